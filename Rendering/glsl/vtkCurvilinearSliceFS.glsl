//VTK::System::Dec
// Classify the C-Space texture through the transfer functions; premultiplied alpha (the
// table's opacity is corrected for the slice spacing); blended back to front with (ONE,
// ONE_MINUS_SRC_ALPHA). Intensity projections write the normalised scalar and a coverage flag
// instead.
in vec3 tc;
in vec3 cc;
in vec3 positionMC;
in vec3 positionVC;
uniform sampler3D volumeTex;
uniform sampler3D colorTex;    // the colour array's node values (colorByArray)
uniform sampler2D transferTex; // transferTableSize x 1: rgb = colour over colorRange, a = opacity over
                               // scalarRange, already corrected for the slice spacing
uniform vec2 scalarRange;
uniform vec2 colorRange;
uniform sampler3D modulationTex; // focus and context: the modulation array's node values
uniform sampler2D gradientOpacityTex; // the property's gradient opacity over gradientRange
uniform vec2 gradientRange;
uniform vec2 modulationRange;
uniform float croppingPlanes[6];
uniform int croppingFlags; // bit r: region r = ix + 3 iy + 9 iz is kept
uniform sampler3D basisTex0;   // shading: rows of M^-1 (vtkCurvilinearShadingBasis)
uniform sampler3D basisTex1;
uniform sampler3D basisTex2;
uniform mat3 normalMatrixMCVC;
uniform int numberOfLights;
uniform vec3 lightDirectionVC[6]; // towards each light, view coordinates
uniform vec3 lightColor[6];       // diffuse colour times intensity
uniform float ambientCoefficient;
uniform float diffuseCoefficient;
uniform float specularCoefficient;
uniform float specularPower;
uniform sampler2D preIntegratedTex; // pre-integration: slab colour and opacity, (front, back)
uniform float sliceSpacing;         // model units between slices along planeNormalMC
uniform vec3 planeNormalMC;
uniform int numberOfBlocks;   // pre-integration: each block's texel-centre box in the atlas
uniform vec3 blockLo[64];     // (0 blocks: no clamp)
uniform vec3 blockHi[64];
uniform int numberOfClippingPlanes;
uniform vec4 clippingPlanes[6]; // model coordinates: kept where dot(plane, (x, 1)) >= 0
// What the draw needs, as constants (vtkCurvilinearSliceProgram::Variant: the compiler drops
// what a draw does not use, its fetches and its varyings): const int colorByArray (colour by
// the array's colorTex), modulateOpacity, gradientOpacity (0 or 1); projection (0 composite;
// 1 maximum, 2 minimum intensity, blended with GL_MAX); perspective (1: a ray at angle theta to
// the view axis crosses the slab between two slices over spacing / cos(theta));
// volumeDifferences (1: volumeTex's gba hold the one-texel differences along its axes, which
// equal those of the samples one texel either way, so the gradient is one fetch).
//VTK::Variant::Dec
//VTK::Output::Dec
//VTK::TransferTable::Dec
const float minimumRangeWidth = 1e-30; // a constant field still maps to a valid entry
const float minimumGradient = 1e-12;   // below it the texture is flat: no normal

float normalised(float v, vec2 range)
{
  return clamp((v - range.x) / max(range.y - range.x, minimumRangeWidth), 0.0, 1.0);
}

vec4 lookup(float v, vec2 range)
{
  return texture(transferTex, transferTableCoordinate(normalised(v, range)));
}

// The rows of M^-1 at tc (basisTex0..2, scaled for one-texel differences; bound for shading,
// pre-integration, jittering and gradient opacity), fetched once per fragment by whichever
// of them asks first.
vec3 basisRow[3];
bool basisFetched = false;
void fetchBasis()
{
  if (!basisFetched)
  {
    basisRow[0] = texture(basisTex0, tc).rgb;
    basisRow[1] = texture(basisTex1, tc).rgb;
    basisRow[2] = texture(basisTex2, tc).rgb;
    basisFetched = true;
  }
}

