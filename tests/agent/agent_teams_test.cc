// Teams of AgentCores on missions nobody chose (RandomMission), stepped
// together on one-period-old states of each other and driving the simulated
// hardware with 10% command and pose loss (lockstep_team.h): no two bodies
// ever overlap, a team that converges ends at a KKT point of the joint
// problem, and nearly every team converges within the mission's budget.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <tuple>

#include "../support/joint_kkt.h"
#include "../support/lockstep_team.h"
#include "umbra/core/contact_safety.h"
#include "umbra/core/random_mission.h"

namespace umbra::agent {
namespace {

constexpr std::uint64_t kFirstSeed = 1;
constexpr std::uint64_t kLastSeed = 30;
constexpr double kLoss = 0.1;
// Teams that must converge within max_time_s (300 s). Seeds 8 and 22 do not
// yet: slow, not stuck (docs/paper.md, "Agents on random missions").
constexpr int kMustConverge = 28;

struct TeamRun {
  Scenario scenario;
  test::LockstepResult result;
};

// A seed's run, once per process (ctest runs each test in its own).
// `max_accel_mps2` > 0 replaces the mission's acceleration limit.
const TeamRun& RunOf(std::uint64_t seed, DriveModel model = DriveModel::kSingleIntegrator,
                     double max_accel_mps2 = 0.0) {
  static std::map<std::tuple<std::uint64_t, DriveModel, double>, TeamRun> runs;
  const auto key = std::tuple(seed, model, max_accel_mps2);
  if (!runs.count(key)) {
    RandomMissionOptions options;
    options.drive_model = model;
    Scenario scenario = RandomMission(seed, options);
    if (max_accel_mps2 > 0.0) scenario.hardware.max_accel_mps2 = max_accel_mps2;
    runs[key] = {scenario, test::RunLockstepTeam(scenario, kLoss, seed)};
  }
  return runs.at(key);
}

void ExpectNoOverlapAndJointKktWhenConverged(const TeamRun& run) {
  const double diameter_m = run.scenario.region.Diameter();
  EXPECT_EQ(run.result.separations.overlaps, 0u);
  EXPECT_GE(run.result.separations.min_separation_m, -1e-9 * diameter_m);
  if (!run.result.converged) return;  // counted by the tallies
  const double tolerance_m = run.scenario.controller.tolerance * diameter_m;
  const test::JointKkt kkt = test::CheckJointKkt(run.scenario, run.result.positions,
                                                 TouchingGap_m(run.scenario), 10.0 * tolerance_m);
  EXPECT_TRUE(kkt.kkt) << "worst residual " << kkt.worst_residual_m << " m";
}

class AgentTeams : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(AgentTeams, NeverOverlapAndEndAtAJointKktPointWhenConverged) {
  const TeamRun& run = RunOf(GetParam());
  RecordProperty("converged", run.result.converged ? "yes" : "no");
  RecordProperty("time_s", std::to_string(run.result.time_s));
  ExpectNoOverlapAndJointKktWhenConverged(run);
}

INSTANTIATE_TEST_SUITE_P(Seeds, AgentTeams,
                         ::testing::Range<std::uint64_t>(kFirstSeed, kLastSeed + 1));

// How many teams of seeds first..last converged, and the seeds that did not.
struct Tally {
  int converged = 0;
  std::string not_converged;
};

Tally CountConverged(std::uint64_t first, std::uint64_t last, DriveModel model,
                     double max_accel_mps2 = 0.0) {
  Tally tally;
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    if (RunOf(seed, model, max_accel_mps2).result.converged)
      ++tally.converged;
    else
      tally.not_converged += " " + std::to_string(seed);
  }
  return tally;
}

TEST(AgentTeamsTally, MostConvergeWithinTheBudget) {
  const Tally tally = CountConverged(kFirstSeed, kLastSeed, DriveModel::kSingleIntegrator);
  EXPECT_GE(tally.converged, kMustConverge)
      << "not converged within max_time_s:" << tally.not_converged;
  RecordProperty("converged", std::to_string(tally.converged));
  RecordProperty("not_converged", tally.not_converged);
}

}  // namespace
}  // namespace umbra::agent

namespace umbra::agent {
namespace {

// Differential drives (hardware.model: unicycle): the bridge turns each
// command into (v, ω) under its turn-rate limit.
constexpr std::uint64_t kLastUnicycleSeed = 10;
constexpr int kUnicyclesMustConverge = 9;  // seed 8 does not yet, as above

class UnicycleTeams : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(UnicycleTeams, NeverOverlapAndEndAtAJointKktPointWhenConverged) {
  const TeamRun& run = RunOf(GetParam(), DriveModel::kUnicycle);
  ASSERT_EQ(run.scenario.hardware.model, DriveModel::kUnicycle);
  RecordProperty("converged", run.result.converged ? "yes" : "no");
  ExpectNoOverlapAndJointKktWhenConverged(run);
}

INSTANTIATE_TEST_SUITE_P(Seeds, UnicycleTeams,
                         ::testing::Range<std::uint64_t>(kFirstSeed, kLastUnicycleSeed + 1));

TEST(UnicycleTeamsTally, MostConvergeWithinTheBudget) {
  const Tally tally = CountConverged(kFirstSeed, kLastUnicycleSeed, DriveModel::kUnicycle);
  EXPECT_GE(tally.converged, kUnicyclesMustConverge)
      << "not converged within max_time_s:" << tally.not_converged;
}

}  // namespace
}  // namespace umbra::agent

namespace umbra::agent {
namespace {

// Agile robots (max_accel 10 m/s², the missions' 2 m/s² otherwise): with
// only the acceleration limit to bound how far a robot can have drifted,
// touching clusters froze and 3 of 30 teams converged; bounded by their own
// commands (OwnSpeedHistory) they converge as the others do.
constexpr double kAgileAccel_mps2 = 10.0;
constexpr std::uint64_t kLastAgileSeed = 12;
constexpr int kAgileMustConverge = 11;  // seed 8 does not yet, as above

class AgileTeams : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(AgileTeams, NeverOverlapAndEndAtAJointKktPointWhenConverged) {
  const TeamRun& run = RunOf(GetParam(), DriveModel::kSingleIntegrator, kAgileAccel_mps2);
  ASSERT_EQ(run.scenario.hardware.max_accel_mps2, kAgileAccel_mps2);
  RecordProperty("converged", run.result.converged ? "yes" : "no");
  ExpectNoOverlapAndJointKktWhenConverged(run);
}

INSTANTIATE_TEST_SUITE_P(Seeds, AgileTeams,
                         ::testing::Range<std::uint64_t>(kFirstSeed, kLastAgileSeed + 1));

TEST(AgileTeamsTally, MostConvergeWithinTheBudget) {
  const Tally tally =
      CountConverged(kFirstSeed, kLastAgileSeed, DriveModel::kSingleIntegrator, kAgileAccel_mps2);
  EXPECT_GE(tally.converged, kAgileMustConverge)
      << "not converged within max_time_s:" << tally.not_converged;
}

}  // namespace
}  // namespace umbra::agent
