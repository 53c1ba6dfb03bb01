add_executable(BenchCToCSpaceResample BenchCToCSpaceResample.cxx)
target_link_libraries(BenchCToCSpaceResample PRIVATE CurviFlow::Filters
  VTK::IOParallel VTK::FiltersCore VTK::CommonCore)
target_compile_definitions(BenchCToCSpaceResample PRIVATE
  "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
vtk_module_autoinit(TARGETS BenchCToCSpaceResample
  MODULES CurviFlow::Filters VTK::IOParallel VTK::FiltersCore)
