// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowUnsteadyStage.h
 * @brief vtkCurviFlowPipeline's time series path: the grid at the start time for the steady
 * stages, and the advection through physical time (vtkGridMotionVelocity ->
 * vtkCToCSpaceResample -> vtkUnsteadyTextureAdvection) from the input's own connection.
 *
 * A series is an input whose producer publishes two or more TIME_STEPS. The steady stages
 * (sizing, seed region, seeding, the flow's scales, walls, focus) run on a copy of the grid at
 * the start time, taken once per input, producer state and start time, so that the time
 * requests of the advection do not re-execute them; the initial texture (the seeding's output)
 * stays the same object and the advection continues frame after frame. A moving grid is shown
 * at the time reached, its coordinates interpolated linearly between the stored steps
 * (vtkTemporalInterpolator).
 *
 * Under MPI (a controller with several ranks) each rank's input gives its piece: the start
 * grid is this rank's piece (the pipeline gathers it), and the advection on the root reads the
 * stored steps through a vtkCurviFlowGatherPieces with ServeTimes, which the other ranks serve
 * in Synchronize until the root's Synchronize ends it.
 */
#ifndef CurviFlowUnsteadyStage_h
#define CurviFlowUnsteadyStage_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkAlgorithmOutput;
class vtkCToCSpaceResample;
class vtkCurviFlowGatherPieces;
class vtkMultiProcessController;
class vtkCurvilinearSliceMapper;
class vtkDataObject;
class vtkGridMotionVelocity;
class vtkTemporalInterpolator;
class vtkTextureAdvection;
class vtkTrivialProducer;
class vtkOpenGLUnsteadyTextureAdvection;

namespace curviflow
{
/// What the unsteady advection takes from the pipeline's settings.
struct UnsteadySettings
{
  /// The steady advection at the start time, whose choices the unsteady one takes: its step
  /// (TimeStep, the flow-term step), fading, scheme (the level set as MacCormack) and pulses.
  vtkTextureAdvection* Steady = nullptr;
  bool GridToMapper = true;   ///< a moving grid: the mapper draws it at the time reached
  bool WholeSeries = true;    ///< advect from the series' first to its last time
  double Range[2] = { 0, 0 }; ///< else this interval
  double To = 1e300;          ///< the time to advect to (clamped to the interval)
  double TimeStep = 0.0;      ///< the longest step (0: the vtkUnsteadyTextureAdvection rule)
  double Attenuation = 0.0;
  int Scheme = 0; ///< vtkUnsteadyTextureAdvection::SchemeType
  bool ContinuousInjection = false;
  int InjectionPeriod = 0, InjectionSteps = 0;
  std::string Vectors; ///< the velocity's name ("": the active vectors)
};

class UnsteadyStage
{
public:
  UnsteadyStage();
  ~UnsteadyStage();
  UnsteadyStage(const UnsteadyStage&) = delete;
  UnsteadyStage& operator=(const UnsteadyStage&) = delete;

  /// The MPI ranks (nullptr or one rank: no gather).
  void SetController(vtkMultiProcessController* controller);
  bool IsDistributed() const;

  /**
   * After the root's Advect, or instead of it on the other ranks: under MPI the other ranks
   * serve the root's reads of @p input's stored steps until the root, arriving here, ends them.
   * Every rank calls it once per Advect of the root (a no-op without MPI).
   */
  void Synchronize(vtkAlgorithmOutput* input);

  /// Whether @p input's producer publishes two or more stored times (after UpdateInformation).
  bool Detect(vtkAlgorithmOutput* input);
  bool IsSeries() const { return this->Times.size() >= 2; }
  const std::vector<double>& GetTimes() const { return this->Times; }
  /// The interval of @p s within the series.
  void Interval(const UnsteadySettings& s, double range[2]) const;

  /// The grid at @p start as data of its own (nullptr with @p error when the input fails).
  vtkAlgorithmOutput* StartGrid(vtkAlgorithmOutput* input, double start, std::string& error);

  /**
   * Advect the initial texture @p initial (the steady stages' seeding output) through the
   * series as @p s says, the C-Space texture sized and configured as @p like (the steady
   * resample), and hand @p mapper the texture (and a moving grid at the time reached, its only
   * block for a composite of one, with GridToMapper). False with @p error
   * when a stage fails or the settings are not valid.
   */
  bool Advect(vtkAlgorithmOutput* input, const UnsteadySettings& s, vtkCToCSpaceResample* like,
    vtkDataObject* initial, vtkCurvilinearSliceMapper* mapper, std::string& error);
  /// The wall-clock seconds of the last Advect.
  double GetSeconds() const { return this->Seconds; }

  /// The advected texture (the mapper's texture connection).
  vtkAlgorithmOutput* TexturePort();
  vtkOpenGLUnsteadyTextureAdvection* GetAdvection() { return this->Advection; }
  vtkGridMotionVelocity* GetMotion() { return this->Motion; }
  /// The report's line ("" when the input is no series).
  std::string Summary() const;

private:
  std::vector<double> Times;
  vtkNew<vtkCurviFlowGatherPieces> Gather; ///< the stored steps on the root, under MPI
  vtkNew<vtkGridMotionVelocity> Motion;
  vtkNew<vtkCToCSpaceResample> CSpace;
  vtkNew<vtkOpenGLUnsteadyTextureAdvection> Advection;
  vtkNew<vtkTemporalInterpolator> Interpolator;
  vtkNew<vtkTrivialProducer> Start;
  vtkNew<vtkTrivialProducer> Current;
  bool Moving = false;
  double Seconds = 0.0;
  /// @p input, or under MPI the gather of its pieces (the stages' source).
  vtkAlgorithmOutput* Source(vtkAlgorithmOutput* input);
  /// The stages' settings from @p s; false with @p error when they are not valid.
  bool Configure(const UnsteadySettings& s, vtkCToCSpaceResample* like, std::string& error);
  // The start grid's key: the producer, its state and the time.
  void* StartProducer = nullptr;
  unsigned long StartState = 0;
  double StartTime = 0.0;
};
}

#endif
