// SPDX-License-Identifier: BSD-3-Clause
#include "LargeBuffer.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace gve
{

void* allocateLarge(std::size_t bytes)
{
  bytes = bytes == 0 ? 1 : bytes;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t HugePage = std::size_t(2) << 20;
  if (bytes >= HugePage)
  {
    void* p = nullptr;
    if (posix_memalign(&p, HugePage, bytes) != 0)
    {
      return nullptr;
    }
    // Advice only: without THP (mode "never") the kernel ignores it and the
    // buffer behaves as malloc's would.
    madvise(p, bytes, MADV_HUGEPAGE);
    return p;
  }
#endif
  return std::malloc(bytes);
}

} // namespace gve
