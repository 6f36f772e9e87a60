// SPDX-License-Identifier: BSD-3-Clause
// The ranks' decisions, run on threads instead of MPI processes.
#include "Communicator.h"
#include "ParallelReductions.h"

#include <gtest/gtest.h>

#include <functional>
#include <new>
#include <string>
#include <thread>

using namespace gve;

namespace
{

/// Runs body(communicator) on n threads, one rank each.
void onRanks(int n, const std::function<void(Communicator&)>& body)
{
  ThreadGroup group(n);
  std::vector<std::thread> threads;
  for (int r = 0; r < n; ++r)
  {
    threads.emplace_back(
      [&group, &body, r]
      {
        ThreadCommunicator ranks(group, r);
        body(ranks);
      });
  }
  for (auto& t : threads)
  {
    t.join();
  }
}

} // namespace

TEST(Communicator, ReductionsAndBroadcastsAgreeOnEveryRank)
{
  std::vector<std::int64_t> sums(4), mins(4);
  std::vector<double> maxima(4);
  std::vector<std::string> texts(4);
  std::vector<int> firsts(4), none(4);
  onRanks(4,
    [&](Communicator& c)
    {
      const int r = c.rank();
      sums[r] = c.allReduce(static_cast<std::int64_t>(r + 1), ReduceOp::Sum);
      mins[r] = c.allReduce(static_cast<std::int64_t>(10 - r), ReduceOp::Min);
      const double mine = 0.5 * r;
      c.allReduce(&mine, &maxima[r], 1, ReduceOp::Max);
      std::string text = r == 2 ? "from rank two" : "";
      c.broadcast(text, 2);
      texts[r] = text;
      firsts[r] = firstRankWith(c, r >= 1);
      none[r] = firstRankWith(c, false);
    });
  for (int r = 0; r < 4; ++r)
  {
    EXPECT_EQ(sums[r], 10);
    EXPECT_EQ(mins[r], 7);
    EXPECT_EQ(maxima[r], 1.5);
    EXPECT_EQ(texts[r], "from rank two");
    EXPECT_EQ(firsts[r], 1);
    EXPECT_EQ(none[r], 4);
  }
  SerialCommunicator serial;
  EXPECT_FALSE(serial.distributed());
  EXPECT_EQ(firstRankWith(serial, true), 0);
  EXPECT_TRUE(serial.all(true));
}

TEST(Communicator, TheLayoutIsOneAnswerForAllRanks)
{
  // A reader that is not parallel: rank 0 holds the whole volume, the
  // others nothing; rank 2's input changed.
  std::vector<RankLayout> serialReader(3);
  onRanks(3,
    [&](Communicator& c)
    {
      const int r = c.rank();
      serialReader[r] = agreeOnLayout(c, r == 0, r != 0, r == 0, r == 2);
    });
  for (int r = 0; r < 3; ++r)
  {
    EXPECT_TRUE(serialReader[r].inputChanged);
    EXPECT_FALSE(serialReader[r].everyRankHoldsRequest);
    EXPECT_FALSE(serialReader[r].volumeInPieces);
    EXPECT_EQ(serialReader[r].holdsWholeVolume, r == 0);
  }
  // A parallel reader: every rank a piece, none changed.
  std::vector<RankLayout> pieces(3);
  onRanks(
    3, [&](Communicator& c) { pieces[c.rank()] = agreeOnLayout(c, false, false, true, false); });
  for (const RankLayout& l : pieces)
  {
    EXPECT_FALSE(l.inputChanged);
    EXPECT_TRUE(l.everyRankHoldsRequest);
    EXPECT_TRUE(l.volumeInPieces);
  }
}

TEST(Communicator, RankZeroDecidesAVoxelOperationForEveryRank)
{
  std::vector<std::optional<std::string>> errors(3);
  std::vector<std::size_t> regions(3);
  onRanks(3,
    [&](Communicator& c)
    {
      const int r = c.rank();
      // Only rank 0 holds the voxels; the others guessed.
      std::optional<std::string> error;
      if (r == 0)
      {
        error = "region 4 has no voxels";
      }
      std::size_t made = r == 0 ? 0 : 5;
      agreeWithRankZero(c, error, made);
      errors[r] = error;
      regions[r] = made;
      // And a success after the refusal.
      std::optional<std::string> ok = r == 0 ? std::nullopt : std::optional<std::string>("guess");
      std::size_t three = r == 0 ? 3 : 0;
      agreeWithRankZero(c, ok, three);
      if (ok || three != 3)
      {
        regions[r] = 99;
      }
    });
  for (int r = 0; r < 3; ++r)
  {
    ASSERT_TRUE(errors[r].has_value());
    EXPECT_EQ(*errors[r], "region 4 has no voxels");
    EXPECT_EQ(regions[r], 0u);
  }
}

