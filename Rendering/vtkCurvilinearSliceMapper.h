// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearSliceMapper
 * @brief   volume mapper for curvilinear grids by viewport-aligned slicing in P-Space
 *
 * Input 0: the P-Space vtkStructuredGrid, or a vtkMultiBlockDataSet (any composite) of them.
 * Input 1 (optional): the C-Space texture, a vtkImageData over the grid's index space (e.g.
 * vtkTextureAdvection's output), or a composite of images with one per grid block in the same
 * order; its active point scalars (or the array chosen with SelectScalarArray) are rendered.
 * Without input 1 the grid's own point scalars are rendered: a general curvilinear volume
 * renderer.
 *
 * Slices perpendicular to the view direction, SampleDistance apart over the depth range of
 * all blocks, are cut
 * - through every cell (PER_CELL),
 * - through clusters of ClusterSize cells merged into one hexahedron (CLUSTERED), or
 * - through the grid's boundary surface only, whose contour loops are filled (holes kept) and
 *   refined SubdivisionDepth times with exact C-Space coordinates at the inserted vertices
 *   (BOUNDARY_SUBDIVISION),
 * textured with their C-Space coordinates, classified by the vtkVolumeProperty's transfer
 * functions (opacity corrected for the sample distance against ScalarOpacityUnitDistance) and
 * blended back to front, depth-tested against the opaque geometry already drawn. Every block
 * is cut by the same planes and the blocks are drawn plane by plane, so interleaved blocks
 * composite correctly. The textures of all blocks share one 3D texture (stacked along k).
 *
 * Hidden cells (vtkStructuredGrid blanking: PLOT3D IBlank 0 points, hidden-cell ghosts) are
 * not sliced in PER_CELL mode; CLUSTERED leaves out clusters whose cells are all hidden;
 * BOUNDARY_SUBDIVISION fills the index box's boundary.
 *
 * The volume property's InterpolationType (nearest, or linear; VTK's default is nearest)
 * applies to the textures. With the property's shading on (ShadeOn), the texture is lit by the
 * renderer's lights with the property's material, its gradient taken from the texture's C-Space
 * differences mapped to P-Space by the rows of the inverse Jacobian (vtkCurvilinearShadingBasis).
 *
 * With ColorArrayName set, the colour transfer function maps that point array of the grid
 * (the magnitude of a vector array), while the texture drives the opacity. Cropping
 * (vtkVolumeMapper's region planes and flags, in model coordinates) is applied per fragment.
 * Blend modes: COMPOSITE_BLEND, and MAXIMUM_INTENSITY_BLEND / MINIMUM_INTENSITY_BLEND, which
 * classify the extreme value of the rendered scalar along each ray through the transfer
 * functions (without opacity correction; a colour array is not used).
 *
 * Textures on the GPU: SetTextureProvider(provider) (e.g. the GPU advection's,
 * vtkOpenGLTextureAdvection::GetTextureProvider()) draws the provider's texture, already on
 * the GPU, instead of the texture on port 1 (several blocks when the provider's texture holds
 * them all). Each Render updates the mapper's own inputs (ports 0 and 1, as every VTK mapper
 * does) and then only asks the provider for its current texture in this window's context;
 * neither the mapper nor the provider updates, moves or advances the provider's algorithm
 * there. Without a provider, a texture input whose information names one
 * (vtkCurvilinearTextureProvider::TEXTURE_PROVIDER(), as the GPU advection's output does) is
 * drawn from the GPU when that provider holds exactly its values in this context.
 *
 * Animation: the caller drives it between renders. Set the advection's window to this
 * mapper's (adv->SetRenderWindow(window)) before the advection updates, give the mapper
 * adv->GetTextureProvider(), and before each window->Render() that should show @p n more steps
 * call adv->AdvanceOnGPU(n). An advection computing in another context gives no texture: the
 * frame is not drawn and the error says to call SetRenderWindow on the advection.
 *
 * Periodic axes (seams along which texture coordinates wrap) are those the texture records in
 * its field data ("PeriodicAxes", as vtkCToCSpaceResample writes them, a user's override
 * included); they are detected from the grid only where no texture records them.
 *
 * The mapper's parts (as vtkOpenGLGPUVolumeRayCastMapper's): vtkCurvilinearSliceGeometry
 * (blocks and slicing geometry), vtkCurvilinearTextureAtlas (the volume and colour textures),
 * vtkCurvilinearTransferTable, vtkCurvilinearSliceCompositor (floating-point accumulation);
 * shaders in Rendering/glsl.
 */
