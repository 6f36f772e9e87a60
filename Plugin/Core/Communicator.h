// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gve
{

/// Ends a section of collectives on every rank together when a rank ran out
/// of memory (see collectively() in VoxelPieces.h): thrown where the ranks
/// agreed that one of them cannot go on. `here`: this rank is the one.
struct CollectiveAbandoned : std::runtime_error
{
  explicit CollectiveAbandoned(bool here = false)
    : std::runtime_error(
        here ? "not enough memory on this rank" : "another rank had not enough memory")
    , here(here)
  {
  }
  bool here;
};

enum class ReduceOp
{
  Sum,
  Min,
  Max
};

/// The collectives the ranks of a parallel run take part in: every rank
/// makes the same calls in the same order (a rank that skipped one would
/// leave the others waiting). The plugin implements it once over VTK's
/// vtkMultiProcessController (Plugin/VTKAdapters/ControllerCommunicator); the core's
/// decisions take it, so the tests run them on a SerialCommunicator or on
/// threads (ThreadCommunicator) instead of MPI.
class Communicator
{
public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool distributed() const { return size() > 1; }

  virtual void allReduce(const std::int64_t* in, std::int64_t* out, std::size_t n, ReduceOp op) = 0;
  virtual void allReduce(
    const std::uint64_t* in, std::uint64_t* out, std::size_t n, ReduceOp op) = 0;
  virtual void allReduce(const double* in, double* out, std::size_t n, ReduceOp op) = 0;
  /// root's bytes to every rank (data's size must agree on every rank).
  virtual void broadcast(void* data, std::size_t bytes, int root) = 0;
  /// Every rank's words concatenated in rank order, on every rank (the
  /// lengths may differ). It first agrees (all()) that every rank can go
  /// on and that every rank holds the memory it needs, before each exchange:
  /// when one cannot, every rank throws CollectiveAbandoned, so none waits.
  virtual std::vector<std::uint32_t> allGather(const std::vector<std::uint32_t>& mine) = 0;

  /// Convenience: one value over the ranks.
  std::int64_t allReduce(std::int64_t value, ReduceOp op)
  {
    std::int64_t out = value;
    this->allReduce(&value, &out, 1, op);
    return out;
  }
  /// Whether any rank's flag is set.
  bool any(bool flag) { return this->allReduce(flag ? 1 : 0, ReduceOp::Max) != 0; }
  /// Whether every rank's flag is set.
  bool all(bool flag) { return this->allReduce(flag ? 1 : 0, ReduceOp::Min) != 0; }
  /// The agreement before an exchange: every rank says whether it can go on
  /// (held: its buffers are there); when one cannot, every rank throws
  /// CollectiveAbandoned (here on that rank), so none waits in the exchange.
  void goOnTogether(bool held)
  {
    if (!this->all(held))
    {
      throw CollectiveAbandoned(!held);
    }
  }
  /// root's text to every rank.
  void broadcast(std::string& text, int root);
};

/// One process: every collective is the identity.
class SerialCommunicator final : public Communicator
{
public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void allReduce(const std::int64_t* in, std::int64_t* out, std::size_t n, ReduceOp) override;
  void allReduce(const std::uint64_t* in, std::uint64_t* out, std::size_t n, ReduceOp) override;
  void allReduce(const double* in, double* out, std::size_t n, ReduceOp) override;
  void broadcast(void*, std::size_t, int) override {}
  std::vector<std::uint32_t> allGather(const std::vector<std::uint32_t>& mine) override
  {
    return mine;
  }
};

/// Ranks as threads of one process (for tests of the collectives'
/// decisions): make one ThreadGroup of n, then one ThreadCommunicator per
/// thread, rank 0..n-1.
class ThreadGroup
{
public:
  explicit ThreadGroup(int size);
  int size() const { return Size; }
  /// Every rank's bytes, once all n ranks have given theirs.
  std::vector<std::vector<unsigned char>> exchange(int rank, std::vector<unsigned char> mine);

private:
  int Size;
  std::mutex Mutex;
  std::condition_variable Done;
  int Arrived = 0;
  std::uint64_t Generation = 0;
  std::vector<std::vector<unsigned char>> Slots;
  std::vector<std::vector<unsigned char>> Last;
};

class ThreadCommunicator final : public Communicator
{
public:
  ThreadCommunicator(ThreadGroup& group, int rank)
    : Group(group)
    , Rank(rank)
  {
  }
  int rank() const override { return Rank; }
  int size() const override { return Group.size(); }
  void allReduce(const std::int64_t* in, std::int64_t* out, std::size_t n, ReduceOp op) override;
  void allReduce(const std::uint64_t* in, std::uint64_t* out, std::size_t n, ReduceOp op) override;
  void allReduce(const double* in, double* out, std::size_t n, ReduceOp op) override;
  void broadcast(void* data, std::size_t bytes, int root) override;
  std::vector<std::uint32_t> allGather(const std::vector<std::uint32_t>& mine) override;

private:
  template<typename T>
  void reduce(const T* in, T* out, std::size_t n, ReduceOp op);
  ThreadGroup& Group;
  int Rank;
};

/// What the ranks decide together at each update of the filter. Each
/// decision is a collective every rank must reach, so they are taken in one
/// all-reduce at one place; serial: this process's own answers.
struct RankLayout
{
  /// Some rank's input changed: the border planes are exchanged again.
  bool inputChanged = true;
  /// Every rank holds the extent asked of it, so the volume may be cropped
  /// to it: a reader that is not parallel (.mha, DICOM) gives rank 0 the
  /// whole volume and the others nothing, and cropping rank 0 to its piece
  /// dropped the rest of the volume from every picture.
  bool everyRankHoldsRequest = true;
  /// Some rank holds a proper piece of the volume (a parallel reader):
  /// voxel operations merge the ranks' pieces (VoxelPieces).
  bool volumeInPieces = false;
  /// This rank holds the whole volume (its own answer, not reduced).
  bool holdsWholeVolume = true;
};

/// The layout from this rank's answers: holdsWhole (its extent is the
/// whole extent), empty (it holds no voxel), holdsRequest (it holds the
/// extent asked of it), inputChanged.
RankLayout agreeOnLayout(
  Communicator& ranks, bool holdsWhole, bool empty, bool holdsRequest, bool inputChanged);

/// With rank 0 holding every voxel (a reader that is not parallel): rank
/// 0's outcome of a voxel operation (a refusal, or the number of regions it
/// made) for every rank.
void agreeWithRankZero(
  Communicator& ranks, std::optional<std::string>& error, std::size_t& regions);

/// The first rank (lowest) whose flag is set, or size() when none.
int firstRankWith(Communicator& ranks, bool flag);

} // namespace gve
