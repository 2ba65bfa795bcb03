#include "umbra/agent/partition_planner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace umbra::agent {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::Not;

constexpr double kTopSpeed_mps = 0.5;

PartitionPlanner Planner(double hold_s) {
  SpatialPartitionsOptions options;
  options.writer_hold_s = hold_s;
  PartitionPlanner planner;
  planner.SetGrid(SpatialPartitions(TileGrid{Vec2::Zero(), 10.0}, kTopSpeed_mps, options));
  return planner;
}

// Leaving "unplaced" needs no hold: every reader starts on every tile.
TEST(PartitionPlanner, TheFirstTileIsAnnouncedAloneAndOnce) {
  PartitionPlanner planner = Planner(5.0);
  planner.MoveWriter(0.0, Vec2(5, 5));
  const auto first = planner.TakeWriterPartitions();
  ASSERT_TRUE(first);
  ASSERT_EQ(first->size(), 1u);
  EXPECT_NE(first->front(), SpatialPartitions::kUnplaced);
  EXPECT_FALSE(planner.TakeWriterPartitions());
  planner.MoveWriter(0.1, Vec2(5.5, 5));  // same tile
  EXPECT_FALSE(planner.TakeWriterPartitions());
}

// Make before break: the tile left stays announced for the hold, then goes.
TEST(PartitionPlanner, AMovedWriterKeepsTheTileItLeftForTheHold) {
  PartitionPlanner planner = Planner(5.0);
  planner.MoveWriter(0.0, Vec2(5, 5));
  const std::string first = planner.TakeWriterPartitions()->front();
  planner.MoveWriter(1.0, Vec2(15, 5));
  const auto moved = planner.TakeWriterPartitions();
  ASSERT_TRUE(moved);
  ASSERT_EQ(moved->size(), 2u);
  EXPECT_NE(moved->front(), first);
  EXPECT_EQ(moved->back(), first);
  planner.MoveWriter(5.9, Vec2(15, 5));
  EXPECT_FALSE(planner.TakeWriterPartitions());
  planner.MoveWriter(6.0, Vec2(15, 5));
  const auto released = planner.TakeWriterPartitions();
  ASSERT_TRUE(released);
  EXPECT_THAT(*released, ElementsAre(moved->front()));
}

// A neighbour inside the box that discovery still knows by a partition the
// tiles do not list keeps that partition; one outside the box, or not heard,
// does not.
TEST(PartitionPlanner, TheReaderKeepsTheStalePartitionOfANeighbourInsideItsBox) {
  const PartitionPlanner planner = Planner(5.0);
  const Box box{Vec2(0, 0), Vec2(8, 8)};
  const std::map<RobotId, std::vector<std::string>> discovered = {
      {RobotId(2), {"stale_inside", "older"}},
      {RobotId(3), {"stale_outside"}},
      {RobotId(4), {"never_heard"}}};
  const auto position_of = [](RobotId id) -> std::optional<Vec2> {
    if (id == RobotId(2)) return Vec2(4, 4);
    if (id == RobotId(3)) return Vec2(50, 50);
    return std::nullopt;
  };
  const std::vector<std::string> names = planner.ReaderPartitions(box, discovered, position_of);
  EXPECT_THAT(names, Contains("stale_inside"));
  EXPECT_THAT(names, Not(Contains("older")));
  EXPECT_THAT(names, Not(Contains("stale_outside")));
  EXPECT_THAT(names, Not(Contains("never_heard")));
  EXPECT_EQ(names.size(), planner.ReaderPartitions(box, {}, position_of).size() + 1);
}

}  // namespace
}  // namespace umbra::agent
