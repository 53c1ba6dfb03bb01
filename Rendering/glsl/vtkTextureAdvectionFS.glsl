//VTK::System::Dec
// One semi-Lagrangian texture-advection step for one slice of a 3D texture: the GPU twin of
// curviflow::AdvectScalarStep (Filters/TextureAdvectionKernel.cxx). Positions are in texel
// space (texel t at p = t); velocities are stored in normalised texture units.

in vec2 texCoord; // from the full-screen-quad vertex shader (unused: gl_FragCoord addresses)

uniform sampler3D valuesTex;    // R: values to advect
uniform sampler3D velocityTex;  // RGBA: xyz = u_s, a = validity (1 valid, 0 hole)
uniform sampler3D laterTex;     // unsteady: the later stored step's velocity and validity
uniform int unsteady;           // 1: the velocity is interpolated in time (AdvectionField)
uniform float traceTime;        // unsteady: a trace's start time, from the earlier step's
uniform float interval;         // unsteady: the later step's time, from the earlier step's
uniform sampler3D injectionTex; // R: dye source
uniform sampler3D blendTex;     // R: noise of this step
uniform sampler3D hatTex;       // R: MacCormack forward predictor (correction pass)
uniform sampler3D tildeTex;     // R: MacCormack reverse predictor (correction pass)
uniform int dimsArr[3];     // the block's texels per axis
uniform int periodicArr[3];
uniform int originArr[3];   // the block's first texel in the texture (one block: 0)
// An atlas of blocks side by side along stackAxis (numberOfBlocks > 0; BlockAtlasKernel.h): the
// fragment's block is the last whose origin along that axis it has reached, and its origin,
// size and periodic axes replace originArr, dimsArr and periodicArr.
const int MaxAtlasBlocks = 64;
uniform int numberOfBlocks;
uniform int stackAxis;
uniform int blockOrigin[3 * MaxAtlasBlocks];
uniform int blockDims[3 * MaxAtlasBlocks];
uniform int blockPeriodic[3 * MaxAtlasBlocks];
uniform int slice;          // the texture's layer drawn
uniform float dt;
uniform int method;        // 0 Euler, 1 RK2, 2 RK4
uniform int maxSubSteps;   // local sub-stepping (curviflow::SubStepRule): the cap per texel
uniform float subStepTexels; // the longest sub-step, texels at its start point's speed
uniform int hardware;      // 1: hardware-filtered lookups, 0: exact fp32 trilinear
uniform float inflow;
uniform float keep;        // 1 - attenuation
uniform int useInjection;
uniform int useBlend;
uniform float blendWeight;
uniform sampler3D coordsTex;  // RGB: advected texture coordinates (-1: left the domain)
uniform sampler3D coords1Tex; // the second coordinate set (pass 5)
uniform sampler3D noise0Tex;  // R: the noise of set 0's cycle (pass 5)
uniform sampler3D noise1Tex;  // R: the noise of set 1's cycle (pass 5)
uniform vec3 noiseWeights;    // pass 5: w0, w1, 1 / sqrt(w0^2 + w1^2)
uniform int pass;          // 0 advection step (curviflow::AdvectScalarStep); 1 MacCormack
                           // corrector (MacCormackCorrectionStep); 2 level-set renormalisation
                           // (RenormaliseLevelSet); 3 level set to dye (LevelSetDye::ToDye);
                           // 4 coordinate step (AdvectCoordinateStep); 5 Lagrangian noise
                           // (BlendLagrangianNoise); 6 halo exchange (curviflow::ExchangeAtlas);
                           // 7 block coordinate step (AdvectBlockCoordinateStep); 8 coordinate
                           // exchange (ExchangeCoordinateHalo)
uniform float band;           // level set: phi is clamped to [-band, band]
uniform float interfaceWidth; // level set: the dye ramps over phi in [-w, w]
uniform sampler3D haloIndexTex; // R: gather + 1 of a ghost texel, 0 elsewhere (pass 6)
// RGBA, one layer: per gather 8 corners (atlas texel, weight) (pass 6); a 3D texture as every
// other sampler (samplers of different types must not share a texture unit)
uniform sampler3D gatherTex;
uniform int gathersPerRow;
uniform sampler3D haloFrameTex; // R: frame + 1 of a ghost texel's gather, 0 elsewhere (pass 8)
uniform sampler3D frameMapTex;  // RGBA, 3 texels per frame row: [M | o] (pass 8)

