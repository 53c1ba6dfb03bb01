// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurviFlowGatherPieces.h"

#include "CurviFlowFieldContract.h"

#include "vtkAlgorithmOutput.h"
#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDataSetAttributes.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkMultiProcessStream.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkCurviFlowGatherPieces);
vtkCxxSetObjectMacro(vtkCurviFlowGatherPieces, Controller, vtkMultiProcessController);

namespace
{
using Pieces = std::vector<vtkSmartPointer<vtkDataObject>>;

/// Node (or, with @p cells, cell) count of an extent.
vtkIdType CountOf(const int e[6], bool cells)
{
  vtkIdType n = 1;
  for (int a = 0; a < 3; ++a)
  {
    const int span = e[2 * a + 1] - e[2 * a];
    n *= cells ? std::max(span, 1) : span + 1;
  }
  return n;
}

/// The index of (i, j, k) in extent @p e (cells: a flat axis has one cell).
vtkIdType IndexIn(const int e[6], int i, int j, int k, bool cells)
{
  const int c = cells ? 0 : 1;
  const vtkIdType ni = std::max(e[1] - e[0] + c, 1), nj = std::max(e[3] - e[2] + c, 1);
  return (vtkIdType(k - e[4]) * nj + (j - e[2])) * ni + (i - e[0]);
}

/// Copies @p from's tuples into @p to at the place of @p part's extent in @p whole: i-rows
/// by memcpy where both arrays are contiguous of one type, else tuple by tuple.
void CopyRows(
  vtkAbstractArray* from, vtkAbstractArray* to, const int part[6], const int whole[6], bool cells)
{
  const int c = cells ? 1 : 0;
  auto last = [&](int a) { return std::max(part[2 * a + 1] - c, part[2 * a]); };
  const vtkIdType row = last(0) - part[0] + 1;
  auto* src = vtkDataArray::FastDownCast(from);
  auto* dst = vtkDataArray::FastDownCast(to);
  const bool raw = src && dst && src->GetDataType() == dst->GetDataType() &&
    src->GetNumberOfComponents() == dst->GetNumberOfComponents() &&
    src->HasStandardMemoryLayout() && dst->HasStandardMemoryLayout();
  const std::size_t tuple =
    raw ? std::size_t(src->GetDataTypeSize()) * std::size_t(src->GetNumberOfComponents()) : 0;
  for (int k = part[4]; k <= last(2); ++k)
    for (int j = part[2]; j <= last(1); ++j)
    {
      const vtkIdType from0 = IndexIn(part, part[0], j, k, cells);
      const vtkIdType to0 = IndexIn(whole, part[0], j, k, cells);
      if (raw)
        std::memcpy(dst->GetVoidPointer(to0 * dst->GetNumberOfComponents()),
          src->GetVoidPointer(from0 * src->GetNumberOfComponents()), tuple * std::size_t(row));
      else
        for (vtkIdType i = 0; i < row; ++i)
          to->SetTuple(to0 + i, from0 + i, from);
    }
}

/// Every array of @p from (ghost markers aside) into @p to's array of its name.
void CopyArrays(vtkDataSetAttributes* from, vtkDataSetAttributes* to, const int part[6],
  const int whole[6], bool cells)
{
  for (int a = 0; a < to->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* target = to->GetAbstractArray(a);
    vtkAbstractArray* source =
      target->GetName() ? from->GetAbstractArray(target->GetName()) : nullptr;
    if (source)
      CopyRows(source, target, part, whole, cells);
  }
}

/// Whether @p a and @p b carry the same arrays (names and components; ghost markers aside).
bool SameArrays(vtkDataSetAttributes* a, vtkDataSetAttributes* b)
{
  auto names = [](vtkDataSetAttributes* d)
  {
    std::vector<std::string> n;
    for (int i = 0; i < d->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* array = d->GetAbstractArray(i);
      const char* name = array->GetName() ? array->GetName() : "";
      if (std::string(name) != vtkDataSetAttributes::GhostArrayName())
        n.push_back(std::string(name) + "/" + std::to_string(array->GetNumberOfComponents()));
    }
    std::sort(n.begin(), n.end());
    return n;
  };
  return names(a) == names(b);
}

/// One array a piece sends: where it lives (points, point data, cell data), its name, type,
/// components and attribute role (vtkDataSetAttributes::AttributeTypes, -1: none).
struct ArraySlot
{
  int Where = 0; ///< 0 points, 1 point data, 2 cell data
  std::string Name;
  int Type = 0, Components = 0, Attribute = -1;
  bool operator==(const ArraySlot& o) const
  {
    return this->Where == o.Where && this->Name == o.Name && this->Type == o.Type &&
      this->Components == o.Components && this->Attribute == o.Attribute;
  }
};

/// @p g's arrays in the order they are sent (points first; ghost markers aside); empty for an
/// empty piece; false where an array is no vtkDataArray (such pieces go as data objects).
bool SlotsOf(vtkStructuredGrid* g, std::vector<ArraySlot>& slots)
{
  slots.clear();
  if (!g || g->GetNumberOfPoints() == 0)
    return true;
  vtkDataArray* p = g->GetPoints()->GetData();
  slots.push_back({ 0, "", p->GetDataType(), p->GetNumberOfComponents(), -1 });
  for (int where : { 1, 2 })
  {
    vtkDataSetAttributes* d = where == 1 ? static_cast<vtkDataSetAttributes*>(g->GetPointData())
                                         : static_cast<vtkDataSetAttributes*>(g->GetCellData());
    for (int i = 0; i < d->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* a = d->GetAbstractArray(i);
      const std::string name = a->GetName() ? a->GetName() : "";
      if (name == vtkDataSetAttributes::GhostArrayName())
        continue;
      if (!vtkDataArray::SafeDownCast(a) || name.empty())
        return false;
      slots.push_back(
        { where, name, a->GetDataType(), a->GetNumberOfComponents(), d->IsArrayAnAttribute(i) });
    }
  }
  return true;
}

/// The array of @p g that @p slot names.
vtkDataArray* ArrayOf(vtkStructuredGrid* g, const ArraySlot& slot)
{
  return slot.Where == 0 ? g->GetPoints()->GetData()
    : slot.Where == 1    ? g->GetPointData()->GetArray(slot.Name.c_str())
                         : g->GetCellData()->GetArray(slot.Name.c_str());
}

/// The slots of rank @p from on every rank (@p slots is @p from's own there).
void BroadcastSlots(vtkMultiProcessController* c, int from, std::vector<ArraySlot>& slots)
{
  vtkMultiProcessStream stream;
  if (c->GetLocalProcessId() == from)
  {
    stream << static_cast<int>(slots.size());
    for (const ArraySlot& a : slots)
      stream << a.Where << a.Name << a.Type << a.Components << a.Attribute;
  }
  c->Broadcast(stream, from);
  int count = 0;
  stream >> count;
  slots.assign(static_cast<std::size_t>(count), ArraySlot());
  for (ArraySlot& a : slots)
    stream >> a.Where >> a.Name >> a.Type >> a.Components >> a.Attribute;
}

/**
 * Every rank's @p piece of one block as pieces on the root (@p all; nullptr for an empty one,
 * @p extents: 6 per rank there): array by array (GatherV) where every non-empty piece has the
 * same arrays, else as data objects (VTK's marshalling; the root then names the difference).
 */
void GatherPiece(vtkMultiProcessController* c, int root, vtkStructuredGrid* piece,
  const std::vector<int>& extents, Pieces& all)
{
  const int n = c->GetNumberOfProcesses(), me = c->GetLocalProcessId();
  std::vector<ArraySlot> mine, shared;
  const int plain = SlotsOf(piece, mine) ? 1 : 0;
  int first = mine.empty() ? n : me, lowest = n, allPlain = 0;
  c->AllReduce(&first, &lowest, 1, vtkCommunicator::MIN_OP);
  c->AllReduce(&plain, &allPlain, 1, vtkCommunicator::MIN_OP);
  all.assign(me == root ? static_cast<std::size_t>(n) : 0, nullptr);
  if (lowest == n)
    return; // (every piece empty)
  shared = mine;
  if (allPlain)
    BroadcastSlots(c, lowest, shared);
  int differs = !allPlain || (!mine.empty() && !(mine == shared)) ? 1 : 0, any = 0;
  c->AllReduce(&differs, &any, 1, vtkCommunicator::MAX_OP);
  if (any)
  {
    c->Gather(piece, all, root);
    return;
  }
  if (me == root)
    for (int r = 0; r < n; ++r)
      if (CountOf(&extents[6 * r], false) > 0 && extents[6 * r + 1] >= extents[6 * r])
      {
        auto g = vtkSmartPointer<vtkStructuredGrid>::New();
        g->SetExtent(const_cast<int*>(&extents[6 * r]));
        all[r] = g;
      }
  for (const ArraySlot& slot : shared)
  {
    vtkSmartPointer<vtkDataArray> send, received;
    send.TakeReference(vtkDataArray::CreateDataArray(slot.Type));
    send->SetNumberOfComponents(slot.Components);
    if (!mine.empty())
      send = ArrayOf(piece, slot);
    received.TakeReference(vtkDataArray::CreateDataArray(slot.Type));
    received->SetNumberOfComponents(slot.Components);
    c->GatherV(send, received, root);
    if (me != root)
      continue;
    vtkIdType offset = 0;
    for (int r = 0; r < n; ++r)
    {
      auto* g = vtkStructuredGrid::SafeDownCast(all[r]);
      if (!g)
        continue;
      const vtkIdType tuples = CountOf(&extents[6 * r], slot.Where == 2);
      vtkSmartPointer<vtkDataArray> part;
      part.TakeReference(vtkDataArray::CreateDataArray(slot.Type));
      part->SetNumberOfComponents(slot.Components);
      part->SetNumberOfTuples(tuples);
      part->SetName(slot.Where == 0 ? nullptr : slot.Name.c_str());
      part->InsertTuples(0, tuples, offset, received);
      offset += tuples;
      if (slot.Where == 0)
      {
        vtkNew<vtkPoints> points;
        points->SetData(part);
        g->SetPoints(points);
        continue;
      }
      vtkDataSetAttributes* d = slot.Where == 1
        ? static_cast<vtkDataSetAttributes*>(g->GetPointData())
        : static_cast<vtkDataSetAttributes*>(g->GetCellData());
      d->AddArray(part);
      if (slot.Attribute >= 0)
        d->SetActiveAttribute(slot.Name.c_str(), slot.Attribute);
    }
  }
  // The field data (the reader's properties) of the first piece.
  vtkNew<vtkStructuredGrid> carrier;
  if (me == lowest)
    carrier->GetFieldData()->ShallowCopy(piece->GetFieldData());
  if (lowest != root && me == lowest)
    c->Send(carrier, root, 6028);
  else if (lowest != root && me == root)
    c->Receive(carrier, lowest, 6028);
  if (me == root)
    vtkStructuredGrid::SafeDownCast(all[lowest])
      ->GetFieldData()
      ->ShallowCopy(carrier->GetFieldData());
}

/**
 * The whole block from its pieces (@p extents: 6 per piece) into @p out; false with @p error
 * when the pieces do not tile their union or carry different arrays.
 */
bool MergeBlock(
  const Pieces& pieces, const std::vector<int>& extents, vtkStructuredGrid* out, std::string& error)
{
  std::vector<std::size_t> filled;
  int whole[6] = { VTK_INT_MAX, VTK_INT_MIN, VTK_INT_MAX, VTK_INT_MIN, VTK_INT_MAX, VTK_INT_MIN };
  for (std::size_t r = 0; r < pieces.size(); ++r)
  {
    auto* g = vtkStructuredGrid::SafeDownCast(pieces[r]);
    if (!pieces[r] || pieces[r]->GetNumberOfElements(vtkDataObject::POINT) == 0)
      continue;
    const int* e = &extents[6 * r];
    if (!g || g->GetNumberOfPoints() != CountOf(e, false))
    {
      error = g ? "a piece's points do not fill its extent" : "a piece is no vtkStructuredGrid";
      return false;
    }
    filled.push_back(r);
    for (int a = 0; a < 3; ++a)
    {
      whole[2 * a] = std::min(whole[2 * a], e[2 * a]);
      whole[2 * a + 1] = std::max(whole[2 * a + 1], e[2 * a + 1]);
    }
  }
  out->Initialize();
  if (filled.empty())
    return true;
  auto* first = vtkStructuredGrid::SafeDownCast(pieces[filled[0]]);
  const vtkIdType nodes = CountOf(whole, false);
  std::vector<char> covered(static_cast<std::size_t>(nodes), 0);
  for (std::size_t r : filled)
  {
    const int* e = &extents[6 * r];
    for (int k = e[4]; k <= e[5]; ++k)
      for (int j = e[2]; j <= e[3]; ++j)
        for (int i = e[0]; i <= e[1]; ++i)
          covered[IndexIn(whole, i, j, k, false)] = 1;
    auto* g = vtkStructuredGrid::SafeDownCast(pieces[r]);
    if (!SameArrays(g->GetPointData(), first->GetPointData()) ||
      !SameArrays(g->GetCellData(), first->GetCellData()))
    {
      error = "the pieces carry different arrays";
      return false;
    }
  }
  const auto gap = std::count(covered.begin(), covered.end(), 0);
  if (gap > 0)
  {
    error = "the pieces leave " + std::to_string(gap) + " nodes of their extents' box uncovered";
    return false;
  }
  out->SetExtent(whole);
  vtkNew<vtkPoints> points;
  points->SetDataType(first->GetPoints()->GetDataType());
  points->SetNumberOfPoints(nodes);
  out->SetPoints(points);
  const vtkIdType cells = CountOf(whole, true);
  for (vtkDataSetAttributes* d : { static_cast<vtkDataSetAttributes*>(out->GetPointData()),
         static_cast<vtkDataSetAttributes*>(out->GetCellData()) })
    d->CopyFieldOff(vtkDataSetAttributes::GhostArrayName());
  out->GetPointData()->CopyAllocate(first->GetPointData(), nodes);
  out->GetCellData()->CopyAllocate(first->GetCellData(), cells);
  for (int a = 0; a < out->GetPointData()->GetNumberOfArrays(); ++a)
    out->GetPointData()->GetAbstractArray(a)->SetNumberOfTuples(nodes);
  for (int a = 0; a < out->GetCellData()->GetNumberOfArrays(); ++a)
    out->GetCellData()->GetAbstractArray(a)->SetNumberOfTuples(cells);
  for (std::size_t r : filled)
  {
    auto* g = vtkStructuredGrid::SafeDownCast(pieces[r]);
    const int* e = &extents[6 * r];
    CopyRows(g->GetPoints()->GetData(), points->GetData(), e, whole, false);
    CopyArrays(g->GetPointData(), out->GetPointData(), e, whole, false);
    CopyArrays(g->GetCellData(), out->GetCellData(), e, whole, true);
  }
  out->GetFieldData()->ShallowCopy(first->GetFieldData());
  return true;
}
}

