// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TextureAdvectionKernel.h
 * @brief CPU reference of texture advection in C-Space (Weiskopf et al., as used by Reck et
 * al.): semi-Lagrangian back-traces through the C-Space velocity texture. Plain C++ over
 * arrays; the GPU path is tested against it.
 *
 * Positions are in *texel space*: texel t of an axis sits at p = t (integer texel centres),
 * related to the normalised texture coordinate by s = (p + 0.5) / T and to C-Space by
 * p = xi (T-1)/(N-1) (see CSpaceTransformKernel.h). The velocity texture holds u_s
 * (normalised texture units per time, as vtkCToCSpaceResample writes "CSpaceVelocity"), so
 * the texel-space velocity is u_p = u_s T. A periodic axis keeps its duplicated seam texel:
 * positions wrap with period T-1. A flat axis (T == 1) never moves.
 *
 * Boundaries (the "documented inflow value"): the texture is padded, on every non-periodic
 * axis, by one layer of texels holding the inflow value (texel -1 and texel T), and holes
 * (invalid texels) hold the inflow value too. A back-trace that leaves the domain therefore
 * blends continuously into the inflow value over that layer and takes it fully beyond; one
 * that lands next to a hole interpolates the inflow value there. Velocities are extended
 * constant beyond the faces. Every rule is continuous in the trace position, so the CPU and
 * GPU paths agree to float precision, and every value is a convex combination of texture,
 * inflow, dye and noise values (the maximum principle). This is exactly OpenGL's
 * GL_CLAMP_TO_BORDER with the inflow value as border colour.
 */
