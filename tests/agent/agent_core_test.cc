// AgentCore with tile partitions (agent/agent_core.h): what its AgentState
// writer announces as the robot moves, and what its reader subscribes to.
#include "umbra/agent/agent_core.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace umbra::agent {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::Not;

using Names = std::vector<std::string>;

constexpr double kPeriod_s = 0.1;

// A width x height rectangle from the origin with one interest and one avoid
// component, and robots (id, start) of `radius_m`.
Scenario Rectangle(const std::string& name, double width_m, double height_m, const Vec2& interest,
                   const Vec2& avoid, const std::vector<std::pair<int, Vec2>>& robots,
                   double radius_m = 0.0) {
  Scenario scenario;
  scenario.name = name;
  scenario.region =
      ConvexPolygon::FromVertices({{0, 0}, {width_m, 0}, {width_m, height_m}, {0, height_m}});
  scenario.interest.components.push_back({interest, Eigen::Matrix2d::Identity() * 100.0, 1.0});
  scenario.avoid.components.push_back({avoid, Eigen::Matrix2d::Identity(), 0.1});
  for (const auto& [id, start] : robots) scenario.robots.push_back({RobotId(id), start, {}, {}});
  scenario.robot_radius_m = radius_m;
  return scenario;
}

// A 100 m square with 4 robots: tiles of 50 m from the origin.
Scenario FourRobots() {
  Scenario scenario = Rectangle("tiles", 100, 100, {50, 50}, {5, 5},
                                {{1, {10, 10}}, {2, {90, 10}}, {3, {10, 90}}, {4, {90, 90}}});
  scenario.hardware.max_speed_mps = 1.0;
  scenario.Validate();
  return scenario;
}

std::string TileName(int ix, int iy) {
  return "umbra_tile_50000_0_0_" + std::to_string(ix) + "_" + std::to_string(iy);
}

// Steps robot 1 at `position` at time `t` and returns what its writer announces.
std::optional<Names> StepAt(AgentCore& core, const Vec2& position, double t) {
  core.SetPose(position, t);
  EXPECT_TRUE(core.Step(t, 1.0).has_value());
  return core.TakeWriterPartitions();
}

TEST(AgentCoreTiles, AWriterThatMovesOnKeepsTheTileItLeftForTheHold) {
  AgentCore core(RobotId(1), /*neighbour_filter=*/true, /*startup_wait_s=*/0.0);
  ASSERT_TRUE(core.SetMission(FourRobots(), 1, 0.0));
  const double hold_s = SpatialPartitionsOptions{}.writer_hold_s;
  // Placed: its tile only (every reader starts on every tile).
  EXPECT_EQ(StepAt(core, Vec2(10, 10), 0.0), (Names{TileName(0, 0)}));
  EXPECT_EQ(StepAt(core, Vec2(11, 10), kPeriod_s), std::nullopt);
  EXPECT_EQ(StepAt(core, Vec2(11, 10), hold_s), std::nullopt);
  // Into the next tile (past the 5 m hysteresis): both until the hold ends.
  const double moved_s = hold_s + 1.0;
  EXPECT_EQ(StepAt(core, Vec2(56, 10), moved_s), (Names{TileName(1, 0), TileName(0, 0)}));
  EXPECT_EQ(StepAt(core, Vec2(57, 10), moved_s + 0.5 * hold_s), std::nullopt);
  // And on again before it ends: the newest tile and the one just left.
  EXPECT_EQ(StepAt(core, Vec2(56, 56), moved_s + 0.6 * hold_s),
            (Names{TileName(1, 1), TileName(1, 0)}));
  EXPECT_EQ(StepAt(core, Vec2(56, 56), moved_s + 1.7 * hold_s), (Names{TileName(1, 1)}));
}

