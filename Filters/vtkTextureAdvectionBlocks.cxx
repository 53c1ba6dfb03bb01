// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureAdvection on a multi-block C-Space input: every block advected, as one field
// across the block interfaces (BlockHaloKernel.h) or each alone; and dye along seed segments
// that leave a block.
#include "vtkTextureAdvection.h"

#include "BlockCoordinateKernel.h"
#include "BlockHaloKernel.h"
#include "CellLocationKernel.h"
#include "CurviFlowChimera.h"
#include "CurviFlowFieldContract.h"
#include "LevelSetDyeKernel.h"
#include "TextureAdvectionKernel.h"

#include "vtkDataArray.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>

struct vtkTextureAdvection::BlockRun
{
  std::vector<vtkImageData*> Inputs;
  std::vector<curviflow::ImageAdvectionField> Fields;
  std::vector<std::vector<float>> Values; ///< initial textures
  std::vector<vtkSmartPointer<vtkImageData>> Outputs;
  std::vector<curviflow::BlockInterface> Interfaces; ///< of the input's field data
  std::vector<curviflow::ChimeraDonor> Donors;       ///< of the input's field data
  bool Joined = false; ///< advected as one field (BlocksAsOneField, interfaces or donors)
};

namespace
{
/// Columns of a row of the "BlockInterfaces" field array (CurviFlowBlockConnectivity).
constexpr int InterfaceComponents = 22;

/// The interfaces of the input's "BlockInterfaces" field array (empty without one).
std::vector<curviflow::BlockInterface> ReadInterfaces(vtkFieldData* fd)
{
  std::vector<curviflow::BlockInterface> found;
  vtkDataArray* table = fd ? fd->GetArray(curviflow::names::BlockInterfaces) : nullptr;
  if (!table || table->GetNumberOfComponents() != InterfaceComponents)
  {
    return found;
  }
  for (vtkIdType r = 0; r < table->GetNumberOfTuples(); ++r)
  {
    int t[InterfaceComponents];
    for (int c = 0; c < InterfaceComponents; ++c)
    {
      t[c] = static_cast<int>(table->GetComponent(r, c));
    }
    curviflow::BlockInterface i;
    i.BlockA = t[0];
    i.FaceA = t[1];
    i.BlockB = t[2];
    i.FaceB = t[3];
    std::copy(t + 4, t + 10, i.RangeA.begin());
    std::copy(t + 10, t + 16, i.RangeB.begin());
    std::copy(t + 16, t + 19, i.Transform.begin());
    std::copy(t + 19, t + 22, i.OriginB.begin());
    found.push_back(i);
  }
  return found;
}

/// The block of @p image for the halo: texels, the grid's nodes (GridDimensions), periodic axes.
curviflow::HaloBlock HaloBlockOf(vtkImageData* image, const curviflow::AdvectionField& f)
{
  curviflow::HaloBlock b;
  vtkDataArray* nodes = image->GetFieldData()->GetArray(curviflow::names::GridDimensions);
  for (int a = 0; a < 3; ++a)
  {
    b.Texels[a] = f.Dims[a];
    b.Nodes[a] =
      nodes && nodes->GetNumberOfTuples() == 3 ? static_cast<int>(nodes->GetTuple1(a)) : f.Dims[a];
    b.Periodic[a] = f.Periodic[a];
  }
  return b;
}

/// Runs @p kernel(b, begin, end) over every block's texels, each block in parallel.
template <typename Kernel>
void ForEachBlock(const std::vector<curviflow::AdvectionField>& fields, Kernel&& kernel)
{
  for (std::size_t b = 0; b < fields.size(); ++b)
  {
    vtkSMPTools::For(0, fields[b].NumberOfTexels(),
      [&](vtkIdType begin, vtkIdType end) { kernel(b, begin, end); });
  }
}

/// The halo of one run: ghost layers deep enough for a step of @p dt, their plan, and the
/// blocks' fields on the extended layouts (ExtendFields; the arrays they point into).
struct BlockHalo
{
  curviflow::HaloPlan Plan;
  std::vector<std::vector<float>> Velocity;
  std::vector<std::vector<std::uint8_t>> Valid;
  std::vector<curviflow::AdvectionField> Fields;
  BlockHalo(const std::vector<curviflow::AdvectionField>& own,
    const std::vector<curviflow::HaloBlock>& blocks,
    const std::vector<curviflow::BlockInterface>& interfaces,
    const std::vector<curviflow::FringeTexel>& fringe, double dt, int maximumWidth)
    : Plan(curviflow::BuildHaloPlan(
        blocks, interfaces, curviflow::HaloWidthFor(own, dt, maximumWidth)))
  {
    curviflow::AddFringeGathers(blocks, fringe, this->Plan);
    this->Fields = curviflow::ExtendFields(this->Plan, own, this->Velocity, this->Valid);
  }
};

/**
 * The Chimera fringe texels of @p blocks from the fringe nodes' @p donors: a texel whose eight
 * surrounding nodes all have donors in the same block takes their donor positions' trilinear
 * blend (exact with one texel per node), else a texel whose nearest node has a donor takes
 * that donor position.
 */
std::vector<curviflow::FringeTexel> FringeTexels(const std::vector<curviflow::ChimeraDonor>& donors,
  const std::vector<curviflow::HaloBlock>& blocks)
{
  std::vector<curviflow::FringeTexel> fringe;
  std::vector<std::vector<int>> donorOf(blocks.size());
  for (std::size_t d = 0; d < donors.size(); ++d)
  {
    const curviflow::ChimeraDonor& c = donors[d];
    const std::size_t b = static_cast<std::size_t>(c.Block);
    if (b >= blocks.size() || c.Donor < 0 || std::size_t(c.Donor) >= blocks.size())
    {
      continue;
    }
    const curviflow::HaloBlock& blk = blocks[b];
    donorOf[b].resize(std::size_t(blk.Nodes[0]) * blk.Nodes[1] * blk.Nodes[2], -1);
    if (c.Node >= 0 && std::size_t(c.Node) < donorOf[b].size())
    {
      donorOf[b][std::size_t(c.Node)] = int(d);
    }
  }
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    if (donorOf[b].empty())
    {
      continue;
    }
    const curviflow::HaloBlock& blk = blocks[b];
    auto nodeIndex = [&](const int n[3])
    { return (std::size_t(n[2]) * blk.Nodes[1] + n[1]) * blk.Nodes[0] + n[0]; };
    for (int k = 0; k < blk.Texels[2]; ++k)
      for (int j = 0; j < blk.Texels[1]; ++j)
        for (int i = 0; i < blk.Texels[0]; ++i)
        {
          const int t[3] = { i, j, k };
          double xi[3], w[3];
          int base[3], nearest[3];
          for (int a = 0; a < 3; ++a)
          {
            xi[a] = blk.Texels[a] > 1 ? t[a] * double(blk.Nodes[a] - 1) / (blk.Texels[a] - 1) : 0.0;
            base[a] = std::min(int(std::floor(xi[a])), std::max(blk.Nodes[a] - 2, 0));
            w[a] = blk.Nodes[a] > 1 ? xi[a] - base[a] : 0.0;
            nearest[a] = int(std::lround(xi[a]));
          }
          const int own = donorOf[b][nodeIndex(nearest)];
          if (own < 0)
          {
            continue;
          }
          curviflow::FringeTexel f;
          f.Block = int(b);
          f.Texel = { { i, j, k } };
          f.Donor = donors[std::size_t(own)].Donor;
          f.DonorXi = donors[std::size_t(own)].Xi;
          std::array<double, 3> blend{ { 0.0, 0.0, 0.0 } };
          bool all = true;
          for (int c = 0; c < 8 && all; ++c)
          {
            const int n[3] = { std::min(base[0] + (c & 1), blk.Nodes[0] - 1),
              std::min(base[1] + ((c >> 1) & 1), blk.Nodes[1] - 1),
              std::min(base[2] + (c >> 2), blk.Nodes[2] - 1) };
            const int d = donorOf[b][nodeIndex(n)];
            all = d >= 0 && donors[std::size_t(d)].Donor == f.Donor;
            const double weight = ((c & 1) ? w[0] : 1.0 - w[0]) *
              (((c >> 1) & 1) ? w[1] : 1.0 - w[1]) * ((c >> 2) ? w[2] : 1.0 - w[2]);
            for (int a = 0; all && a < 3; ++a)
            {
              blend[a] += weight * donors[std::size_t(d)].Xi[a];
            }
          }
          f.DonorXi = all ? blend : f.DonorXi;
          fringe.push_back(f);
        }
  }
  return fringe;
}