//VTK::Output::Dec

ivec3 dims;     // texels per axis (set from dimsArr)
ivec3 periodic; // 1 where the axis wraps
ivec3 origin;   // the block's first texel (set from originArr); every lookup is block-local

// Wrap periodic axes into [0, T-1); flat axes to 0.
vec3 wrapPeriodic(vec3 p)
{
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] <= 1)
    {
      p[a] = 0.0;
    }
    else if (periodic[a] != 0)
    {
      float last = float(dims[a] - 1);
      p[a] = p[a] - last * floor(p[a] / last);
      if (p[a] >= last || p[a] < 0.0)
      {
        p[a] = 0.0;
      }
    }
  }
  return p;
}

// Whether texel t (of the block at origin) is valid: in both bracketing steps when unsteady.
bool validAt(ivec3 t)
{
  return texelFetch(velocityTex, t, 0).a > 0.5 &&
    (unsteady == 0 || texelFetch(laterTex, t, 0).a > 0.5);
}

// The weight of the later step at time tau (from the earlier step's; 0 when steady).
float laterWeight(float tau)
{
  return unsteady == 0 ? 0.0 : clamp(tau / interval, 0.0, 1.0);
}

// The stored velocity at texel t (of the block at origin), w the later step's weight.
vec3 storedVelocity(ivec3 t, float w)
{
  vec3 u = texelFetch(velocityTex, t, 0).xyz;
  return w > 0.0 ? u + w * (texelFetch(laterTex, t, 0).xyz - u) : u;
}

// Texel-space velocity at p and time tau (curviflow::SampleVelocityAt), extended constant
// beyond the faces.
vec3 velocityAt(vec3 pIn, float tau)
{
  float lw = laterWeight(tau);
  vec3 p = wrapPeriodic(pIn);
  p = clamp(p, vec3(0.0), vec3(dims - ivec3(1)));
  vec3 u = vec3(0.0);
  if (hardware != 0)
  {
    vec3 size = vec3(textureSize(velocityTex, 0));
    vec3 at = (vec3(origin) + p + vec3(0.5)) / size;
    u = texture(velocityTex, at).xyz;
    if (lw > 0.0)
    {
      u += lw * (texture(laterTex, at).xyz - u);
    }
  }
  else
  {
    ivec3 c;
    vec3 w;
    for (int a = 0; a < 3; ++a)
    {
      c[a] = dims[a] <= 1 ? 0 : min(int(floor(p[a])), dims[a] - 2);
      w[a] = dims[a] <= 1 ? 0.0 : p[a] - float(c[a]);
    }
    for (int corner = 0; corner < 8; ++corner)
    {
      ivec3 o = ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
      float cw = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        cw *= (o[a] == 1) ? w[a] : 1.0 - w[a];
      }
      if (cw != 0.0)
      {
        u += cw * storedVelocity(origin + c + o, lw);
      }
    }
  }
  vec3 v = u * vec3(dims);
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] <= 1)
    {
      v[a] = 0.0;
    }
  }
  return v;
}

// One integrator step of h back from p at time tau, k1 the velocity there.
vec3 integratorStep(vec3 p, float tau, float h, vec3 k1)
{
  float mid = tau - 0.5 * h;
  if (method == 0)
  {
    return p - h * k1;
  }
  if (method == 1)
  {
    return p - h * velocityAt(p - 0.5 * h * k1, mid);
  }
  vec3 k2 = velocityAt(p - 0.5 * h * k1, mid);
  vec3 k3 = velocityAt(p - 0.5 * h * k2, mid);
  vec3 k4 = velocityAt(p - h * k3, tau - h);
  return p - h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// curviflow::BackTraceFrom: sub-steps of at most subStepTexels texels of travel at their start
// point's speed, at most maxSubSteps of them, the last one taking the remaining time; from
// time traceTime (unsteady), every stage at its own time.
vec3 backTrace(vec3 p)
{
  float sgn = dt < 0.0 ? -1.0 : 1.0;
  float remaining = abs(dt);
  float tau = traceTime;
  int cap = max(maxSubSteps, 1);
  for (int n = 0; n < cap; ++n)
  {
    vec3 k1 = velocityAt(p, tau);
    float speed = length(k1);
    bool last = n + 1 == cap || !(speed * remaining > subStepTexels * (1.0 + 1e-5));
    float h = last ? remaining : subStepTexels / speed;
    p = integratorStep(p, tau, sgn * h, k1);
    if (last)
    {
      break;
    }
    remaining -= h;
    tau -= sgn * h;
  }
  return wrapPeriodic(p);
}

// True when p lies beyond the padding layer of a non-periodic axis (the lookup is inflow).
bool beyondPadding(vec3 p)
{
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] > 1 && periodic[a] == 0 && !(p[a] > -1.0 && p[a] < float(dims[a])))
    {
      return true;
    }
  }
  return false;
}

