set(classes
  vtkCSpacePathAccuracy
  vtkCToCSpaceResample
  vtkCurvilinearFlowSource
  vtkTextureAdvection)

# Numerical kernels: plain C++ over arrays (no pipeline code), not wrapped for Python.
set(kernel_sources
  CSpacePathKernel.cxx
  CSpaceTransformKernel.cxx
  CellLocationKernel.cxx
  SyntheticGrids.cxx
  TextureAdvectionKernel.cxx)
set(kernel_headers
  CSpacePathKernel.h
  CSpaceTransformKernel.h
  CellLocationKernel.h
  SyntheticGrids.h
  TextureAdvectionKernel.h)

vtk_module_add_module(CurviFlow::Filters
  CLASSES ${classes}
  SOURCES ${kernel_sources}
  NOWRAP_HEADERS ${kernel_headers})
vtk_module_link(CurviFlow::Filters PUBLIC ${CURVIFLOW_GLM_TARGET})
