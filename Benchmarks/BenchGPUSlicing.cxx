// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: where should the per-plane slice geometry be computed? The mapper's way (the CPU
// kernel curviflow::SliceHexahedra cuts the Kuhn tetrahedra of every hexahedron by every plane;
// the triangles are packed as floats, uploaded and drawn in one call) against the vertex-program
// slicing of Rezk-Salama and Kolb (2005) for tetrahedra: the tetrahedra's corners stay on the
// GPU in a buffer texture; each frame the CPU computes each tetrahedron's depth range, sorts
// them by it and uploads the order (one float per tetrahedron); each plane is an instanced draw
// of a 4-vertex strip per candidate tetrahedron (the tetrahedra are grouped by depth extent in
// powers of two of the plane spacing; in each group, those whose nearest depth lies within the
// group's largest extent before the plane), whose vertex program sorts the corners by their
// distance to the plane and places the strip's vertices on the cut edges (a triangle, a quad,
// or nothing). Both draw the same planes, farthest first, with the same fragment program (one
// fetch of the C-Space texture and a blend), at WIDTHxWIDTH under a parallel camera: median
// frame time after a warm-up (glFinish included), the CPU share, and the pictures' difference.
// Per cell and 4x4x4 clusters, on the synthetic O-grid and (when ../shared/data is there) the
// blunt fin. Exits non-zero when the pictures differ by more than round-off (a ctest runs it
// small).
//
//   xvfb-run -a build/bin/BenchGPUSlicing [DATA_DIR [WIDTH [PLANES]]]
#include "CurviFlowData.h"
#include "CurviFlowGridPoints.h"
#include "CurviFlowThreads.h"
#include "SliceGeometryKernel.h"
#include "TextureAdvectionKernel.h"
#include "vtkCurvilinearFlowSource.h"

#include "vtkCamera.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkStructuredGrid.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

namespace
{
constexpr int DefaultWidth = 512;
constexpr int DefaultPlanes = 256;
constexpr int TimedFrames = 5;
constexpr float SliceAlpha = 0.05f;
/// The two slicings draw the same triangles (split differently): their pictures may differ by
/// the rasteriser's round-off on shared edges, no more.
constexpr int MaxLevels = 4;
constexpr double MaxOverShare = 0.005;
constexpr int MaxExtentClass = 20; ///< depth extents up to 2^20 plane spacings
const int KuhnTets[6][4] = { { 0, 1, 3, 7 }, { 0, 1, 5, 7 }, { 0, 2, 3, 7 }, { 0, 2, 6, 7 },
  { 0, 4, 5, 7 }, { 0, 4, 6, 7 } };

const char* FragmentShader = R"(//VTK::System::Dec
in vec3 tc;
uniform sampler3D tex;
//VTK::Output::Dec
void main()
{
  float v = texture(tex, tc).r;
  gl_FragData[0] = vec4(v * alpha, v * alpha, v * alpha, alpha);
}
)";

const char* CPUVertexShader = R"(//VTK::System::Dec
in vec3 vertexMC;
in vec3 tcoordMC;
uniform mat4 MCDCMatrix;
out vec3 tc;
void main()
{
  tc = tcoordMC;
  gl_Position = MCDCMatrix * vec4(vertexMC, 1.0);
}
)";