#ifndef vtkCurvilinearSliceMapper_h
#define vtkCurvilinearSliceMapper_h

#include "CurviFlowRenderingModule.h" // for export macro
#include "CurviFlowSetRange.h"        // for curviflowSetRangeMacro
#include "vtkSmartPointer.h"          // for members
#include "vtkVolumeMapper.h"

#include <memory> // for the internals

class vtkCurvilinearTextureProvider;
class vtkDataArray;
class vtkShaderProgram;
class vtkOpenGLRenderWindow;
class vtkRenderWindow;
class vtkWindow;

class CURVIFLOWRENDERING_EXPORT vtkCurvilinearSliceMapper : public vtkVolumeMapper
{
public:
  static vtkCurvilinearSliceMapper* New();
  vtkTypeMacro(vtkCurvilinearSliceMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    PER_CELL = 0,
    CLUSTERED = 1,
    BOUNDARY_SUBDIVISION = 2,
    REFERENCE = 3,
    ADAPTIVE = 4
  };

  ///@{
  /// PER_CELL (default, accurate), CLUSTERED (fast: ClusterSize cells per hexahedron),
  /// BOUNDARY_SUBDIVISION (the boundary's cross-sections, refined SubdivisionDepth times) or
  /// REFERENCE: the exact picture, ray-cast on the CPU with the samples on the same planes
  /// (ReferenceRayCastKernel.h; slow, for measuring the others' error). REFERENCE classifies
  /// the rendered scalar point by point (and the colour array): no pre-integration or
  /// jittering, and shading, opacity modulation, gradient opacity, cropping, clipping planes,
  /// the intensity projections and a texture provider do not apply (warned; an error for a
  /// texture provider).
  /// ADAPTIVE: error-bounded clusters (AdaptiveClusterKernel.h), the coarsest tensor-product
  /// clusters of each block that draw every grid node within Tau pixels of where PER_CELL
  /// draws it, chosen again whenever the camera, the viewport or Tau changes.
  curviflowSetRangeMacro(Mode, int, PER_CELL, ADAPTIVE, "");
  vtkGetMacro(Mode, int);
  void SetModeToPerCell() { this->SetMode(PER_CELL); }
  void SetModeToClustered() { this->SetMode(CLUSTERED); }
  void SetModeToBoundarySubdivision() { this->SetMode(BOUNDARY_SUBDIVISION); }
  void SetModeToReference() { this->SetMode(REFERENCE); }
  void SetModeToAdaptive() { this->SetMode(ADAPTIVE); }
  /// ADAPTIVE: the screen deviation in pixels that no grid node exceeds (default 1; positive
  /// and finite, else an error and the value is kept). Near 0 it gives PER_CELL's cells;
  /// very large, one cluster per block.
  void SetTau(double tau);
  vtkGetMacro(Tau, double);
  /**
   * ADAPTIVE: a frame-time target in seconds (default 0: off; negative or non-finite: an
   * error, the value kept). When set, τ is chosen frame by frame, starting from Tau: a frame
   * (its geometry and drawing, finished) slower than the target by a tenth multiplies the next
   * frame's τ by FrameTimeTauStep, one faster than 70 % of it divides τ by that, within
   * [min(Tau, MinimumTargetTau), MaximumTargetTau] pixels. A target not reached at the largest
   * τ is warned once.
   */
  void SetFrameTimeTarget(double seconds);
  vtkGetMacro(FrameTimeTarget, double);
  /// ADAPTIVE with a frame-time target: render @p window until τ settles (at most
  /// @p maximumFrames frames; none otherwise); the frames rendered.
  int SettleTau(vtkRenderWindow* window, int maximumFrames);
  ///@{
  /**
   * Level of detail for interactive renders (default on): a render whose window asks for more
   * than InteractiveUpdateRate frames a second (vtkRenderWindow's DesiredUpdateRate, which
   * VTK's interactors raise while the camera moves) draws PER_CELL, CLUSTERED and ADAPTIVE as
   * ADAPTIVE clusters whose τ is chosen frame by frame, by FrameTimeTarget's rule, for
   * 1 / DesiredUpdateRate seconds a frame (coarsening by up to MaximumInteractiveTauStep at
   * once); once τ reaches MaximumTargetTau, slower frames widen
   * the slices' spacing too (by FrameTimeTauStep, up to MaximumInteractiveSpacing times), and
   * then frames still slower are drawn plain: without shading and pre-integration (one sample
   * per slice). Faster frames go back the same way: the full program once a plain frame takes
   * less than PlainProgramShare of the faster-frame threshold, then narrower slices, then a
   * finer τ. That level is kept from one interaction to the next, apart from a still frame-time
   * target's; every other render draws the Mode as set. GetLastInteractive() says whether the
   * last frame was drawn so, GetLastPlain() whether it was drawn plain.
   */
  vtkSetMacro(InteractiveLevelOfDetail, bool);
  vtkGetMacro(InteractiveLevelOfDetail, bool);
  vtkBooleanMacro(InteractiveLevelOfDetail, bool);
  vtkGetMacro(LastInteractive, bool);
  vtkGetMacro(LastPlain, bool);
  /// The share of the full program's time a plain frame is taken to need (measured in
  /// docs/performance.md): a plain frame faster than this share of the faster-frame threshold
  /// returns to the full program.
  static constexpr double PlainProgramShare = 0.5;
  static constexpr double InteractiveUpdateRate = 1.0;
  static constexpr double MaximumInteractiveSpacing = 4.0;
  ///@}
  static constexpr double MinimumTargetTau = 0.25;
  static constexpr double MaximumTargetTau = 64.0;
  static constexpr double FrameTimeTauStep = 1.5;
  /// An interactive frame slower than its target coarsens τ (or the spacing) by its time over
  /// the target, at least FrameTimeTauStep, at most this.
  static constexpr double MaximumInteractiveTauStep = 4.0;
  curviflowSetVector3RangeMacro(ClusterSize, int, 1, 256, "");
  vtkGetVector3Macro(ClusterSize, int);
  curviflowSetRangeMacro(SubdivisionDepth, int, 0, 8, "");
  vtkGetMacro(SubdivisionDepth, int);
  /// BOUNDARY_SUBDIVISION: the most slice triangles of a frame (default 2^22). Each plane may
  /// have its share (this over the number of planes); a plane's refinement stops at the last
  /// level within it, so a deep SubdivisionDepth costs bounded memory and time (each level
  /// roughly triples the triangles). A warning and GetLastShallowSlices() say when it did.
  curviflowSetRangeMacro(MaximumSliceTriangles, vtkIdType, 1, VTK_ID_MAX, "");
  vtkGetMacro(MaximumSliceTriangles, vtkIdType);
  ///@}