// The lower corner c (-1 .. T-1 per axis) and the weights w of the padded lookup at p.
void paddedCell(vec3 p, out ivec3 c, out vec3 w)
{
  for (int a = 0; a < 3; ++a)
  {
    c[a] = dims[a] <= 1 ? 0 : min(int(floor(p[a])), dims[a] - 1);
    w[a] = dims[a] <= 1 ? 0.0 : p[a] - float(c[a]);
  }
}

// The weight (into cw) and the value of corner `corner` of the padded cell (c, w): inflow
// for the padding layer.
float cornerValue(ivec3 c, vec3 w, int corner, out float cw)
{
  ivec3 o = ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
  cw = 1.0;
  bool pad = false;
  for (int a = 0; a < 3; ++a)
  {
    cw *= (o[a] == 1) ? w[a] : 1.0 - w[a];
    int n = c[a] + o[a];
    pad = pad || n < 0 || n >= dims[a];
  }
  return (pad || cw == 0.0) ? inflow : texelFetch(valuesTex, origin + c + o, 0).r;
}

// Trilinear lookup in the texture padded by one layer of inflow texels; holes hold the
// inflow value already (they are written as such), so no validity test is needed.
float samplePadded(vec3 p)
{
  if (beyondPadding(p))
  {
    return inflow;
  }
  if (hardware != 0)
  {
    // (the border colour is the inflow value)
    vec3 size = vec3(textureSize(valuesTex, 0));
    return texture(valuesTex, (vec3(origin) + p + vec3(0.5)) / size).r;
  }
  ivec3 c;
  vec3 w;
  paddedCell(p, c, w);
  float v = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    float cw;
    float value = cornerValue(c, w, corner, cw);
    if (cw != 0.0)
    {
      v += cw * value;
    }
  }
  return v;
}

// Range of the values the padded lookup at p interpolates (limiter of the MacCormack step):
// the corners with weight above curviflow::LimiterMinimumWeight, inflow for padding; p beyond
// the padding: inflow.
vec2 sampleRange(vec3 p)
{
  if (beyondPadding(p))
  {
    return vec2(inflow);
  }
  ivec3 c;
  vec3 w;
  paddedCell(p, c, w);
  vec2 range = vec2(3.0e38, -3.0e38);
  for (int corner = 0; corner < 8; ++corner)
  {
    float cw;
    float v = cornerValue(c, w, corner, cw);
    if (cw > 1.0e-4)
    {
      range = vec2(min(range.x, v), max(range.y, v));
    }
  }
  return range;
}

// The neighbour of texel t along axis a one step away: wrapped (periodic); -1 beyond a face
// or along a flat axis (curviflow::RenormaliseLevelSet's rules).
int neighbour(int t, int step, int a)
{
  if (dims[a] <= 1)
  {
    return -1;
  }
  int n = t + step;
  if (periodic[a] != 0)
  {
    int period = dims[a] - 1;
    return ((n % period) + period) % period;
  }
  return (n < 0 || n >= dims[a]) ? -1 : n;
}

