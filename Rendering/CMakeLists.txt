set(classes
  vtkCurviFlowGPUContext)

vtk_module_add_module(CurviFlow::Rendering
  CLASSES ${classes})
find_package(X11)
if (X11_FOUND)
  vtk_module_link(CurviFlow::Rendering PRIVATE X11::X11)
endif ()
