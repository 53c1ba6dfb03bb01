// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowStudyBaselines.h
 * @brief BenchSliceStudy's baselines beside the slicer: what else a VTK user would pick (the
 * texture resampled to a box through vtkSmartVolumeMapper; the tetrahedralized grid through
 * vtkUnstructuredGridVolumeRayCastMapper), and the physical floor: the slice fragments drawn
 * with the cheapest shader there is (one 3D-texture fetch and a blend per fragment, no
 * geometry work), which no slicing mode can go below on the same machine.
 */
#ifndef CurviFlowStudyBaselines_h
#define CurviFlowStudyBaselines_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkResampleToImage.h"
#include "vtkShaderProgram.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace cfstudy
{

/// @p grid (with the texture as its point scalars) resampled to @p n^3 points in its bounds,
/// as a vtkSmartVolumeMapper's input (points outside the grid get 0: transparent).
inline vtkSmartPointer<vtkSmartVolumeMapper> ResampledMapper(vtkDataSet* grid, int n)
{
  vtkNew<vtkResampleToImage> resample;
  resample->SetInputDataObject(grid);
  resample->SetSamplingDimensions(n, n, n);
  resample->UseInputBoundsOn();
  resample->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(resample->GetOutput());
  image->GetPointData()->SetActiveScalars(grid->GetPointData()->GetScalars()->GetName());
  auto mapper = vtkSmartPointer<vtkSmartVolumeMapper>::New();
  mapper->SetInputData(image);
  mapper->SetRequestedRenderModeToGPU();
  return mapper;
}

/**
 * Seconds (median of @p frames) to draw @p planes screen-aligned quads, each covering
 * @p coverage of @p win's pixels, with a fragment shader that fetches @p texture's scalars (as
 * a float 3D texture of its dimensions) once and blends: the fragments of that many slices of
 * that area, and nothing else. Negative when the shader or texture cannot be made.
 */
inline double PhysicalFloor(
  vtkOpenGLRenderWindow* win, vtkImageData* texture, int planes, double coverage, int frames)
{
  vtkDataArray* values = texture->GetPointData()->GetScalars();
  std::vector<float> texels(static_cast<std::size_t>(values->GetNumberOfTuples()));
  for (vtkIdType t = 0; t < values->GetNumberOfTuples(); ++t)
  {
    texels[t] = static_cast<float>(values->GetTuple1(t));
  }
  const int* dims = texture->GetDimensions();
  win->MakeCurrent();
  auto tex = vtkSmartPointer<vtkTextureObject>::New();
  tex->SetContext(win);
  tex->SetMinificationFilter(vtkTextureObject::Linear);
  tex->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!tex->Create3DFromRaw(
        dims[0], dims[1], dims[2], 1, VTK_FLOAT, const_cast<float*>(texels.data())))
  {
    return -1.0;
  }
  const char* fs = "//VTK::System::Dec\n"
                   "in vec2 texCoord;\n"
                   "uniform sampler3D tex;\n"
                   "uniform float depth;\n"
                   "//VTK::Output::Dec\n"
                   "void main() {\n"
                   "  float v = texture(tex, vec3(texCoord, depth)).r;\n"
                   "  gl_FragData[0] = vec4(v, v, v, 0.05);\n"
                   "}\n";
  vtkOpenGLQuadHelper quad(win, nullptr, fs, "");
  if (!quad.Program || !quad.Program->GetCompiled())
  {
    return -1.0;
  }
  const int* size = win->GetSize();
  const double side = std::sqrt(std::max(coverage, 0.0));
  const int w = std::max(1, int(side * size[0])), h = std::max(1, int(side * size[1]));
  vtkOpenGLState* state = win->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglViewport viewport(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglViewport((size[0] - w) / 2, (size[1] - h) / 2, w, h);
  win->GetShaderCache()->ReadyShaderProgram(quad.Program);
  tex->Activate();
  quad.Program->SetUniformi("tex", tex->GetTextureUnit());
  std::vector<double> t;
  for (int f = 0; f <= frames; ++f) // (the first a warm-up)
  {
    const auto t0 = std::chrono::steady_clock::now();
    for (int p = 0; p < planes; ++p)
    {
      quad.Program->SetUniformf("depth", (p + 0.5f) / planes);
      quad.Render();
    }
    glFinish();
    if (f > 0)
    {
      t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  tex->Deactivate();
  tex->ReleaseGraphicsResources(win);
  std::sort(t.begin(), t.end());
  return t.empty() ? -1.0 : t[t.size() / 2];
}

} // namespace cfstudy

#endif