TEST(AgentCoreTiles, AReaderKeepsThePartitionItsDiscoveryKnowsANeighbourBy) {
  AgentCore core(RobotId(1), /*neighbour_filter=*/true, /*startup_wait_s=*/0.0);
  ASSERT_TRUE(core.SetMission(FourRobots(), 1, 0.0));
  core.HearPeer({RobotId(2), "", Vec2(20, 10), 1, 1, false, {}}, 0.0);  // near, in tile (0, 0)
  core.HearPeer({RobotId(4), "", Vec2(90, 90), 1, 1, false, {}}, 0.0);  // far
  const Box box{Vec2(0, 0), Vec2(30, 30)};
  const Names tiles = core.ReaderPartitions(box);
  ASSERT_THAT(tiles, Contains(TileName(0, 0)));
  ASSERT_THAT(tiles, Not(Contains(TileName(1, 1))));
  // Discovery still knows robot 2 as unplaced (its move has not reached us):
  // dropping that partition would unmatch a neighbour.
  std::map<RobotId, Names> discovered{{RobotId(2), {SpatialPartitions::kUnplaced}},
                                      {RobotId(4), {TileName(1, 1)}}};
  Names expected = tiles;
  expected.push_back(SpatialPartitions::kUnplaced);
  EXPECT_EQ(core.ReaderPartitions(box, discovered), expected)
      << "robot 4 is outside the box: not its tile";
  // Once discovery knows robot 2's tile (one of the box's), nothing is added.
  discovered[RobotId(2)] = {TileName(0, 0), SpatialPartitions::kUnplaced};
  EXPECT_EQ(core.ReaderPartitions(box, discovered), tiles);
  // A box listening to every tile needs nothing more.
  EXPECT_THAT(core.ReaderPartitions(UnboundedBox(), discovered),
              ElementsAre("", SpatialPartitions::kEveryTile));
}

// A corridor with four robots of 0.2 m: robot 1 at the west end hears 2 and
// 3 close by and 4 far east.
Scenario Corridor() {
  Scenario scenario = Rectangle("corridor", 100, 10, {50, 5}, {95, 5},
                                {{1, {10, 5}}, {2, {12, 5}}, {3, {11, 7}}, {4, {60, 5}}}, 0.2);
  scenario.Validate();
  return scenario;
}

// A peer that falls silent deep inside the neighbour filter's box (its agent
// died) is kept clear of; one last heard at the box's rim may just have left
// the box, and is not (else every robot that ever left would stay behind as
// an obstacle).
TEST(AgentCoreBodies, KeepsClearOfAPeerSilentInsideItsBoxNotOfOneThatLeftIt) {
  const Scenario scenario = Corridor();
  AgentCore core(RobotId(1), /*neighbour_filter=*/true);
  ASSERT_TRUE(core.SetMission(scenario, 1, 0.0));
  core.SetStartTime(0.0);
  std::map<int, Vec2> where{{2, {12, 5}}, {3, {11, 7}}, {4, {60, 5}}};
  std::set<int> silent;
  std::uint64_t seq = 0;
  std::optional<Box> box;
  std::optional<StepOutput> out;
  for (int step = 1; step <= 80; ++step) {
    const double t = step * kPeriod_s;
    ++seq;
    for (const auto& [id, position] : where) {
      if (silent.count(id)) continue;
      core.HearPeer({RobotId(id), "w" + std::to_string(id), position, seq, 1, false, {}}, t);
    }
    core.SetPose(Vec2(10, 5), t);
    out = core.Step(t, 1.0);
    ASSERT_TRUE(out.has_value());
    if (auto change = core.TakeFilterChange()) box = change;
    if (step == 30) {  // the box has settled: robot 4 to its rim, then both go quiet
      ASSERT_TRUE(box.has_value());
      ASSERT_LT(box->hi.x(), 59.0) << "the box did not narrow";
      where[4] = Vec2(box->hi.x() - 0.05, 5);
    }
    if (step == 31) silent = {3, 4};
  }
  EXPECT_THAT(out->unheard, Contains(RobotId(3)));
  EXPECT_THAT(out->unheard, Not(Contains(RobotId(4))));
  EXPECT_THAT(out->unheard, Not(Contains(RobotId(2))));
}