/// Pointers to the blocks' buffers.
std::vector<float*> Pointers(std::vector<std::vector<float>>& v)
{
  std::vector<float*> p;
  for (auto& x : v)
  {
    p.push_back(x.data());
  }
  return p;
}
} // namespace

bool vtkTextureAdvection::PrepareBlocks(
  vtkInformationVector** inputVector, vtkMultiBlockDataSet* output, BlockRun& run)
{
  using namespace curviflow;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  const std::vector<vtkDataObject*> leaves = LeavesOf(input);
  const std::vector<vtkDataObject*> textures = LeavesOf(vtkDataObject::GetData(inputVector[1], 0));
  const std::vector<vtkDataObject*> grids = LeavesOf(vtkDataObject::GetData(inputVector[2], 0));
  vtkPolyData* seeds = vtkPolyData::GetData(inputVector[3], 0);
  vtkImageData* oneTexture = vtkImageData::GetData(inputVector[1], 0);
  vtkStructuredGrid* oneGrid = vtkStructuredGrid::GetData(inputVector[2], 0);
  output->CopyStructure(vtkMultiBlockDataSet::SafeDownCast(input));
  if (leaves.empty())
  {
    vtkErrorMacro("The input multi-block holds no C-Space texture: nothing to advect.");
    return false;
  }
  if (!this->PrepareFlowScales(vtkDataObject::GetData(inputVector[2], 0)))
  {
    return false;
  }
  run.Interfaces = ReadInterfaces(input->GetFieldData());
  run.Donors = ReadChimeraDonors(input->GetFieldData());
  run.Joined = this->BlocksAsOneField && (!run.Interfaces.empty() || !run.Donors.empty());
  this->PassesThroughInterfaces = run.Joined;
  double dt = 0.0;
  for (std::size_t b = 0; b < leaves.size(); ++b)
  {
    auto* image = vtkImageData::SafeDownCast(leaves[b]);
    if (!image)
    {
      vtkErrorMacro("Block " << b << " of the input is a "
                             << (leaves[b] ? leaves[b]->GetClassName() : "null block")
                             << ", not a C-Space image.");
      return false;
    }
    run.Inputs.push_back(image);
    run.Fields.emplace_back();
    std::string error;
    if (!this->CheckProperties(image->GetNumberOfPoints()) ||
      !AdvectionFieldFromImage(image, run.Fields.back(), error))
    {
      vtkErrorMacro(<< "Block " << b << ": " << error);
      return false;
    }
    const bool chosen = this->ChooseTimeStep(image, run.Fields.back());
    if (!chosen)
    {
      this->PassesThroughInterfaces = false;
      return false;
    }
    // All blocks advance by the same time: the step of the fastest block.
    dt = b == 0 ? this->LastTimeStep : std::min(dt, this->LastTimeStep);
  }
  this->PassesThroughInterfaces = false;
  this->LastTimeStep = dt;
  this->ChooseAttenuation();
  this->PlanRun(inputVector);
  for (std::size_t b = 0; b < leaves.size(); ++b)
  {
    vtkNew<vtkImageData> out;
    out->CopyStructure(run.Inputs[b]);
    const BlockSources sources{ b < textures.size() ? vtkImageData::SafeDownCast(textures[b])
                                                    : oneTexture,
      b < grids.size() ? vtkStructuredGrid::SafeDownCast(grids[b]) : oneGrid, seeds };
    run.Values.emplace_back();
    if (!this->PrepareInitialTexture(
          run.Inputs[b], sources, run.Fields[b].Field.Dims, run.Values.back(), out))
    {
      vtkErrorMacro("Block " << b << ": no initial texture.");
      return false;
    }
    run.Outputs.push_back(out);
  }
  return true;
}

