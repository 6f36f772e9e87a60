// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>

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

} // namespace gve