  ///@{
  /// Distance between slices in world units; <= 0 (default) uses the depth range / 256, or
  /// with SliceCountFromTexture fewer slices where the texture has fewer texels along the view.
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  /// Without a SampleDistance: no more slices than sample every texel along the view twice
  /// (SliceCullingKernel's TexelsPerDepth, the largest over the grid's cells). Default off:
  /// fewer slices sample the trilinear texture less often along each ray, which changes the
  /// picture by more than round-off (the README has the figures).
  vtkSetMacro(SliceCountFromTexture, bool);
  vtkGetMacro(SliceCountFromTexture, bool);
  vtkBooleanMacro(SliceCountFromTexture, bool);
  /// Whether the last Render()'s slices were fewer than the default's because of the texture.
  vtkGetMacro(LastSlicesFromTexture, bool);
  ///@}

  ///@{
  /// At most this many slices per frame (default 4096): a smaller SampleDistance is widened
  /// to fit, with a warning, so that a tiny distance cannot exhaust memory.
  curviflowSetRangeMacro(MaximumNumberOfPlanes, int, 1, 1000000, "");
  vtkGetMacro(MaximumNumberOfPlanes, int);
  ///@}

  ///@{
  /// Point array of the grid mapped through the colour transfer function (the magnitude of a
  /// vector array) while the texture drives the opacity; nullptr (default): the texture does
  /// both.
  vtkSetStringMacro(ColorArrayName);
  vtkGetStringMacro(ColorArrayName);
  ///@}