int vtkTextureAdvection::AdvectMultiBlock(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using namespace curviflow;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  auto* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("A multi-block input needs a multi-block output.");
    return 0;
  }
  BlockRun run;
  if (!this->PrepareBlocks(inputVector, output, run))
  {
    return 0;
  }
  this->LastBackend = "CPU";
  this->LastHaloWidth = 0;
  this->LastHaloTexels = 0;
  std::vector<std::vector<float>> results(run.Values.size()), working(run.Values.size());
  if (run.Joined)
  {
    std::vector<AdvectionField> fields;
    std::vector<HaloBlock> blocks;
    for (std::size_t b = 0; b < run.Fields.size(); ++b)
    {
      fields.push_back(run.Fields[b].Field);
      blocks.push_back(HaloBlockOf(run.Inputs[b], run.Fields[b].Field));
    }
    results = run.Values;
    const std::vector<FringeTexel> fringe = FringeTexels(run.Donors, blocks);
    const bool joined = this->Mode == PROPERTY
      ? this->AdvectBlocks(fields, blocks, run.Interfaces, fringe, results, working)
      : this->AdvectBlockCoordinates(fields, blocks, run.Interfaces, fringe, results);
    if (!joined)
    {
      return 0;
    }
  }
  else
  {
    for (std::size_t b = 0; b < run.Values.size(); ++b)
    {
      if (this->Mode != PROPERTY)
      {
        this->AdvectCoordinates(run.Fields[b].Field, run.Values[b], results[b]);
      }
      else if (!this->AdvectProperty(
                 run.Fields[b].Field, run.Values[b], results[b], b, &working[b]))
      {
        return 0;
      }
    }
  }
  this->KeepState(inputVector, std::move(working));
  vtkSmartPointer<vtkDataObjectTreeIterator> in;
  in.TakeReference(vtkMultiBlockDataSet::SafeDownCast(input)->NewTreeIterator());
  in->VisitOnlyLeavesOn();
  std::size_t b = 0;
  for (in->InitTraversal(); !in->IsDoneWithTraversal(); in->GoToNextItem(), ++b)
  {
    this->StoreResult(run.Inputs[b], run.Outputs[b], results[b]);
    vtkNew<vtkDoubleArray> dt;
    dt->SetName("TimeStep");
    dt->InsertNextValue(this->LastTimeStep);
    run.Outputs[b]->GetFieldData()->AddArray(dt);
    output->SetDataSet(in, run.Outputs[b]);
  }
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(input->GetFieldData());
  std::vector<const AdvectionField*> own;
  for (const auto& field : run.Fields)
  {
    own.push_back(&field.Field);
  }
  this->MeasureSubSteps(own, fd);
  vtkNew<vtkIntArray> width;
  width->SetName(names::HaloWidth);
  width->InsertNextValue(this->LastHaloWidth);
  fd->AddArray(width);
  output->SetFieldData(fd);
  return 1;
}

