// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvilinearSliceProgram.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkCamera.h"
#include "vtkCurvilinearSliceClippingFS.h"
#include "vtkCurvilinearSliceCroppingFS.h"
#include "vtkCurvilinearSliceFS.h"
#include "vtkCurvilinearSliceJitterFS.h"
#include "vtkCurvilinearSlicePreIntegrationFS.h"
#include "vtkCurvilinearSliceShadingFS.h"
#include "vtkCurvilinearSliceVS.h"
#include "vtkCurvilinearTransferTable.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkCurvilinearSliceProgram::vtkCurvilinearSliceProgram()
  : VBO(vtkSmartPointer<vtkOpenGLBufferObject>::New())
  , VAO(vtkSmartPointer<vtkOpenGLVertexArrayObject>::New())
{
}

vtkCurvilinearSliceProgram::~vtkCurvilinearSliceProgram() = default;

vtkShaderProgram* vtkCurvilinearSliceProgram::Ready(
  vtkOpenGLRenderWindow* window, const std::vector<float>& vertices, const Variant& variant)
{
  const bool colorByArray = variant.NodeAtlasCoordinates();
  std::string fragment = vtkCurvilinearSliceFS;
  vtkShaderProgram::Substitute(
    fragment, "//VTK::TransferTable::Dec", vtkCurvilinearTransferTable::ShaderDeclaration());
  vtkShaderProgram::Substitute(
    fragment, "//VTK::Cropping::Impl", variant.Cropping ? vtkCurvilinearSliceCroppingFS : "");
  vtkShaderProgram::Substitute(
    fragment, "//VTK::Clipping::Impl", variant.Clipping ? vtkCurvilinearSliceClippingFS : "");
  vtkShaderProgram::Substitute(fragment, "//VTK::PreIntegration::Impl",
    variant.PreIntegration ? vtkCurvilinearSlicePreIntegrationFS : "");
  vtkShaderProgram::Substitute(
    fragment, "//VTK::Shading::Impl", variant.Shading ? vtkCurvilinearSliceShadingFS : "");
  vtkShaderProgram::Substitute(
    fragment, "//VTK::Jitter::Impl", variant.Jitter ? vtkCurvilinearSliceJitterFS : "");
  vtkShaderProgram::Substitute(fragment, "//VTK::Variant::Dec",
    "const int colorByArray = " + std::to_string(variant.Color ? 1 : 0) +
      ";\nconst int modulateOpacity = " + std::to_string(variant.Modulation ? 1 : 0) +
      ";\nconst int gradientOpacity = " + std::to_string(variant.GradientOpacity ? 1 : 0) +
      ";\nconst int projection = " + std::to_string(variant.Projection) +
      ";\nconst int perspective = " + std::to_string(variant.Perspective ? 1 : 0) +
      ";\nconst int volumeDifferences = " + std::to_string(variant.Differences ? 1 : 0) + ";\n");
  vtkShaderProgram* prog =
    window->GetShaderCache()->ReadyShaderProgram(vtkCurvilinearSliceVS, fragment.c_str(), "");
  if (!prog)
  {
    return nullptr;
  }
  this->VBO->Upload(vertices, vtkOpenGLBufferObject::ArrayBuffer);
  if (prog != this->LastProgram)
  {
    this->VAO->ShaderProgramChanged(); // the cropping variant or a re-created program
    this->LastProgram = prog;
  }
  const int stride = colorByArray ? ColoredVertexStride : VertexStride;
  const int bytes = stride * sizeof(float);
  this->VAO->Bind();
  this->VAO->AddAttributeArray(prog, this->VBO, "vertexMC", 0, bytes, VTK_FLOAT, 3, false);
  this->VAO->AddAttributeArray(
    prog, this->VBO, "tcoordMC", 3 * sizeof(float), bytes, VTK_FLOAT, 3, false);
  if (colorByArray)
  {
    this->VAO->AddAttributeArray(
      prog, this->VBO, "ccoordMC", 6 * sizeof(float), bytes, VTK_FLOAT, 3, false);
  }
  else
  {
    this->VAO->RemoveAttributeArray("ccoordMC");
  }
  return prog;
}