vtkCurviFlowGatherPieces::vtkCurviFlowGatherPieces()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkCurviFlowGatherPieces::~vtkCurviFlowGatherPieces()
{
  this->SetController(nullptr);
}

bool vtkCurviFlowGatherPieces::IsHelperRank()
{
  const int n = this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
  return n > 1 && this->Controller->GetLocalProcessId() != std::min(this->RootRank, n - 1);
}

int vtkCurviFlowGatherPieces::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkCurviFlowGatherPieces::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  if (!input)
    return 0;
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  if (!output || !output->IsA(input->GetClassName()))
  {
    vtkSmartPointer<vtkDataObject> fresh;
    fresh.TakeReference(input->NewInstance());
    outputVector->GetInformationObject(0)->Set(vtkDataObject::DATA_OBJECT(), fresh);
  }
  return 1;
}

namespace
{
/// @p info asks for this rank's piece of @p c's ranks, without ghost layers.
void RequestRankPiece(vtkInformation* info, vtkMultiProcessController* c)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  info->Set(SDDP::UPDATE_PIECE_NUMBER(), c->GetLocalProcessId());
  info->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), c->GetNumberOfProcesses());
  info->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}
}

int vtkCurviFlowGatherPieces::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkMultiProcessController* c = this->Controller;
  if (!this->ServeTimes || !c || c->GetNumberOfProcesses() <= 1)
    return 1;
  RequestRankPiece(inputVector[0]->GetInformationObject(0), c);
  return 1;
}