// The renormalised phi of texel t (curviflow::RenormaliseLevelSet with the interface kept): a
// texel next to the interface (a valid neighbour of the other sign) keeps its value; any other
// texel gets the upwind (Godunov) solution of |grad phi| = 1 from its neighbours' magnitudes;
// clamped to the band.
float renormalise(ivec3 t)
{
  float phi = texelFetch(valuesTex, origin + t, 0).r;
  bool negative = phi < 0.0;
  float big = 3.0e38;
  vec3 a = vec3(big);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      int m = neighbour(t[axis], side == 0 ? -1 : 1, axis);
      if (m < 0 || m == t[axis])
      {
        continue;
      }
      ivec3 tn = t;
      tn[axis] = m;
      if (!validAt(origin + tn))
      {
        continue; // holes carry no distance
      }
      float v = texelFetch(valuesTex, origin + tn, 0).r;
      if ((v < 0.0) != negative)
      {
        return phi; // next to the interface: kept
      }
      a[axis] = min(a[axis], abs(v));
    }
  }
  // Sort the three magnitudes (without arithmetic on absent ones).
  float a0 = min(a.x, min(a.y, a.z));
  float a2 = max(a.x, max(a.y, a.z));
  float a1 = max(min(a.x, a.y), min(max(a.x, a.y), a.z));
  float x = a0 + 1.0;
  if (x > a1)
  {
    x = 0.5 * (a0 + a1 + sqrt(2.0 - (a0 - a1) * (a0 - a1)));
    if (x > a2)
    {
      float s = a0 + a1 + a2;
      float q = a0 * a0 + a1 * a1 + a2 * a2;
      x = (s + sqrt(max(s * s - 3.0 * (q - 1.0), 0.0))) / 3.0;
    }
  }
  return (negative ? -1.0 : 1.0) * min(x, band);
}

// curviflow::CanonicalPosition: wrap periodic axes, clamp round-off at faces; false outside.
bool canonical(inout vec3 p)
{
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] <= 1)
    {
      p[a] = 0.0;
      continue;
    }
    float last = float(dims[a] - 1);
    if (periodic[a] != 0)
    {
      p[a] = p[a] - last * floor(p[a] / last);
      if (p[a] >= last || p[a] < 0.0)
      {
        p[a] = 0.0;
      }
      continue;
    }
    if (!(p[a] >= -1.0e-4 && p[a] <= last + 1.0e-4))
    {
      return false;
    }
    p[a] = clamp(p[a], 0.0, last);
  }
  return true;
}

// A block coordinate below this is lost (curviflow::LostCoordinateBelow); lost ones carry
// BlockLost (curviflow::LostCoordinate).
const float BlockLostBelow = -1.0e29;
const float BlockLost = -1.0e30;

// Wrap the periodic axes of a block coordinate into [0, T-1) (BlockCoordinateKernel's wrap).
vec3 wrapBlockCoordinate(vec3 c, ivec3 texels, ivec3 per)
{
  for (int a = 0; a < 3; ++a)
  {
    float period = float(texels[a] - 1);
    if (per[a] != 0 && period > 0.0)
    {
      c[a] -= period * floor(c[a] / period);
    }
  }
  return c;
}

// One Lagrangian-Eulerian step of the coordinates at texel t (AdvectCoordinateStep): the
// coordinates interpolated at the back-traced point, unwrapped across periodic seams; -1 when
// the trace left the domain or a corner already came from outside or a hole. Pass 7 (blocks,
// AdvectBlockCoordinateStep): coordinates in the block's frame, any value above BlockLostBelow,
// only periodic axes wrapped at the end; lost is BlockLost.
vec3 advectCoordinates(ivec3 t)
{
  bool blockFrame = pass == 7;
  vec3 lost = vec3(blockFrame ? BlockLost : -1.0);
  vec3 p = vec3(t);
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] <= 1)
    {
      p[a] = 0.0;
    }
  }
  p = backTrace(p);
  if (!validAt(origin + t) || !canonical(p))
  {
    return lost;
  }
  ivec3 c;
  vec3 w;
  for (int a = 0; a < 3; ++a)
  {
    c[a] = dims[a] <= 1 ? 0 : min(int(floor(p[a])), dims[a] - 2);
    w[a] = dims[a] <= 1 ? 0.0 : p[a] - float(c[a]);
  }
  vec3 sum = vec3(0.0);
  vec3 ref = vec3(0.0);
  bool first = true;
  for (int corner = 0; corner < 8; ++corner)
  {
    ivec3 o = ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    float cw = 1.0;
    bool off = false;
    for (int a = 0; a < 3; ++a)
    {
      off = off || (dims[a] <= 1 && o[a] == 1);
      cw *= (o[a] == 1) ? w[a] : 1.0 - w[a];
    }
    if (off || cw == 0.0)
    {
      continue;
    }
    vec3 q = texelFetch(coordsTex, origin + c + o, 0).xyz;
    if (q.x < (blockFrame ? BlockLostBelow : 0.0) ||
      !validAt(origin + c + o))
    {
      return lost;
    }
    if (first)
    {
      ref = q;
      first = false;
    }
    for (int a = 0; a < 3; ++a)
    {
      float period = float(dims[a] - 1);
      if (periodic[a] != 0 && period > 0.0)
      {
        q[a] += period * floor((ref[a] - q[a]) / period + 0.5);
      }
    }
    sum += cw * q;
  }
  if (blockFrame)
  {
    return wrapBlockCoordinate(sum, dims, periodic);
  }
  return canonical(sum) ? sum : lost;
}

