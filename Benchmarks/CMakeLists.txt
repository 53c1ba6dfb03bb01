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

add_executable(BenchSliceScaling BenchSliceScaling.cxx)
target_link_libraries(BenchSliceScaling PRIVATE CurviFlow::Filters CurviFlow::Rendering
  VTK::FiltersGeneral VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchSliceScaling MODULES CurviFlow::Filters CurviFlow::Rendering
  VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2)

add_executable(BenchSliceFragments BenchSliceFragments.cxx)
target_link_libraries(BenchSliceFragments PRIVATE CurviFlow::Filters CurviFlow::Rendering
  VTK::IOImage VTK::IOParallel VTK::RenderingOpenGL2 VTK::glew VTK::opengl)
target_include_directories(BenchSliceFragments PRIVATE "${PROJECT_SOURCE_DIR}/Utilities")
target_compile_definitions(BenchSliceFragments PRIVATE
  "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
vtk_module_autoinit(TARGETS BenchSliceFragments MODULES CurviFlow::Filters CurviFlow::Rendering
  VTK::IOParallel VTK::RenderingOpenGL2)

add_executable(BenchGPUSlicing BenchGPUSlicing.cxx)
target_link_libraries(BenchGPUSlicing PRIVATE CurviFlow::Filters CurviFlow::Rendering
  VTK::IOParallel VTK::RenderingOpenGL2 VTK::glew VTK::opengl)
target_include_directories(BenchGPUSlicing PRIVATE "${PROJECT_SOURCE_DIR}/Utilities")
target_compile_definitions(BenchGPUSlicing PRIVATE "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
vtk_module_autoinit(TARGETS BenchGPUSlicing MODULES CurviFlow::Filters CurviFlow::Rendering VTK::IOParallel
  VTK::RenderingOpenGL2)

# The rendering benchmarks hold their X display from their start (see the file).
foreach(bench IN ITEMS BenchTextureAdvection BenchSliceMapper BenchBlockHalo BenchSliceStudy
    BenchSliceScaling BenchGPUSlicing BenchSliceFragments)
  target_sources(${bench} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Include/CurviFlowHoldDisplay.cxx")
endforeach()

add_executable(BenchAdvectionStudy BenchAdvectionStudy.cxx)
target_link_libraries(BenchAdvectionStudy PRIVATE CurviFlow::Filters CurviFlow::Kernels
  VTK::IOParallel VTK::FiltersFlowPaths VTK::CommonCore)
target_include_directories(BenchAdvectionStudy PRIVATE "${PROJECT_SOURCE_DIR}/Utilities")
target_compile_definitions(BenchAdvectionStudy PRIVATE
  "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
vtk_module_autoinit(TARGETS BenchAdvectionStudy
  MODULES CurviFlow::Filters VTK::IOParallel VTK::FiltersFlowPaths)

# The vertex-program slicing draws what the CPU slicing draws (pictures, not timings).
add_test(NAME CurviFlow::Bench-gpu-slicing-pictures
  COMMAND BenchGPUSlicing "${CURVIFLOW_DATA_DIR}" 128 64)
set_tests_properties(CurviFlow::Bench-gpu-slicing-pictures PROPERTIES LABELS "CurviFlow::Benchmarks")

add_executable(BenchUnsteadyAdvection BenchUnsteadyAdvection.cxx)
target_link_libraries(BenchUnsteadyAdvection PRIVATE CurviFlow::Filters CurviFlow::Rendering
  VTK::FiltersCore VTK::CommonCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchUnsteadyAdvection MODULES CurviFlow::Filters
  CurviFlow::Rendering VTK::FiltersCore VTK::RenderingOpenGL2)
target_sources(BenchUnsteadyAdvection PRIVATE
  "${PROJECT_SOURCE_DIR}/Testing/Include/CurviFlowHoldDisplay.cxx")

# The pipeline over MPI ranks (run under mpiexec; BenchMPIPipeline.cxx).
if (TARGET VTK::ParallelMPI)
  add_executable(BenchMPIPipeline BenchMPIPipeline.cxx)
  target_link_libraries(BenchMPIPipeline PRIVATE CurviFlow::Filters CurviFlow::Rendering
    VTK::ParallelMPI VTK::FiltersExtraction VTK::CommonSystem VTK::RenderingOpenGL2)
  vtk_module_autoinit(TARGETS BenchMPIPipeline MODULES CurviFlow::Filters CurviFlow::Rendering
    VTK::RenderingOpenGL2)
endif ()

# The time budget's nominal step cost against the clock (BenchStepCost.cxx).
add_executable(BenchStepCost BenchStepCost.cxx)
target_link_libraries(BenchStepCost PRIVATE CurviFlow::Filters CurviFlow::Rendering
  VTK::CommonCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchStepCost MODULES CurviFlow::Filters CurviFlow::Rendering
  VTK::RenderingOpenGL2)
target_sources(BenchStepCost PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Include/CurviFlowHoldDisplay.cxx")
