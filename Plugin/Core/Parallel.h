// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace gve
{

/// The threads this process may use: the hardware threads, fewer when
/// VTK_SMP_MAX_THREADS says so or a cgroup CPU quota (cpu.max, as in
/// containers) allows fewer; at most 16. Read once.
unsigned systemWorkerCount();

/// Caps the workers (0: no cap), e.g. to the process's share when several
/// MPI ranks run on one machine; the filter sets it before each update.
void setWorkerLimit(unsigned limit);

/// Number of worker threads the core uses; Debian's VTK defaults to the
/// sequential SMP backend, so the core schedules its own threads.
unsigned workerCount();

/// Splits [begin, end) into one contiguous chunk per worker and runs
/// fn(chunkBegin, chunkEnd, workerIndex) on each; the calling thread takes
/// the first chunk. Chunks are contiguous so per-worker partial results can
/// be merged in a fixed order, which keeps results deterministic.
///
/// An exception in any chunk (std::bad_alloc when memory runs out) reaches
/// the caller once every chunk has ended: escaping a worker thread it would
/// call std::terminate (SIGABRT, ParaView and its session lost). A thread
/// the system cannot create (no address space for its stack) leaves its
/// chunk to the calling thread, with the same result.
template<typename Fn>
void parallelFor(std::size_t begin, std::size_t end, Fn&& fn, unsigned workers = workerCount())
{
  const std::size_t n = end > begin ? end - begin : 0;
  workers = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(workers, n)));
  if (workers <= 1)
  {
    fn(begin, end, 0u);
    return;
  }
  std::vector<std::exception_ptr> errors(workers);
  auto run = [&fn, &errors](std::size_t b, std::size_t e, unsigned w)
  {
    try
    {
      fn(b, e, w);
    }
    catch (...)
    {
      errors[w] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(workers - 1);
  const std::size_t chunk = (n + workers - 1) / workers;
  for (unsigned w = 1; w < workers; ++w)
  {
    const std::size_t b = begin + w * chunk;
    const std::size_t e = std::min(end, b + chunk);
    if (b >= e)
    {
      break;
    }
    try
    {
      threads.emplace_back(run, b, e, w);
    }
    catch (const std::system_error&)
    {
      run(b, e, w);
    }
  }
  run(begin, std::min(end, begin + chunk), 0u);
  for (auto& t : threads)
  {
    t.join();
  }
  for (const auto& error : errors)
  {
    if (error)
    {
      std::rethrow_exception(error);
    }
  }
}

} // namespace gve