TEST(Communicator, PiecesReduceToTheOneProcessCountsMomentsAndRuns)
{
  std::vector<std::vector<std::uint64_t>> counts(3);
  std::vector<VoxelTally> tallies(3);
  std::vector<std::vector<CellMoments>> moments(3);
  std::vector<ValueRange> ranges(3);
  std::vector<std::vector<std::uint32_t>> gathered(3);
  onRanks(3,
    [&](Communicator& c)
    {
      const int r = c.rank();
      std::vector<std::uint64_t> mine{ static_cast<std::uint64_t>(r), 10, 0 };
      VoxelTally tally;
      tally.binned = 100 + static_cast<std::uint64_t>(r);
      tally.nonFinite = r == 1 ? 2 : 0;
      reduceCounts(c, mine, tally);
      counts[r] = mine;
      tallies[r] = tally;
      // Rank 1 holds no voxel of the cell: its empty moments take no part
      // in the bounds.
      std::vector<CellMoments> m(1);
      if (r != 1)
      {
        m[0].count = 2;
        m[0].sum = 10.0 * (r + 1);
        m[0].min = r == 0 ? -5.0 : 3.0;
        m[0].max = r == 0 ? 1.0 : 8.0;
        m[0].indexLow = { { r * 4.0, 0, 0 } };
        m[0].indexHigh = { { r * 4.0 + 3, 1, 1 } };
      }
      reduceMoments(c, m);
      moments[r] = m;
      ValueRange local;
      if (r != 2)
      {
        local.include(r == 0 ? -1.0 : 2.0);
      }
      ranges[r] = reduceRange(c, local);
      const int extent[6] = { 4 * r, 4 * r + 3, 0, 1, 0, 1 }, whole[6] = { 0, 11, 0, 1, 0, 1 };
      const VoxelPieces p = voxelPieces(c, extent, whole, { { 0, 4, 0, 2, 0, 2 } });
      std::vector<std::uint32_t> words(static_cast<std::size_t>(r), static_cast<std::uint32_t>(r));
      p.gather(words);
      gathered[r] = words;
      EXPECT_EQ(p.offset[0], 4 * r);
      EXPECT_EQ(p.wholeDims[0], 12);
    });
  for (int r = 0; r < 3; ++r)
  {
    EXPECT_EQ(counts[r], (std::vector<std::uint64_t>{ 3, 30, 0 }));
    EXPECT_EQ(tallies[r].binned, 303u);
    EXPECT_EQ(tallies[r].nonFinite, 2u);
    EXPECT_EQ(moments[r][0].count, 4.0);
    EXPECT_EQ(moments[r][0].sum, 40.0);
    EXPECT_EQ(moments[r][0].min, -5.0);
    EXPECT_EQ(moments[r][0].max, 8.0);
    EXPECT_EQ(moments[r][0].indexHigh[0], 11.0);
    EXPECT_TRUE(ranges[r].valid);
    EXPECT_EQ(ranges[r].min, -1.0);
    EXPECT_EQ(ranges[r].max, 2.0);
    EXPECT_EQ(gathered[r], (std::vector<std::uint32_t>{ 1, 2, 2 }));
  }
}

TEST(Communicator, ARankOutOfMemoryEndsTheCollectiveSectionOnEveryRank)
{
  // Under MPI a rank that ran out of memory in an operation used to leave
  // the other ranks waiting in the operation's next collective.
  for (const int failAfter : { 0, 1, 2 }) // before the first sum, between, after the last
  {
    std::vector<std::string> outcome(3);
    onRanks(3,
      [&](Communicator& c)
      {
        const int whole[6] = { 0, 5, 0, 0, 0, 0 };
        const VoxelPieces pieces = voxelPieces(c, whole, whole, { { 0, 6, 0, 1, 0, 1 } });
        try
        {
          const auto total = collectively(&pieces,
            [&]
            {
              std::vector<std::uint64_t> v{ 1 };
              for (int step = 0; step < 2; ++step)
              {
                if (c.rank() == 1 && failAfter == step)
                {
                  throw std::bad_alloc();
                }
                pieces.sum(v);
              }
              if (c.rank() == 1 && failAfter == 2)
              {
                throw std::bad_alloc();
              }
              return v[0];
            });
          outcome[c.rank()] = "total " + std::to_string(total);
        }
        catch (const std::bad_alloc&)
        {
          outcome[c.rank()] = "out of memory";
        }
        catch (const CollectiveAbandoned&)
        {
          outcome[c.rank()] = "abandoned";
        }
      });
    EXPECT_EQ(outcome, (std::vector<std::string>{ "abandoned", "out of memory", "abandoned" }))
      << "failing after " << failAfter << " sums";
  }
  std::vector<std::uint64_t> totals(2);
  onRanks(2,
    [&](Communicator& c)
    {
      const int whole[6] = { 0, 5, 0, 0, 0, 0 };
      const VoxelPieces pieces = voxelPieces(c, whole, whole, { { 0, 6, 0, 1, 0, 1 } });
      totals[c.rank()] = collectively(&pieces,
        [&]
        {
          std::vector<std::uint64_t> v{ 1 };
          pieces.sum(v);
          pieces.sum(v);
          return v[0];
        });
    });
  EXPECT_EQ(totals, (std::vector<std::uint64_t>{ 4, 4 }));
}

TEST(Communicator, RunStartsAreSummedOverPiecesOrTakenFromTheHolder)
{
  // The Materials start's counts: a parallel reader's pieces add up; with
  // the whole volume on rank 0 (a serial reader) every rank takes rank 0's.
  std::vector<std::vector<std::uint64_t>> summed(3), taken(3);
  onRanks(3,
    [&](Communicator& c)
    {
      const auto r = static_cast<std::uint64_t>(c.rank());
      std::vector<std::uint64_t> mine{ r + 1, 10 * r };
      agreeRunStarts(c, mine, true);
      summed[r] = mine;
      std::vector<std::uint64_t> held{ r == 0 ? 7u : 0u, r == 0 ? 5u : 99u };
      agreeRunStarts(c, held, false);
      taken[r] = held;
    });
  for (int r = 0; r < 3; ++r)
  {
    EXPECT_EQ(summed[r], (std::vector<std::uint64_t>{ 6, 30 }));
    EXPECT_EQ(taken[r], (std::vector<std::uint64_t>{ 7, 5 }));
  }
}