bool vtkTextureAdvection::AdvectBlocks(const std::vector<curviflow::AdvectionField>& own,
  const std::vector<curviflow::HaloBlock>& blocks,
  const std::vector<curviflow::BlockInterface>& interfaces,
  const std::vector<curviflow::FringeTexel>& fringe, std::vector<std::vector<float>>& values,
  std::vector<std::vector<float>>& working)
{
  using namespace curviflow;
  const bool levelSet = this->Scheme == LEVEL_SET;
  if (levelSet && !this->CheckLevelSet())
  {
    return false;
  }
  const BlockHalo halo(own, blocks, interfaces, fringe, this->LastTimeStep, MaximumHaloWidth);
  this->LastHaloWidth = halo.Plan.Width;
  this->LastHaloTexels = halo.Plan.NumberOfGathers();
  const HaloPlan& plan = halo.Plan;
  const std::vector<AdvectionField>& fields = halo.Fields;

  // The values on the extended layouts: holes (and uncovered ghosts) hold the inflow value.
  const float inflow = static_cast<float>(this->InflowValue);
  const std::size_t nb = own.size();
  std::vector<std::vector<float>> cur(nb), injection;
  for (std::size_t b = 0; b < nb; ++b)
  {
    cur[b].resize(static_cast<std::size_t>(fields[b].NumberOfTexels()));
    ToExtended(plan.Layouts[b], values[b].data(), 1, inflow, cur[b].data());
    for (std::size_t t = 0; t < cur[b].size(); ++t)
    {
      cur[b][t] = fields[b].Valid[t] ? cur[b][t] : inflow;
    }
  }
  ExchangeHalo(plan, Pointers(cur));
  if (this->ContinuousInjection)
  {
    injection = cur;
  }
  if (levelSet)
  {
    this->BlocksToLevelSet(plan, fields, cur, injection);
  }
  for (std::size_t b = 0; b < nb; ++b)
  {
    this->Quantise(cur[b]);
    if (const std::vector<float>* kept = this->ContinuedValues(b))
    {
      cur[b] = *kept; // (ghosts included; the injection is the initial texture's)
    }
  }
  if (!this->StepBlocks(plan, fields, cur, injection))
  {
    return false;
  }
  if (this->ContinuesOnCPU())
  {
    working = cur;
  }
  const LevelSetDye dye(this->StepOptions());
  for (std::size_t b = 0; b < nb; ++b)
  {
    if (levelSet)
    {
      std::transform(
        cur[b].begin(), cur[b].end(), cur[b].begin(), [&](float phi) { return dye.ToDye(phi); });
    }
    values[b].resize(static_cast<std::size_t>(own[b].NumberOfTexels()));
    FromExtended(plan.Layouts[b], cur[b].data(), 1, values[b].data());
  }
  return true;
}

