// SPDX-License-Identifier: BSD-3-Clause
#include "ControllerCommunicator.h"

#include "vtkCommunicator.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <new>

namespace gve
{
namespace vtkhelpers
{
namespace
{

int vtkOperation(ReduceOp op)
{
  switch (op)
  {
    case ReduceOp::Sum:
      return vtkCommunicator::SUM_OP;
    case ReduceOp::Min:
      return vtkCommunicator::MIN_OP;
    default:
      return vtkCommunicator::MAX_OP;
  }
}

/// Whether this rank can hold the scratch an MPI reduction of n values
/// allocates (Open MPI's reduce-scatter/allgather takes buffers of the
/// message's size): allocated and freed here, so that the address space is
/// there when MPI asks.
template<typename T>
bool holdsReductionScratch(std::size_t n)
{
  try
  {
    std::unique_ptr<T[]> scratch(new T[2 * n]);
    // Written through volatile: a new/delete pair nothing reads may be
    // removed by the compiler (GCC's -fallocation-dce), probing nothing.
    volatile T* touched = scratch.get();
    touched[0] = T{};
    touched[2 * n - 1] = T{};
    return true;
  }
  catch (const std::bad_alloc&)
  {
    return false;
  }
}

/// Reductions of at least this many values first agree that every rank can
/// hold MPI's scratch (a one-value reduction's comes from MPI's own pools).
constexpr std::size_t ProbedReduction = 64;

} // namespace

template<typename T, typename VtkT>
void ControllerCommunicator::reduceThrough(const T* in, T* out, std::size_t n, ReduceOp op)
{
  static_assert(sizeof(T) == sizeof(VtkT), "same width");
  vtkMultiProcessController* c = this->controller();
  if (!c || c->GetNumberOfProcesses() < 2)
  {
    std::copy(in, in + n, out);
    return;
  }
  // A rank whose MPI cannot allocate that scratch ends the job inside MPI
  // (MPI_ERR_INTERN, exit code 17) with no word of memory, while the others
  // wait (seen in pv.MemoryLimitsMPI at 1 GB); agreed first, every rank
  // leaves the collective section instead (CollectiveAbandoned).
  if (n >= ProbedReduction)
  {
    this->goOnTogether(holdsReductionScratch<T>(n));
  }
  c->AllReduce(reinterpret_cast<const VtkT*>(in), reinterpret_cast<VtkT*>(out),
    static_cast<vtkIdType>(n), vtkOperation(op));
}

vtkMultiProcessController* ControllerCommunicator::controller() const
{
  return vtkMultiProcessController::GetGlobalController();
}

int ControllerCommunicator::rank() const
{
  vtkMultiProcessController* c = this->controller();
  return c ? c->GetLocalProcessId() : 0;
}

int ControllerCommunicator::size() const
{
  vtkMultiProcessController* c = this->controller();
  return c ? std::max(1, c->GetNumberOfProcesses()) : 1;
}

void ControllerCommunicator::allReduce(
  const std::int64_t* in, std::int64_t* out, std::size_t n, ReduceOp op)
{
  this->reduceThrough<std::int64_t, vtkTypeInt64>(in, out, n, op);
}

void ControllerCommunicator::allReduce(
  const std::uint64_t* in, std::uint64_t* out, std::size_t n, ReduceOp op)
{
  this->reduceThrough<std::uint64_t, vtkTypeUInt64>(in, out, n, op);
}

void ControllerCommunicator::allReduce(const double* in, double* out, std::size_t n, ReduceOp op)
{
  this->reduceThrough<double, double>(in, out, n, op);
}

void ControllerCommunicator::broadcast(void* data, std::size_t bytes, int root)
{
  vtkMultiProcessController* c = this->controller();
  if (!c || c->GetNumberOfProcesses() < 2 || bytes == 0)
  {
    return;
  }
  // vtkIdType lengths: large buffers go in chunks.
  auto* p = static_cast<char*>(data);
  constexpr std::size_t chunk = static_cast<std::size_t>(std::numeric_limits<int>::max());
  for (std::size_t done = 0; done < bytes; done += chunk)
  {
    c->Broadcast(p + done, static_cast<vtkIdType>(std::min(chunk, bytes - done)), root);
  }
}

std::vector<std::uint32_t> ControllerCommunicator::allGather(const std::vector<std::uint32_t>& mine)
{
  vtkMultiProcessController* c = this->controller();
  if (!c || c->GetNumberOfProcesses() < 2)
  {
    return mine;
  }
  // Every allocation comes before the exchange it serves, and the ranks
  // agree on it first: a rank that could not hold its part would leave the
  // others in AllGather or AllGatherV.
  const int ranks = c->GetNumberOfProcesses();
  std::vector<long long> sizes;
  std::vector<vtkIdType> lengths, offsets;
  bool held = true;
  try
  {
    sizes.resize(static_cast<std::size_t>(ranks));
    lengths.resize(sizes.size());
    offsets.resize(sizes.size());
  }
  catch (const std::bad_alloc&)
  {
    held = false;
  }
  this->goOnTogether(held);
  const long long size = static_cast<long long>(mine.size());
  c->AllGather(&size, sizes.data(), 1);
  std::copy(sizes.begin(), sizes.end(), lengths.begin());
  for (std::size_t r = 1; r < offsets.size(); ++r)
  {
    offsets[r] = offsets[r - 1] + lengths[r - 1];
  }
  std::vector<std::uint32_t> all;
  try
  {
    all.resize(static_cast<std::size_t>(offsets.back() + lengths.back()));
  }
  catch (const std::bad_alloc&)
  {
    held = false;
  }
  this->goOnTogether(held);
  static_assert(sizeof(unsigned int) == sizeof(std::uint32_t), "32-bit words");
  // (A rank with nothing to send still passes a valid pointer.)
  unsigned int none = 0;
  unsigned int dummy = 0;
  c->AllGatherV(mine.empty() ? &none : reinterpret_cast<const unsigned int*>(mine.data()),
    all.empty() ? &dummy : reinterpret_cast<unsigned int*>(all.data()),
    static_cast<vtkIdType>(mine.size()), lengths.data(), offsets.data());
  return all;
}

void requestThisRanksPiece(vtkInformation* info)
{
  const ControllerCommunicator ranks;
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), ranks.rank());
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), ranks.size());
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}

} // namespace vtkhelpers
} // namespace gve
