// SPDX-License-Identifier: BSD-3-Clause
// Output-array helpers of vtkHistogramHierarchy (private to the module).
#pragma once

#include "LargeBuffer.h"

#include <new>

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace gve
{
namespace vtkhelpers
{

/// A new array of tuples x components values in gve::allocateLarge memory
/// (huge pages: the first write does not pay a fault per 4 KiB), owned by
/// the array; nullptr when the memory is not available.
template<typename ArrayT>
vtkSmartPointer<ArrayT> newLargeArray(const char* name, int components, vtkIdType tuples)
{
  using Value = typename ArrayT::ValueType;
  const vtkIdType values = tuples * components;
  auto* data = static_cast<Value*>(allocateLarge(static_cast<std::size_t>(values) * sizeof(Value)));
  if (!data)
  {
    return nullptr;
  }
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetArray(data, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return a;
}

/// newLargeArray, throwing std::bad_alloc when the memory is not there, for
/// the callers whose failures RequestData and the writers turn into a
/// message: VTK's own SetNumberOfTuples aborts the process when its
/// allocation fails (SIGABRT: ParaView and its session are lost).
template<typename ArrayT>
vtkSmartPointer<ArrayT> newArrayOrThrow(const char* name, int components, vtkIdType tuples)
{
  auto a = newLargeArray<ArrayT>(name, components, tuples);
  if (!a)
  {
    throw std::bad_alloc();
  }
  return a;
}

/// One reusable output array of one kind, rewritten in place by every
/// update that keeps its size. Fresh arrays of tens of MB come from mmap and
/// cost a page fault per 4 KiB on first write (60 ms for the 8 M-voxel
/// engine, more than the relabelling itself; it made the first operation
/// after an analysis 0.1-0.4 s against 15 ms for the next ones), and a
/// second array would cost another 4 bytes per voxel. Rewriting in place is
/// safe here: downstream (ParaView's representations, its delivery to the
/// client) shares the array through the output and renders what the latest
/// update wrote; Modified() tells the mappers to upload it again.
template<typename ArrayT>
class ArrayPool
{
public:
  ArrayT* next(const char* name, int components, vtkIdType tuples)
  {
    if (this->Array && this->Array->GetNumberOfTuples() == tuples &&
        this->Array->GetNumberOfComponents() == components)
    {
      this->Array->Modified();
      return this->Array;
    }
    this->Array = newLargeArray<ArrayT>(name, components, tuples);
    return this->Array;
  }

  /// Frees the values even where downstream still holds the array object
  /// (ParaView's post filter keeps the previous output until it re-runs).
  void release()
  {
    if (this->Array)
    {
      this->Array->Initialize();
    }
    this->Array = nullptr;
  }

private:
  vtkSmartPointer<ArrayT> Array;
};

inline /// Stores ranges the filter already knows in the array's range cache
       /// (VTK's per-component and L2-norm keys), so that ParaView's data
       /// information, gathered after every update, does not rescan millions of
       /// voxels (slow in Debian's -O0 VTK: 1.4 s for a 7 M-voxel CT).
  void
  seedRanges(vtkDataArray* array, const std::vector<std::array<double, 2>>& components,
    const std::array<double, 2>& norm)
{
  vtkInformation* info = array->GetInformation();
  for (vtkInformationInformationVectorKey* key :
    { vtkAbstractArray::PER_COMPONENT(), vtkAbstractArray::PER_FINITE_COMPONENT() })
  {
    vtkNew<vtkInformationVector> perComponent;
    perComponent->SetNumberOfInformationObjects(static_cast<int>(components.size()));
    for (std::size_t c = 0; c < components.size(); ++c)
    {
      perComponent->GetInformationObject(static_cast<int>(c))
        ->Set(vtkDataArray::COMPONENT_RANGE(), components[c].data(), 2);
    }
    info->Set(key, perComponent);
  }
  info->Set(vtkDataArray::L2_NORM_RANGE(), norm.data(), 2);
  info->Set(vtkDataArray::L2_NORM_FINITE_RANGE(), norm.data(), 2);
}

/// Range of values[i] over the i with present[i] set.
inline std::array<double, 2> rangeOver(
  const std::vector<std::uint8_t>& present, const std::vector<double>& values)
{
  std::array<double, 2> r{ { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN } };
  for (std::size_t i = 0; i < present.size(); ++i)
  {
    if (present[i])
    {
      r[0] = std::min(r[0], values[i]);
      r[1] = std::max(r[1], values[i]);
    }
  }
  return r;
}

} // namespace vtkhelpers
} // namespace gve
