// The silent-agent restarter (supervisor/src/silent_restart.h) on a fake
// fleet and a fake clock: who is restarted, when, how often, and who never is.
#include "silent_restart.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fleet_fake.h"

namespace umbra::supervisor {
namespace {

using test::FakeFleet;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

class SilentAgentRestarterTest : public ::testing::Test {
 protected:
  SilentAgentRestarter Make(const Scenario& scenario, double after_s, int max_restarts) {
    return SilentAgentRestarter(
        scenario, fleet_, [this] { return heard_; }, events_, after_s, max_restarts,
        [this] { return clock_s_; });
  }
  // Advances the fake clock to `t_s` in 0.5 s ticks and returns the calls made.
  std::vector<std::string> RunUntil(SilentAgentRestarter* restarter, double t_s) {
    while (clock_s_ < t_s - 1e-9) {
      clock_s_ += 0.5;
      restarter->OnTick(clock_s_ - 100.0);
    }
    return fleet_.Take();
  }

  FakeFleet fleet_;
  std::set<RobotId> heard_;
  double clock_s_ = 100.0;  // the restarter counts from its construction
  std::filesystem::path events_path_ =
      test::EventsFile(::testing::UnitTest::GetInstance()->current_test_info()->name());
  report::CsvLog events_{events_path_, "t,event,target,detail"};
};

TEST_F(SilentAgentRestarterTest,
       RestartsOnlyAgentsNeverHeardAfterTheirGraceAndAtMostMaxRestartsTimes) {
  Scenario scenario = test::FourRobots();
  scenario.Validate();
  SilentAgentRestarter restarter = Make(scenario, 10.0, 2);
  heard_ = {RobotId(1), RobotId(2)};
  EXPECT_THAT(RunUntil(&restarter, 109.5), IsEmpty()) << "9.5 s of a 10 s grace";
  EXPECT_THAT(RunUntil(&restarter, 110.0),
              ElementsAre("terminate 3 1000 ms", "start 3", "terminate 4 1000 ms", "start 4"));
  heard_.insert(RobotId(3));  // the restarted agent 3 is heard
  EXPECT_THAT(RunUntil(&restarter, 119.5), IsEmpty()) << "the grace runs again from the restart";
  EXPECT_THAT(RunUntil(&restarter, 120.0), ElementsAre("terminate 4 1000 ms", "start 4"));
  EXPECT_THAT(RunUntil(&restarter, 200.0), IsEmpty()) << "robot 4 had its 2 restarts";

  const std::vector<std::string> rows = test::DataLines(events_path_);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_THAT(rows[0], HasSubstr("10,restart_silent,3,not heard 10"));
  EXPECT_THAT(rows[2], HasSubstr("20,restart_silent,4,"));
}

TEST_F(SilentAgentRestarterTest, LeavesAloneRobotsTheFaultScheduleSilencesAndAgentsHeardOnce) {
  Scenario scenario = test::FourRobots();
  Fault kill;
  kill.at_s = 1.0;
  kill.kind = FaultKind::kKill;
  kill.robot = RobotId(2);
  Fault pause;
  pause.at_s = 2.0;
  pause.kind = FaultKind::kPause;
  pause.robot = RobotId(4);
  pause.for_s = 30.0;
  scenario.faults = {kill, pause};
  scenario.Validate();
  SilentAgentRestarter restarter = Make(scenario, 5.0, 3);
  heard_ = {RobotId(1)};
  EXPECT_THAT(RunUntil(&restarter, 101.0), IsEmpty());
  heard_.clear();  // robot 1 falls silent later: that is the monitor's business
  EXPECT_THAT(RunUntil(&restarter, 105.0), ElementsAre("terminate 3 1000 ms", "start 3"));
  EXPECT_THAT(RunUntil(&restarter, 130.0),
              ElementsAre("terminate 3 1000 ms", "start 3", "terminate 3 1000 ms", "start 3"));
}

TEST_F(SilentAgentRestarterTest, ATeamHeardInTimeIsNeverTouched) {
  Scenario scenario = test::FourRobots();
  scenario.Validate();
  SilentAgentRestarter restarter = Make(scenario, 3.0, 2);
  EXPECT_THAT(RunUntil(&restarter, 102.5), IsEmpty());
  heard_ = {RobotId(1), RobotId(2), RobotId(3), RobotId(4)};
  EXPECT_THAT(RunUntil(&restarter, 500.0), IsEmpty());
  EXPECT_THAT(test::DataLines(events_path_), IsEmpty());
}

}  // namespace
}  // namespace umbra::supervisor
