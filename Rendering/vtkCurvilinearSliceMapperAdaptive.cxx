// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearSliceMapper's ADAPTIVE mode: τ, and the frame-time target that chooses it.
#include "vtkCurvilinearSliceMapper.h"

#include "vtkRenderWindow.h"

#include <algorithm>
#include <cmath>

namespace
{
/// A frame slower than the target by this factor coarsens the next frame's clusters...
constexpr double SlowerThanTarget = 1.1;
/// ... one faster than this share of it refines them.
constexpr double FasterThanTarget = 0.7;
}

void vtkCurvilinearSliceMapper::SetTau(double tau)
{
  if (!(tau > 0.0) || !std::isfinite(tau))
  {
    vtkErrorMacro("Tau must be a positive, finite number of pixels, not " << tau << "; it stays "
                                                                          << this->Tau << ".");
    return;
  }
  if (tau != this->Tau)
  {
    this->Tau = tau;
    this->TargetTau = 0.0; // a frame-time target starts again from it
    this->Modified();
  }
}

void vtkCurvilinearSliceMapper::SetFrameTimeTarget(double seconds)
{
  if (!(seconds >= 0.0) || !std::isfinite(seconds))
  {
    vtkErrorMacro("FrameTimeTarget must be a non-negative, finite number of seconds (0: off), not "
      << seconds << "; it stays " << this->FrameTimeTarget << ".");
    return;
  }
  if (seconds != this->FrameTimeTarget)
  {
    this->FrameTimeTarget = seconds;
    this->TargetTau = 0.0;
    this->WarnedTarget = false;
    this->Modified();
  }
}

void vtkCurvilinearSliceMapper::ChooseFrameMode(vtkRenderWindow* window)
{
  const double rate = window ? window->GetDesiredUpdateRate() : 0.0;
  this->LastInteractive = this->InteractiveLevelOfDetail && rate > InteractiveUpdateRate &&
    (this->Mode == PER_CELL || this->Mode == CLUSTERED || this->Mode == ADAPTIVE);
  this->InteractiveTarget = this->LastInteractive ? 1.0 / rate : 0.0;
  this->LastPlain = this->LastInteractive && this->InteractivePlain;
}

double vtkCurvilinearSliceMapper::FrameTau() const
{
  const double chosen = this->LastInteractive ? this->InteractiveTau : this->TargetTau;
  return this->FrameTarget() > 0.0 && chosen > 0.0 ? chosen : this->Tau;
}

void vtkCurvilinearSliceMapper::AdaptTau(double seconds)
{
  this->LastFrameTime = seconds;
  const double lowest = std::min(this->Tau, MinimumTargetTau);
  const double target = this->FrameTarget();
  double tau = this->FrameTau();
  double& spacing = this->InteractiveSpacing;
  // (An interactive frame far slower than its target coarsens by up to its excess at once.)
  const double coarser = this->LastInteractive
    ? std::min(std::max(seconds / target, FrameTimeTauStep), MaximumInteractiveTauStep)
    : FrameTimeTauStep;
  if (this->LastInteractive && seconds > SlowerThanTarget * target && tau >= MaximumTargetTau)
  {
    // (The last rung: the widest slices, then plain frames.)
    this->InteractivePlain = this->InteractivePlain || spacing >= MaximumInteractiveSpacing;
    spacing = std::min(spacing * coarser, MaximumInteractiveSpacing);
  }
  else if (this->LastPlain)
  {
    // Plain frames hold their level until the full program would be faster than it too.
    this->InteractivePlain = !(seconds < PlainProgramShare * FasterThanTarget * target);
  }
  else if (this->LastInteractive && seconds < FasterThanTarget * target && spacing > 1.0)
  {
    spacing = std::max(spacing / FrameTimeTauStep, 1.0);
  }
  else if (seconds > SlowerThanTarget * target)
  {
    // (An interactive frame rate is the window's wish, not the user's target: no warning.)
    if (tau >= MaximumTargetTau && !this->WarnedTarget && !this->LastInteractive)
    {
      vtkWarningMacro("The frame-time target of " << this->FrameTimeTarget
                                                  << " s is not reached with the coarsest clusters "
                                                     "(tau "
                                                  << MaximumTargetTau << " px): a frame takes "
                                                  << seconds << " s.");
      this->WarnedTarget = true;
    }
    tau = std::min(tau * coarser, MaximumTargetTau);
  }
  else if (seconds < FasterThanTarget * target)
  {
    tau = std::max(tau / FrameTimeTauStep, lowest);
  }
  (this->LastInteractive ? this->InteractiveTau : this->TargetTau) = tau;
}

int vtkCurvilinearSliceMapper::SettleTau(vtkRenderWindow* window, int maximumFrames)
{
  int frames = 0;
  double tau = 0.0;
  while (window && this->Mode == ADAPTIVE && this->FrameTimeTarget > 0.0 &&
    frames < maximumFrames && tau != this->LastTau)
  {
    tau = this->LastTau;
    window->Render();
    ++frames;
  }
  return frames;
}
