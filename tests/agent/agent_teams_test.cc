// Teams of AgentCores on missions nobody chose (RandomMission), stepped
// together on one-period-old states of each other and driving the simulated
// hardware with 10% command and pose loss (lockstep_team.h): no two bodies
// ever overlap, a team that converges ends at a KKT point of the joint
// problem, and nearly every team converges within the mission's budget.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "../support/joint_kkt.h"
#include "../support/lockstep_team.h"
#include "umbra/core/contact_safety.h"
#include "umbra/core/random_mission.h"

namespace umbra::agent {
namespace {

constexpr std::uint64_t kFirstSeed = 1;
constexpr std::uint64_t kLastSeed = 30;
constexpr double kLoss = 0.1;
// Teams that must converge within max_time_s (300 s). Seeds 8 and 22 do
// not yet (stiff missions; docs/paper.md, "Agents on random missions").
constexpr int kMustConverge = 28;

struct TeamRun {
  Scenario scenario;
  test::LockstepResult result;
};

// A seed's run, once per process (ctest runs each test in its own).
const TeamRun& RunOf(std::uint64_t seed) {
  static std::map<std::uint64_t, TeamRun> runs;
  if (!runs.count(seed)) {
    const Scenario scenario = RandomMission(seed, RandomMissionOptions{});
    runs[seed] = {scenario, test::RunLockstepTeam(scenario, kLoss, seed)};
  }
  return runs.at(seed);
}

class AgentTeams : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(AgentTeams, NeverOverlapAndEndAtAJointKktPointWhenConverged) {
  const TeamRun& run = RunOf(GetParam());
  const double diameter_m = run.scenario.region.Diameter();
  EXPECT_EQ(run.result.separations.overlaps, 0u);
  EXPECT_GE(run.result.separations.min_separation_m, -1e-9 * diameter_m);
  RecordProperty("converged", run.result.converged ? "yes" : "no");
  RecordProperty("time_s", std::to_string(run.result.time_s));
  if (!run.result.converged) return;  // counted by MostConverge
  const double tolerance_m = run.scenario.controller.tolerance * diameter_m;
  const test::JointKkt kkt =
      test::CheckJointKkt(run.scenario, run.result.positions, TouchingGap_m(run.scenario), 10.0 * tolerance_m);
  EXPECT_TRUE(kkt.kkt) << "worst residual " << kkt.worst_residual_m << " m";
}

INSTANTIATE_TEST_SUITE_P(Seeds, AgentTeams, ::testing::Range<std::uint64_t>(kFirstSeed, kLastSeed + 1));

TEST(AgentTeamsTally, MostConvergeWithinTheBudget) {
  int converged = 0;
  std::ostringstream failed;
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    if (RunOf(seed).result.converged) ++converged;
    else failed << " " << seed;
  }
  EXPECT_GE(converged, kMustConverge) << "not converged within max_time_s:" << failed.str();
  RecordProperty("converged", std::to_string(converged));
  RecordProperty("not_converged", failed.str());
}

}  // namespace
}  // namespace umbra::agent
