// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkCurvilinearSliceMapperInternals.h
 * @brief internal to vtkCurvilinearSliceMapper: the helpers and state it keeps between frames
 * (shared by the mapper's source files).
 */
#ifndef vtkCurvilinearSliceMapperInternals_h
#define vtkCurvilinearSliceMapperInternals_h

#include "vtkCurvilinearSliceMapper.h"

#include "SliceCullingKernel.h"
#include "vtkCurvilinearReferenceRenderer.h"
#include "vtkCurvilinearShadingBasis.h"
#include "vtkCurvilinearSliceCompositor.h"
#include "vtkCurvilinearSliceGeometry.h"
#include "vtkCurvilinearSliceProgram.h"
#include "vtkCurvilinearTextureAtlas.h"
#include "vtkCurvilinearTextureProvider.h"
#include "vtkCurvilinearTransferTable.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h" // for the helpers' smart pointers
#include "vtkWeakPointer.h"

#include <array>
#include <utility>
#include <vector>

struct vtkCurvilinearSliceMapper::vtkInternals
{
  vtkCurvilinearSliceGeometry Geometry;
  vtkCurvilinearTextureAtlas VolumeAtlas, ColorAtlas, ModulationAtlas;
  vtkCurvilinearTransferTable Transfer;
  vtkCurvilinearSliceCompositor Compositor;
  vtkCurvilinearSliceProgram Program;
  vtkCurvilinearShadingBasis Shading;
  std::vector<float> Vertices;
  double WarnedSpacing = 0.0; ///< the last widened spacing warned about
  bool WarnedClipping = false;
  vtkIdType WarnedDropped = -1, WarnedFailed = -1, WarnedShallow = -1;
  vtkWeakPointer<vtkOpenGLRenderWindow> LastWindow; ///< whose context holds the GL objects
  vtkSmartPointer<vtkCurvilinearTextureProvider> Provider;
  std::array<int, 3> ProviderDims{ { 1, 1, 1 } }; ///< texels of the provider's texture
  vtkCurvilinearReferenceRenderer Reference;      ///< REFERENCE mode
  bool WarnedReference = false;
  /// Empty-space skipping: each block's texture range per brick, and what it was built from.
  std::vector<curviflow::ValueBricks> Bricks;
  std::vector<std::pair<vtkDataArray*, vtkMTimeType>> BrickSources;
};

/// The volume's model coordinates to the renderer's viewport pixels, through the active
/// camera (ADAPTIVE mode's view; vtkCurvilinearSliceMapperView.cxx).
curviflow::ScreenProjection vtkCurvilinearSliceModelToPixels(vtkRenderer* ren, vtkVolume* vol);

#endif