// The nearest texel of coordinate x along axis a (wrapped if periodic).
int nearestTexel(float x, int a)
{
  if (dims[a] <= 1)
  {
    return 0;
  }
  int t = int(floor(x + 0.5));
  if (periodic[a] != 0)
  {
    int period = dims[a] - 1;
    t = ((t % period) + period) % period;
  }
  return clamp(t, 0, dims[a] - 1);
}

// The blended Lagrangian noise at texel t (BlendLagrangianNoise).
float lagrangianNoise(ivec3 t)
{
  float v = 0.0;
  for (int set = 0; set < 2; ++set)
  {
    vec3 q = set == 0 ? texelFetch(coordsTex, origin + t, 0).xyz
                      : texelFetch(coords1Tex, origin + t, 0).xyz;
    ivec3 source = t;
    if (q.x >= 0.0)
    {
      source = ivec3(nearestTexel(q.x, 0), nearestTexel(q.y, 1), nearestTexel(q.z, 2));
    }
    float n = set == 0 ? texelFetch(noise0Tex, origin + source, 0).r
                       : texelFetch(noise1Tex, origin + source, 0).r;
    v += noiseWeights[set] * (n - 0.5);
  }
  return clamp(0.5 + noiseWeights.z * v, 0.0, 1.0);
}

// The refreshed value of atlas texel a: its gather's weighted corners for a ghost, else its own.
float exchangeHalo(ivec3 a)
{
  int g = int(texelFetch(haloIndexTex, a, 0).r) - 1;
  if (g < 0)
  {
    return texelFetch(valuesTex, a, 0).r;
  }
  ivec3 first = ivec3(8 * (g % gathersPerRow), g / gathersPerRow, 0);
  float v = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    vec4 corner = texelFetch(gatherTex, first + ivec3(c, 0, 0), 0);
    if (corner.w != 0.0)
    {
      v += corner.w * texelFetch(valuesTex, ivec3(corner.xyz), 0).r;
    }
  }
  return v;
}

// The block of atlas texel a: the last whose origin along the stacking axis it has reached.
int blockOf(ivec3 a)
{
  int b = 0;
  for (int q = 1; q < numberOfBlocks; ++q)
  {
    b = a[stackAxis] >= blockOrigin[3 * q + stackAxis] ? q : b;
  }
  return b;
}

ivec3 blockOriginOf(int b)
{
  return ivec3(blockOrigin[3 * b], blockOrigin[3 * b + 1], blockOrigin[3 * b + 2]);
}

ivec3 blockDimsOf(int b)
{
  return ivec3(blockDims[3 * b], blockDims[3 * b + 1], blockDims[3 * b + 2]);
}

ivec3 blockPeriodicOf(int b)
{
  return ivec3(blockPeriodic[3 * b], blockPeriodic[3 * b + 1], blockPeriodic[3 * b + 2]);
}

