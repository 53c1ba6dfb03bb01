// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowPipelineDefaults.h
 * @brief The defaults of vtkCurviFlowPipeline, in one place: the front ends (curviflow-render,
 * the Python example, the ParaView representation) take theirs from here or from the pipeline.
 */
#ifndef CurviFlowPipelineDefaults_h
#define CurviFlowPipelineDefaults_h

namespace curviflow
{
namespace defaults
{
/// Noise spots: the share of the seed region's texels that start a spot.
constexpr double SpotDensity = 0.02;
/// Dye at P-Space seeds: the radius of each seed's ball, in texels.
constexpr double DyeRadius = 1.0;
/// Steps of an injection pulse while animating (bands that travel along the flow; streaks
/// of steady injection stand still in a steady flow).
constexpr int AnimationPulse = 24;
/// Steps between the frames of an animation (Advance): bands that visibly travel.
constexpr int StepsPerFrame = 8;
/// Frames a second an interactive window asks for (its render window's DesiredUpdateRate:
/// the slice mapper's level of detail holds the time the advection leaves of the frame).
constexpr double InteractiveFramesPerSecond = 5.0;
/// The slicing's share of an interactive frame is at least this fraction of it, however long
/// the advection takes.
constexpr double InteractiveSlicingShare = 0.25;
/// The advection's nominal share of an interactive frame: the window's texture is sized so that
/// a frame's steps take at most this fraction of it (vtkCurviFlowPipeline::FrameTimeBudget).
constexpr double InteractiveAdvectionShare = 0.5;
/// The texture from the screen: texels per pixel of the cells' screen size, the memory budget
/// of all textures (MiB) and the time budget of the advection (seconds; 0: none).
constexpr double PixelsPerTexel = 1.0;
constexpr double MemoryBudget = 512.0;
constexpr double TimeBudget = 20.0;
/// The texture sized from the screen is sized again for a new view only when the view's
/// factors differ from the kept ones by more than this ratio on an axis (camera moves do not
/// re-advect the texture).
constexpr double ResizeRatio = 1.5;
/// Slices per diagonal of the data's bounds.
constexpr int SlicesPerDiagonal = 256;
/// The opacity unit distance, as a fraction of the data's diagonal.
constexpr double OpacityUnitFraction = 1.0 / 100.0;
/// The texture's opacity: 0 up to the threshold, rising to TextureOpacity at 1.
constexpr double TextureOpacity = 0.9;
constexpr double OpacityThreshold = 0.05;
/// The material when shading (the texture's streaks read as tubes under the headlight).
constexpr double ShadeAmbient = 0.35, ShadeDiffuse = 0.75, ShadeSpecular = 0.25,
                 ShadeSpecularPower = 20.0;
} // namespace defaults

/// The ranges of the settings that a front end passes on (the pipeline's setters refuse a
/// value beyond them; curviflow-render's options and the ParaView properties have the same).
namespace limits
{
constexpr int MaximumSteps = 100000;
constexpr double MaximumSamplingFactor = 64.0;
constexpr double MaximumBodyLengthsPerStep = 1.0;
constexpr double MaximumTrailBodyLengths = 1000.0;
constexpr double MaximumDyeRadius = 1e6;
constexpr int MaximumClusterSize = 256;
constexpr int MaximumSlicesPerDiagonal = 8192;
} // namespace limits
} // namespace curviflow

#endif