void vtkTextureAdvection::BlocksToLevelSet(const curviflow::HaloPlan& plan,
  const std::vector<curviflow::AdvectionField>& fields, std::vector<std::vector<float>>& values,
  std::vector<std::vector<float>>& injection)
{
  using namespace curviflow;
  const LevelSetDye dye(this->StepOptions());
  // The dye as a distance to its boundary: converted, then renormalised (ghosts refreshed
  // after every pass) until the slope reaches the band's edge.
  const int passes = static_cast<int>(std::ceil(dye.Band));
  for (std::vector<std::vector<float>>* set : { &values, &injection })
  {
    if (set->empty())
    {
      continue;
    }
    std::vector<std::vector<float>> scratch(*set);
    for (auto& v : *set)
    {
      std::transform(v.begin(), v.end(), v.begin(), [&](float x) { return dye.ToLevelSet(x); });
    }
    for (int p = 0; p < passes; ++p)
    {
      ForEachBlock(fields,
        [&](std::size_t b, vtkIdType begin, vtkIdType end)
        { RenormaliseLevelSet(fields[b], dye, (*set)[b].data(), scratch[b].data(), begin, end); });
      set->swap(scratch);
      ExchangeHalo(plan, Pointers(*set));
    }
  }
}

bool vtkTextureAdvection::StepBlocks(const curviflow::HaloPlan& plan,
  const std::vector<curviflow::AdvectionField>& fields, std::vector<std::vector<float>>& values,
  const std::vector<std::vector<float>>& injection)
{
  using namespace curviflow;
  const std::size_t nb = fields.size();
  std::vector<std::vector<float>> next(values), hat, tilde, noise;
  AdvectionStepOptions o = this->StepOptions();
  const bool maccormack = o.Scheme == AdvectionScheme::MacCormack;
  if (maccormack)
  {
    hat = values;
    tilde = values;
  }
  if (o.BlendWeight > 0.0f)
  {
    noise = values;
  }
  // Each block's options with its departure points, and its predictors' (MacCormack).
  std::int64_t texels = 0;
  for (const AdvectionField& f : fields)
  {
    texels += f.NumberOfTexels();
  }
  std::vector<AdvectionStepOptions> blockOptions(nb, o), forward(nb), reverse(nb);
  for (std::size_t b = 0; b < nb; ++b)
  {
    this->AttachDepartures(fields[b], blockOptions[b], b, texels);
    forward[b] = TransportOnly(blockOptions[b], false);
    reverse[b] = TransportOnly(blockOptions[b], true);
  }
  for (int step = this->RunFirstStep; step < this->RunEndStep; ++step)
  {
    for (std::size_t b = 0; b < noise.size(); ++b)
    {
      // Each block its own noise (the block index in the seed).
      this->StepNoise(step + int(b) * BlockNoiseSeedStride, noise[b].data(),
        static_cast<vtkIdType>(noise[b].size()));
    }
    const bool inject = o.InjectsAt(step) && !injection.empty();
    auto stepOptions = [&](std::size_t b)
    {
      AdvectionStepOptions ob = blockOptions[b];
      ob.Injection = inject ? injection[b].data() : nullptr;
      ob.Blend = noise.empty() ? nullptr : noise[b].data();
      return ob;
    };
    if (maccormack)
    {
      ForEachBlock(fields,
        [&](std::size_t b, vtkIdType i, vtkIdType e)
        { AdvectScalarStep(fields[b], values[b].data(), hat[b].data(), forward[b], i, e); });
      ExchangeHalo(plan, Pointers(hat));
      ForEachBlock(fields,
        [&](std::size_t b, vtkIdType i, vtkIdType e)
        { AdvectScalarStep(fields[b], hat[b].data(), tilde[b].data(), reverse[b], i, e); });
      ExchangeHalo(plan, Pointers(tilde));
      ForEachBlock(fields,
        [&](std::size_t b, vtkIdType i, vtkIdType e)
        {
          MacCormackCorrectionStep(fields[b], values[b].data(), hat[b].data(), tilde[b].data(),
            next[b].data(), stepOptions(b), i, e);
        });
    }
    else
    {
      ForEachBlock(fields,
        [&](std::size_t b, vtkIdType i, vtkIdType e)
        { AdvectScalarStep(fields[b], values[b].data(), next[b].data(), stepOptions(b), i, e); });
    }
    ExchangeHalo(plan, Pointers(next));
    values.swap(next);
    if (o.RenormalisesAfter(step))
    {
      const LevelSetDye dye(o);
      ForEachBlock(fields,
        [&](std::size_t b, vtkIdType i, vtkIdType e)
        { RenormaliseLevelSet(fields[b], dye, values[b].data(), next[b].data(), i, e, true); });
      values.swap(next);
      ExchangeHalo(plan, Pointers(values));
    }
    for (std::size_t b = 0; b < nb; ++b)
    {
      this->Quantise(values[b]);
    }
    this->UpdateProgress(this->RunProgress(step));
    if (this->GetAbortExecute())
    {
      vtkErrorMacro("Aborted.");
      return false;
    }
  }
  return true;
}

