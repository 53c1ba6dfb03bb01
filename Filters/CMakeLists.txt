set(classes
  vtkCSpacePathAccuracy
  vtkCToCSpaceResample
  vtkCurvilinearFlowSource
  vtkCurvilinearWallFilter
  vtkCurviFlowGatherPieces
  vtkCurviFlowOpacityFocus
  vtkCurviFlowSeedRegionStage
  vtkGridMotionVelocity
  vtkTextureAdvection
  vtkTextureSeeding
  vtkTextureToGrid
  vtkUnsteadyTextureAdvection)

vtk_module_add_module(CurviFlow::Filters
  CLASSES ${classes}
  SOURCES CurviFlowAdvectionState.cxx CurviFlowBlockConnectivity.cxx CurviFlowChimera.cxx CurviFlowFieldContract.cxx
    CurviFlowFlowScales.cxx CurviFlowSeedRegion.cxx CurviFlowThreads.cxx
    vtkTextureAdvectionSchemes.cxx
    vtkTextureAdvectionBlocks.cxx vtkTextureAdvectionFlowScales.cxx
    vtkTextureSeedingDye.cxx
  NOWRAP_HEADERS CurviFlowFieldContract.h CurviFlowSetRange.h CurviFlowFlowScales.h CurviFlowGridPoints.h
    CurviFlowSeedRegion.h CurviFlowThreads.h
  PRIVATE_HEADERS CurviFlowAdvectionState.h CurviFlowBlockConnectivity.h CurviFlowChimera.h CurviFlowCSpaceArrays.h
    CurviFlowProgressStages.h vtkTextureSeedingError.h)