#ifndef TextureAdvectionKernel_h
#define TextureAdvectionKernel_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace curviflow
{

enum class Integrator
{
  Euler = 0, ///< one velocity lookup per step (the paper)
  RK2 = 1,   ///< midpoint rule
  RK4 = 2    ///< classical Runge-Kutta
};

/**
 * The C-Space velocity texture an advection runs in. Unsteady flow: with LaterVelocity set and
 * LaterTime > EarlierTime, Velocity is the field at EarlierTime and LaterVelocity the one at
 * LaterTime (the two stored steps that bracket the step), and the velocity at time t is
 * u0 + w (u1 - u0), w = (t - EarlierTime) / (LaterTime - EarlierTime) clamped to [0, 1], at
 * every stage of every back-trace: exact for a field linear in time, and exactly the steady
 * field when both are equal. Without LaterVelocity the field is steady and times are ignored.
 */
struct AdvectionField
{
  int Dims[3] = { 1, 1, 1 };
  bool Periodic[3] = { false, false, false };
  const float* Velocity = nullptr;      ///< 3 per texel, normalised texture units per time
  const std::uint8_t* Valid = nullptr;  ///< optional validity mask (0 = hole)
  const float* LaterVelocity = nullptr; ///< optional: the velocity at LaterTime (unsteady)
  double EarlierTime = 0.0;             ///< the time of Velocity (unsteady)
  double LaterTime = 0.0;               ///< the time of LaterVelocity (unsteady)

  /// Whether the velocity depends on time.
  bool IsUnsteady() const
  {
    return this->LaterVelocity != nullptr && this->LaterTime > this->EarlierTime;
  }
  /// The weight of LaterVelocity at time @p t (0 for a steady field).
  double LaterWeight(double t) const
  {
    if (!this->IsUnsteady())
    {
      return 0.0;
    }
    const double w = (t - this->EarlierTime) / (this->LaterTime - this->EarlierTime);
    return w < 0.0 ? 0.0 : (w > 1.0 ? 1.0 : w);
  }

  std::int64_t NumberOfTexels() const
  {
    return static_cast<std::int64_t>(Dims[0]) * Dims[1] * Dims[2];
  }
  std::int64_t Index(int i, int j, int k) const
  {
    return (static_cast<std::int64_t>(k) * Dims[1] + j) * Dims[0] + i;
  }
};

/**
 * Bring @p p into the texture: wrap periodic axes into [0, T-1), clamp round-off at the
 * faces. False when @p p lies outside a non-periodic axis (the back-trace left the domain).
 */
CURVIFLOWKERNELS_EXPORT bool CanonicalPosition(const AdvectionField& f, glm::dvec3& p);

/**
 * The texels (indices) and weights of the trilinear interpolation at canonical position
 * @p p, leaving out corners of weight 0; returns how many (at most 8).
 */
CURVIFLOWKERNELS_EXPORT int TrilinearCorners(
  const AdvectionField& f, const glm::dvec3& p, std::int64_t index[8], double weight[8]);

/**
 * Exact (double-precision weights) trilinear interpolation of a scalar texture at canonical
 * position @p p. @p valid is false when a texel with non-zero weight is masked out.
 */
CURVIFLOWKERNELS_EXPORT double SampleScalar(
  const AdvectionField& f, const float* values, const glm::dvec3& p, bool& valid);

/**
 * Trilinear interpolation at any position @p p in the padded texture: periodic axes wrap,
 * the padding layer and holes hold @p inflow (see the file comment).
 */
CURVIFLOWKERNELS_EXPORT double SamplePadded(
  const AdvectionField& f, const float* values, const glm::dvec3& p, float inflow);

/// Texel-space velocity u_p = u_s T at position @p p, clamped to the domain (trilinear), at
/// time @p t (unsteady fields; the default, LaterTime, is the later stored step's).
CURVIFLOWKERNELS_EXPORT glm::dvec3 SampleVelocityAt(
  const AdvectionField& f, const glm::dvec3& p, double t);
/// SampleVelocityAt at the field's LaterTime (the steady field for a steady one).
inline glm::dvec3 SampleVelocity(const AdvectionField& f, const glm::dvec3& p)
{
  return SampleVelocityAt(f, p, f.LaterTime);
}

/**
 * Local sub-stepping of a back-trace: each texel integrates its trace over the global step in
 * as many sub-steps as its own C-Space speed needs, so that the global step need not be chosen
 * for the fastest texels. A sub-step starts with the velocity k1 at its start point (the
 * integrator's first stage) and lasts h = MaximumTexels / |k1|, the remaining time where that is
 * shorter, and the remaining time in any case when it is the MaximumSubSteps-th. The GPU's
 * fragment program applies the same rule.
 */
struct SubStepRule
{
  double MaximumTexels = 1.0; ///< the longest sub-step, in texels at its start point's speed
  int MaximumSubSteps = 1;    ///< the cap per texel and step; 1: one step of dt (the paper's)
};

/// The advection filters' default cap of sub-steps per texel and step.
constexpr int DefaultMaximumSubSteps = 16;
/// The sub-step travel the advection filters default to (texels).
constexpr double DefaultSubStepTexels = 1.0;

/**
 * Trace back from @p p over a time @p dt: integrate dp/dt = -u_p(p) with the integrator in the
 * sub-steps of @p rule (by default one step of dt). Periodic axes of the result are wrapped;
 * other axes may lie outside the domain. Returns the number of sub-steps taken; @p capped
 * (optional) tells whether the last one was longer than the rule's MaximumTexels.
 */
CURVIFLOWKERNELS_EXPORT int BackTrace(const AdvectionField& f, glm::dvec3& p, double dt,
  Integrator integrator, const SubStepRule& rule = SubStepRule(), bool* capped = nullptr);

/**
 * BackTrace from time @p time (the step's end; unsteady fields): the trace ends at time
 * @p time - @p dt, and every integrator stage samples the velocity at its own time. BackTrace
 * starts at the field's LaterTime.
 */
CURVIFLOWKERNELS_EXPORT int BackTraceFrom(const AdvectionField& f, glm::dvec3& p, double time,
  double dt, Integrator integrator, const SubStepRule& rule = SubStepRule(),
  bool* capped = nullptr);

/// Sub-steps of the back-traces of one step of @p dt over the valid texels of a field.
struct SubStepStatistics
{
  std::int64_t Texels = 0;                          ///< valid texels traced
  double Mean = 0.0;                                ///< sub-steps per texel
  int Maximum = 0;                                  ///< the most sub-steps of a texel
  std::int64_t Capped = 0;                          ///< texels whose trace reached the cap
  std::int64_t Histogram[6] = { 0, 0, 0, 0, 0, 0 }; ///< 1, 2, 3-4, 5-8, 9-16, >16 sub-steps
};

/**
 * The sub-steps one step of @p dt takes at every valid texel of @p f under @p rule (the same
 * back-traces as the step itself), for the advection's report.
 */
CURVIFLOWKERNELS_EXPORT SubStepStatistics MeasureSubSteps(
  const AdvectionField& f, double dt, Integrator integrator, const SubStepRule& rule);
/// MeasureSubSteps over the valid texels among [begin, end) only (a chunk of a parallel loop).
CURVIFLOWKERNELS_EXPORT SubStepStatistics MeasureSubSteps(const AdvectionField& f, double dt,
  Integrator integrator, const SubStepRule& rule, std::int64_t begin, std::int64_t end);
/// The statistics of the texels of @p a and @p b together.
CURVIFLOWKERNELS_EXPORT SubStepStatistics Combine(
  const SubStepStatistics& a, const SubStepStatistics& b);

/// How a step transports the values.
enum class AdvectionScheme
{
  SemiLagrangian = 0, ///< one trilinear lookup at the back-traced point (diffuses every step)
  MacCormack = 1      ///< error-compensated (Selle et al. 2008), limited to the lookup's range
};

/// How each step treats the advected values.
struct AdvectionStepOptions
{
  AdvectionScheme Scheme = AdvectionScheme::SemiLagrangian;
  double TimeStep = 1.0;
  /// The time at the step's end, where its back-traces start (unsteady fields only).
  double EndTime = 0.0;
  Integrator Method = Integrator::RK4;
  float InflowValue = 0.0f;         ///< taken where the trace leaves the domain or hits a hole
  float Attenuation = 0.0f;         ///< per-step fading: v <- (1 - a) v (the paper's trail)
  const float* Injection = nullptr; ///< optional dye source: v <- max(v, source) each step
  const float* Blend = nullptr;     ///< optional noise for blending: v <- (1 - b) v + b noise
  float BlendWeight = 0.0f;
  SubStepRule SubSteps; ///< local sub-stepping of every back-trace
  ///@{
  /// Level-set dye (LevelSetDyeKernel.h): the values are phi, renormalised after every
  /// ReinitializationInterval-th step (counted from FirstStep); LevelSetBand 0: not a level set.
  float LevelSetBand = 0.0f;
  float InterfaceWidth = 1.0f;
  int ReinitializationInterval = 0;
  int FirstStep = 0;
  ///@}

  ///@{
  /// Pulsed injection: with InjectionPeriod > 0 the source is injected only in the first
  /// InjectionSteps steps of every InjectionPeriod steps (counted from 0 at FirstStep = 0 of the
  /// run), so the dye leaves in bands that travel with the flow.
  int InjectionPeriod = 0;
  int InjectionSteps = 0;
  ///@}

  ///@{
  /// Optional departure points (TraceDepartures): per texel, where this step's back-trace ends,
  /// and where the reverse predictor's does (MacCormack). A step given them looks them up
  /// instead of tracing; traced with these options on this steady field, they give the same
  /// values, bit for bit.
  const glm::dvec3* Departures = nullptr;
  const glm::dvec3* ReverseDepartures = nullptr;
  ///@}

  /// Whether step @p step (counted from FirstStep) injects the source.
  bool InjectsAt(int step) const
  {
    return this->InjectionPeriod <= 0 ||
      (this->FirstStep + step) % this->InjectionPeriod < this->InjectionSteps;
  }

  /// Whether the step with index @p step (counted from 0 at FirstStep) ends with a
  /// renormalisation of the level set.
  bool RenormalisesAfter(int step) const
  {
    return this->LevelSetBand > 0.0f && this->ReinitializationInterval > 0 &&
      (this->FirstStep + step + 1) % this->ReinitializationInterval == 0;
  }
};

/**
 * One semi-Lagrangian step on texels [begin, end): out(p) = in(backtrace(p)) in the padded
 * texture, then fading, injection and blending; holes get the inflow value. Every output is a
 * convex combination of inputs, inflow, source and noise values, so the maximum principle
 * holds for any time step.
 */
CURVIFLOWKERNELS_EXPORT void AdvectScalarStep(const AdvectionField& f, const float* in, float* out,
  const AdvectionStepOptions& options, std::int64_t begin, std::int64_t end);

/**
 * The options of the transport alone (no fading, injection or blending), for the forward
 * (@p reverse false) or the reverse (time step negated) predictor of a MacCormack step.
 */
CURVIFLOWKERNELS_EXPORT AdvectionStepOptions TransportOnly(
  const AdvectionStepOptions& options, bool reverse);

/**
 * The corrector of a MacCormack step on texels [begin, end), after the predictors
 * hat = A(in) and tilde = A_reverse(hat) (AdvectScalarStep with TransportOnly options):
 * out = hat + (in - tilde) / 2, clamped to the range of the values the semi-Lagrangian lookup
 * of the back-traced point interpolates (its 8 corners in the padded texture, so the maximum
 * principle holds for any time step), then fading, injection and blending as in
 * AdvectScalarStep; holes get the inflow value. Second order in space and time where the
 * field is smooth; a sharp edge keeps its width instead of spreading by about one texel per
 * hundred steps.
 */
CURVIFLOWKERNELS_EXPORT void MacCormackCorrectionStep(const AdvectionField& f, const float* in,
  const float* hat, const float* tilde, float* out, const AdvectionStepOptions& options,
  std::int64_t begin, std::int64_t end);

/// Corners of a lookup with less weight than this do not widen the MacCormack limiter's range:
/// a trace that lands on a texel to round-off (float on the GPU, double here) sees the same
/// corners on both paths.
constexpr double LimiterMinimumWeight = 1e-4;

/**
 * One whole MacCormack step of @p in into @p out: the predictor into @p hat, the reverse
 * predictor into @p tilde, then the limited corrector. @p forEach(kernel) must run
 * kernel(begin, end) over all texels [0, n) (serially, or in parallel chunks) and return when
 * it is done, since each pass reads the previous one's output.
 */
template <typename ForEach>
void MacCormackStep(const AdvectionField& f, const float* in, float* hat, float* tilde, float* out,
  const AdvectionStepOptions& options, ForEach&& forEach)
{
  const AdvectionStepOptions forward = TransportOnly(options, false);
  const AdvectionStepOptions reverse = TransportOnly(options, true);
  forEach([&](std::int64_t b, std::int64_t e) { AdvectScalarStep(f, in, hat, forward, b, e); });
  forEach([&](std::int64_t b, std::int64_t e) { AdvectScalarStep(f, hat, tilde, reverse, b, e); });
  forEach([&](std::int64_t b, std::int64_t e)
    { MacCormackCorrectionStep(f, in, hat, tilde, out, options, b, e); });
}

/**
 * The departure points of texels [begin, end): @p out[n] is where the back-trace of texel n
 * over one step of @p o ends (its TimeStep from its EndTime, its integrator and sub-step rule);
 * with @p reverse, the reverse predictor's (TransportOnly(o, true)). Holes get their own
 * position, which no step reads. A steady field's steps repeat these traces, so a run traces
 * them once and hands them to every step (AdvectionStepOptions::Departures).
 */
CURVIFLOWKERNELS_EXPORT void TraceDepartures(const AdvectionField& f, const AdvectionStepOptions& o,
  bool reverse, glm::dvec3* out, std::int64_t begin, std::int64_t end);

/**
 * A steady field's departure points (TraceDepartures), forward and, for MacCormack, reverse,
 * with the time step, integrator and sub-step rule they were traced for.
 */
struct CURVIFLOWKERNELS_EXPORT DeparturePoints
{
  /// The memory of one texel's forward or reverse point.
  static constexpr double BytesPerTexel = sizeof(glm::dvec3);

  double TimeStep = 0.0;
  Integrator Method = Integrator::RK4;
  SubStepRule SubSteps;
  std::vector<glm::dvec3> Forward, Reverse;

  /// Whether the points serve steps of @p o on @p texels texels (the reverse ones as well
  /// when @p reverse).
  bool Serves(const AdvectionStepOptions& o, std::int64_t texels, bool reverse) const;
  /// Note the key of @p o and size the points for @p texels texels (reverse ones as well when
  /// @p reverse); TraceDepartures then fills them.
  void Prepare(const AdvectionStepOptions& o, std::int64_t texels, bool reverse);
  /// Hand the points to the steps of @p o.
  void Attach(AdvectionStepOptions& o) const;
};

/**
 * Range [lo, hi] of the values a padded trilinear lookup at canonical position @p p
 * interpolates (the corners with weight above LimiterMinimumWeight; inflow for padding, holes
 * and positions beyond the padding layer).
 */
CURVIFLOWKERNELS_EXPORT void SampleRange(const AdvectionField& f, const float* values,
  const glm::dvec3& p, float inflow, float& lo, float& hi);

/**
 * One Lagrangian-Eulerian step of the texture coordinates (3 floats per texel, texel space)
 * ending at time @p endTime (unsteady fields):
 * out(p) = in(backtrace(p)), interpolating the coordinates with periodic unwrapping. Texels
 * whose trace leaves the domain (beyond round-off) or touches a hole get the marker -1 in all
 * components (their final value is the inflow value).
 */
CURVIFLOWKERNELS_EXPORT void AdvectCoordinateStep(const AdvectionField& f, const float* in,
  float* out, double dt, Integrator method, std::int64_t begin, std::int64_t end,
  const SubStepRule& rule = SubStepRule(), double endTime = 0.0);

/**
 * The @p quantile (in [0, 1]) of the texel speeds |u_p| (texels per time unit) over the valid
 * texels of @p f whose @p excluded flag (optional, one per texel) is 0: a robust scale of the
 * field, which one singular texel cannot set. 0 when no texel counts.
 */
CURVIFLOWKERNELS_EXPORT double TexelSpeedQuantile(
  const AdvectionField& f, const std::uint8_t* excluded, double quantile);

/// Quantise a value in [0, 1] as an 8-bit unorm texture stores it.
inline float QuantiseUNorm8(float v)
{
  const float c = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
  return static_cast<float>(static_cast<int>(c * 255.0f + 0.5f)) / 255.0f;
}

/// Round a float to the nearest IEEE half-precision value (as a float16 texture stores it).
CURVIFLOWKERNELS_EXPORT float QuantiseHalf(float v);

/// Deterministic hash-based uniform random number in [0, 1) for texel @p index and @p seed.
CURVIFLOWKERNELS_EXPORT float HashUniform(std::uint64_t index, std::uint64_t seed);

} // namespace curviflow

#endif