// The refreshed coordinates of atlas texel a (ExchangeCoordinateHalo): a ghost's gather of its
// source block's coordinates, unwrapped across the source's periodic seams, mapped into the
// target block's frame by its frame's affine map; lost if a weighted corner is; other texels
// (fringe texels included) keep their own.
vec3 exchangeCoordinates(ivec3 a)
{
  vec3 own = texelFetch(coordsTex, a, 0).xyz;
  int frame = int(texelFetch(haloFrameTex, a, 0).r) - 1;
  int g = int(texelFetch(haloIndexTex, a, 0).r) - 1;
  if (frame < 0 || g < 0)
  {
    return own;
  }
  ivec3 first = ivec3(8 * (g % gathersPerRow), g / gathersPerRow, 0);
  vec3 sum = vec3(0.0);
  vec3 ref = vec3(0.0);
  int source = -1;
  for (int c = 0; c < 8; ++c)
  {
    vec4 corner = texelFetch(gatherTex, first + ivec3(c, 0, 0), 0);
    if (corner.w == 0.0)
    {
      continue;
    }
    vec3 q = texelFetch(coordsTex, ivec3(corner.xyz), 0).xyz;
    if (q.x < BlockLostBelow)
    {
      return vec3(BlockLost);
    }
    if (source < 0)
    {
      source = blockOf(ivec3(corner.xyz));
      ref = q;
    }
    ivec3 texels = blockDimsOf(source);
    ivec3 per = blockPeriodicOf(source);
    for (int x = 0; x < 3; ++x)
    {
      float period = float(texels[x] - 1);
      if (per[x] != 0 && period > 0.0)
      {
        q[x] += period * floor((ref[x] - q[x]) / period + 0.5);
      }
    }
    sum += corner.w * q;
  }
  vec3 mapped;
  for (int r = 0; r < 3; ++r)
  {
    vec4 row = texelFetch(frameMapTex, ivec3(r, frame, 0), 0);
    mapped[r] = dot(row.xyz, sum) + row.w;
  }
  int target = blockOf(a);
  return wrapBlockCoordinate(mapped, blockDimsOf(target),
    blockPeriodicOf(target));
}

void main()
{
  dims = ivec3(dimsArr[0], dimsArr[1], dimsArr[2]);
  periodic = ivec3(periodicArr[0], periodicArr[1], periodicArr[2]);
  origin = ivec3(originArr[0], originArr[1], originArr[2]);
  ivec3 atlasTexel = ivec3(int(gl_FragCoord.x), int(gl_FragCoord.y), slice);
  if (pass == 6)
  {
    gl_FragData[0] = vec4(exchangeHalo(atlasTexel), texCoord.x, 0.0, 1.0);
    return;
  }
  if (pass == 8)
  {
    gl_FragData[0] = vec4(exchangeCoordinates(atlasTexel), texCoord.x);
    return;
  }
  if (numberOfBlocks > 0)
  {
    int b = blockOf(atlasTexel);
    origin = blockOriginOf(b);
    dims = blockDimsOf(b);
    periodic = blockPeriodicOf(b);
  }
  ivec3 t = atlasTexel - origin;
  float v = inflow;
  if (any(greaterThanEqual(t, dims)))
  {
    // Beside a narrower block of an atlas: a gap no block reads.
    gl_FragData[0] = vec4(v, texCoord.x, 0.0, 1.0);
    return;
  }
  bool valid = validAt(origin + t);
  if (pass == 4 || pass == 7)
  {
    gl_FragData[0] = vec4(advectCoordinates(t), texCoord.x);
    return;
  }
  if (pass == 5)
  {
    v = lagrangianNoise(t);
  }
  else if (pass == 3)
  {
    v = clamp(0.5 + 0.5 * texelFetch(valuesTex, origin + t, 0).r / interfaceWidth, 0.0, 1.0);
  }
  else if (pass == 2)
  {
    v = valid ? renormalise(t) : texelFetch(valuesTex, origin + t, 0).r;
  }
  else if (valid)
  {
    vec3 p = backTrace(vec3(t));
    if (pass == 1)
    {
      vec2 range = sampleRange(p);
      float corrected = texelFetch(hatTex, origin + t, 0).r +
        0.5 * (texelFetch(valuesTex, origin + t, 0).r - texelFetch(tildeTex, origin + t, 0).r);
      v = clamp(corrected, range.x, range.y) * keep;
    }
    else
    {
      v = samplePadded(p) * keep;
    }
    if (useInjection != 0)
    {
      v = max(v, texelFetch(injectionTex, origin + t, 0).r);
    }
    if (useBlend != 0)
    {
      v = (1.0 - blendWeight) * v + blendWeight * texelFetch(blendTex, origin + t, 0).r;
    }
  }
  // The target is single-channel: green only keeps texCoord alive for the quad's VAO.
  gl_FragData[0] = vec4(v, texCoord.x, 0.0, 1.0);
}
