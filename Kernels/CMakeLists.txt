# The kernel library: plain C++ over arrays and GLM. Interfaces take no VTK pipeline types;
# implementations use vtkSMPTools (parallel loops) and, as the boundary fill's fall-back,
# vtkContourTriangulator. Not wrapped for Python.
set(kernels
  AdaptiveClusterKernel
  BlockAtlasKernel
  BlockConnectivityKernel
  BlockCoordinateKernel
  BlockHaloKernel
  BodyViewKernel
  BoundaryMesh
  BoundaryRefinement
  BoundarySliceKernel
  CSpacePathKernel
  CSpaceTransformKernel
  CellLocationKernel
  ChimeraDonorKernel
  FlowScaleKernel
  LagrangianNoiseKernel
  LevelSetDyeKernel
  PlanarPolygonFill
  PreIntegrationKernel
  ReferenceRayCastKernel
  ShadingBasisKernel
  SliceCullingKernel
  SliceGeometryKernel
  SyntheticGrids
  TextureAdvectionKernel
  TextureSizeKernel
  UnsteadyFlows
  WallFaceKernel)
set(sources)
set(headers)
foreach (kernel IN LISTS kernels)
  list(APPEND sources "${kernel}.cxx")
  list(APPEND headers "${kernel}.h")
endforeach ()

# (CSpaceTransformKernel.h's resampling stage has a source file of its own.)
list(APPEND sources CSpaceResampleKernel.cxx)
vtk_module_add_module(CurviFlow::Kernels
  SOURCES ${sources}
  HEADERS ${headers})
vtk_module_link(CurviFlow::Kernels PUBLIC ${CURVIFLOW_GLM_TARGET})