// Corners: 8 texels per tetrahedron (4 positions, then 4 texture coordinates); order: the
// tetrahedra sorted by nearest depth.
const char* GPUVertexShader = R"(//VTK::System::Dec
uniform samplerBuffer corners;
uniform samplerBuffer order;
uniform int base;
uniform vec3 normal;
uniform float plane;
uniform mat4 MCDCMatrix;
out vec3 tc;
void main()
{
  int tet = int(texelFetch(order, base + gl_InstanceID).r);
  vec3 x[4];
  vec3 t[4];
  float s[4];
  for (int v = 0; v < 4; ++v)
  {
    x[v] = texelFetch(corners, 8 * tet + v).xyz;
    t[v] = texelFetch(corners, 8 * tet + 4 + v).xyz;
    s[v] = dot(normal, x[v]) - plane;
  }
  int i[4] = int[4](0, 1, 2, 3);
  // Sorting network on the distances (5 compare-exchanges).
  ivec2 pairs[5] = ivec2[5](ivec2(0, 1), ivec2(2, 3), ivec2(0, 2), ivec2(1, 3), ivec2(1, 2));
  for (int p = 0; p < 5; ++p)
  {
    int a = pairs[p].x, b = pairs[p].y;
    if (s[i[b]] < s[i[a]])
    {
      int tmp = i[a];
      i[a] = i[b];
      i[b] = tmp;
    }
  }
  int below = 0; // a distance of 0 counts as above, as in the CPU kernel
  for (int v = 0; v < 4; ++v)
  {
    below += s[v] < 0.0 ? 1 : 0;
  }
  int k = gl_VertexID;
  ivec2 e;
  if (below == 1)
  {
    e = ivec2(i[0], i[min(k + 1, 3)]);
  }
  else if (below == 2)
  {
    e = ivec2(i[k / 2], i[2 + k % 2]);
  }
  else if (below == 3)
  {
    e = ivec2(i[min(k, 2)], i[3]);
  }
  else
  {
    tc = vec3(0.0);
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // every vertex alike: nothing drawn
    return;
  }
  float w = s[e.x] / (s[e.x] - s[e.y]);
  tc = mix(t[e.x], t[e.y], w);
  gl_Position = MCDCMatrix * vec4(mix(x[e.x], x[e.y], w), 1.0);
}
)";

double Since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The scene: a window, a parallel camera on the grid, the planes and the texture.
struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkOpenGLRenderWindow* GL = nullptr;
  vtkNew<vtkTextureObject> Texture;
  glm::dvec3 Normal{ 0.0 };
  std::vector<double> Planes;
  float MCDC[16];
  double TexScale[3] = { 1, 1, 1 }, TexOffset[3] = { 0, 0, 0 }; ///< node units to [0, 1]
};

struct Result
{
  double Seconds = 0.0, CPU = 0.0;
  long long Primitives = 0;
  std::vector<unsigned char> Pixels;
};

void BeginFrame(Scene& s)
{
  const int* size = s.Window->GetSize();
  glViewport(0, 0, size[0], size[1]);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void EndFrame(Scene& s, Result& r, bool read)
{
  glFinish();
  if (read)
  {
    const int* size = s.Window->GetSize();
    r.Pixels.resize(std::size_t(size[0]) * size[1] * 4);
    glReadPixels(0, 0, size[0], size[1], GL_RGBA, GL_UNSIGNED_BYTE, r.Pixels.data());
  }
}

vtkShaderProgram* Program(Scene& s, const char* vs)
{
  std::string fs = FragmentShader;
  fs.replace(fs.find("in vec3 tc;"), 11,
    "in vec3 tc;\nconst float alpha = " + std::to_string(SliceAlpha) + ";");
  vtkShaderProgram* p = s.GL->GetShaderCache()->ReadyShaderProgram(vs, fs.c_str(), "");
  if (!p)
  {
    std::fprintf(stderr, "shader did not compile\n");
    return nullptr;
  }
  p->SetUniformMatrix4x4("MCDCMatrix", s.MCDC);
  p->SetUniformi("tex", s.Texture->GetTextureUnit());
  return p;
}

/// The mapper's way: the CPU cuts, packs and uploads; one draw.
Result CPUSlicing(Scene& s, const std::vector<curviflow::Hexahedron>& hexes)
{
  Result r;
  vtkNew<vtkOpenGLBufferObject> vbo;
  vtkNew<vtkOpenGLVertexArrayObject> vao;
  std::vector<curviflow::SliceTriangles> slices;
  std::vector<float> v;
  std::vector<double> times;
  vtkShaderProgram* p = Program(s, CPUVertexShader); // (compiled once, outside the frames)
  if (!p)
    return r;
  for (int f = 0; f <= TimedFrames; ++f)
  {
    const auto t0 = std::chrono::steady_clock::now();
    curviflow::SliceHexahedra(hexes, s.Normal, s.Planes, slices);
    v.clear();
    for (const auto& t : slices)
      for (std::size_t q = 0; q < t.X.size(); ++q)
        for (int a : { 0, 1, 2, 3, 4, 5 })
          v.push_back(a < 3 ? float(t.X[q][a])
                            : float(t.Xi[q][a - 3] * s.TexScale[a - 3] + s.TexOffset[a - 3]));
    vbo->Upload(v, vtkOpenGLBufferObject::ArrayBuffer);
    const double cpu = Since(t0);
    s.GL->GetShaderCache()->ReadyShaderProgram(p);
    vao->Bind();
    vao->AddAttributeArray(p, vbo, "vertexMC", 0, 6 * sizeof(float), VTK_FLOAT, 3, false);
    vao->AddAttributeArray(
      p, vbo, "tcoordMC", 3 * sizeof(float), 6 * sizeof(float), VTK_FLOAT, 3, false);
    BeginFrame(s);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(v.size() / 6));
    EndFrame(s, r, f == TimedFrames);
    vao->Release();
    if (f > 0)
    {
      times.push_back(Since(t0));
      r.CPU += cpu / TimedFrames;
    }
    r.Primitives = (long long)(v.size() / 18);
  }
  std::sort(times.begin(), times.end());
  r.Seconds = times[times.size() / 2];
  vao->ReleaseGraphicsResources();
  vbo->ReleaseGraphicsResources();
  return r;
}

