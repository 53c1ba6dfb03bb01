// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurviFlowSeedRegionStage
 * @brief   the seed region on the C-Space textures: noise spots along walls and cores
 *
 * Input 0: the C-Space images of vtkCToCSpaceResample (an image, or a flat multi-block of
 * them); input 1: the P-Space grid they came from (a vtkStructuredGrid, or the multi-block
 * of the same blocks). Passes the images through and, when enabled, puts the point array
 * curviflow::SeedRegionName on each (curviflow::AddSeedRegion: a layer along the no-slip
 * walls and the vortex cores of VelocityArray), so that vtkTextureAdvection places its noise
 * spots there. Where no block has a wall or a vortex core the region is every texel (seeds
 * everywhere). A missing velocity array fails the request with an error. GetLastReport()
 * says what the last request found. vtkCurviFlowPipeline's seeding stage.
 */
#ifndef vtkCurviFlowSeedRegionStage_h
#define vtkCurviFlowSeedRegionStage_h

#include "CurviFlowFiltersModule.h" // for export macro
#include "CurviFlowSeedRegion.h"    // for the report
#include "vtkPassInputTypeAlgorithm.h"

#include <string> // for the array's name

class CURVIFLOWFILTERS_EXPORT vtkCurviFlowSeedRegionStage : public vtkPassInputTypeAlgorithm
{
public:
  static vtkCurviFlowSeedRegionStage* New();
  vtkTypeMacro(vtkCurviFlowSeedRegionStage, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Seeds along the walls and at the vortex cores (default on); off: the images as they are.
  vtkSetMacro(Enabled, bool);
  vtkGetMacro(Enabled, bool);
  ///@}

  ///@{
  /// The grid's point vectors (empty, the default: the grid's active vectors).
  void SetVelocityArray(const std::string& name);
  const std::string& GetVelocityArray() const { return this->VelocityArray; }
  ///@}

  /// What the last request found (walls, cores, texels of the region).
  const curviflow::SeedReport& GetLastReport() const { return this->LastReport; }

  /// The grid (input 1).
  void SetGridConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetGridData(vtkDataObject* data) { this->SetInputData(1, data); }

protected:
  vtkCurviFlowSeedRegionStage();
  ~vtkCurviFlowSeedRegionStage() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Each input whole (the images' extent is not the grid's).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool Enabled = true;
  std::string VelocityArray;
  curviflow::SeedReport LastReport;

private:
  vtkCurviFlowSeedRegionStage(const vtkCurviFlowSeedRegionStage&) = delete;
  void operator=(const vtkCurviFlowSeedRegionStage&) = delete;
};

#endif
