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

add_executable(BenchSliceMapper BenchSliceMapper.cxx)
target_link_libraries(BenchSliceMapper PRIVATE CurviFlow::Filters CurviFlow::Rendering
  VTK::IOParallel VTK::FiltersGeneral VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::RenderingOpenGL2)
target_compile_definitions(BenchSliceMapper PRIVATE "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
vtk_module_autoinit(TARGETS BenchSliceMapper MODULES CurviFlow::Filters CurviFlow::Rendering
  VTK::IOParallel VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2)

add_executable(BenchBlockHalo BenchBlockHalo.cxx)
target_link_libraries(BenchBlockHalo PRIVATE CurviFlow::Filters CurviFlow::Rendering
  VTK::FiltersExtraction VTK::CommonCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchBlockHalo MODULES CurviFlow::Filters CurviFlow::Rendering
  VTK::RenderingOpenGL2)

add_executable(BenchSliceStudy BenchSliceStudy.cxx)
target_link_libraries(BenchSliceStudy PRIVATE CurviFlow::Filters CurviFlow::Rendering
  VTK::IOParallel VTK::FiltersCore VTK::FiltersGeneral VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2 VTK::glew VTK::opengl)
target_include_directories(BenchSliceStudy PRIVATE "${PROJECT_SOURCE_DIR}/Utilities")
target_compile_definitions(BenchSliceStudy PRIVATE "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
vtk_module_autoinit(TARGETS BenchSliceStudy MODULES CurviFlow::Filters CurviFlow::Rendering
  VTK::IOParallel VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2)

# The rendering benchmarks hold their X display from their start (see the file).
foreach(bench IN ITEMS BenchTextureAdvection BenchSliceMapper BenchBlockHalo BenchSliceStudy)
  target_sources(${bench} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Include/CurviFlowHoldDisplay.cxx")
endforeach()
