#include "umbra/agent/duplicate_id_guard.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace umbra::agent {
namespace {

constexpr double kWindow_s = 2.0;

// An agent that has not published yet yields to anyone already running.
TEST(DuplicateIdGuard, ANewcomerYieldsToAnAgentThatAlreadyRuns) {
  const DuplicateIdGuard guard("b|1", kWindow_s);
  EXPECT_TRUE(guard.MustYield(1, "c|1", 0.0));
}

TEST(DuplicateIdGuard, DuringStartUpTheAgentThatSentMoreStatesKeepsTheId) {
  DuplicateIdGuard guard("b|1", kWindow_s);
  guard.OnPublished(1, 10.0);
  guard.OnPublished(5, 10.25);
  EXPECT_TRUE(guard.MustYield(6, "z|1", 10.3));   // it ran longer
  EXPECT_FALSE(guard.MustYield(4, "a|1", 10.3));  // it is the newcomer
}

TEST(DuplicateIdGuard, ATieGoesToTheSmallerWriterGuid) {
  DuplicateIdGuard guard("b|1", kWindow_s);
  guard.OnPublished(3, 0.0);
  EXPECT_TRUE(guard.MustYield(3, "a|1", 0.5));
  EXPECT_FALSE(guard.MustYield(3, "c|1", 0.5));
}

// The window runs from the first published state, in seconds, whatever the
// control rate (it used to be 40 steps: 2 s at 20 Hz, 8 s at 5 Hz).
TEST(DuplicateIdGuard, AfterTheStartUpWindowForeignStatesAreIgnored) {
  DuplicateIdGuard guard("b|1", kWindow_s);
  guard.OnPublished(1, 100.0);
  guard.OnPublished(2, 101.0);
  EXPECT_TRUE(guard.Starting(102.0));
  EXPECT_TRUE(guard.MustYield(1000, "a|1", 102.0));
  EXPECT_FALSE(guard.Starting(102.01));
  EXPECT_FALSE(guard.MustYield(1000, "a|1", 102.01));
}

TEST(DuplicateIdGuard, RefusesANegativeWindow) {
  EXPECT_THROW(DuplicateIdGuard("b|1", -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace umbra::agent
