// SPDX-License-Identifier: BSD-3-Clause
#include "Communicator.h"

#include <algorithm>
#include <cstring>
#include <new>

namespace gve
{

void Communicator::broadcast(std::string& text, int root)
{
  std::uint64_t size = text.size();
  this->broadcast(&size, sizeof size, root);
  text.resize(static_cast<std::size_t>(size));
  if (size > 0)
  {
    this->broadcast(&text[0], text.size(), root);
  }
}

void SerialCommunicator::allReduce(
  const std::int64_t* in, std::int64_t* out, std::size_t n, ReduceOp)
{
  std::copy(in, in + n, out);
}

void SerialCommunicator::allReduce(
  const std::uint64_t* in, std::uint64_t* out, std::size_t n, ReduceOp)
{
  std::copy(in, in + n, out);
}

void SerialCommunicator::allReduce(const double* in, double* out, std::size_t n, ReduceOp)
{
  std::copy(in, in + n, out);
}

//------------------------------------------------------------------------------
ThreadGroup::ThreadGroup(int size)
  : Size(std::max(1, size))
  , Slots(static_cast<std::size_t>(Size))
{
}

std::vector<std::vector<unsigned char>> ThreadGroup::exchange(
  int rank, std::vector<unsigned char> mine)
{
  std::unique_lock<std::mutex> lock(Mutex);
  Slots[static_cast<std::size_t>(rank)] = std::move(mine);
  if (++Arrived == Size)
  {
    // The round is complete: every rank reads this round's copy, which the
    // next round cannot replace before all of them gave theirs again.
    Last = Slots;
    Arrived = 0;
    ++Generation;
    Done.notify_all();
    return Last;
  }
  const std::uint64_t round = Generation;
  Done.wait(lock, [&] { return Generation != round; });
  return Last;
}

template<typename T>
void ThreadCommunicator::reduce(const T* in, T* out, std::size_t n, ReduceOp op)
{
  std::vector<unsigned char> mine(n * sizeof(T));
  if (n > 0)
  {
    std::memcpy(mine.data(), in, mine.size());
  }
  const auto all = Group.exchange(Rank, std::move(mine));
  for (std::size_t i = 0; i < n; ++i)
  {
    T acc{};
    for (std::size_t r = 0; r < all.size(); ++r)
    {
      T v;
      std::memcpy(&v, all[r].data() + i * sizeof(T), sizeof(T));
      acc = r == 0                ? v
            : op == ReduceOp::Sum ? acc + v
            : op == ReduceOp::Min ? std::min(acc, v)
                                  : std::max(acc, v);
    }
    out[i] = acc;
  }
}

void ThreadCommunicator::allReduce(
  const std::int64_t* in, std::int64_t* out, std::size_t n, ReduceOp op)
{
  this->reduce(in, out, n, op);
}

void ThreadCommunicator::allReduce(
  const std::uint64_t* in, std::uint64_t* out, std::size_t n, ReduceOp op)
{
  this->reduce(in, out, n, op);
}

void ThreadCommunicator::allReduce(const double* in, double* out, std::size_t n, ReduceOp op)
{
  this->reduce(in, out, n, op);
}

void ThreadCommunicator::broadcast(void* data, std::size_t bytes, int root)
{
  std::vector<unsigned char> mine;
  if (Rank == root)
  {
    mine.assign(static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + bytes);
  }
  const auto all = Group.exchange(Rank, std::move(mine));
  const auto& theirs = all[static_cast<std::size_t>(root)];
  std::memcpy(data, theirs.data(), std::min(bytes, theirs.size()));
}

std::vector<std::uint32_t> ThreadCommunicator::allGather(const std::vector<std::uint32_t>& mine)
{
  std::vector<unsigned char> bytes;
  bool held = true;
  try
  {
    bytes.resize(mine.size() * sizeof(std::uint32_t));
  }
  catch (const std::bad_alloc&)
  {
    held = false;
  }
  this->goOnTogether(held);
  if (!bytes.empty())
  {
    std::memcpy(bytes.data(), mine.data(), bytes.size());
  }
  const auto all = Group.exchange(Rank, std::move(bytes));
  std::vector<std::uint32_t> out;
  for (const auto& theirs : all)
  {
    const std::size_t n = theirs.size() / sizeof(std::uint32_t);
    const std::size_t at = out.size();
    out.resize(at + n);
    if (n > 0)
    {
      std::memcpy(out.data() + at, theirs.data(), n * sizeof(std::uint32_t));
    }
  }
  return out;
}

//------------------------------------------------------------------------------
RankLayout agreeOnLayout(
  Communicator& ranks, bool holdsWhole, bool empty, bool holdsRequest, bool inputChanged)
{
  RankLayout here;
  here.holdsWholeVolume = holdsWhole;
  here.inputChanged = inputChanged;
  here.everyRankHoldsRequest = holdsRequest;
  // Rank 0 counts as a piece even when empty: a parallel reader that gave
  // it nothing still splits the volume.
  here.volumeInPieces = !holdsWhole && (ranks.rank() == 0 || !empty);
  if (!ranks.distributed())
  {
    return here;
  }
  // All three as "any rank" flags: the maximum over the ranks.
  const std::int64_t mine[3] = { here.inputChanged, !here.everyRankHoldsRequest,
    here.volumeInPieces };
  std::int64_t any[3] = { 0, 0, 0 };
  ranks.allReduce(mine, any, 3, ReduceOp::Max);
  RankLayout all = here;
  all.inputChanged = any[0] != 0;
  all.everyRankHoldsRequest = any[1] == 0;
  all.volumeInPieces = any[2] != 0;
  return all;
}

void agreeWithRankZero(Communicator& ranks, std::optional<std::string>& error, std::size_t& regions)
{
  std::int64_t header[2] = { error ? 1 : 0, static_cast<std::int64_t>(regions) };
  ranks.broadcast(header, sizeof header, 0);
  regions = static_cast<std::size_t>(header[1]);
  if (header[0] == 0)
  {
    error.reset();
    return;
  }
  std::string text = error ? *error : std::string();
  ranks.broadcast(text, 0);
  error = text;
}

int firstRankWith(Communicator& ranks, bool flag)
{
  return static_cast<int>(
    ranks.allReduce(flag ? ranks.rank() : static_cast<std::int64_t>(ranks.size()), ReduceOp::Min));
}

} // namespace gve