void vtkCurvilinearSliceProgram::SetUniforms(vtkShaderProgram* prog, vtkRenderer* ren,
  vtkVolume* vol, const double shift[3], const double croppingPlanes[6], int croppingFlags,
  vtkPlaneCollection* clippingPlanes)
{
  vtkCamera* cam = ren->GetActiveCamera();
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* norm;
  vtkOpenGLCamera::SafeDownCast(cam)->GetKeyMatrices(ren, wcvc, norm, vcdc, wcdc);
  vtkNew<vtkMatrix4x4> mcdc, mcvc;
  if (vol->GetIsIdentity())
  {
    mcdc->DeepCopy(wcdc);
    mcvc->DeepCopy(wcvc);
  }
  else
  {
    vtkNew<vtkMatrix4x4> mcwc;
    vtkMatrix4x4::Transpose(vol->GetMatrix(), mcwc);
    vtkMatrix4x4::Multiply4x4(mcwc, wcdc, mcdc);
    vtkMatrix4x4::Multiply4x4(mcwc, wcvc, mcvc);
  }
  // The vertices are x - shift: (VTK's row-vector matrices) x_DC = (x - s, 1) T_s MCDC with
  // T_s the translation by s, multiplied out in double before the matrices become floats.
  vtkNew<vtkMatrix4x4> translate, shiftedDC, shiftedVC;
  for (int c = 0; c < 3; ++c)
  {
    translate->SetElement(3, c, shift[c]);
  }
  vtkMatrix4x4::Multiply4x4(translate, mcdc, shiftedDC);
  vtkMatrix4x4::Multiply4x4(translate, mcvc, shiftedVC);
  // The shaders use view coordinates for directions only: scaled by the grid's size they stay
  // near 1, so that their squared lengths neither overflow nor underflow in float (grids of
  // size 1e30 or 1e-30).
  const double* bounds = vol->GetMapper()->GetBounds();
  double size = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    size = std::max(size, bounds[2 * a + 1] - bounds[2 * a]);
  }
  const double toUnit = size > 0.0 && std::isfinite(size) ? 1.0 / size : 1.0;
  for (int i = 0; i < 4; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      shiftedVC->SetElement(i, c, shiftedVC->GetElement(i, c) * toUnit);
    }
  }
  prog->SetUniformMatrix("MCDCMatrix", shiftedDC);
  prog->SetUniformMatrix("MCVCMatrix", shiftedVC);
  // The normal matrix N = A^-T of the true model-to-view matrix A = mcvc^T; the uniform gets
  // N^T = A^-1 (uploaded transposed again, so that the shader's mat3 is N, and its transpose
  // A^-1 takes view directions to model coordinates).
  vtkNew<vtkMatrix3x3> inverse;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      inverse->SetElement(i, j, mcvc->GetElement(j, i));
  inverse->Invert();
  prog->SetUniformMatrix("normalMatrixMCVC", inverse);
  float planes[6];
  for (int c = 0; c < 6; ++c)
  {
    planes[c] = static_cast<float>(croppingPlanes[c] - shift[c / 2]);
  }
  prog->SetUniform1fv("croppingPlanes", 6, planes);
  prog->SetUniformi("croppingFlags", croppingFlags);
  // Clipping planes n . (x_WC - o) >= 0 kept; in model coordinates x_WC = R x_MC + t, so the
  // plane is (R^T n, n . (t - o)).
  float clip[4 * MaximumClippingPlanes] = {};
  const int count =
    clippingPlanes ? std::min(clippingPlanes->GetNumberOfItems(), MaximumClippingPlanes) : 0;
  vtkMatrix4x4* m = vol->GetMatrix();
  for (int p = 0; p < count; ++p)
  {
    vtkPlane* plane = clippingPlanes->GetItem(p);
    double n[3], o[3];
    plane->GetNormal(n);
    plane->GetOrigin(o);
    double nm[3];
    for (int c = 0; c < 3; ++c)
    {
      nm[c] = m->GetElement(0, c) * n[0] + m->GetElement(1, c) * n[1] + m->GetElement(2, c) * n[2];
      clip[4 * p + c] = static_cast<float>(nm[c]);
    }
    // (At x_MC = x' + s the constant term gains the plane's model normal dotted with s.)
    clip[4 * p + 3] = static_cast<float>(n[0] * (m->GetElement(0, 3) - o[0]) +
      n[1] * (m->GetElement(1, 3) - o[1]) + n[2] * (m->GetElement(2, 3) - o[2]) + nm[0] * shift[0] +
      nm[1] * shift[1] + nm[2] * shift[2]);
  }
  prog->SetUniformi("numberOfClippingPlanes", count);
  prog->SetUniform4fv("clippingPlanes", MaximumClippingPlanes, reinterpret_cast<float(*)[4]>(clip));
}