  ///@{
  /**
   * Focus and context: a point array of the grid (the magnitude of a vector array; e.g. a
   * feature measure such as vorticity or the Q-criterion from vtkGradientFilter) that scales
   * each slab's opacity by its value normalised over OpacityModulationRange (clamped to
   * [0, 1]), so the texture shows where the flow does something and fades elsewhere. nullptr
   * (default): no modulation. The range defaults to the array's (when its two values are equal).
   */
  vtkSetStringMacro(OpacityModulationArrayName);
  vtkGetStringMacro(OpacityModulationArrayName);
  vtkSetVector2Macro(OpacityModulationRange, double);
  vtkGetVector2Macro(OpacityModulationRange, double);
  ///@}

  ///@{
  /// The texture provider whose current GPU texture every Render draws (nullptr, the
  /// default: the texture on port 1, or the grid's scalars). See the class comment: the
  /// mapper only asks it; the caller updates and advances what is behind it.
  void SetTextureProvider(vtkCurvilinearTextureProvider* provider);
  vtkCurvilinearTextureProvider* GetTextureProvider();
  ///@}

  /// The grid (vtkVolumeMapper's SetInputData rejects structured grids) or a multiblock.
  /// vtkAlgorithm's SetInputDataObject(port, data) and SetInputConnection(port, output) work
  /// as for any algorithm (port 0 the grid, port 1 the texture).
  void SetInputData(vtkDataSet* input) override;
  void SetInputData(vtkImageData* input) override;
  void SetInputData(vtkRectilinearGrid* input) override;

  /// The C-Space texture (port 1).
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTextureData(vtkDataObject* texture);

  /// Bounds of all blocks.
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  ///@{
  /// Blend the slices in floating point (RGBA32F, multisampled like the scene, sharing the
  /// scene's depth buffer) and composite them over the scene once (default on). Off, or where
  /// the scene's framebuffer does not allow it (no framebuffer object), the slices are blended
  /// into the scene directly, at its 8-bit precision per slice.
  vtkSetMacro(FloatingPointBlending, bool);
  vtkGetMacro(FloatingPointBlending, bool);
  vtkBooleanMacro(FloatingPointBlending, bool);
  ///@}

  ///@{
  /**
   * Pre-integrated classification for composite blending (default on; Engel, Kraus and Ertl
   * 2001): each slab between two slices is classified by its front and its back sample (the
   * texture one slice further along the ray), so thin sheets crossing the slices obliquely do
   * not show as bands. A constant texture gives the per-slice classification exactly. Off:
   * one sample per slice.
   */
  vtkSetMacro(PreIntegration, bool);
  vtkGetMacro(PreIntegration, bool);
  vtkBooleanMacro(PreIntegration, bool);
  ///@}

  ///@{
  /**
   * Jittered samples for per-slice classification (composite blending without
   * PreIntegration; default off), as VTK's ray casters jitter their rays: each slice samples
   * the texture a fraction of a slab behind itself, the fraction fixed per pixel and varying
   * from pixel to pixel, so that slice banding becomes fine noise. The opacity law is the
   * per-slice one; a constant texture gives the same picture.
   */
  vtkSetMacro(UseJittering, bool);
  vtkGetMacro(UseJittering, bool);
  vtkBooleanMacro(UseJittering, bool);
  ///@}

