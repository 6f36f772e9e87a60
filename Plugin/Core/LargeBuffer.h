// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

namespace gve
{

/// Memory for a per-voxel buffer (labels, bins, the gradient), released
/// with std::free, so VTK arrays can own it (VTK_DATA_ARRAY_FREE).
///
/// Why not plain malloc: the first write to fresh memory costs a page fault
/// per 4 KiB page, and in a virtual machine a fault costs ~10 us. Measured
/// on the project's 2-core VM: writing a fresh 64 MiB buffer takes 170 ms
/// with malloc, 7 ms when it is 2 MiB aligned and advised for transparent
/// huge pages (Linux's default THP mode "madvise" uses them only on
/// request). A 256^3 analysis writes 128 MiB of such buffers.
/// Returns nullptr when the memory is not available.
void* allocateLarge(std::size_t bytes);

/// A std allocator on allocateLarge, for per-voxel temporaries that are
/// std::vectors (voxel lists, samples): the same page-fault saving.
template<typename T>
struct LargeAllocator
{
  using value_type = T;
  LargeAllocator() = default;
  template<typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept
  {
  }
  T* allocate(std::size_t n)
  {
    void* p = allocateLarge(n * sizeof(T));
    if (!p)
    {
      throw std::bad_alloc();
    }
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }
  /// resize() default-initialises (no zero fill): every per-voxel
  /// temporary is written before it is read, and zeroing 100 MB costs
  /// more than the pass that fills it. Explicit values still apply.
  template<typename U>
  void construct(U* p) noexcept
  {
    ::new (static_cast<void*>(p)) U;
  }
  template<typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template<typename U>
  bool operator==(const LargeAllocator<U>&) const noexcept
  {
    return true;
  }
  template<typename U>
  bool operator!=(const LargeAllocator<U>&) const noexcept
  {
    return false;
  }
};

template<typename T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

} // namespace gve