void vtkCurvilinearSliceProgram::SetLighting(
  vtkShaderProgram* prog, vtkRenderer* ren, vtkVolume* vol)
{
  vtkCamera* cam = ren->GetActiveCamera();
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* norm;
  vtkOpenGLCamera::SafeDownCast(cam)->GetKeyMatrices(ren, wcvc, norm, vcdc, wcdc);
  vtkNew<vtkMatrix4x4> wcvcTrue; // VTK keeps the key matrices transposed (for OpenGL)
  vtkMatrix4x4::Transpose(wcvc, wcvcTrue);
  // Lights: the direction towards each (its position from its focal point), world to view.
  float dirs[3 * MaximumLights] = {}, colors[3 * MaximumLights] = {};
  int count = 0;
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || count == MaximumLights)
      continue;
    double p[3], f[3], d[3];
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    for (int c = 0; c < 3; ++c)
      d[c] = p[c] - f[c];
    double v[3] = { 0, 0, 0 };
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        v[i] += wcvcTrue->GetElement(i, j) * d[j];
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    double rgb[3];
    light->GetDiffuseColor(rgb);
    for (int c = 0; c < 3; ++c)
    {
      dirs[3 * count + c] = len > 0.0 ? float(v[c] / len) : (c == 2 ? 1.0f : 0.0f);
      colors[3 * count + c] = float(rgb[c] * light->GetIntensity());
    }
    ++count;
  }
  prog->SetUniformi("numberOfLights", count);
  prog->SetUniform3fv("lightDirectionVC", MaximumLights, reinterpret_cast<float(*)[3]>(dirs));
  prog->SetUniform3fv("lightColor", MaximumLights, reinterpret_cast<float(*)[3]>(colors));
  vtkVolumeProperty* property = vol->GetProperty();
  prog->SetUniformf("ambientCoefficient", float(property->GetAmbient(0)));
  prog->SetUniformf("diffuseCoefficient", float(property->GetDiffuse(0)));
  prog->SetUniformf("specularCoefficient", float(property->GetSpecular(0)));
  prog->SetUniformf("specularPower", float(property->GetSpecularPower(0)));
}

void vtkCurvilinearSliceProgram::SetSlabs(vtkShaderProgram* prog, const double normal[3],
  double spacing, const int atlas[3], const std::vector<std::array<int, 3>>& texDims,
  const std::vector<std::array<int, 3>>& origin)
{
  const float n[3] = { float(normal[0]), float(normal[1]), float(normal[2]) };
  prog->SetUniform3f("planeNormalMC", n);
  prog->SetUniformf("sliceSpacing", float(spacing));
  const int count = texDims.size() <= std::size_t(MaximumClampedBlocks) ? int(texDims.size()) : 0;
  float lo[3 * MaximumClampedBlocks] = {}, hi[3 * MaximumClampedBlocks] = {};
  for (int b = 0; b < count; ++b)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double first = origin[b][a];
      lo[3 * b + a] = float((first + 0.5) / atlas[a]);
      hi[3 * b + a] = float((first + texDims[b][a] - 0.5) / atlas[a]);
    }
  }
  prog->SetUniformi("numberOfBlocks", count);
  prog->SetUniform3fv("blockLo", MaximumClampedBlocks, reinterpret_cast<float(*)[3]>(lo));
  prog->SetUniform3fv("blockHi", MaximumClampedBlocks, reinterpret_cast<float(*)[3]>(hi));
}

