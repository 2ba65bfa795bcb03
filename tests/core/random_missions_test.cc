// Missions nobody chose (RandomMission): robots with bodies always converge
// in `umbra simulate` to a KKT point of the joint problem (checked
// independently), no two bodies ever overlap and H never falls. Point robots
// on the same missions either converge or are reported singular.
#include <gtest/gtest.h>

#include "../support/joint_kkt.h"
#include "umbra/core/contact_safety.h"
#include "umbra/core/random_mission.h"
#include "umbra/core/simulation.h"

namespace umbra {
namespace {

// H may drop by round-off only, relative to max(1, |H|).
constexpr double kHRoundoff = 1e-12;
// The KKT residual allowed, in multiples of tolerance·diameter(E).
constexpr double kKktSlack = 10.0;

class RandomMissions : public ::testing::TestWithParam<std::uint64_t> {};

void ExpectJointKktWithoutOverlapAndHNeverFalls(const Scenario& scenario) {
  Simulation sim(scenario);
  double previous_h = sim.evaluation().H;
  while (sim.time_s() < scenario.controller.max_time_s && sim.Step()) {
    ASSERT_GE(sim.evaluation().H, previous_h - kHRoundoff * std::max(1.0, std::abs(previous_h)))
        << "step " << sim.steps();
    previous_h = sim.evaluation().H;
  }
  ASSERT_TRUE(sim.converged()) << "not converged after " << sim.time_s() << " s";
  EXPECT_EQ(sim.overlaps(), 0);
  EXPECT_GE(sim.min_separation_m(), -1e-9 * scenario.region.Diameter());
  const double tolerance_m = scenario.controller.tolerance * scenario.region.Diameter();
  const test::JointKkt kkt = test::CheckJointKkt(scenario, sim.positions(), TouchingGap_m(scenario),
                                                 kKktSlack * tolerance_m);
  EXPECT_TRUE(kkt.kkt) << "worst residual " << kkt.worst_residual_m << " m with " << kkt.constraints
                       << " constraints";
}

TEST_P(RandomMissions, BodiesConvergeToAJointKktPointWithoutOverlapAndHNeverFalls) {
  ExpectJointKktWithoutOverlapAndHNeverFalls(RandomMission(GetParam(), RandomMissionOptions{}));
}

// Differential drives (hardware.model: unicycle, random start headings): the
// turn-rate limit slows the point robots without bending their steps.
TEST_P(RandomMissions, UnicyclesConvergeToAJointKktPointWithoutOverlapAndHNeverFalls) {
  RandomMissionOptions options;
  options.drive_model = DriveModel::kUnicycle;
  const Scenario scenario = RandomMission(GetParam(), options);
  ASSERT_EQ(scenario.hardware.model, DriveModel::kUnicycle);
  ExpectJointKktWithoutOverlapAndHNeverFalls(scenario);
}

TEST_P(RandomMissions, PointRobotsThatMeetAreReportedSingularAndStop) {
  Scenario scenario = RandomMission(GetParam(), RandomMissionOptions{});
  scenario.robot_radius_m = 0.0;
  for (RobotSpec& robot : scenario.robots) robot.radius_m.reset();
  Simulation sim(scenario);
  while (sim.time_s() < scenario.controller.max_time_s && sim.Step()) {
  }
  const bool met = sim.min_separation_m() <= 1e-9 * scenario.region.Diameter();
  EXPECT_EQ(sim.singular(), met) << "closest approach " << sim.min_separation_m() << " m";
  EXPECT_EQ(sim.coincident_pairs().empty(), !met);
  EXPECT_FALSE(sim.singular() && sim.converged());
  EXPECT_FALSE(sim.Step() && sim.singular());  // a singular run takes no further step
  RecordProperty("outcome",
                 sim.singular() ? "singular" : (sim.converged() ? "converged" : "not_converged"));
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomMissions, ::testing::Range<std::uint64_t>(1, 31));

}  // namespace
}  // namespace umbra
