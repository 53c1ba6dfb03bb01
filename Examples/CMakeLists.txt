add_executable(curviflow-cspace curviflow-cspace.cxx)
target_link_libraries(curviflow-cspace PRIVATE CurviFlow::Filters
  VTK::IOParallel VTK::IOXML VTK::CommonSystem)
vtk_module_autoinit(TARGETS curviflow-cspace MODULES CurviFlow::Filters VTK::IOParallel VTK::IOXML)
install(TARGETS curviflow-cspace RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