int vtkCurviFlowGatherPieces::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (this->ServeTimes && this->Controller && this->Controller->GetNumberOfProcesses() > 1 &&
    !this->IsHelperRank())
  {
    // (The ranks in ServeRoot read their pieces at this time, say whether they could, then
    // gather with the root.)
    double message[2] = { 1.0,
      outInfo->Has(SDDP::UPDATE_TIME_STEP()) ? outInfo->Get(SDDP::UPDATE_TIME_STEP()) : 0.0 };
    const int n = this->Controller->GetNumberOfProcesses();
    this->Controller->Broadcast(message, 2, std::min(this->RootRank, n - 1));
    const int none = -1;
    int failed = -1;
    this->Controller->AllReduce(&none, &failed, 1, vtkCommunicator::MAX_OP);
    if (failed >= 0)
    {
      std::ostringstream why;
      why << "rank " << failed << " could not read its piece at the time " << message[1];
      this->LastError = why.str();
      vtkErrorMacro(<< "Cannot gather the pieces: " << this->LastError << ".");
      return 0;
    }
  }
  const int ok = this->GatherInto(input, output);
  if (ok && input && input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
  return ok;
}

bool vtkCurviFlowGatherPieces::ServeRoot()
{
  if (!this->IsHelperRank())
    return true;
  vtkMultiProcessController* c = this->Controller;
  vtkAlgorithmOutput* port =
    this->GetNumberOfInputConnections(0) > 0 ? this->GetInputConnection(0, 0) : nullptr;
  const int root = std::min(this->RootRank, c->GetNumberOfProcesses() - 1);
  bool ok = true;
  for (;;)
  {
    double message[2] = { 0.0, 0.0 };
    c->Broadcast(message, 2, root);
    if (message[0] == 0.0)
      return ok;
    // This rank's piece at the root's time (whatever happens, it takes part in the gather).
    vtkAlgorithm* producer = port ? port->GetProducer() : nullptr;
    bool read = producer && producer->GetExecutive()->UpdateInformation();
    using SDDP = vtkStreamingDemandDrivenPipeline;
    if (read)
    {
      vtkInformation* info = producer->GetOutputInformation(port->GetIndex());
      info->Set(SDDP::UPDATE_TIME_STEP(), message[1]);
      RequestRankPiece(info, c);
      read = producer->GetExecutive()->Update(port->GetIndex()) != 0;
    }
    vtkDataObject* piece = read ? producer->GetOutputDataObject(port->GetIndex()) : nullptr;
    if (!read)
      vtkErrorMacro(<< "This rank's piece could not be read at the time " << message[1] << ".");
    ok = ok && read;
    // (A rank that could not read fails the root's request: nobody gathers.)
    const int mine = read ? -1 : c->GetLocalProcessId();
    int failed = -1;
    c->AllReduce(&mine, &failed, 1, vtkCommunicator::MAX_OP);
    if (failed >= 0)
      continue;
    vtkSmartPointer<vtkDataObject> scratch;
    scratch.TakeReference(piece ? piece->NewInstance() : vtkStructuredGrid::New());
    ok = this->GatherInto(piece, scratch) && ok;
  }
}