  ///@{
  /**
   * What a frame leaves out (PER_CELL and CLUSTERED; default both on). FrustumCulling: cells
   * (or clusters) entirely outside the camera's view frustum are not sliced.
   * EmptySpaceSkipping: cells whose texture values the scalar opacity function maps to zero
   * are not sliced (composite blending, the texture's values at hand: not while a texture
   * provider's texture is drawn). Both are conservative, so the picture is the same: a cell is left
   * out only when its slices' fragments, with the trilinear stencil and the samples
   * pre-integration and jittering take up to two slabs beyond the slice, see opacity 0
   * everywhere.
   */
  vtkSetMacro(FrustumCulling, bool);
  vtkGetMacro(FrustumCulling, bool);
  vtkBooleanMacro(FrustumCulling, bool);
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  /// Cells (or clusters) the last Render() left out: outside the frustum, and empty.
  vtkGetMacro(LastCulledCells, vtkIdType);
  vtkGetMacro(LastSkippedCells, vtkIdType);
  ///@}

  ///@{
  /// Statistics of the last Render(): slice triangles drawn, slice planes, blocks, and whether
  /// the slices were blended in floating point.
  vtkGetMacro(LastTriangleCount, vtkIdType);
  /// REFERENCE mode: the last picture's samples inside a cell.
  vtkGetMacro(LastReferenceSamples, vtkIdType);
  /// ADAPTIVE mode: the clusters of the last Render() (all blocks), and the largest screen
  /// deviation of a grid node among them, in pixels (at most Tau).
  vtkGetMacro(LastAdaptiveClusters, vtkIdType);
  vtkGetMacro(LastAdaptiveDeviation, double);
  /// ADAPTIVE mode: the τ of the last Render() (Tau, or the frame-time target's choice) and,
  /// with a frame-time target, that frame's seconds.
  vtkGetMacro(LastTau, double);
  vtkGetMacro(LastFrameTime, double);
  vtkGetMacro(LastPlaneCount, int);
  vtkGetMacro(LastBlockCount, int);
  vtkGetMacro(LastFloatingPointBlending, bool);
  /// CPU seconds of the slice geometry (cut, fill, refine, pack) in the last Render().
  vtkGetMacro(LastGeometryTime, double);
  /// BOUNDARY_SUBDIVISION: contour loops that could not be closed and were dropped, and
  /// planes whose fill does not cover its loops, in the last Render() (a warning says so).
  vtkGetMacro(LastDroppedLoops, vtkIdType);
  vtkGetMacro(LastFailedFills, vtkIdType);
  /// BOUNDARY_SUBDIVISION: planes refined less deeply than SubdivisionDepth in the last
  /// Render(), to stay within MaximumSliceTriangles.
  vtkGetMacro(LastShallowSlices, vtkIdType);
  /// Whether the last Render() drew a texture already on the GPU (a provider's, or the GPU
  /// copy of the texture on port 1 in this context) instead of uploading the array.
  vtkGetMacro(LastTextureFromGPU, bool);
  ///@}

protected:
  vtkCurvilinearSliceMapper();
  ~vtkCurvilinearSliceMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  struct Frame;
  ///@{
  /// The stages of Render(), in order, handing on the frame's values in @p frame; false ends
  /// the frame (after an error where one is due).
  bool CollectBlocks(vtkRenderer* ren, vtkVolume* vol);
  bool UpdateVolumeTexture(vtkOpenGLRenderWindow* renWin, Frame& frame);
  /// The colour array's (@p modulation false) or the opacity modulation array's node values.
  bool UpdateNodeTexture(vtkOpenGLRenderWindow* renWin, bool modulation);
  bool UseTextureOnGPU(vtkOpenGLRenderWindow* renWin, vtkDataArray* rendered, Frame& frame);
  bool SlicePlanes(vtkRenderer* ren, vtkVolume* vol, Frame& frame);
  void UpdateTransferTable(vtkOpenGLRenderWindow* renWin, vtkVolume* vol, Frame& frame);
  bool PackVertices(Frame& frame);
  void Draw(vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* renWin, const Frame& frame);
  /// REFERENCE mode: the exact picture (vtkCurvilinearSliceMapperReference.cxx).
  void DrawReference(
    vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* renWin, const Frame& frame);
  ///@}
  ///@{
  /// Parts of the stages.
  bool PlaneRange(vtkRenderer* ren, vtkVolume* vol, Frame& frame);
  /// The most texel steps per unit length along the unit view direction @p n (model
  /// coordinates) over every block's cells (TexelsPerDepth); infinity without cells.
  double MostTexelsPerDepth(const double n[3]) const;
  /// Flag the cells this frame leaves out (FrustumCulling, EmptySpaceSkipping).
  void CullCells(vtkRenderer* ren, vtkVolume* vol, const Frame& frame);
  bool DrawSlices(vtkOpenGLRenderWindow* renWin, vtkShaderProgram* prog, const Frame& frame);
  ///@}