/// The vertex-program slicing (see the top).
Result GPUSlicing(Scene& s, const std::vector<curviflow::Hexahedron>& hexes)
{
  const double spacing = s.Planes.size() > 1 ? s.Planes[1] - s.Planes[0] : 1.0;
  Result r;
  const std::size_t ntet = 6 * hexes.size();
  std::vector<float> corners(ntet * 8 * 4);
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (int k = 0; k < 6; ++k)
      for (int v = 0; v < 4; ++v)
      {
        float* c = &corners[((6 * h + k) * 8 + v) * 4];
        const int b = KuhnTets[k][v];
        for (int a = 0; a < 3; ++a)
        {
          c[a] = float(hexes[h].X[b][a]);
          c[16 + a] = float(hexes[h].Xi[b][a] * s.TexScale[a] + s.TexOffset[a]);
        }
      }
  vtkNew<vtkOpenGLBufferObject> cornerBuffer, orderBuffer;
  cornerBuffer->Upload(corners, vtkOpenGLBufferObject::TextureBuffer);
  vtkNew<vtkTextureObject> cornerTex, orderTex;
  cornerTex->SetContext(s.GL);
  orderTex->SetContext(s.GL);
  cornerTex->CreateTextureBuffer(unsigned(ntet * 8), 4, VTK_FLOAT, cornerBuffer);
  std::vector<float> nearest(ntet), order(ntet);
  std::vector<std::uint32_t> ids(ntet);
  vtkNew<vtkOpenGLVertexArrayObject> vao; // (no attributes: the strips come from the buffers)
  std::vector<double> times;
  std::vector<float> extent(ntet), sorted(ntet);
  std::vector<std::uint8_t> cls(ntet);
  vtkShaderProgram* p = Program(s, GPUVertexShader); // (compiled once, outside the frames)
  if (!p)
    return r;
  for (int f = 0; f <= TimedFrames; ++f)
  {
    const auto t0 = std::chrono::steady_clock::now();
    // Nearest depth and extent per tetrahedron, sorted.
    vtkSMPTools::For(0, vtkIdType(ntet),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType t = b; t < e; ++t)
        {
          double lo = 1e300, hi = -1e300;
          for (int v = 0; v < 4; ++v)
          {
            const float* c = &corners[(t * 8 + v) * 4];
            const double d = s.Normal.x * c[0] + s.Normal.y * c[1] + s.Normal.z * c[2];
            lo = std::min(lo, d), hi = std::max(hi, d);
          }
          nearest[t] = float(lo), extent[t] = float(hi - lo);
        }
      });
    // Classes of depth extent (powers of two of the plane spacing), each sorted by nearest
    // depth, so that a plane's candidates in a class are those within its widest extent.
    for (std::size_t t = 0; t < ntet; ++t)
      cls[t] = std::uint8_t(std::min<double>(
        MaxExtentClass, std::ceil(std::log2(std::max(1.0, double(extent[t]) / spacing)))));
    std::iota(ids.begin(), ids.end(), 0u);
    vtkSMPTools::Sort(ids.begin(), ids.end(),
      [&](std::uint32_t a, std::uint32_t b)
      { return cls[a] != cls[b] ? cls[a] < cls[b] : nearest[a] < nearest[b]; });
    std::vector<std::size_t> begin(MaxExtentClass + 2, ntet);
    std::vector<float> widest(MaxExtentClass + 1, 0.0f);
    for (std::size_t t = ntet; t-- > 0;)
    {
      order[t] = float(ids[t]), sorted[t] = nearest[ids[t]];
      begin[cls[ids[t]]] = t;
      widest[cls[ids[t]]] = std::max(widest[cls[ids[t]]], extent[ids[t]]);
    }
    for (int c = MaxExtentClass; c >= 0; --c)
      begin[c] = std::min(begin[c], begin[c + 1]);
    orderBuffer->Upload(order, vtkOpenGLBufferObject::TextureBuffer);
    if (f == 0)
      orderTex->CreateTextureBuffer(unsigned(ntet), 1, VTK_FLOAT, orderBuffer);
    s.GL->GetShaderCache()->ReadyShaderProgram(p);
    cornerTex->Activate();
    orderTex->Activate();
    p->SetUniformi("corners", cornerTex->GetTextureUnit());
    p->SetUniformi("order", orderTex->GetTextureUnit());
    p->SetUniform3f("normal", glm::value_ptr(glm::vec3(s.Normal)));
    double cpu = Since(t0);
    BeginFrame(s);
    vao->Bind();
    long long instances = 0;
    for (const double d : s.Planes)
      for (int c = 0; c <= MaxExtentClass; ++c)
      {
        const auto classEnd = sorted.begin() + std::ptrdiff_t(begin[c + 1]);
        const auto first = std::lower_bound(
          sorted.begin() + std::ptrdiff_t(begin[c]), classEnd, float(d) - widest[c]);
        const auto last = std::upper_bound(first, classEnd, float(d));
        if (last == first)
          continue;
        const auto t1 = std::chrono::steady_clock::now();
        p->SetUniformi("base", int(first - sorted.begin()));
        p->SetUniformf("plane", float(d));
        cpu += Since(t1);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(last - first));
        instances += last - first;
      }
    vao->Release();
    EndFrame(s, r, f == TimedFrames);
    cornerTex->Deactivate();
    orderTex->Deactivate();
    if (f > 0)
    {
      times.push_back(Since(t0));
      r.CPU += cpu / TimedFrames;
    }
    r.Primitives = instances;
  }
  std::sort(times.begin(), times.end());
  r.Seconds = times[times.size() / 2];
  cornerTex->ReleaseGraphicsResources(s.GL);
  orderTex->ReleaseGraphicsResources(s.GL);
  cornerBuffer->ReleaseGraphicsResources();
  orderBuffer->ReleaseGraphicsResources();
  vao->ReleaseGraphicsResources();
  return r;
}

