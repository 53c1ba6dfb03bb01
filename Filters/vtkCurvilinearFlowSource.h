// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearFlowSource
 * @brief   analytic curvilinear grids with analytic flows, for tests and demos
 *
 * Produces a vtkStructuredGrid with point vectors "Velocity" (the active vectors) and
 * "ExactIndexVelocity", the exact C-Space velocity d(xi)/dt that vtkCToCSpaceResample should
 * reproduce. Cases: Affine and Sheared grids (uniform or linear flow; the transform is exact
 * to round-off), Cylinder (annulus or full cylinder O-grid with rigid rotation, optionally
 * including the singular axis r = 0 and a closed periodic seam), PaperCylinder (Reck et al.'s
 * 16x16x16 cylinder with the default Dimensions), PotentialCylinder (potential flow around a
 * circular cylinder), BoundaryLayer (flat-plate grid with wall-cell aspect ratio
 * AspectRatio), Folded (one node pushed through its neighbour: 4 folded cells) and
 * DeltaWingVortex (a conical grid over a delta wing whose i = 0 face collapses to the apex
 * line, graded towards the wing, the j = 0 face, by WallGradingRatio; a symmetric pair of
 * conical leading-edge vortices over it; the velocity is zero on the wing, a no-slip wall;
 * the reported failing case has Dimensions 37 x 65 x 65; see curviflow::DeltaWingVelocity in
 * Kernels/SyntheticGrids.h). A Dimensions entry of 1 gives a 2D grid (not for DeltaWingVortex,
 * which needs 3 nodes per axis).
 *
 * Unsteady cases (issue 27; the flows of Kernels/UnsteadyFlows.h, see there): DoubleGyre
 * (Shadden et al.'s double gyre on a static grid graded Grading : 1 toward the walls),
 * RotatingGrid (an annulus O-grid turning about z at Omega, the fluid at rest; point vectors
 * "GridVelocity", dX/dt, with WriteGridVelocity) and VortexStreet (a Karman vortex street past
 * a cylinder, static O-grid graded Grading : 1 toward the wall, FreeStream its speed; the
 * street's other parameters are UnsteadyParameters' defaults). Dimensions must be >= 2 along
 * every axis (>= 3 along j, the angle, for the O-grids). For these the source is time-aware:
 * RequestInformation publishes TIME_STEPS, the NumberOfTimeSteps times StartTime + k
 * TimeStepSpacing, and TIME_RANGE; RequestData makes the step at UPDATE_TIME_STEP (the last
 * step at or below it, within a millionth of the spacing, clamped to the range; StartTime
 * without a request) and sets the output's DATA_TIME_STEP to that step's time. "Velocity" is
 * the lab-frame velocity, "ExactIndexVelocity" M^-1 (v - dX/dt). The steady cases publish no
 * time.
 *
 * A piece request (UPDATE_PIECE_NUMBER of UPDATE_NUMBER_OF_PIECES, e.g. pvbatch's ranks) gives
 * the piece's sub-extent of the whole grid (CAN_PRODUCE_SUB_EXTENT), its values those of the
 * whole grid there.
 */
#ifndef vtkCurvilinearFlowSource_h
#define vtkCurvilinearFlowSource_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSetRange.h"      // for curviflowSetRangeMacro
#include "vtkStructuredGridAlgorithm.h"

class vtkStructuredGrid;

class CURVIFLOWFILTERS_EXPORT vtkCurvilinearFlowSource : public vtkStructuredGridAlgorithm
{
public:
  static vtkCurvilinearFlowSource* New();
  vtkTypeMacro(vtkCurvilinearFlowSource, vtkStructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CaseType
  {
    AFFINE = 0,
    SHEARED = 1,
    CYLINDER = 2,
    PAPER_CYLINDER = 3,
    POTENTIAL_CYLINDER = 4,
    BOUNDARY_LAYER = 5,
    FOLDED = 6,
    DELTA_WING_VORTEX = 7,
    DOUBLE_GYRE = 8,
    ROTATING_GRID = 9,
    VORTEX_STREET = 10
  };

  ///@{
  /// The analytic case (default CYLINDER).
  curviflowSetRangeMacro(Case, int, AFFINE, VORTEX_STREET, "");
  vtkGetMacro(Case, int);
  void SetCaseToAffine() { this->SetCase(AFFINE); }
  void SetCaseToSheared() { this->SetCase(SHEARED); }
  void SetCaseToCylinder() { this->SetCase(CYLINDER); }
  void SetCaseToPaperCylinder() { this->SetCase(PAPER_CYLINDER); }
  void SetCaseToPotentialCylinder() { this->SetCase(POTENTIAL_CYLINDER); }
  void SetCaseToBoundaryLayer() { this->SetCase(BOUNDARY_LAYER); }
  void SetCaseToFolded() { this->SetCase(FOLDED); }
  void SetCaseToDeltaWingVortex() { this->SetCase(DELTA_WING_VORTEX); }
  void SetCaseToDoubleGyre() { this->SetCase(DOUBLE_GYRE); }
  void SetCaseToRotatingGrid() { this->SetCase(ROTATING_GRID); }
  void SetCaseToVortexStreet() { this->SetCase(VORTEX_STREET); }
  /// "Affine", ..., "DeltaWingVortex", "DoubleGyre", "RotatingGrid", "VortexStreet".
  const char* GetCaseAsString();
  /// True for DOUBLE_GYRE, ROTATING_GRID and VORTEX_STREET (time-aware).
  bool IsUnsteadyCase() const { return this->Case >= DOUBLE_GYRE; }
  ///@}

  ///@{
  /// Number of nodes along i, j, k (default 16x16x16). 1 along an axis gives a 2D grid.
  curviflowSetVector3RangeMacro(Dimensions, int, 1, 1 << 16, "");
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// Affine / Sheared: linear flow v = L x + c instead of a uniform flow (default off).
  vtkSetMacro(LinearFlow, bool);
  vtkGetMacro(LinearFlow, bool);
  vtkBooleanMacro(LinearFlow, bool);
  ///@}

  ///@{
  /// Radii of the O-grids (defaults 0.5 and 2). InnerRadius is the body of PotentialCylinder.
  vtkSetMacro(InnerRadius, double);
  vtkGetMacro(InnerRadius, double);
  vtkSetMacro(OuterRadius, double);
  vtkGetMacro(OuterRadius, double);
  ///@}

  ///@{
  /// Extent along z; for BoundaryLayer and DeltaWingVortex, the wall-normal height (default 1).
  vtkSetMacro(Height, double);
  vtkGetMacro(Height, double);
  ///@}

  ///@{
  /// Cylinder: start the radial lines on the axis r = 0, a singular line (default off).
  vtkSetMacro(IncludeAxis, bool);
  vtkGetMacro(IncludeAxis, bool);
  vtkBooleanMacro(IncludeAxis, bool);
  ///@}

  ///@{
  /// Angular extent in degrees (default 360: a closed O-grid whose first and last theta
  /// planes coincide, a periodic seam).
  curviflowSetRangeMacro(SectorAngle, double, 1e-3, 360.0, "");
  vtkGetMacro(SectorAngle, double);
  ///@}

  ///@{
  /// Rigid-rotation rate of the cylinder cases (default 1 rad per time unit).
  vtkSetMacro(AngularVelocity, double);
  vtkGetMacro(AngularVelocity, double);
  ///@}

  ///@{
  /// Free-stream speed of PotentialCylinder, BoundaryLayer and DeltaWingVortex (default 1).
  vtkSetMacro(FreeStream, double);
  vtkGetMacro(FreeStream, double);
  ///@}

  ///@{
  /// BoundaryLayer: streamwise spacing / first wall-normal spacing (default 1000).
  vtkSetMacro(AspectRatio, double);
  vtkGetMacro(AspectRatio, double);
  ///@}

  ///@{
  /// Folded: displacement of the centre node along +i, in cells (default 1.5).
  vtkSetMacro(FoldDisplacement, double);
  vtkGetMacro(FoldDisplacement, double);
  ///@}

  ///@{
  /// DeltaWingVortex: sweep of the leading edges in degrees (default 65, a half apex angle of
  /// 25 degrees).
  curviflowSetRangeMacro(LeadingEdgeSweep, double, 1.0, 89.0, "");
  vtkGetMacro(LeadingEdgeSweep, double);
  ///@}

  ///@{
  /// DeltaWingVortex: largest / smallest wall-normal spacing (default 1e4; 1e6 for stress
  /// tests).
  curviflowSetRangeMacro(WallGradingRatio, double, 1.0, 1e12, "");
  vtkGetMacro(WallGradingRatio, double);
  ///@}

  ///@{
  /// DeltaWingVortex: circulation of each vortex at the trailing edge, in FreeStream x chord
  /// (default 0.8: a particle released a core radius from the core at a tenth of the chord
  /// turns about 8.6 times about it before the trailing edge).
  vtkSetMacro(VortexCirculation, double);
  vtkGetMacro(VortexCirculation, double);
  ///@}

  ///@{
  /// DeltaWingVortex: Lamb-Oseen core radius per unit chordwise distance from the apex
  /// (default 0.06: r_c = 0.06 x).
  curviflowSetRangeMacro(VortexCoreRadius, double, 1e-6, 1.0, "");
  vtkGetMacro(VortexCoreRadius, double);
  ///@}

  ///@{
  /// Multiplies coordinates and velocities (default 1); the C-Space field is unchanged.
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /// Unsteady cases: the number of time steps (default 21), the time between them (default
  /// 0.5) and the time of the first (default 0).
  curviflowSetRangeMacro(NumberOfTimeSteps, int, 1, 1000000, "");
  vtkGetMacro(NumberOfTimeSteps, int);
  curviflowSetRangeMacro(TimeStepSpacing, double, 1e-12, 1e12, "");
  vtkGetMacro(TimeStepSpacing, double);
  vtkSetMacro(StartTime, double);
  vtkGetMacro(StartTime, double);
  ///@}

  ///@{
  /// DoubleGyre: the amplitude A (default 0.1) and the oscillation eps (default 0.25); Omega:
  /// the double gyre's angular frequency w and the grid's rotation rate (default 2 pi / 10:
  /// both periods 10).
  vtkSetMacro(Amplitude, double);
  vtkGetMacro(Amplitude, double);
  vtkSetMacro(Epsilon, double);
  vtkGetMacro(Epsilon, double);
  vtkSetMacro(Omega, double);
  vtkGetMacro(Omega, double);
  ///@}

  ///@{
  /// DoubleGyre and VortexStreet: largest / smallest spacing of the stretched axes (default
  /// 100).
  curviflowSetRangeMacro(Grading, double, 1.0, 1e12, "");
  vtkGetMacro(Grading, double);
  ///@}

  ///@{
  /// RotatingGrid: add the point vectors "GridVelocity", dX/dt (default on).
  vtkSetMacro(WriteGridVelocity, bool);
  vtkGetMacro(WriteGridVelocity, bool);
  vtkBooleanMacro(WriteGridVelocity, bool);
  ///@}

protected:
  vtkCurvilinearFlowSource();
  ~vtkCurvilinearFlowSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The unsteady cases' RequestData.
  int RequestUnsteadyData(vtkInformation* outInfo, vtkStructuredGrid* output);
  /// The steady cases' RequestData.
  int RequestSteadyData(vtkStructuredGrid* output);

  int Case = CYLINDER;
  int Dimensions[3] = { 16, 16, 16 };
  bool LinearFlow = false;
  double InnerRadius = 0.5;
  double OuterRadius = 2.0;
  double Height = 1.0;
  bool IncludeAxis = false;
  double SectorAngle = 360.0;
  double AngularVelocity = 1.0;
  double FreeStream = 1.0;
  double AspectRatio = 1000.0;
  double FoldDisplacement = 1.5;
  double Scale = 1.0;
  double LeadingEdgeSweep = 65.0;
  double WallGradingRatio = 1e4;
  double VortexCirculation = 0.8;
  double VortexCoreRadius = 0.06;
  int NumberOfTimeSteps = 21;
  double TimeStepSpacing = 0.5;
  double StartTime = 0.0;
  double Amplitude = 0.1;
  double Epsilon = 0.25;
  double Omega = 2.0 * 3.14159265358979323846 / 10.0;
  double Grading = 100.0;
  bool WriteGridVelocity = true;

private:
  vtkCurvilinearFlowSource(const vtkCurvilinearFlowSource&) = delete;
  void operator=(const vtkCurvilinearFlowSource&) = delete;
};

#endif