  int Mode = PER_CELL;
  int ClusterSize[3] = { 2, 2, 2 };
  double Tau = 1.0;
  double FrameTimeTarget = 0.0;
  double TargetTau = 0.0; ///< the frame-time target's τ for the next frame (0: Tau)
  bool WarnedTarget = false;
  bool InteractiveLevelOfDetail = true;
  bool LastInteractive = false;    ///< this frame is an interactive one (InteractiveLevelOfDetail)
  double InteractiveTau = 0.0;     ///< the interactive frames' τ for the next one (0: Tau)
  double InteractiveSpacing = 1.0; ///< their slice spacing over the still one
  bool InteractivePlain = false;   ///< they are drawn without shading and pre-integration
  bool LastPlain = false;          ///< this frame is (LastInteractive and InteractivePlain)
  double InteractiveTarget = 0.0;  ///< this interactive frame's seconds (1 / DesiredUpdateRate)
  /// Whether this frame is interactive, and its target, from @p window's desired update rate.
  void ChooseFrameMode(vtkRenderWindow* window);
  /// The mode this frame draws: Mode, or ADAPTIVE for an interactive one.
  int FrameMode() const { return this->LastInteractive ? static_cast<int>(ADAPTIVE) : this->Mode; }
  /// The frame-time target of this frame (0: none).
  double FrameTarget() const
  {
    return this->LastInteractive ? this->InteractiveTarget : this->FrameTimeTarget;
  }
  /// ADAPTIVE: the τ this frame uses.
  double FrameTau() const;
  /// ADAPTIVE with a frame-time target: the next frame's τ after a frame of @p seconds.
  void AdaptTau(double seconds);
  int SubdivisionDepth = 2;
  double SampleDistance = 0.0;
  bool SliceCountFromTexture = false;
  bool LastSlicesFromTexture = false;
  int MaximumNumberOfPlanes = 4096;
  char* ColorArrayName = nullptr;
  char* OpacityModulationArrayName = nullptr;
  double OpacityModulationRange[2] = { 0.0, 0.0 };
  vtkIdType LastTriangleCount = 0;
  vtkIdType LastAdaptiveClusters = 0;
  double LastAdaptiveDeviation = 0.0;
  double LastTau = 0.0;
  double LastFrameTime = 0.0;
  int LastPlaneCount = 0;
  int LastBlockCount = 0;
  bool FloatingPointBlending = true;
  bool PreIntegration = true;
  bool UseJittering = false;
  bool LastFloatingPointBlending = false;
  double LastGeometryTime = 0.0;
  vtkIdType LastDroppedLoops = 0;
  vtkIdType LastReferenceSamples = 0;
  vtkIdType LastFailedFills = 0;
  vtkIdType LastShallowSlices = 0;
  vtkIdType MaximumSliceTriangles = vtkIdType(1) << 22;
  bool LastTextureFromGPU = false;
  bool FrustumCulling = true;
  bool EmptySpaceSkipping = true;
  vtkIdType LastCulledCells = 0;
  vtkIdType LastSkippedCells = 0;

private:
  vtkCurvilinearSliceMapper(const vtkCurvilinearSliceMapper&) = delete;
  void operator=(const vtkCurvilinearSliceMapper&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
