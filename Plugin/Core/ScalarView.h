// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <cstdint>

namespace gve
{

/// A read-only view of one array of numbers of any of the numeric types a
/// volume comes in: what the VTK layer hands the core instead of a
/// vtkDataArray (a pointer and its type, as TTK's base layer takes them).
enum class ScalarKind : std::uint8_t
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

struct ScalarView
{
  const void* data = nullptr; ///< null: no array
  ScalarKind kind = ScalarKind::Float64;
  std::size_t count = 0;
  explicit operator bool() const { return data != nullptr; }
};

/// Calls f with the view's typed pointer (const T*).
template<typename F>
decltype(auto) visitScalars(const ScalarView& v, F&& f)
{
  switch (v.kind)
  {
    case ScalarKind::Int8:
      return f(static_cast<const std::int8_t*>(v.data));
    case ScalarKind::UInt8:
      return f(static_cast<const std::uint8_t*>(v.data));
    case ScalarKind::Int16:
      return f(static_cast<const std::int16_t*>(v.data));
    case ScalarKind::UInt16:
      return f(static_cast<const std::uint16_t*>(v.data));
    case ScalarKind::Int32:
      return f(static_cast<const std::int32_t*>(v.data));
    case ScalarKind::UInt32:
      return f(static_cast<const std::uint32_t*>(v.data));
    case ScalarKind::Int64:
      return f(static_cast<const std::int64_t*>(v.data));
    case ScalarKind::UInt64:
      return f(static_cast<const std::uint64_t*>(v.data));
    case ScalarKind::Float32:
      return f(static_cast<const float*>(v.data));
    case ScalarKind::Float64:
    default:
      return f(static_cast<const double*>(v.data));
  }
}

/// Labels of voxels (histogram cell ids, region ids): the filter keeps them
/// in 16 bits while they fit, else 32. At most one pointer is set.
template<typename Short, typename Int>
struct LabelsOf
{
  Short* shorts = nullptr;
  Int* ints = nullptr;
  std::size_t count = 0;
  explicit operator bool() const { return shorts || ints; }
  /// Calls f with the typed pointer (only when there is one).
  template<typename F>
  decltype(auto) visit(F&& f) const
  {
    return shorts ? f(shorts) : f(ints);
  }
};
using LabelView = LabelsOf<const std::int16_t, const std::int32_t>;
using MutableLabels = LabelsOf<std::int16_t, std::int32_t>;

} // namespace gve
