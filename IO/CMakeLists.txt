vtk_module_add_module(CurviFlow::IO
  CLASSES vtkCurviFlowReader)
