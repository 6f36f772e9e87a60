// SPDX-License-Identifier: BSD-3-Clause
#include "Parallel.h"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <string>

namespace gve
{
namespace
{

std::atomic<unsigned> WorkerLimit{ 0 };

/// CPUs a cgroup v2 quota grants ("max 100000" or "QUOTA PERIOD"), or 0.
unsigned cgroupCpus()
{
  std::ifstream in("/sys/fs/cgroup/cpu.max");
  std::string quota;
  long long period = 0;
  if (!(in >> quota >> period) || quota == "max" || period <= 0)
  {
    return 0;
  }
  const long long q = std::atoll(quota.c_str());
  return q > 0 ? static_cast<unsigned>(std::max(1LL, (q + period - 1) / period)) : 0;
}

} // namespace

unsigned systemWorkerCount()
{
  static const unsigned count = []()
  {
    const unsigned hw = std::thread::hardware_concurrency();
    unsigned n = hw == 0 ? 1u : hw;
    if (const char* env = std::getenv("VTK_SMP_MAX_THREADS"))
    {
      const long v = std::atol(env);
      if (v > 0)
      {
        n = std::min(n, static_cast<unsigned>(v));
      }
    }
    if (const unsigned c = cgroupCpus())
    {
      n = std::min(n, c);
    }
    return std::max(1u, std::min(n, 16u));
  }();
  return count;
}

void setWorkerLimit(unsigned limit)
{
  WorkerLimit = limit;
}

unsigned workerCount()
{
  const unsigned limit = WorkerLimit;
  const unsigned n = systemWorkerCount();
  return limit > 0 ? std::max(1u, std::min(n, limit)) : n;
}

} // namespace gve
