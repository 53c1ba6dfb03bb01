vtk_add_test_cxx(CurviFlowRenderingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestAdaptiveClusters.cxx
  TestBoundarySlice.cxx
  TestCurviFlowPipeline.cxx
  TestFuzzPipeline.cxx
  TestGPUBlockHalo.cxx
  TestGPUContext.cxx
  TestGPULagrangianNoise.cxx
  TestGPUSharpAdvection.cxx
  TestGPUTextureAdvection.cxx
  TestGPUUnsteadyAdvection.cxx
  TestReferenceRenderer.cxx
  TestSliceCulling.cxx
  TestSliceGeometry.cxx
  TestSliceMapperAPI.cxx
  TestSliceMapperAnimation.cxx
  TestSliceMapperBadInput.cxx
  TestSliceMapperCulling.cxx
  TestSliceMapperLargeCoordinates.cxx
  TestSliceMapperOptions.cxx
  TestSliceMapperPreIntegration.cxx
  TestSliceMapperShading.cxx
  TestStabilityExtremes.cxx
  TestTextureSizer.cxx)
vtk_test_cxx_executable(CurviFlowRenderingCxxTests tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS
  "${PROJECT_SOURCE_DIR}/Testing/Include/CurviFlowHoldDisplay.cxx")
target_include_directories(CurviFlowRenderingCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Include")
target_compile_definitions(CurviFlowRenderingCxxTests PRIVATE
  "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")

set_tests_properties("CurviFlow::RenderingCxx-TestSliceMapperAnimation" PROPERTIES RUN_SERIAL ON)
# The 1,000-frame soak (issue 14): host memory flat, the texture finite and moving. Labelled
# Soak as well, so that the sanitizer run (where memory and time mean nothing) leaves it out.
add_test(NAME "CurviFlow::RenderingCxx-TestAnimationSoak"
  COMMAND CurviFlowRenderingCxxTests TestSliceMapperAnimation --soak)
set_tests_properties("CurviFlow::RenderingCxx-TestAnimationSoak" PROPERTIES RUN_SERIAL ON
  LABELS "CurviFlow::Rendering;CurviFlow::Soak")
# The tests that exit 125 (skipped) without the real data or without a GPU context, stated
# here rather than left to the VTK version's vtk_add_test_cxx.
set_tests_properties("CurviFlow::RenderingCxx-TestBoundarySlice" PROPERTIES SKIP_RETURN_CODE 125)
set_tests_properties("CurviFlow::RenderingCxx-TestGPUTextureAdvection"
  "CurviFlow::RenderingCxx-TestGPUBlockHalo" "CurviFlow::RenderingCxx-TestReferenceRenderer"
  "CurviFlow::RenderingCxx-TestGPULagrangianNoise" "CurviFlow::RenderingCxx-TestGPUSharpAdvection"
  "CurviFlow::RenderingCxx-TestGPUUnsteadyAdvection"
  PROPERTIES SKIP_RETURN_CODE 125)

# Image regression tests: baselines in Rendering/Testing/Data/Baseline.
vtk_add_test_cxx(CurviFlowRenderingImageTests image_tests
  TestSliceMapperBluntFin.cxx
  TestSliceMapperCombustor.cxx
  TestSliceMapperCylinder.cxx
  TestSliceMapperLOXPost.cxx
  TestSliceMapperMultiBlock.cxx)
vtk_test_cxx_executable(CurviFlowRenderingImageTests image_tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS
  "${PROJECT_SOURCE_DIR}/Testing/Include/CurviFlowHoldDisplay.cxx")
target_include_directories(CurviFlowRenderingImageTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Include")
target_compile_definitions(CurviFlowRenderingImageTests PRIVATE
  "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
set_tests_properties(
  "CurviFlow::RenderingCxx-TestSliceMapperBluntFin"
  "CurviFlow::RenderingCxx-TestSliceMapperCombustor"
  "CurviFlow::RenderingCxx-TestSliceMapperLOXPost"
  "CurviFlow::RenderingCxx-TestSliceMapperMultiBlock"
  PROPERTIES SKIP_RETURN_CODE 125)

# The pipeline over MPI ranks (TestMPIPipeline.cxx): one process (as vtk_add_test_cxx runs
# it), and 2, 3 and 4 ranks under mpiexec (oversubscribed: this machine may have fewer cores).
if (TARGET VTK::ParallelMPI)
  find_program(CURVIFLOW_MPIEXEC NAMES mpiexec mpirun)
  vtk_add_test_cxx(CurviFlowMPITests mpi_tests NO_DATA NO_VALID NO_OUTPUT TestMPIPipeline.cxx)
  vtk_test_cxx_executable(CurviFlowMPITests mpi_tests
    RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
  target_link_libraries(CurviFlowMPITests PRIVATE VTK::ParallelMPI VTK::FiltersExtraction)
  target_include_directories(CurviFlowMPITests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Include")
  # (labelled MPI too: the sanitizer build leaves them out, as it does not build this executable)
  set_tests_properties("CurviFlow::RenderingCxx-TestMPIPipeline" PROPERTIES
    LABELS "CurviFlow::Rendering;CurviFlow::MPI")
  if (CURVIFLOW_MPIEXEC)
    foreach (ranks 2 3 4)
      add_test(NAME "CurviFlow::RenderingCxx-TestMPIPipeline-${ranks}-ranks"
        COMMAND "${CURVIFLOW_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${ranks}
          "$<TARGET_FILE:CurviFlowMPITests>" TestMPIPipeline)
      set_tests_properties("CurviFlow::RenderingCxx-TestMPIPipeline-${ranks}-ranks" PROPERTIES
        TIMEOUT 120 LABELS "CurviFlow::Rendering;CurviFlow::MPI")
    endforeach ()
  endif ()
endif ()
