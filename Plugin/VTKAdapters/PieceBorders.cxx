// SPDX-License-Identifier: BSD-3-Clause
#include "PieceBorders.h"

#include "LargeBuffer.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkPointData.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace gve
{
namespace vtkhelpers
{
namespace
{

using Box = std::array<int, 6>; ///< a point extent; empty when some lo > hi

constexpr int HaloTag = 77301;

bool isEmpty(const Box& b)
{
  return b[0] > b[1] || b[2] > b[3] || b[4] > b[5];
}

Box intersect(const Box& a, const Box& b)
{
  Box r;
  for (int i = 0; i < 3; ++i)
  {
    r[2 * i] = std::max(a[2 * i], b[2 * i]);
    r[2 * i + 1] = std::min(a[2 * i + 1], b[2 * i + 1]);
  }
  return r;
}

bool inside(const Box& a, const Box& b)
{
  for (int i = 0; i < 3; ++i)
  {
    if (a[2 * i] < b[2 * i] || a[2 * i + 1] > b[2 * i + 1])
    {
      return false;
    }
  }
  return true;
}

std::size_t length(const Box& b, int axis)
{
  return static_cast<std::size_t>(b[2 * axis + 1] - b[2 * axis] + 1);
}

std::size_t voxels(const Box& b)
{
  return isEmpty(b) ? 0 : length(b, 0) * length(b, 1) * length(b, 2);
}

/// The piece grown by one plane on each side, inside the whole extent.
Box grow(const Box& e, const int whole[6])
{
  if (isEmpty(e))
  {
    return e;
  }
  Box r;
  for (int i = 0; i < 3; ++i)
  {
    r[2 * i] = std::max(whole[2 * i], e[2 * i] - 1);
    r[2 * i + 1] = std::min(whole[2 * i + 1], e[2 * i + 1] + 1);
  }
  return r;
}

/// Byte offset of point (i, j, k) of box in an array laid out over it.
std::size_t offsetIn(const Box& box, int i, int j, int k, std::size_t tupleBytes)
{
  return ((static_cast<std::size_t>(k - box[4]) * length(box, 1) +
            static_cast<std::size_t>(j - box[2])) *
             length(box, 0) +
           static_cast<std::size_t>(i - box[0])) *
         tupleBytes;
}

/// Copies the voxels of part (inside both boxes) row by row.
void copyPart(const char* from, const Box& fromBox, char* to, const Box& toBox, const Box& part,
  std::size_t tupleBytes)
{
  const std::size_t rowBytes = length(part, 0) * tupleBytes;
  for (int k = part[4]; k <= part[5]; ++k)
  {
    for (int j = part[2]; j <= part[3]; ++j)
    {
      std::memcpy(to + offsetIn(toBox, part[0], j, k, tupleBytes),
        from + offsetIn(fromBox, part[0], j, k, tupleBytes), rowBytes);
    }
  }
}

/// Fills the grown box from the piece, each voxel outside the piece taking
/// its nearest piece voxel (overwritten where a neighbour sends the truth).
void fillFromPiece(
  const char* piece, const Box& pieceBox, char* grown, const Box& grownBox, std::size_t tupleBytes)
{
  const std::size_t rowBytes = length(pieceBox, 0) * tupleBytes;
  for (int k = grownBox[4]; k <= grownBox[5]; ++k)
  {
    const int pk = std::min(std::max(k, pieceBox[4]), pieceBox[5]);
    for (int j = grownBox[2]; j <= grownBox[3]; ++j)
    {
      const int pj = std::min(std::max(j, pieceBox[2]), pieceBox[3]);
      char* row = grown + offsetIn(grownBox, grownBox[0], j, k, tupleBytes);
      const char* source = piece + offsetIn(pieceBox, pieceBox[0], pj, pk, tupleBytes);
      char* first = grown + offsetIn(grownBox, pieceBox[0], j, k, tupleBytes);
      std::memcpy(first, source, rowBytes);
      for (char* t = row; t < first; t += tupleBytes)
      {
        std::memcpy(t, first, tupleBytes);
      }
      const char* last = first + rowBytes - tupleBytes;
      const char* end = grown + offsetIn(grownBox, grownBox[1], j, k, tupleBytes) + tupleBytes;
      for (char* t = first + rowBytes; t < end; t += tupleBytes)
      {
        std::memcpy(t, last, tupleBytes);
      }
    }
  }
}

/// One array slot as every rank must see it: VTK type (-1: absent) and
/// components.
struct Slot
{
  int type = -1;
  int components = 0;
  std::size_t tupleBytes() const
  {
    return static_cast<std::size_t>(vtkAbstractArray::GetDataTypeSize(type)) *
           static_cast<std::size_t>(components);
  }
};

/// Every rank's extent, its grown box, and the arrays' types as all ranks
/// must see them (collective); false, with error, when the ranks' arrays
/// disagree in type or components (the same answer on every rank).
bool gatherLayout(vtkMultiProcessController* controller, const Box& mine, const int wholeExtent[6],
  const std::vector<vtkDataArray*>& arrays, std::vector<Box>& extents, std::vector<Box>& wanted,
  std::vector<Slot>& agreed, std::string& error)
{
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  const std::size_t slots = arrays.size();
  std::vector<int> local(mine.begin(), mine.end());
  for (vtkDataArray* a : arrays)
  {
    local.push_back(a ? a->GetDataType() : -1);
    local.push_back(a ? a->GetNumberOfComponents() : 0);
  }
  const std::size_t stride = local.size();
  std::vector<int> all(stride * static_cast<std::size_t>(ranks));
  if (ranks > 1)
  {
    controller->AllGather(local.data(), all.data(), static_cast<vtkIdType>(stride));
  }
  else
  {
    all = local;
  }
  extents.assign(static_cast<std::size_t>(ranks), Box{});
  wanted.assign(extents.size(), Box{});
  agreed.assign(slots, Slot{});
  error.clear();
  for (std::size_t r = 0; r < extents.size(); ++r)
  {
    const int* row = all.data() + r * stride;
    std::copy(row, row + 6, extents[r].begin());
    wanted[r] = grow(extents[r], wholeExtent);
    for (std::size_t s = 0; s < slots; ++s)
    {
      const Slot seen{ row[6 + 2 * s], row[7 + 2 * s] };
      if (seen.type < 0)
      {
        continue;
      }
      if (agreed[s].type < 0)
      {
        agreed[s] = seen;
      }
      else if (agreed[s].type != seen.type || agreed[s].components != seen.components)
      {
        error = "the ranks' pieces hold array " + std::to_string(s) +
                " with different types or numbers of components (" +
                vtkImageScalarTypeNameMacro(agreed[s].type) + " x " +
                std::to_string(agreed[s].components) + " and " +
                vtkImageScalarTypeNameMacro(seen.type) + " x " + std::to_string(seen.components) +
                ")";
      }
    }
  }
  return error.empty();
}

/// Sends every other rank the voxels of this rank's piece that its grown
/// box lacks (read from arrays laid out over sourceBox), and receives into
/// arrays laid out over targetBox the voxels of this rank's grown box that
/// the other pieces hold. Planes between each pair of ranks go the lower
/// rank first (one consistent order, so blocking sends cannot wait on
/// each other in a cycle); both ends compute the same boxes from the
/// gathered extents.
void exchangePlanes(vtkMultiProcessController* controller, const std::vector<Box>& extents,
  const std::vector<Box>& wanted, const std::vector<Slot>& agreed,
  const std::vector<const char*>& sources, const Box& sourceBox, const std::vector<char*>& targets,
  const Box& targetBox)
{
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  const int me = controller ? controller->GetLocalProcessId() : 0;
  const std::size_t slots = agreed.size();
  const Box& mine = extents[static_cast<std::size_t>(me)];
  const Box& myWanted = wanted[static_cast<std::size_t>(me)];
  std::vector<char> buffer;
  auto sendTo = [&](int peer)
  {
    const Box part = intersect(wanted[static_cast<std::size_t>(peer)], mine);
    if (isEmpty(part) || inside(part, extents[static_cast<std::size_t>(peer)]))
    {
      return;
    }
    buffer.clear();
    for (std::size_t s = 0; s < slots; ++s)
    {
      if (agreed[s].type < 0)
      {
        continue;
      }
      const std::size_t tb = agreed[s].tupleBytes();
      const std::size_t at = buffer.size();
      buffer.resize(at + voxels(part) * tb, 0);
      if (sources[s])
      {
        copyPart(sources[s], sourceBox, buffer.data() + at, part, part, tb);
      }
    }
    controller->Send(buffer.data(), static_cast<vtkIdType>(buffer.size()), peer, HaloTag);
  };
  auto receiveFrom = [&](int peer)
  {
    const Box part = intersect(myWanted, extents[static_cast<std::size_t>(peer)]);
    if (isEmpty(part) || inside(part, mine))
    {
      return;
    }
    std::size_t bytes = 0;
    for (const Slot& slot : agreed)
    {
      bytes += slot.type < 0 ? 0 : voxels(part) * slot.tupleBytes();
    }
    buffer.resize(bytes);
    controller->Receive(buffer.data(), static_cast<vtkIdType>(bytes), peer, HaloTag);
    std::size_t at = 0;
    for (std::size_t s = 0; s < slots; ++s)
    {
      if (agreed[s].type < 0)
      {
        continue;
      }
      const std::size_t tb = agreed[s].tupleBytes();
      if (targets[s])
      {
        copyPart(buffer.data() + at, part, targets[s], targetBox, part, tb);
      }
      at += voxels(part) * tb;
    }
  };
  for (int peer = 0; peer < ranks; ++peer)
  {
    if (peer == me)
    {
      continue;
    }
    if (me < peer)
    {
      sendTo(peer);
      receiveFrom(peer);
    }
    else
    {
      receiveFrom(peer);
      sendTo(peer);
    }
  }
}

} // namespace

vtkSmartPointer<vtkImageData> growPiece(vtkImageData* input, const int wholeExtent[6],
  const std::vector<vtkDataArray*>& arrays, vtkMultiProcessController* controller,
  std::vector<vtkDataArray*>& grown, std::string& error)
{
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  const int me = controller ? controller->GetLocalProcessId() : 0;
  const std::size_t slots = arrays.size();

  Box mine{ { 0, -1, 0, -1, 0, -1 } };
  if (input->GetNumberOfPoints() > 0)
  {
    input->GetExtent(mine.data());
  }
  std::vector<Box> extents, wanted;
  std::vector<Slot> agreed;
  grown.assign(slots, nullptr);
  if (!gatherLayout(controller, mine, wholeExtent, arrays, extents, wanted, agreed, error))
  {
    return nullptr; // every rank saw the same table: all return here
  }

  // This rank's image: the piece's structure over the grown extent.
  const Box& myWanted = wanted[static_cast<std::size_t>(me)];
  const bool grows = !isEmpty(mine) && myWanted != mine;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetOrigin(input->GetOrigin());
  image->SetSpacing(input->GetSpacing());
  image->SetDirectionMatrix(input->GetDirectionMatrix());
  Box imageBox = grows ? myWanted : mine;
  image->SetExtent(imageBox.data());
  bool outOfMemory = false;
  for (std::size_t s = 0; s < slots; ++s)
  {
    if (agreed[s].type < 0)
    {
      continue;
    }
    vtkDataArray* source = arrays[s];
    if (!grows && source)
    {
      image->GetPointData()->AddArray(source);
      grown[s] = source;
      continue;
    }
    if (isEmpty(mine))
    {
      continue;
    }
    // Absent here but present elsewhere (only the point ghost array can
    // be): zeros, "an ordinary voxel".
    // Huge-page memory, as the filter's other per-voxel arrays: the copy
    // is the first write to these pages, and their faults were most of its
    // time.
    const std::size_t bytes = voxels(imageBox) * agreed[s].tupleBytes();
    auto copy = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(agreed[s].type));
    char* to = static_cast<char*>(allocateLarge(std::max<std::size_t>(1, bytes)));
    if (!to)
    {
      outOfMemory = true;
      break;
    }
    copy->SetNumberOfComponents(agreed[s].components);
    copy->SetName(source ? source->GetName() : nullptr);
    copy->SetVoidArray(to, static_cast<vtkIdType>(voxels(imageBox)) * agreed[s].components, 0,
      vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    if (source)
    {
      fillFromPiece(static_cast<const char*>(source->GetVoidPointer(0)), mine, to, imageBox,
        agreed[s].tupleBytes());
    }
    else
    {
      std::memset(to, 0, voxels(imageBox) * agreed[s].tupleBytes());
    }
    image->GetPointData()->AddArray(copy);
    grown[s] = copy;
  }

  // A rank without the memory for its copy stops every rank (before any
  // message, so none waits for it).
  int failed = outOfMemory ? 1 : 0;
  if (ranks > 1)
  {
    const int here = failed;
    controller->AllReduce(&here, &failed, 1, vtkCommunicator::MAX_OP);
  }
  if (failed)
  {
    error = "not enough memory on " + std::string(outOfMemory ? "this rank" : "another rank") +
            " for a copy of its piece";
    grown.assign(slots, nullptr);
    return nullptr;
  }

  std::vector<const char*> sources(slots, nullptr);
  std::vector<char*> targets(slots, nullptr);
  for (std::size_t s = 0; s < slots; ++s)
  {
    sources[s] = arrays[s] ? static_cast<const char*>(arrays[s]->GetVoidPointer(0)) : nullptr;
    targets[s] = grown[s] ? static_cast<char*>(grown[s]->GetVoidPointer(0)) : nullptr;
  }
  exchangePlanes(controller, extents, wanted, agreed, sources, mine, targets, imageBox);
  return image;
}

bool refreshGrownPlanes(vtkImageData* piece, const int wholeExtent[6],
  const std::vector<vtkDataArray*>& arrays, vtkMultiProcessController* controller,
  std::string& error)
{
  Box mine{ { 0, -1, 0, -1, 0, -1 } };
  if (piece->GetNumberOfPoints() > 0)
  {
    piece->GetExtent(mine.data());
  }
  std::vector<Box> extents, wanted;
  std::vector<Slot> agreed;
  if (!gatherLayout(controller, mine, wholeExtent, arrays, extents, wanted, agreed, error))
  {
    return false;
  }
  const int me = controller ? controller->GetLocalProcessId() : 0;
  const Box& grownBox = wanted[static_cast<std::size_t>(me)];
  std::vector<const char*> sources(arrays.size(), nullptr);
  std::vector<char*> targets(arrays.size(), nullptr);
  for (std::size_t s = 0; s < arrays.size(); ++s)
  {
    // Only arrays over the grown box take part (the others send zeros and
    // receive nothing, so every rank still makes the same messages).
    vtkDataArray* a = arrays[s];
    if (a && !isEmpty(grownBox) &&
        static_cast<std::size_t>(a->GetNumberOfTuples()) == voxels(grownBox))
    {
      targets[s] = static_cast<char*>(a->GetVoidPointer(0));
      sources[s] = targets[s];
    }
  }
  exchangePlanes(controller, extents, wanted, agreed, sources, grownBox, targets, grownBox);
  for (vtkDataArray* a : arrays)
  {
    if (a)
    {
      a->Modified();
    }
  }
  return true;
}

} // namespace vtkhelpers
} // namespace gve
