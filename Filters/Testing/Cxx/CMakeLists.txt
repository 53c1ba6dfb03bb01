vtk_add_test_cxx(CurviFlowFiltersCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestCSpaceKernels.cxx
  TestCSpaceAffine.cxx
  TestCSpaceConvergence.cxx
  TestCSpaceDegenerate.cxx
  TestDeltaWingVortex.cxx
  TestCSpaceScaleInvariance.cxx
  TestCSpaceBadInput.cxx
  TestCSpaceRealData.cxx
  TestCSpacePipeline.cxx
  TestTextureAdvectionKernel.cxx
  TestTextureAdvection.cxx
  TestAdvectionContinuation.cxx
  TestPSpaceSeeding.cxx
  TestLagrangianNoise.cxx
  TestSharpAdvection.cxx
  TestTimeStep.cxx
  TestFlowTerms.cxx
  TestCSpaceAccuracy.cxx
  TestWallFilter.cxx
  TestSeedRegion.cxx
  TestTextureSeeding.cxx
  TestTextureToGrid.cxx
  TestBlockConnectivity.cxx
  TestBlockHalo.cxx
  TestChimera.cxx
  TestUnsteadyAdvection.cxx
  TestUnsteadyFlows.cxx
  TestUnsteadySeries.cxx)
vtk_test_cxx_executable(CurviFlowFiltersCxxTests tests
  DISABLE_FLOATING_POINT_EXCEPTIONS)
target_compile_definitions(CurviFlowFiltersCxxTests PRIVATE
  "CURVIFLOW_DATA_DIR=\"${CURVIFLOW_DATA_DIR}\"")
# Real-data checks skip (exit 125) when ../shared/data is absent (TestCSpaceAccuracy after
# its synthetic checks).
set_tests_properties("CurviFlow::FiltersCxx-TestCSpaceRealData"
  "CurviFlow::FiltersCxx-TestCSpaceAccuracy" "CurviFlow::FiltersCxx-TestWallFilter"
  "CurviFlow::FiltersCxx-TestBlockHalo"
  PROPERTIES SKIP_RETURN_CODE 125)
target_include_directories(CurviFlowFiltersCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Include")
