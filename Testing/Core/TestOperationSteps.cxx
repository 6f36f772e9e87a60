// SPDX-License-Identifier: BSD-3-Clause
#include "OperationSteps.h"

#include <gtest/gtest.h>

using gve::OperationSteps;

TEST(OperationSteps, AnActionOnSeveralRegionsIsOneStep)
{
  OperationSteps s;
  s.follow({ "restore 0" });
  s.follow({ "restore 0", "split 0", "split 1" }); // one click on two regions
  EXPECT_EQ(s.stepCount(), 2u);
  EXPECT_EQ(s.lastStepSize(), 2u);
  // Taken back (the dock's Undo or Edit > Undo): the step goes as a whole.
  s.follow({ "restore 0" });
  EXPECT_EQ(s.stepCount(), 1u);
  EXPECT_EQ(s.lastStepSize(), 1u);
  // Redone: one step again.
  s.follow({ "restore 0", "split 0", "split 1" });
  EXPECT_EQ(s.lastStepSize(), 2u);
  // Reset.
  s.follow({});
  EXPECT_EQ(s.stepCount(), 0u);
  EXPECT_EQ(s.lastStepSize(), 0u);
}

TEST(OperationSteps, AListChangedElsewhereIsOneStepALine)
{
  OperationSteps s;
  s.follow({ "a", "b", "c" }); // appended at once: one step
  EXPECT_EQ(s.lastStepSize(), 3u);
  s.follow({ "a", "b" }); // cut inside that step
  EXPECT_EQ(s.stepCount(), 2u);
  EXPECT_EQ(s.lastStepSize(), 1u);
  s.follow({ "x", "y" }); // replaced (a loaded file)
  EXPECT_EQ(s.stepCount(), 2u);
  EXPECT_EQ(s.lastStepSize(), 1u);
}

TEST(OperationSteps, AListFoundOnAFilterIsOneStepALine)
{
  OperationSteps s;
  s.restart({ "split 0", "delete 1", "delete 2" });
  EXPECT_EQ(s.stepCount(), 3u);
  EXPECT_EQ(s.lastStepSize(), 1u);
  s.follow({ "split 0", "delete 1", "delete 2", "delete 3", "delete 4" });
  EXPECT_EQ(s.lastStepSize(), 2u);
}