/// Largest channel difference and the share of pixels that differ by more than 2 levels.
void Difference(const Result& a, const Result& b, int& worst, double& over2)
{
  worst = 0;
  std::size_t over = 0;
  for (std::size_t p = 0; p + 3 < a.Pixels.size() && p + 3 < b.Pixels.size(); p += 4)
  {
    int m = 0;
    for (int c = 0; c < 3; ++c)
      m = std::max(m, std::abs(int(a.Pixels[p + c]) - int(b.Pixels[p + c])));
    worst = std::max(worst, m);
    over += m > 2 ? 1 : 0;
  }
  over2 = double(over) / std::max<std::size_t>(1, a.Pixels.size() / 4);
}

bool Run(const std::string& name, vtkStructuredGrid* grid, int width, int planes)
{
  bool ok = true;
  Scene s;
  s.Window->SetSize(width, width);
  s.Window->SetMultiSamples(0);
  s.Window->AddRenderer(s.Renderer);
  s.Window->Render();
  s.GL = vtkOpenGLRenderWindow::SafeDownCast(s.Window);
  vtkCamera* cam = s.Renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  s.Renderer->ResetCamera(grid->GetBounds());
  cam->Elevation(30.0);
  cam->Azimuth(30.0);
  cam->OrthogonalizeViewUp();
  s.Renderer->ResetCamera(grid->GetBounds());
  vtkMatrix4x4 *wcvc, *wcdc;
  vtkMatrix3x3* norms;
  vtkMatrix4x4* vcdc;
  vtkOpenGLCamera::SafeDownCast(cam)->GetKeyMatrices(s.Renderer, wcvc, norms, vcdc, wcdc);
  for (int q = 0; q < 16; ++q)
    s.MCDC[q] = float(wcdc->GetElement(q / 4, q % 4));
  double dir[3];
  cam->GetDirectionOfProjection(dir);
  s.Normal = -glm::dvec3(dir[0], dir[1], dir[2]); // depth grows towards the camera
  const curviflow::GridPoints points(grid);
  const curviflow::StructuredGrid& g = points.View;
  const int* nd = g.Dims;
  double lo, hi;
  curviflow::DepthRange(g, s.Normal, lo, hi);
  const double spacing = (hi - lo) / planes;
  for (int k = 0; k < planes; ++k)
    s.Planes.push_back(lo + (k + 0.5) * spacing); // farthest first (depth grows to the camera)
  // A noise texture, one texel per node.
  std::vector<float> noise(grid->GetNumberOfPoints());
  for (std::size_t t = 0; t < noise.size(); ++t)
    noise[t] = curviflow::HashUniform(t, 1);
  s.GL->MakeCurrent();
  s.Texture->SetContext(s.GL);
  s.Texture->SetMinificationFilter(vtkTextureObject::Linear);
  s.Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  s.Texture->Create3DFromRaw(nd[0], nd[1], nd[2], 1, VTK_FLOAT, noise.data());
  s.Texture->Activate();
  for (int a = 0; a < 3; ++a)
    s.TexScale[a] = 1.0 / nd[a], s.TexOffset[a] = 0.5 / nd[a];
  for (const int c : { 1, 4 })
  {
    const int cluster[3] = { c, c, c };
    const std::vector<curviflow::Hexahedron> hexes = curviflow::GridHexahedra(g, cluster);
    const Result cpu = CPUSlicing(s, hexes);
    const Result gpu = GPUSlicing(s, hexes);
    int worst;
    double over2;
    Difference(cpu, gpu, worst, over2);
    ok = ok && !cpu.Pixels.empty() && !gpu.Pixels.empty() && worst <= MaxLevels &&
      over2 <= MaxOverShare;
    std::printf("%-18s %s: CPU slicing %.3f s/frame (CPU %.3f s, %lld triangles); vertex-program "
                "slicing %.3f s/frame (CPU %.3f s, %lld strips): %.2fx; pictures: max %d levels, "
                "%.2f %% of pixels > 2 levels\n",
      name.c_str(), c == 1 ? "per cell" : "clusters 4x4x4", cpu.Seconds, cpu.CPU, cpu.Primitives,
      gpu.Seconds, gpu.CPU, gpu.Primitives, cpu.Seconds / gpu.Seconds, worst, 100.0 * over2);
  }
  s.Texture->Deactivate();
  s.Texture->ReleaseGraphicsResources(s.GL);
  return ok;
}
}

