// The fault schedule's executor (supervisor/src/fault_injector.h) on a fake
// fleet and a fake clock: what it does to the processes and when, how many
// agents it expects, and how it measures recovery.
#include "fault_injector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <utility>

#include "fleet_fake.h"

namespace umbra::supervisor {
namespace {

using test::FakeFleet;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

Fault Make(double at_s, FaultKind kind, int robot = 0) {
  Fault fault;
  fault.at_s = at_s;
  fault.kind = kind;
  fault.robot = RobotId(robot);
  return fault;
}

class FaultInjectorTest : public ::testing::Test {
 protected:
  // Ticks every 0.1 s on one clock, up to (not including) to_s, with the
  // team converged or not.
  void Tick(FaultInjector* injector, double to_s, bool converged) {
    for (; 0.1 * ticks_ < to_s - 1e-9; ++ticks_) injector->OnTick(0.1 * ticks_, converged);
  }

  int ticks_ = 0;

  FakeFleet fleet_;
  std::vector<std::pair<double, double>> losses_sent_;
  FaultInjector::SendLoss send_loss_ = [this](double cmd, double pose) {
    losses_sent_.emplace_back(cmd, pose);
  };
  std::filesystem::path events_path_ =
      test::EventsFile(::testing::UnitTest::GetInstance()->current_test_info()->name());
  report::CsvLog events_{events_path_, "t,event,target,detail"};
};

TEST_F(FaultInjectorTest, ExecutesEachFaultAtItsTimeOnItsTarget) {
  Scenario scenario = test::FourRobots();
  Fault pause = Make(2.0, FaultKind::kPause, 3);
  pause.for_s = 1.5;
  Fault loss = Make(4.0, FaultKind::kLoss);
  loss.cmd_loss = 0.3;
  loss.pose_loss = 0.1;
  scenario.faults = {Make(1.0, FaultKind::kKill, 2),    pause,
                     Make(3.0, FaultKind::kRestart, 2), loss,
                     Make(5.0, FaultKind::kKillSim),    Make(6.0, FaultKind::kRestartSim)};
  scenario.Validate();
  FaultInjector injector(scenario, fleet_, send_loss_, events_, 1.0);

  EXPECT_EQ(injector.expected_agents(), 4u);
  Tick(&injector, 0.95, false);
  EXPECT_TRUE(fleet_.Take().empty()) << "nothing is due before 1 s";
  Tick(&injector, 1.05, false);
  EXPECT_THAT(fleet_.Take(), ElementsAre("signal 2 " + std::to_string(SIGKILL)));
  EXPECT_EQ(injector.expected_agents(), 3u);
  Tick(&injector, 2.05, false);
  EXPECT_THAT(fleet_.Take(), ElementsAre("signal 3 " + std::to_string(SIGSTOP)));
  EXPECT_EQ(injector.expected_agents(), 2u) << "robot 2 killed, robot 3 paused";
  Tick(&injector, 3.05, false);
  EXPECT_THAT(fleet_.Take(), ElementsAre("start 2"));
  EXPECT_EQ(injector.expected_agents(), 3u);
  Tick(&injector, 3.45, false);
  EXPECT_TRUE(fleet_.Take().empty()) << "the pause lasts 1.5 s";
  Tick(&injector, 3.55, false);
  EXPECT_THAT(fleet_.Take(), ElementsAre("signal 3 " + std::to_string(SIGCONT)));
  EXPECT_EQ(injector.expected_agents(), 4u);
  Tick(&injector, 5.05, false);
  EXPECT_THAT(losses_sent_, ElementsAre(std::make_pair(0.3, 0.1)));
  EXPECT_THAT(fleet_.Take(), ElementsAre("signal sim " + std::to_string(SIGKILL)));
  EXPECT_FALSE(injector.done());
  Tick(&injector, 6.05, false);
  EXPECT_THAT(fleet_.Take(), ElementsAre("start sim"));
  EXPECT_TRUE(injector.done());

  const std::vector<std::string> rows = test::DataLines(events_path_);
  ASSERT_EQ(rows.size(), 7u) << "six faults and one resume";
  EXPECT_THAT(rows[0], HasSubstr(",fault,2,kill robot 2"));
  EXPECT_THAT(rows[3], HasSubstr(",resume,3,SIGCONT"));
  EXPECT_THAT(rows[4], HasSubstr(",fault,sim,loss cmd 0.3 pose 0.1"));
}

TEST_F(FaultInjectorTest, RecoveryRunsFromTheFaultToTheStartOfAConvergedStreakHeldForHoldS) {
  Scenario scenario = test::FourRobots();
  scenario.faults = {Make(5.0, FaultKind::kKill, 1)};
  scenario.Validate();
  FaultInjector injector(scenario, fleet_, send_loss_, events_, 3.0);
  Tick(&injector, 5.0, true);
  Tick(&injector, 12.0, false);  // the kill broke convergence for 7 s
  Tick(&injector, 13.0, true);
  Tick(&injector, 13.5, false);  // a streak too short to count
  Tick(&injector, 16.4, true);
  EXPECT_TRUE(injector.Report()[0]["recovered_at_s"].is_null()) << "2.9 s of the 3 s hold";
  Tick(&injector, 17.0, true);
  const nlohmann::json report = injector.Report();
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NEAR(report[0]["executed_at_s"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(report[0]["recovered_at_s"].get<double>(), 13.5, 1e-9);
  EXPECT_NEAR(report[0]["recovery_s"].get<double>(), 8.5, 1e-9);
  const std::vector<std::string> rows = test::DataLines(events_path_);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_THAT(rows[1], HasSubstr(",recovered,team,kill robot 1 after 8.5"));
}

TEST_F(FaultInjectorTest, AFaultThatNeverBreaksConvergenceRecoversInZeroSecondsAfterItSettles) {
  Scenario scenario = test::FourRobots();
  Fault pause = Make(2.0, FaultKind::kPause, 4);
  pause.for_s = 4.0;
  scenario.faults = {Make(1.0, FaultKind::kLoss), pause};
  scenario.Validate();
  FaultInjector injector(scenario, fleet_, send_loss_, events_, 2.0);
  Tick(&injector, 5.0, true);
  nlohmann::json report = injector.Report();
  EXPECT_NEAR(report[0]["recovery_s"].get<double>(), 0.0, 1e-9)
      << "the loss never broke the streak";
  EXPECT_TRUE(report[1]["recovered_at_s"].is_null())
      << "a pause is settled only when it ends, at 6 s";
  Tick(&injector, 7.9, true);
  EXPECT_TRUE(injector.Report()[1]["recovered_at_s"].is_null())
      << "held 1.9 s of 2 s after the pause";
  Tick(&injector, 8.5, true);
  report = injector.Report();
  EXPECT_NEAR(report[1]["recovered_at_s"].get<double>(), 6.0, 1e-6);
  EXPECT_NEAR(report[1]["recovery_s"].get<double>(), 0.0, 1e-6);
}

TEST_F(FaultInjectorTest, AFaultNotYetDueIsReportedAsNotExecuted) {
  Scenario scenario = test::FourRobots();
  scenario.faults = {Make(1.0, FaultKind::kKill, 1), Make(50.0, FaultKind::kRestart, 1)};
  scenario.Validate();
  FaultInjector injector(scenario, fleet_, send_loss_, events_, 1.0);
  Tick(&injector, 10.0, true);
  const nlohmann::json report = injector.Report();
  EXPECT_FALSE(report[0]["executed_at_s"].is_null());
  EXPECT_TRUE(report[1]["executed_at_s"].is_null());
  EXPECT_TRUE(report[1]["recovery_s"].is_null());
  EXPECT_FALSE(injector.done());
}

}  // namespace
}  // namespace umbra::supervisor
