// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowChimera.h"

#include "CurviFlowBlockConnectivity.h"
#include "CurviFlowFieldContract.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStructuredGrid.h"

#include <cmath>

namespace curviflow
{
namespace
{
constexpr int DonorComponents = 6;
const char* const ComponentNames[DonorComponents] = { "Block", "Node", "Donor", "XiI", "XiJ",
  "XiK" };

void AddCount(vtkFieldData* fd, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
}

ChimeraReport AddChimeraDonors(
  const std::vector<vtkStructuredGrid*>& grids, const char* blanking, vtkFieldData* fd)
{
  ChimeraReport report;
  std::vector<ChimeraBlock> blocks(grids.size());
  std::vector<std::vector<double>> points(grids.size());
  std::vector<std::vector<int>> iblank(grids.size());
  // The blanking arrays first: without a fringe node the points are not copied at all.
  bool fringe = false;
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    const vtkIdType n = grids[b]->GetNumberOfPoints();
    vtkDataArray* a = blanking ? grids[b]->GetPointData()->GetArray(blanking) : nullptr;
    if (a && a->GetNumberOfTuples() == n)
    {
      iblank[b].resize(static_cast<std::size_t>(n));
      for (vtkIdType p = 0; p < n; ++p)
      {
        const double v = a->GetComponent(p, 0);
        iblank[b][p] = std::isfinite(v) ? static_cast<int>(v) : 0;
        fringe = fringe || iblank[b][p] < 0;
      }
      blocks[b].IBlank = iblank[b].data();
    }
  }
  if (!fringe)
  {
    return report;
  }
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    blocks[b].Points = CopyBlockPoints(grids[b], points[b], blocks[b].Dims);
  }
  const std::vector<ChimeraDonor> donors = FindChimeraDonors(blocks, &report);
  vtkNew<vtkDoubleArray> table;
  table->SetName(names::ChimeraDonors);
  table->SetNumberOfComponents(DonorComponents);
  for (int c = 0; c < DonorComponents; ++c)
  {
    table->SetComponentName(c, ComponentNames[c]);
  }
  for (const ChimeraDonor& d : donors)
  {
    const double row[DonorComponents] = { double(d.Block), double(d.Node), double(d.Donor), d.Xi[0],
      d.Xi[1], d.Xi[2] };
    table->InsertNextTuple(row);
  }
  fd->AddArray(table);
  AddCount(fd, names::ChimeraFringeNodes, report.FringeNodes);
  AddCount(fd, names::ChimeraOrphans, report.Orphans);
  return report;
}

std::vector<ChimeraDonor> ReadChimeraDonors(vtkFieldData* fd)
{
  std::vector<ChimeraDonor> donors;
  vtkDataArray* table = fd ? fd->GetArray(names::ChimeraDonors) : nullptr;
  if (!table || table->GetNumberOfComponents() != DonorComponents)
  {
    return donors;
  }
  for (vtkIdType r = 0; r < table->GetNumberOfTuples(); ++r)
  {
    double t[DonorComponents];
    table->GetTuple(r, t);
    ChimeraDonor d;
    d.Block = static_cast<int>(t[0]);
    d.Node = static_cast<std::int64_t>(t[1]);
    d.Donor = static_cast<int>(t[2]);
    d.Xi = { { t[3], t[4], t[5] } };
    donors.push_back(d);
  }
  return donors;
}

} // namespace curviflow