bool vtkTextureAdvection::AdvectBlockCoordinates(const std::vector<curviflow::AdvectionField>& own,
  const std::vector<curviflow::HaloBlock>& blocks,
  const std::vector<curviflow::BlockInterface>& interfaces,
  const std::vector<curviflow::FringeTexel>& fringe, std::vector<std::vector<float>>& values)
{
  using namespace curviflow;
  this->WarnIgnoredByCoordinates();
  if (!fringe.empty())
  {
    vtkWarningMacro("Chimera fringe points take their donors' values in PROPERTY mode only; in "
                    "COORDINATES mode they keep their own.");
  }
  const BlockHalo halo(own, blocks, interfaces, fringe, this->LastTimeStep, MaximumHaloWidth);
  this->LastHaloWidth = halo.Plan.Width;
  this->LastHaloTexels = halo.Plan.NumberOfGathers();
  const HaloPlan& plan = halo.Plan;
  const std::vector<AdvectionField>& fields = halo.Fields;
  const NoiseSchedule schedule = this->LagrangianNoiseSchedule();
  const bool noise = this->NoiseResetInterval > 0;
  const std::size_t nb = own.size();

  // One coordinate set (two for the Lagrangian noise) per block, on the extended layouts.
  std::vector<std::vector<std::vector<float>>> sets(noise ? 2 : 1);
  for (auto& set : sets)
  {
    set.resize(nb);
    for (std::size_t b = 0; b < nb; ++b)
    {
      set[b].resize(static_cast<std::size_t>(3 * fields[b].NumberOfTexels()));
      ResetBlockCoordinates(plan.Layouts[b], set[b].data(), 0, fields[b].NumberOfTexels());
    }
  }
  if (!this->StepBlockCoordinates(plan, blocks, fields, sets))
  {
    return false;
  }

  const std::vector<std::vector<float>> initial(values);
  std::vector<std::int64_t> offsets(nb, 0);
  for (std::size_t b = 1; b < nb; ++b)
  {
    offsets[b] = offsets[b - 1] + own[b - 1].NumberOfTexels();
  }
  const float inflow = static_cast<float>(this->InflowValue);
  for (std::size_t b = 0; b < nb; ++b)
  {
    const HaloLayout& layout = plan.Layouts[b];
    values[b].resize(static_cast<std::size_t>(own[b].NumberOfTexels()));
    if (noise)
    {
      BlendBlockLagrangianNoise(plan, blocks, offsets, int(b), schedule, this->NumberOfSteps,
        sets[0][b].data(), sets[1][b].data(), values[b].data());
      continue;
    }
    vtkSMPTools::For(0, own[b].NumberOfTexels(),
      [&](vtkIdType begin, vtkIdType end)
      {
        const int* t = own[b].Dims;
        for (vtkIdType n = begin; n < end; ++n)
        {
          const int i = int(n % t[0]), j = int((n / t[0]) % t[1]);
          const int k = int(n / (vtkIdType(t[0]) * t[1]));
          const float* c = sets[0][b].data() + 3 * layout.Index(i, j, k);
          int origin = int(b);
          glm::dvec3 p(c[0], c[1], c[2]);
          bool ok = c[0] >= LostCoordinateBelow &&
            ResolveBlockCoordinate(plan, blocks, origin, p) && CanonicalPosition(own[origin], p);
          const double v = ok ? SampleScalar(own[origin], initial[origin].data(), p, ok) : 0.0;
          values[b][n] = ok ? static_cast<float>(v) : inflow;
        }
      });
  }
  return true;
}