// A peer whose writer is gone (its agent exited, or its participant's lease
// ran out at the Discovery Server) before its states timed out: its robot
// is still there, so one deep inside the box is kept clear of at once, until
// it is heard again; one outside the box is not. Before, the writer's loss
// erased it, and in a 100-agent run robots drove into robots whose agents
// had left.
TEST(AgentCoreBodies, KeepsClearOfAPeerWhoseWriterLeftInsideItsBoxUntilItIsHeardAgain) {
  const Scenario scenario = Corridor();
  AgentCore core(RobotId(1), /*neighbour_filter=*/true);
  ASSERT_TRUE(core.SetMission(scenario, 1, 0.0));
  core.SetStartTime(0.0);
  std::map<int, Vec2> where{{2, {12, 5}}, {3, {11, 7}}, {4, {60, 5}}};
  std::map<int, std::string> writer{{2, "w2"}, {3, "w3"}, {4, "w4"}};
  std::set<int> gone;
  std::uint64_t seq = 0;
  std::optional<Box> box;
  const auto step = [&](int k) {
    const double t = k * kPeriod_s;
    ++seq;
    for (const auto& [id, position] : where) {
      if (gone.count(id)) continue;
      core.HearPeer({RobotId(id), writer[id], position, seq, 1, false, {}}, t);
    }
    core.SetPose(Vec2(10, 5), t);
    std::optional<StepOutput> out = core.Step(t, 1.0);
    if (auto change = core.TakeFilterChange()) box = change;
    return out;
  };
  for (int k = 1; k <= 30; ++k) ASSERT_TRUE(step(k).has_value());
  ASSERT_TRUE(box.has_value());
  ASSERT_LT(box->hi.x(), 59.0) << "the box did not narrow";
  ASSERT_GT(where[4].x(), box->hi.x());  // robot 4 is outside the box
  ASSERT_TRUE(step(31).has_value());
  gone = {3, 4};
  const double left_s = 31.5 * kPeriod_s;
  EXPECT_TRUE(core.ForgetPeerWriter(RobotId(3), "w3", left_s));
  EXPECT_TRUE(core.ForgetPeerWriter(RobotId(4), "w4", left_s));
  std::optional<StepOutput> out = step(32);  // one period later, long before any timeout
  ASSERT_TRUE(out.has_value());
  EXPECT_THAT(out->unheard, Contains(RobotId(3)));
  EXPECT_THAT(out->unheard, Not(Contains(RobotId(4))));
  EXPECT_THAT(out->unheard, Not(Contains(RobotId(2))));
  // Its agent back (a new writer): heard, no longer an obstacle of its own.
  writer[3] = "w3-restarted";
  gone = {4};
  out = step(33);
  ASSERT_TRUE(out.has_value());
  EXPECT_THAT(out->unheard, Not(Contains(RobotId(3))));
}

// Before the start states come seldom, and a lost one can time a peer out:
// a robot heard once this mission counts as heard.
TEST(AgentCoreHold, TheTeamIsHeardOnceEveryRobotSentAStateEvenIfOneTimedOutSince) {
  AgentCore core(RobotId(1), /*neighbour_filter=*/true);
  ASSERT_TRUE(core.SetMission(FourRobots(), 1, 0.0));
  core.SetStartTime(10.0);
  const auto hear = [&core](int id, double t) {
    core.HearPeer(
        {RobotId(id), "w" + std::to_string(id), FourRobots().robots[id - 1].start, 1, 1, false, {}},
        t);
  };
  hear(2, 0.1);
  hear(3, 0.1);
  StepAt(core, Vec2(10, 10), 0.2);
  EXPECT_FALSE(core.team_heard_at_s());
  hear(4, 1.5);
  StepAt(core, Vec2(10, 10), 1.5);  // robots 2 and 3 timed out at 1.1
  EXPECT_EQ(core.team_heard_at_s(), 1.5);
  EXPECT_TRUE(core.BeforeStart(9.9));
  EXPECT_FALSE(core.BeforeStart(10.0));
}

}  // namespace
}  // namespace umbra::agent
