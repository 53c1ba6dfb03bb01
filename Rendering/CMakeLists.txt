set(classes
  vtkCurviFlowGPUContext
  vtkCurviFlowPipeline
  vtkCurvilinearSliceMapper
  vtkCurvilinearTextureProvider
  vtkCurvilinearTextureSizer
  vtkGPUTextureAdvector
  vtkOpenGLTextureAdvection
  vtkOpenGLUnsteadyTextureAdvection)

# GLSL sources, embedded as C strings.
set(shader_files
  glsl/vtkCurvilinearSliceClippingFS.glsl
  glsl/vtkCurvilinearSliceCompositeFS.glsl
  glsl/vtkCurvilinearSliceCroppingFS.glsl
  glsl/vtkCurvilinearSliceFS.glsl
  glsl/vtkCurvilinearSliceJitterFS.glsl
  glsl/vtkCurvilinearSlicePreIntegrationFS.glsl
  glsl/vtkCurvilinearSliceShadingFS.glsl
  glsl/vtkCurvilinearSliceVS.glsl
  glsl/vtkTextureAdvectionFS.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader IN LISTS shader_files)
  vtk_encode_string(
    INPUT "${shader}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

# The slice mapper's internal helpers (not wrapped, not installed), as vtkVolumeTexture and
# vtkOpenGLVolumeOpacityTable are for VTK's GPU ray caster.
set(private_classes
  vtkCurvilinearReferenceRenderer
  vtkCurvilinearSliceCompositor
  vtkCurvilinearSliceGeometry
  vtkCurvilinearShadingBasis
  vtkCurvilinearSliceProgram
  vtkCurvilinearTextureAtlas
  vtkCurvilinearTransferTable)
set(private_sources)
set(private_headers)
foreach (class IN LISTS private_classes)
  list(APPEND private_sources "${class}.cxx")
  list(APPEND private_headers "${class}.h")
endforeach ()

vtk_module_add_module(CurviFlow::Rendering
  CLASSES ${classes}
  SOURCES ${shader_sources} ${private_sources} vtkGPUTextureAdvectorNoise.cxx
    vtkGPUTextureAdvectorBlocks.cxx vtkGPUTextureAdvectorBlockCoordinates.cxx
    vtkCurvilinearSliceMapperAdaptive.cxx vtkCurvilinearSliceMapperReference.cxx
    vtkCurvilinearSliceMapperView.cxx
    CurviFlowPipelineReport.cxx CurviFlowSceneContext.cxx CurviFlowTextureBudget.cxx
    CurviFlowTextureLook.cxx CurviFlowUnsteadyStage.cxx CurviFlowGPUVelocitySlots.cxx
    CurviFlowPipelineInput.cxx
  NOWRAP_HEADERS CurviFlowPipelineDefaults.h CurviFlowPipelineReport.h CurviFlowSceneContext.h
    CurviFlowTextureBudget.h CurviFlowTextureLook.h
  PRIVATE_HEADERS ${shader_headers} ${private_headers} vtkGPUTextureAdvectorPassScope.h
    CurviFlowUnsteadyStage.h CurviFlowGPUVelocitySlots.h CurviFlowPipelineInput.h
    vtkCurvilinearSliceMapperFrame.h vtkCurvilinearSliceMapperInternals.h)

find_package(X11)
if (X11_FOUND)
  vtk_module_link(CurviFlow::Rendering PRIVATE X11::X11)
endif ()
