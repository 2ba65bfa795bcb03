#include "umbra/agent/spatial_partitions.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace umbra::agent {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kTopSpeed_mps = 1.0;

double DistanceOutside(const Box& box, const Vec2& p) {
  const Vec2 below = (box.lo - p).cwiseMax(0.0);
  const Vec2 above = (p - box.hi).cwiseMax(0.0);
  return below.cwiseMax(above).maxCoeff();  // L-infinity, like the boxes
}

TEST(SpatialPartitions, AWriterKeepsItsTileWithinTheHysteresis) {
  SpatialPartitionsOptions options;
  options.hysteresis_fraction = 0.1;
  SpatialPartitions partitions(TileGrid{Vec2(0.0, -0.0004), 2.0}, kTopSpeed_mps, options);
  EXPECT_EQ(partitions.MoveWriter(Vec2(1.9, 1.0)), "umbra_tile_2000_0_0_0_0");
  EXPECT_EQ(partitions.MoveWriter(Vec2(2.1, 1.0)), std::nullopt);  // 0.1 m past the border: stays
  EXPECT_EQ(partitions.MoveWriter(Vec2(2.3, 1.0)), "umbra_tile_2000_0_0_1_0");
  EXPECT_EQ(partitions.MoveWriter(Vec2(1.8, -0.1)), std::nullopt);
  EXPECT_EQ(partitions.MoveWriter(Vec2(-0.5, -0.5)), "umbra_tile_2000_0_0_-1_-1");
}

TEST(SpatialPartitions, MeetLikeDdsPartitions) {
  const std::vector<std::string> tiles{"", "umbra_tile_1_0_0_0_0", "umbra_tile_1_0_0_1_0"};
  EXPECT_TRUE(SpatialPartitions::Meet(tiles, {"umbra_tile_1_0_0_1_0"}));
  EXPECT_TRUE(SpatialPartitions::Meet(tiles, {"umbra_tile_1_0_0_5_5", "umbra_tile_1_0_0_0_0"}));
  EXPECT_FALSE(SpatialPartitions::Meet(tiles, {"umbra_tile_1_0_0_5_5"}));
  EXPECT_FALSE(SpatialPartitions::Meet(tiles, {SpatialPartitions::kUnplaced}));
  EXPECT_TRUE(SpatialPartitions::Meet(tiles, {}));  // the default partition
  const std::vector<std::string> every{"", SpatialPartitions::kEveryTile};
  EXPECT_TRUE(SpatialPartitions::Meet(every, {SpatialPartitions::kUnplaced}));
  EXPECT_TRUE(SpatialPartitions::Meet(every, {}));
  EXPECT_FALSE(SpatialPartitions::Meet({SpatialPartitions::kEveryTile}, {}));
}

TEST(SpatialPartitions, AnUnboundedBoxListensToEveryTile) {
  SpatialPartitions partitions(TileGrid{Vec2(1.0, 0.5), 2.0}, kTopSpeed_mps);
  EXPECT_THAT(partitions.ReaderPartitions(UnboundedBox()),
              ElementsAre("", SpatialPartitions::kEveryTile));
  const auto near = partitions.ReaderPartitions(Box{Vec2(3.0, 3.0), Vec2(3.5, 3.5)});
  EXPECT_EQ(near.front(), "");
  EXPECT_THAT(near, Contains("umbra_tile_2000_1000_500_1_1"));
}

// The property the agent relies on: a writer whose announced tile a reader
// does not listen to is at least top speed x match latency outside the
// reader's box, so it cannot enter the box before the reader has matched its
// next announcement.
TEST(SpatialPartitions, AWriterOutsideTheReadersTilesCannotReachItsBoxWithinTheLatency) {
  SpatialPartitionsOptions options;
  options.match_latency_s = 0.8;
  const TileGrid grid{Vec2(-1.0, 2.0), 3.0};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int excluded = 0;
  for (int walk = 0; walk < 40; ++walk) {
    SpatialPartitions partitions(grid, kTopSpeed_mps, options);
    Vec2 p(30.0 * unit(rng), 30.0 * unit(rng));
    std::string announced = *partitions.MoveWriter(p);
    for (int step = 0; step < 200; ++step) {
      const double heading = 6.283185307179586 * unit(rng);
      p += 0.1 * kTopSpeed_mps * Vec2(std::cos(heading), std::sin(heading));
      if (auto moved = partitions.MoveWriter(p)) announced = *moved;
      const Vec2 centre(30.0 * unit(rng), 30.0 * unit(rng));
      const Box box{centre, centre + Vec2(8.0 * unit(rng), 8.0 * unit(rng))};
      const auto names = partitions.ReaderPartitions(box);
      if (std::find(names.begin(), names.end(), announced) != names.end()) continue;
      ++excluded;
      EXPECT_GE(DistanceOutside(box, p), kTopSpeed_mps * options.match_latency_s - 1e-9)
          << "writer at " << p.transpose() << " announced " << announced;
    }
  }
  EXPECT_GT(excluded, 1000);  // the check ran
}

TEST(SpatialPartitions, BadOptionsAreRejectedWithTheValue) {
  SpatialPartitionsOptions options;
  options.hysteresis_fraction = 0.7;
  try {
    SpatialPartitions(TileGrid{Vec2::Zero(), 1.0}, kTopSpeed_mps, options);
    FAIL() << "accepted a hysteresis of 0.7";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("hysteresis_fraction must be in [0, 0.5], got 0.7"));
  }
  EXPECT_THROW(SpatialPartitions(TileGrid{Vec2::Zero(), 0.0}, kTopSpeed_mps),
               std::invalid_argument);
  EXPECT_THROW(SpatialPartitions(TileGrid{Vec2::Zero(), 1.0}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace umbra::agent
