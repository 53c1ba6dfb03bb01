add_executable(BenchCToCSpaceResample BenchCToCSpaceResample.cxx)
target_link_libraries(BenchCToCSpaceResample PRIVATE CurviFlow::Filters
  VTK::IOParallel VTK::FiltersCore VTK::CommonCore)
target_compile_definitions(BenchCToCSpaceResample PRIVATE
  "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
vtk_module_autoinit(TARGETS BenchCToCSpaceResample
  MODULES CurviFlow::Filters VTK::IOParallel VTK::FiltersCore)

add_executable(BenchTextureAdvection BenchTextureAdvection.cxx)
target_link_libraries(BenchTextureAdvection PRIVATE CurviFlow::Filters CurviFlow::Rendering
  VTK::IOParallel VTK::RenderingOpenGL2 VTK::glew VTK::opengl VTK::CommonCore)
target_compile_definitions(BenchTextureAdvection PRIVATE
  "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
vtk_module_autoinit(TARGETS BenchTextureAdvection
  MODULES CurviFlow::Filters CurviFlow::Rendering VTK::IOParallel VTK::RenderingOpenGL2)
