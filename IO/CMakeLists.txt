vtk_module_add_module(CurviFlow::IO
  CLASSES vtkCurviFlowReader
  SOURCES CurviFlowPlot3DHeader.cxx CurviFlowReadGuard.cxx
  HEADERS CurviFlowPlot3DHeader.h CurviFlowReadGuard.h)
