#include "umbra/agent/startup_hold.h"

#include <gtest/gtest.h>

namespace umbra::agent {
namespace {

constexpr double kPeriod_s = 0.05;

TEST(StartupHold, HoldsUntilTheTeamIsHeardAndTwoPeriodsPass) {
  StartupHold hold(30.0);
  hold.Restart(10.0, 3, kPeriod_s);
  hold.NoteHeard(2, 10.5);
  EXPECT_FALSE(hold.Released(10.6));
  hold.NoteHeard(3, 11.0);
  EXPECT_EQ(hold.team_heard_at_s(), 11.0);
  EXPECT_FALSE(hold.Released(11.05));
  EXPECT_TRUE(hold.Released(11.125));
  EXPECT_TRUE(hold.team_heard());
}

// A dead robot must not keep the team waiting.
TEST(StartupHold, ReleasesAfterTheWaitWithoutHearingEveryone) {
  StartupHold hold(5.0);
  hold.Restart(0.0, 4, kPeriod_s);
  hold.NoteHeard(3, 1.0);
  EXPECT_FALSE(hold.Released(4.9));
  EXPECT_TRUE(hold.Released(5.0));
  EXPECT_FALSE(hold.team_heard_at_s());
}

// Negative: 10 s plus 0.3 s per robot (TeamTiming::kAgentStartupWait).
TEST(StartupHold, TheDefaultWaitGrowsWithTheTeam) {
  StartupHold hold;
  hold.Restart(0.0, 100, kPeriod_s);
  EXPECT_FALSE(hold.Released(39.9));
  EXPECT_TRUE(hold.Released(40.0));
}

TEST(StartupHold, WaitsForTheStartTimeOnceHeard) {
  StartupHold hold(30.0);
  hold.Restart(0.0, 1, kPeriod_s);
  hold.SetStartTime(3.0);
  hold.NoteHeard(1, 0.0);
  EXPECT_FALSE(hold.Released(1.0));
  EXPECT_TRUE(hold.team_heard());
  EXPECT_TRUE(hold.BeforeStart(2.99));
  EXPECT_FALSE(hold.BeforeStart(3.0));
  // Two periods more, so the peers' first states of the run have arrived.
  EXPECT_FALSE(hold.Released(3.05));
  EXPECT_TRUE(hold.Released(3.11));
}

// A restarted agent gets the team's old start time: no hold beyond hearing.
TEST(StartupHold, AStartInThePastHoldsOnlyUntilTheTeamIsHeard) {
  StartupHold hold(30.0);
  hold.Restart(100.0, 2, kPeriod_s);
  hold.SetStartTime(40.0);
  EXPECT_FALSE(hold.BeforeStart(100.0));
  hold.NoteHeard(2, 100.5);
  EXPECT_FALSE(hold.Released(100.55));
  EXPECT_TRUE(hold.Released(100.61));
}

TEST(StatePacer, BeforeTheStartPublishesOnceAnInterval) {
  StatePacer pacer(0.5);
  EXPECT_TRUE(pacer.Due(0.0, true));
  EXPECT_FALSE(pacer.Due(0.05, true));
  EXPECT_FALSE(pacer.Due(0.45, true));
  EXPECT_TRUE(pacer.Due(0.5, true));
  EXPECT_FALSE(pacer.Due(0.55, true));
}

TEST(StatePacer, OnceStartedPublishesEveryStep) {
  StatePacer pacer(0.5);
  EXPECT_TRUE(pacer.Due(0.0, true));
  EXPECT_TRUE(pacer.Due(0.05, false));
  EXPECT_TRUE(pacer.Due(0.10, false));
  EXPECT_TRUE(pacer.Due(0.15, false));
}

TEST(StatePacer, AZeroIntervalPublishesEveryStepBeforeTheStartToo) {
  StatePacer pacer(0.0);
  EXPECT_TRUE(pacer.Due(0.0, true));
  EXPECT_TRUE(pacer.Due(0.05, true));
}

TEST(StartupHold, ANewMissionStartsTheHoldAgain) {
  StartupHold hold(30.0);
  hold.Restart(0.0, 1, kPeriod_s);
  hold.NoteHeard(1, 0.0);
  ASSERT_TRUE(hold.Released(1.0));
  hold.Restart(2.0, 2, kPeriod_s);
  EXPECT_FALSE(hold.team_heard());
  EXPECT_FALSE(hold.team_heard_at_s());
  EXPECT_FALSE(hold.Released(2.5));
}

// A restarted agent gets the team's old start time: robots it never heard
// may have moved since then, not only since its own mission arrived.
TEST(StartupHold, UnheardRobotsMayHaveMovedSinceTheEarlierOfArrivalAndStart) {
  StartupHold hold(30.0);
  hold.Restart(50.0, 2, kPeriod_s);
  EXPECT_EQ(hold.UnheardSince_s(), 50.0);
  hold.SetStartTime(20.0);
  EXPECT_EQ(hold.UnheardSince_s(), 20.0);
  hold.SetStartTime(60.0);
  EXPECT_EQ(hold.UnheardSince_s(), 50.0);
}

}  // namespace
}  // namespace umbra::agent
