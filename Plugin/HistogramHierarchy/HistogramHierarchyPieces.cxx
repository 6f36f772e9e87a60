// SPDX-License-Identifier: BSD-3-Clause
#include "HistogramHierarchyPieces.h"

#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkExtentTranslator.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gve
{
namespace vtkhelpers
{

/// The scalars as a contiguous single-component array the core can read:
/// the array itself when it already is one, else a double copy of the
/// chosen component or the magnitude.
vtkSmartPointer<vtkDataArray> singleComponent(vtkDataArray* array, int component)
{
  if (array->GetNumberOfComponents() == 1 && array->HasStandardMemoryLayout())
  {
    return array;
  }
  vtkNew<vtkDoubleArray> copy;
  copy->SetName(array->GetName());
  const vtkIdType n = array->GetNumberOfTuples();
  copy->SetNumberOfTuples(n);
  const int nc = array->GetNumberOfComponents();
  for (vtkIdType t = 0; t < n; ++t)
  {
    double v = 0.0;
    if (component >= 0 && component < nc)
    {
      v = array->GetComponent(t, component);
    }
    else
    {
      for (int c = 0; c < nc; ++c)
      {
        const double x = array->GetComponent(t, c);
        v += x * x;
      }
      v = std::sqrt(v);
    }
    copy->SetValue(t, v);
  }
  return copy;
}

bool isIntegerType(int vtkType)
{
  return vtkType != VTK_FLOAT && vtkType != VTK_DOUBLE;
}

gve::ValueRange reduceRange(vtkMultiProcessController* controller, const gve::ValueRange& local)
{
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return local;
  }
  double mins[1] = { local.valid ? local.min : std::numeric_limits<double>::infinity() };
  double maxs[1] = { local.valid ? local.max : -std::numeric_limits<double>::infinity() };
  double gmin[1], gmax[1];
  controller->AllReduce(mins, gmin, 1, vtkCommunicator::MIN_OP);
  controller->AllReduce(maxs, gmax, 1, vtkCommunicator::MAX_OP);
  gve::ValueRange r;
  if (gmin[0] <= gmax[0])
  {
    r.include(gmin[0]);
    r.include(gmax[0]);
  }
  return r;
}

/// Voxels this piece counts: under MPI, pieces overlap by their ghost
/// layers and share their boundary planes, so each voxel is counted by the
/// one piece whose ghost-free extent holds it, the upper plane going to the
/// next piece unless it is the whole extent's.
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
    vtkNew<vtkExtentTranslator> translator;
    translator->SetWholeExtent(const_cast<int*>(wholeExtent));
    translator->SetPiece(piece);
    translator->SetNumberOfPieces(pieces);
    translator->SetGhostLevel(0);
    translator->PieceToExtent();
    int own[6];
    translator->GetExtent(own);
    uncounted.assign(n, 0);
    std::size_t v = 0;
    for (int k = dataExtent[4]; k <= dataExtent[5]; ++k)
    {
      for (int j = dataExtent[2]; j <= dataExtent[3]; ++j)
      {
        for (int i = dataExtent[0]; i <= dataExtent[1]; ++i, ++v)
        {
          const int ijk[3] = { i, j, k };
          bool owned = true;
          for (int a = 0; a < 3 && owned; ++a)
          {
            const int lo = own[2 * a], hi = own[2 * a + 1];
            const bool upperIsWhole = hi == wholeExtent[2 * a + 1];
            owned = ijk[a] >= lo && (ijk[a] < hi || (upperIsWhole && ijk[a] == hi));
          }
          uncounted[v] = !owned;
        }
      }
    }
  }
  else if (ghosts)
  {
    // A single piece that arrives with ghost points (e.g. from a
    // redistribution filter) leaves its duplicates to their owners.
    uncounted.assign(n, 0);
    for (std::size_t v = 0; v < n; ++v)
    {
      uncounted[v] =
        (static_cast<int>(ghosts->GetComponent(v, 0)) & vtkDataSetAttributes::DUPLICATEPOINT) != 0;
    }
  }
  return uncounted;
}

std::vector<std::uint8_t> hiddenVoxels(vtkDataArray* ghosts)
{
  std::vector<std::uint8_t> hidden;
  if (ghosts)
  {
    const vtkIdType n = ghosts->GetNumberOfTuples();
    hidden.assign(static_cast<std::size_t>(n), 0);
    for (vtkIdType v = 0; v < n; ++v)
    {
      hidden[v] =
        (static_cast<int>(ghosts->GetComponent(v, 0)) & vtkDataSetAttributes::HIDDENPOINT) != 0;
    }
  }
  return hidden;
}

void reduceCounts(
  vtkMultiProcessController* controller, std::vector<std::uint64_t>& counts, VoxelTally& tally)
{
  std::vector<unsigned long long> local(counts.begin(), counts.end()), global(counts.size());
  controller->AllReduce(
    local.data(), global.data(), static_cast<vtkIdType>(local.size()), vtkCommunicator::SUM_OP);
  std::copy(global.begin(), global.end(), counts.begin());
  unsigned long long t[4] = { tally.binned, tally.nonFinite, tally.excluded, tally.outOfRange },
                     gt[4];
  controller->AllReduce(t, gt, 4, vtkCommunicator::SUM_OP);
  tally.binned = gt[0];
  tally.nonFinite = gt[1];
  tally.excluded = gt[2];
  tally.outOfRange = gt[3];
}

} // namespace vtkhelpers
} // namespace gve
