// SPDX-License-Identifier: BSD-3-Clause
// The views of VTK arrays the core reads and the output arrays the plugin's
// VTK classes make.
#pragma once

#include "LargeBuffer.h"
#include "ScalarView.h"

#include <new>

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace gve
{
namespace vtkhelpers
{

/// The core's view of a one-component array (empty for none or another
/// type): its values as the array stores them.
inline ScalarView scalarView(vtkDataArray* array)
{
  ScalarView v;
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return v;
  }
  const bool longIs64 = sizeof(long) == 8;
  switch (array->GetDataType())
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      v.kind = ScalarKind::Int8;
      break;
    case VTK_UNSIGNED_CHAR:
      v.kind = ScalarKind::UInt8;
      break;
    case VTK_SHORT:
      v.kind = ScalarKind::Int16;
      break;
    case VTK_UNSIGNED_SHORT:
      v.kind = ScalarKind::UInt16;
      break;
    case VTK_INT:
      v.kind = ScalarKind::Int32;
      break;
    case VTK_UNSIGNED_INT:
      v.kind = ScalarKind::UInt32;
      break;
    case VTK_LONG:
      v.kind = longIs64 ? ScalarKind::Int64 : ScalarKind::Int32;
      break;
    case VTK_UNSIGNED_LONG:
      v.kind = longIs64 ? ScalarKind::UInt64 : ScalarKind::UInt32;
      break;
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      v.kind = ScalarKind::Int64;
      break;
    case VTK_UNSIGNED_LONG_LONG:
      v.kind = ScalarKind::UInt64;
      break;
    case VTK_FLOAT:
      v.kind = ScalarKind::Float32;
      break;
    case VTK_DOUBLE:
      v.kind = ScalarKind::Float64;
      break;
    default:
      return v;
  }
  v.count = static_cast<std::size_t>(array->GetNumberOfTuples());
  v.data = array->GetVoidPointer(0);
  return v;
}

/// The core's view of a label array (the filter's 16- or 32-bit ids),
/// read-only (LabelView) or writable (MutableLabels).
template<typename Labels>
Labels labelsOf(vtkDataArray* array)
{
  Labels v;
  if (auto* s = vtkShortArray::SafeDownCast(array))
  {
    v.shorts = s->GetPointer(0);
  }
  else if (auto* i = vtkIntArray::SafeDownCast(array))
  {
    v.ints = i->GetPointer(0);
  }
  v.count = v ? static_cast<std::size_t>(array->GetNumberOfTuples()) : 0;
  return v;
}
inline LabelView labelView(vtkDataArray* array)
{
  return labelsOf<LabelView>(array);
}
inline MutableLabels mutableLabels(vtkDataArray* array)
{
  return labelsOf<MutableLabels>(array);
}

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

/// Stores ranges the filter already knows in the array's range cache
/// (VTK's per-component and L2-norm keys), so that ParaView's data
/// information, gathered after every update, does not rescan millions of
/// voxels (slow in Debian's -O0 VTK: 1.4 s for a 7 M-voxel CT).
inline void seedRanges(vtkDataArray* array, const std::vector<std::array<double, 2>>& components,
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