// The texture's P-Space gradient at tc, in model coordinates (M^-T grad_xi f): the texture
// differenced one texel either way along each C-Space axis, the differences weighing the
// P-Space gradients of the C-Space coordinates (the rows of M^-1).
vec3 gradientMC()
{
  fetchBasis();
  if (volumeDifferences != 0)
  {
    vec3 diff = texture(volumeTex, tc).gba;
    return diff.x * basisRow[0] + diff.y * basisRow[1] + diff.z * basisRow[2];
  }
  vec3 d = 1.0 / vec3(textureSize(volumeTex, 0));
  return (texture(volumeTex, tc + vec3(d.x, 0.0, 0.0)).r -
           texture(volumeTex, tc - vec3(d.x, 0.0, 0.0)).r) * basisRow[0] +
    (texture(volumeTex, tc + vec3(0.0, d.y, 0.0)).r -
      texture(volumeTex, tc - vec3(0.0, d.y, 0.0)).r) * basisRow[1] +
    (texture(volumeTex, tc + vec3(0.0, 0.0, d.z)).r -
      texture(volumeTex, tc - vec3(0.0, 0.0, d.z)).r) * basisRow[2];
}

// The texture coordinate one slab further along the fragment's ray, kept inside the fragment's
// block: the C-Space step of that P-Space step dMC comes from the rows of M^-1 (scaled for
// one-texel differences: 2 rows . dMC texels). For pre-integration and jittering.
vec3 slabBackTc()
{
  fetchBasis();
  vec3 toBackVC = perspective != 0 ? normalize(positionVC) : vec3(0.0, 0.0, -1.0);
  vec3 dirMC = normalize(transpose(normalMatrixMCVC) * toBackVC);
  float along = max(abs(dot(dirMC, planeNormalMC)), 1e-3);
  vec3 dMC = dirMC * (sliceSpacing / along);
  vec3 steps = 2.0 * vec3(dot(basisRow[0], dMC), dot(basisRow[1], dMC), dot(basisRow[2], dMC));
  // The block whose box holds tc (boxes lie a texel or more apart in the atlas); beyond it lie
  // padding or other blocks.
  vec3 texel = 1.0 / vec3(textureSize(volumeTex, 0));
  vec3 backTc = tc + steps * texel;
  for (int b = 0; b < numberOfBlocks; ++b)
  {
    if (all(greaterThanEqual(tc, blockLo[b] - 0.25 * texel)) &&
      all(lessThanEqual(tc, blockHi[b] + 0.25 * texel)))
    {
      return clamp(backTc, blockLo[b], blockHi[b]);
    }
  }
  return backTc;
}

int region(float x, float lo, float hi)
{
  return x < lo ? 0 : (x < hi ? 1 : 2);
}

// Cropping (only compiled in when on: a shader that may discard loses the early depth test):
// the region r = ix + 3 iy + 9 iz of the fragment must be kept by croppingFlags.
void main()
{
  //VTK::Cropping::Impl
  //VTK::Clipping::Impl
  vec3 sampleTc = tc;
  //VTK::Jitter::Impl
  float v = texture(volumeTex, sampleTc).r;
  if (projection != 0)
  {
    float u = clamp((v - scalarRange.x) / max(scalarRange.y - scalarRange.x, minimumRangeWidth), 0.0, 1.0);
    gl_FragData[0] = vec4(projection == 2 ? 1.0 - u : u, 1.0, 0.0, 1.0);
    return;
  }
  vec4 c = lookup(v, scalarRange);
  if (colorByArray != 0)
  {
    c.rgb = lookup(texture(colorTex, cc).r, colorRange).rgb;
  }
  //VTK::PreIntegration::Impl
  // A transparent fragment writes (0, 0, 0, 0) whatever its colour: what only scales the
  // opacity or lights the colour is skipped there (the same picture, fewer fetches).
  if (modulateOpacity != 0 && c.a > 0.0)
  {
    c.a *= normalised(texture(modulationTex, cc).r, modulationRange);
  }
  if (gradientOpacity != 0 && c.a > 0.0)
  {
    c.a *= texture(gradientOpacityTex,
      transferTableCoordinate(normalised(length(gradientMC()), gradientRange))).r;
  }
  if (c.a > 0.0)
  {
  //VTK::Shading::Impl
  }
  if (perspective != 0)
  {
    float cosTheta = max(-normalize(positionVC).z, 1e-3);
    c.a = 1.0 - pow(1.0 - clamp(c.a, 0.0, 1.0), 1.0 / cosTheta);
  }
  gl_FragData[0] = vec4(c.rgb * c.a, c.a);
}