int main(int argc, char* argv[])
{
  curviflow::UseThreadedSMPBackend(); // (the library's default, reported below)
  const std::string dir = argc > 1 ? argv[1] : CURVIFLOW_DATA_DIR;
  const int width = argc > 2 ? std::max(64, std::atoi(argv[2])) : DefaultWidth;
  const int planes = argc > 3 ? std::max(1, std::atoi(argv[3])) : DefaultPlanes;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  vtkNew<vtkCurvilinearFlowSource> src;
  src->SetCaseToPotentialCylinder();
  src->SetDimensions(33, 65, 17);
  src->Update();
  bool ok = Run("synthetic O-grid", src->GetOutput(), width, planes);
  vtkSmartPointer<vtkStructuredGrid> fin =
    cfdata::ReadPlot3D(dir + "/bluntfin/bluntfinxyz.bin", dir + "/bluntfin/bluntfinq.bin");
  if (fin)
    ok = Run("blunt fin", fin, width, planes) && ok;
  else
    std::printf("blunt fin: not found in %s, skipped\n", dir.c_str());
  if (!ok)
  {
    std::fprintf(stderr,
      "the two slicings' pictures differ by more than %d levels or in more than "
      "%.1f %% of the pixels\n",
      MaxLevels, 100.0 * MaxOverShare);
  }
  return ok ? 0 : 1;
}
