set(classes
  vtkCSpacePathAccuracy
  vtkCToCSpaceResample
  vtkCurvilinearFlowSource
  vtkCurvilinearWallFilter
  vtkTextureAdvection)

vtk_module_add_module(CurviFlow::Filters
  CLASSES ${classes}
  SOURCES CurviFlowFieldContract.cxx vtkTextureAdvectionSchemes.cxx
  NOWRAP_HEADERS CurviFlowFieldContract.h
  PRIVATE_HEADERS CurviFlowProgressStages.h)
