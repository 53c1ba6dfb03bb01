// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearSliceMapper's REFERENCE mode: the exact picture, ray-cast on the CPU
// (vtkCurvilinearReferenceRenderer, ReferenceRayCastKernel.h) on the frame's planes.
#include "vtkCurvilinearSliceMapper.h"

#include "vtkCurvilinearSliceMapperFrame.h"
#include "vtkCurvilinearSliceMapperInternals.h"

#include "vtkPlaneCollection.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

void vtkCurvilinearSliceMapper::DrawReference(
  vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* renWin, const Frame& frame)
{
  vtkInternals& in = *this->Internals;
  if (in.Provider)
  {
    vtkErrorMacro("REFERENCE mode draws textures given as data, not an animation.");
    return;
  }
  const bool ignored = frame.Shade || frame.Modulate || frame.GradientOpacity || this->Cropping ||
    (this->ClippingPlanes && this->ClippingPlanes->GetNumberOfItems() > 0) ||
    this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND;
  if (ignored && !in.WarnedReference)
  {
    vtkWarningMacro("REFERENCE mode classifies the rendered scalar (and the colour array), "
                    "composited: shading, opacity modulation, gradient opacity, cropping, "
                    "clipping planes and the intensity projections are not applied.");
  }
  in.WarnedReference = ignored;
  vtkCurvilinearReferenceRenderer::Request request;
  request.Normal = frame.Normal;
  request.Planes = &frame.Planes;
  std::copy(frame.ScalarRange, frame.ScalarRange + 2, request.ScalarRange);
  std::copy(frame.ColorRange, frame.ColorRange + 2, request.ColorRange);
  request.ColorArray = frame.ColorByArray ? this->ColorArrayName : nullptr;
  double b[6];
  this->GetBounds(b); // (the rays relative to the bounds' centre: precision far from 0)
  request.Origin = 0.5 * glm::dvec3(b[0] + b[1], b[2] + b[3], b[4] + b[5]);
  std::string error;
  if (!in.Reference.Draw(
        ren, vol, renWin, in.Geometry.Blocks(), this, request, in.Transfer, in.Compositor, error))
  {
    vtkErrorMacro(<< error);
    return;
  }
  this->LastReferenceSamples = in.Reference.GetStatistics().Samples;
  this->UpdateProgress(1.0);
}