void vtkCurviFlowGatherPieces::EndServing()
{
  vtkMultiProcessController* c = this->Controller;
  if (!c || c->GetNumberOfProcesses() <= 1 || this->IsHelperRank())
    return;
  double message[2] = { 0.0, 0.0 };
  c->Broadcast(message, 2, std::min(this->RootRank, c->GetNumberOfProcesses() - 1));
}

int vtkCurviFlowGatherPieces::GatherInto(vtkDataObject* input, vtkDataObject* output)
{
  vtkMultiProcessController* c = this->Controller;
  const int n = c ? c->GetNumberOfProcesses() : 1;
  this->LastContributingRanks = 1;
  this->LastError.clear();
  if (n <= 1)
  {
    output->ShallowCopy(input);
    return 1;
  }
  const int root = std::min(this->RootRank, n - 1);
  const bool isRoot = c->GetLocalProcessId() == root;
  // Poly data (seeds): appended on the root.
  if (auto* polys = vtkPolyData::SafeDownCast(input))
  {
    Pieces all;
    c->Gather(polys, all, root);
    if (!isRoot)
      return 1;
    vtkNew<vtkAppendPolyData> append;
    for (auto& p : all)
      if (auto* pd = vtkPolyData::SafeDownCast(p))
        append->AddInputData(pd);
    append->Update();
    output->ShallowCopy(append->GetOutput());
    return 1;
  }
  // Blocks: the same slot on every rank (missing slots are empty pieces).
  std::vector<vtkDataObject*> slots = curviflow::LeavesOf(input, true);
  const int mine = static_cast<int>(slots.size());
  int most = mine;
  c->AllReduce(&mine, &most, 1, vtkCommunicator::MAX_OP);
  slots.resize(static_cast<std::size_t>(most), nullptr);
  std::vector<vtkSmartPointer<vtkStructuredGrid>> merged(slots.size());
  std::string error;
  std::vector<int> contributed(static_cast<std::size_t>(n), 0);
  for (std::size_t b = 0; b < slots.size(); ++b)
  {
    vtkNew<vtkStructuredGrid> empty;
    auto* piece = vtkStructuredGrid::SafeDownCast(slots[b]);
    if (slots[b] && !piece && error.empty())
      error = "block " + std::to_string(b) + " is a " + slots[b]->GetClassName() +
        " (only structured grids are gathered)";
    int extent[6] = { 0, -1, 0, -1, 0, -1 };
    if (piece && piece->GetNumberOfPoints() > 0)
      piece->GetExtent(extent);
    else
      piece = empty;
    std::vector<int> extents(static_cast<std::size_t>(6 * n));
    Pieces all;
    c->Gather(extent, extents.data(), 6, root);
    GatherPiece(c, root, piece, extents, all);
    this->UpdateProgress(double(b + 1) / double(slots.size()));
    if (!isRoot || !error.empty())
      continue;
    for (int r = 0; r < n; ++r)
      contributed[r] |= all[r] && all[r]->GetNumberOfElements(vtkDataObject::POINT) > 0;
    merged[b] = vtkSmartPointer<vtkStructuredGrid>::New();
    std::string why;
    if (!MergeBlock(all, extents, merged[b], why))
      error = "block " + std::to_string(b) + ": " + why;
  }
  // Errors of a rank's own input are reported where they are found; the root reports its.
  const bool failed = !error.empty();
  this->LastError = error;
  if (!isRoot)
  {
    if (failed)
      vtkErrorMacro(<< "Cannot gather the pieces: " << error);
    output->Initialize();
    return failed ? 0 : 1;
  }
  if (failed)
  {
    vtkErrorMacro(<< "Cannot gather the pieces to rank " << root << ": " << error);
    return 0;
  }
  this->LastContributingRanks =
    static_cast<int>(std::count(contributed.begin(), contributed.end(), 1));
  if (auto* grid = vtkStructuredGrid::SafeDownCast(output))
  {
    grid->ShallowCopy(merged[0]);
    return 1;
  }
  // A tree: the root's own structure where it holds every slot, else a flat multi-block.
  auto* tree = vtkDataObjectTree::SafeDownCast(output);
  vtkNew<vtkMultiBlockDataSet> flat;
  vtkDataObjectTree* target = tree;
  if (mine == most && vtkDataObjectTree::SafeDownCast(input))
    tree->CopyStructure(vtkDataObjectTree::SafeDownCast(input));
  else
  {
    flat->SetNumberOfBlocks(static_cast<unsigned int>(most));
    target = flat;
  }
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(target->NewTreeIterator());
  it->SkipEmptyNodesOff();
  it->VisitOnlyLeavesOn();
  std::size_t b = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal() && b < merged.size(); it->GoToNextItem())
  {
    vtkStructuredGrid* whole = merged[b++];
    target->SetDataSet(it, whole->GetNumberOfPoints() > 0 ? whole : nullptr);
  }
  if (target == flat.GetPointer())
    tree->ShallowCopy(flat);
  return 1;
}

void vtkCurviFlowGatherPieces::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "RootRank: " << this->RootRank << "\n";
  os << indent << "ServeTimes: " << this->ServeTimes << "\n";
  os << indent << "LastContributingRanks: " << this->LastContributingRanks << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