void vtkCurvilinearSliceProgram::Bind(vtkShaderProgram* prog, const Textures& t)
{
  if (!this->Sampler)
  {
    glGenSamplers(1, &this->Sampler);
    glSamplerParameteri(this->Sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(this->Sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(this->Sampler, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  }
  const GLint filter = t.Nearest ? GL_NEAREST : GL_LINEAR;
  glSamplerParameteri(this->Sampler, GL_TEXTURE_MIN_FILTER, filter);
  glSamplerParameteri(this->Sampler, GL_TEXTURE_MAG_FILTER, filter);
  t.Volume->Activate();
  glBindSampler(t.Volume->GetTextureUnit(), this->Sampler);
  t.Transfer->Activate();
  prog->SetUniformi("volumeTex", t.Volume->GetTextureUnit());
  prog->SetUniformi("transferTex", t.Transfer->GetTextureUnit());
  if (t.Color)
  {
    t.Color->Activate();
    glBindSampler(t.Color->GetTextureUnit(), this->Sampler);
    prog->SetUniformi("colorTex", t.Color->GetTextureUnit());
  }
  else
  {
    prog->SetUniformi("colorTex", t.Volume->GetTextureUnit()); // unused, but valid
  }
  if (t.Modulation)
  {
    t.Modulation->Activate();
    glBindSampler(t.Modulation->GetTextureUnit(), this->Sampler);
  }
  prog->SetUniformi(
    "modulationTex", (t.Modulation ? t.Modulation : t.Volume)->GetTextureUnit()); // valid
  if (t.GradientOpacity)
  {
    t.GradientOpacity->Activate();
  }
  prog->SetUniformi("gradientOpacityTex",
    (t.GradientOpacity ? t.GradientOpacity : t.Transfer)->GetTextureUnit()); // valid
  const float grange[2] = { float(t.GradientRange[0]), float(t.GradientRange[1]) };
  prog->SetUniform2f("gradientRange", grange);
  const float mrange[2] = { float(t.ModulationRange[0]), float(t.ModulationRange[1]) };
  prog->SetUniform2f("modulationRange", mrange);
  vtkTextureObject* table = t.PreIntegrated ? t.PreIntegrated : t.Transfer;
  if (t.PreIntegrated)
  {
    t.PreIntegrated->Activate();
  }
  prog->SetUniformi("preIntegratedTex", table->GetTextureUnit()); // unused without
  const char* basisNames[3] = { "basisTex0", "basisTex1", "basisTex2" };
  for (int a = 0; a < 3; ++a)
  {
    vtkTextureObject* basis = t.Basis[a] ? t.Basis[a] : t.Volume; // unused without shading
    if (t.Basis[a])
    {
      basis->Activate();
      glBindSampler(basis->GetTextureUnit(), this->Sampler);
    }
    prog->SetUniformi(basisNames[a], basis->GetTextureUnit());
  }
  const float range[2] = { float(t.ScalarRange[0]), float(t.ScalarRange[1]) };
  const float crange[2] = { float(t.ColorRange[0]), float(t.ColorRange[1]) };
  prog->SetUniform2f("scalarRange", range);
  prog->SetUniform2f("colorRange", crange);
}

void vtkCurvilinearSliceProgram::Unbind(const Textures& t)
{
  glBindSampler(t.Volume->GetTextureUnit(), 0);
  t.Volume->Deactivate();
  t.Transfer->Deactivate();
  if (t.Color)
  {
    glBindSampler(t.Color->GetTextureUnit(), 0);
    t.Color->Deactivate();
  }
  for (vtkTextureObject* basis : t.Basis)
  {
    if (basis)
    {
      glBindSampler(basis->GetTextureUnit(), 0);
      basis->Deactivate();
    }
  }
  if (t.PreIntegrated)
  {
    t.PreIntegrated->Deactivate();
  }
  if (t.Modulation)
  {
    glBindSampler(t.Modulation->GetTextureUnit(), 0);
    t.Modulation->Deactivate();
  }
  if (t.GradientOpacity)
  {
    t.GradientOpacity->Deactivate();
  }
  this->VAO->Release();
}

void vtkCurvilinearSliceProgram::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Sampler && window)
  {
    glDeleteSamplers(1, &this->Sampler);
  }
  this->Sampler = 0;
  this->VBO->ReleaseGraphicsResources();
  this->VAO->ReleaseGraphicsResources();
  this->LastProgram = nullptr;
}
