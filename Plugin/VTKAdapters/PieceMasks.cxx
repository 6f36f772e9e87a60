// SPDX-License-Identifier: BSD-3-Clause
#include "PieceMasks.h"

#include "ArrayAdapters.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>

namespace gve
{
namespace vtkhelpers
{
namespace
{

/// Whether the input holds the extent asked of the volume port (nothing
/// asked counts as held).
bool holdsRequest(vtkImageData* input, vtkInformation* volumeInfo)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (!volumeInfo->Has(SDDP::UPDATE_EXTENT()))
  {
    return true;
  }
  int asked[6], held[6];
  volumeInfo->Get(SDDP::UPDATE_EXTENT(), asked);
  input->GetExtent(held);
  if (asked[0] > asked[1] || asked[2] > asked[3] || asked[4] > asked[5])
  {
    return true;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (asked[2 * a] < held[2 * a] || asked[2 * a + 1] > held[2 * a + 1])
    {
      return false;
    }
  }
  return true;
}

} // namespace

double componentValue(vtkDataArray* array, int component, vtkIdType tuple)
{
  const int nc = array->GetNumberOfComponents();
  if (component >= 0 && component < nc)
  {
    return array->GetComponent(tuple, component);
  }
  double v = 0.0;
  for (int c = 0; c < nc; ++c)
  {
    const double x = array->GetComponent(tuple, c);
    v += x * x;
  }
  return std::sqrt(v);
}

vtkSmartPointer<vtkDataArray> singleComponent(vtkDataArray* array, int component)
{
  // Bits are the one numeric type the core's ScalarView has no kind for.
  if (array->GetNumberOfComponents() == 1 && array->HasStandardMemoryLayout() &&
      array->GetDataType() != VTK_BIT)
  {
    return array;
  }
  const vtkIdType n = array->GetNumberOfTuples();
  auto copy = newArrayOrThrow<vtkDoubleArray>(array->GetName(), 1, n);
  for (vtkIdType t = 0; t < n; ++t)
  {
    copy->SetValue(t, componentValue(array, component, t));
  }
  return copy;
}

bool isIntegerType(int vtkType)
{
  return vtkType != VTK_FLOAT && vtkType != VTK_DOUBLE;
}

/// Voxels this piece counts: under MPI, pieces overlap by their ghost
/// layers and share their boundary planes, so each voxel is counted by the
/// one piece whose ghost-free extent holds it, the upper plane going to the
/// next piece unless it is the whole extent's.
std::array<int, 6> countedBox(
  const int dataExtent[6], const int wholeExtent[6], int piece, int pieces)
{
  vtkNew<vtkExtentTranslator> translator;
  translator->SetWholeExtent(const_cast<int*>(wholeExtent));
  translator->SetPiece(piece);
  translator->SetNumberOfPieces(pieces);
  translator->SetGhostLevel(0);
  translator->PieceToExtent();
  int own[6];
  translator->GetExtent(own);
  std::array<int, 6> box{};
  for (int a = 0; a < 3; ++a)
  {
    const int lo = own[2 * a], hi = own[2 * a + 1];
    const int end = hi == wholeExtent[2 * a + 1] ? hi + 1 : hi; // exclusive
    box[2 * a] =
      std::min(std::max(lo, dataExtent[2 * a]), dataExtent[2 * a + 1] + 1) - dataExtent[2 * a];
    box[2 * a + 1] =
      std::max(box[2 * a], std::min(end, dataExtent[2 * a + 1] + 1) - dataExtent[2 * a]);
  }
  return box;
}

std::vector<std::uint8_t> uncountedVoxels(
  const int dataExtent[6], const int wholeExtent[6], int piece, int pieces, vtkDataArray* ghosts)
{
  const int dims[3] = { dataExtent[1] - dataExtent[0] + 1, dataExtent[3] - dataExtent[2] + 1,
    dataExtent[5] - dataExtent[4] + 1 };
  const std::size_t n = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<std::uint8_t> uncounted;
  const bool isWhole = std::equal(dataExtent, dataExtent + 6, wholeExtent);
  if (pieces > 1 && !isWhole)
  {
    // Row by row: a voxel is counted when it is inside the box along all
    // three axes (a per-voxel test cost 40 ms for half the engine in
    // Debian's build).
    const std::array<int, 6> box = countedBox(dataExtent, wholeExtent, piece, pieces);
    std::vector<std::uint8_t> rowOfOwned(static_cast<std::size_t>(dims[0]), 1);
    std::fill(rowOfOwned.begin() + box[0], rowOfOwned.begin() + box[1], 0);
    uncounted.assign(n, 1);
    for (int k = box[4]; k < box[5]; ++k)
    {
      for (int j = box[2]; j < box[3]; ++j)
      {
        std::copy(rowOfOwned.begin(), rowOfOwned.end(),
          uncounted.begin() +
            static_cast<std::ptrdiff_t>((static_cast<std::size_t>(k) * dims[1] + j) * dims[0]));
      }
    }
  }
  else if (ghosts)
  {
    // A single piece that arrives with ghost points (e.g. from a
    // redistribution filter) leaves its duplicates to their owners.
    uncounted = ghostFlags(ghosts, vtkDataSetAttributes::DUPLICATEPOINT);
  }
  return uncounted;
}

std::vector<std::uint8_t> ghostFlags(vtkDataArray* ghosts, int flag)
{
  std::vector<std::uint8_t> flagged;
  if (!ghosts)
  {
    return flagged;
  }
  const vtkIdType n = ghosts->GetNumberOfTuples();
  flagged.assign(static_cast<std::size_t>(n), 0);
  std::uint8_t any = 0;
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(ghosts);
  if (bytes && bytes->GetNumberOfComponents() == 1)
  {
    // vtkGhostType as VTK writes it: read directly (GetComponent per voxel
    // is a virtual call, slow in Debian's -O0 VTK).
    const unsigned char* g = bytes->GetPointer(0);
    for (vtkIdType v = 0; v < n; ++v)
    {
      flagged[static_cast<std::size_t>(v)] = (g[v] & flag) != 0;
      any |= flagged[static_cast<std::size_t>(v)];
    }
  }
  else
  {
    for (vtkIdType v = 0; v < n; ++v)
    {
      flagged[static_cast<std::size_t>(v)] =
        (static_cast<int>(ghosts->GetComponent(v, 0)) & flag) != 0;
      any |= flagged[static_cast<std::size_t>(v)];
    }
  }
  if (!any)
  {
    flagged.clear(); // no mask: the core's unmasked rows
  }
  return flagged;
}

std::vector<std::uint8_t> hiddenVoxels(vtkDataArray* ghosts)
{
  return ghostFlags(ghosts, vtkDataSetAttributes::HIDDENPOINT);
}

const char* associationName(int association)
{
  switch (association)
  {
    case vtkDataObject::FIELD_ASSOCIATION_CELLS:
      return "a cell array";
    case vtkDataObject::FIELD_ASSOCIATION_NONE:
      return "a field array";
    case vtkDataObject::FIELD_ASSOCIATION_ROWS:
      return "a row array";
    default:
      return "not a point array";
  }
}

std::string pointArrayNames(vtkImageData* input)
{
  std::string names;
  vtkPointData* pd = input->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && array->GetName() && array != input->GetPointGhostArray())
    {
      names += (names.empty() ? "'" : ", '") + std::string(array->GetName()) + "'";
    }
  }
  return names.empty() ? "none" : names;
}

/// The update's RankLayout: this rank's answers, reduced over the ranks.
gve::RankLayout agreeOnLayout(gve::Communicator& ranks, vtkImageData* input, vtkInformation* inInfo,
  vtkInformation* volumeInfo, bool inputChangedHere)
{
  int extent[6], whole[6];
  input->GetExtent(extent);
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  const bool empty = input->GetNumberOfPoints() == 0;
  return gve::agreeOnLayout(ranks, !empty && std::equal(extent, extent + 6, whole), empty,
    holdsRequest(input, volumeInfo), inputChangedHere);
}

} // namespace vtkhelpers
} // namespace gve
