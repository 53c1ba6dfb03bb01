vtk_module_add_module(CurviFlow::ParaViewRepresentation
  CLASSES vtkCurvilinearTextureAdvectionRepresentation
  PRIVATE_CLASSES vtkCurviFlowOpacityFocus) # (internal to the representation, not wrapped)