bool vtkTextureAdvection::StepBlockCoordinates(const curviflow::HaloPlan& plan,
  const std::vector<curviflow::HaloBlock>& blocks,
  const std::vector<curviflow::AdvectionField>& fields,
  std::vector<std::vector<std::vector<float>>>& sets)
{
  using namespace curviflow;
  const curviflow::Integrator method = static_cast<curviflow::Integrator>(this->Integrator);
  const NoiseSchedule schedule = this->LagrangianNoiseSchedule();
  const bool noise = sets.size() > 1;
  std::vector<std::vector<float>> scratch(fields.size());
  for (std::size_t b = 0; b < fields.size(); ++b)
  {
    scratch[b].resize(sets[0][b].size());
  }
  for (int step = 0; step < this->NumberOfSteps; ++step)
  {
    for (std::size_t s = 0; s < sets.size(); ++s)
    {
      if (noise && schedule.ResetsBefore(int(s), step))
      {
        for (std::size_t b = 0; b < fields.size(); ++b)
        {
          ResetBlockCoordinates(plan.Layouts[b], sets[s][b].data(), 0, fields[b].NumberOfTexels());
        }
      }
      ForEachBlock(fields,
        [&](std::size_t b, vtkIdType i, vtkIdType e)
        {
          AdvectBlockCoordinateStep(fields[b], sets[s][b].data(), scratch[b].data(),
            this->LastTimeStep, method, i, e, this->SubStepRuleInUse());
        });
      sets[s].swap(scratch);
      ExchangeCoordinateHalo(plan, blocks, Pointers(sets[s]));
    }
    this->UpdateProgress(double(step + 1) / std::max(this->NumberOfSteps, 1));
    if (this->GetAbortExecute())
    {
      vtkErrorMacro("Aborted.");
      return false;
    }
  }
  return true;
}
