add_executable(curviflow-accuracy curviflow-accuracy.cxx)
target_link_libraries(curviflow-accuracy PRIVATE CurviFlow::Filters VTK::IOParallel VTK::IOXML)
target_compile_definitions(curviflow-accuracy PRIVATE "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
vtk_module_autoinit(TARGETS curviflow-accuracy MODULES CurviFlow::Filters VTK::IOParallel VTK::IOXML)

# An analytic unsteady flow as a ParaView time series (.vts steps and their .pvd), issue 27.
add_executable(curviflow-series curviflow-series.cxx)
target_link_libraries(curviflow-series PRIVATE CurviFlow::Filters VTK::IOXML VTK::vtksys VTK::cgns)
vtk_module_autoinit(TARGETS curviflow-series MODULES CurviFlow::Filters VTK::IOXML)
install(TARGETS curviflow-series RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

add_executable(curviflow-render curviflow-render.cxx
  CurviFlowRenderOptions.cxx CurviFlowRenderOutput.cxx
  CurviFlowRenderTextures.cxx CurviFlowSafeFile.cxx)
target_link_libraries(curviflow-render PRIVATE CurviFlow::Filters CurviFlow::IO CurviFlow::Rendering
  VTK::IOParallel VTK::IOXML VTK::IOImage VTK::IOOggTheora VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingAnnotation VTK::RenderingFreeType VTK::FiltersCore
  VTK::FiltersGeometry VTK::FiltersGeneral VTK::CommonSystem VTK::InteractionStyle
  VTK::RenderingUI VTK::IOCGNSReader)
vtk_module_autoinit(TARGETS curviflow-render MODULES CurviFlow::Filters CurviFlow::Rendering
  VTK::IOParallel VTK::IOXML VTK::IOImage VTK::IOOggTheora VTK::RenderingOpenGL2
  VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingUI)
install(TARGETS curviflow-render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
