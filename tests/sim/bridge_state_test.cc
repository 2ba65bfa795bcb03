// The bridge's state file: what a restarted umbra-sim resumes from.
#include "umbra/sim/bridge_state.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace umbra::sim {
namespace {

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("umbra-bridge-state-" + name + "-" + std::to_string(::getpid()) + ".json");
}

TEST(BridgeState, PositionsHeadingsAndSeparationsReadBackAsWritten) {
  const std::filesystem::path file = TempFile("round-trip");
  BridgeState saved;
  saved.positions_m = {{RobotId(1), Vec2(1.25, -3.5)}, {RobotId(12), Vec2(0.1, 0.2)}};
  saved.headings_rad = {{RobotId(1), -2.75}, {RobotId(12), 0.1}};
  saved.separations = SeparationRecord{0.0125, 3};
  SaveBridgeState(file, saved);
  const BridgeState loaded = LoadBridgeState(file);
  std::filesystem::remove(file);
  EXPECT_EQ(loaded.positions_m, saved.positions_m);
  EXPECT_EQ(loaded.headings_rad, saved.headings_rad);
  ASSERT_TRUE(loaded.separations.has_value());
  EXPECT_EQ(loaded.separations->min_separation_m, 0.0125);
  EXPECT_EQ(loaded.separations->overlaps, 3u);
}

TEST(BridgeState, AFileWithoutHeadingsStillGivesThePositions) {
  const std::filesystem::path file = TempFile("no-headings");
  std::ofstream(file)
      << R"({"positions": {"2": [4.0, 5.0]}, "min_separation_m": 1, "overlaps": 0})";
  const BridgeState loaded = LoadBridgeState(file);
  std::filesystem::remove(file);
  ASSERT_EQ(loaded.positions_m.count(RobotId(2)), 1u);
  EXPECT_EQ(loaded.positions_m.at(RobotId(2)), Vec2(4.0, 5.0));
  EXPECT_TRUE(loaded.headings_rad.empty());
}

TEST(BridgeState, AnUnreadableFileGivesAnEmptyState) {
  const std::filesystem::path file = TempFile("garbage");
  std::ofstream(file) << "{not json";
  const BridgeState loaded = LoadBridgeState(file);
  std::filesystem::remove(file);
  EXPECT_TRUE(loaded.positions_m.empty());
  EXPECT_TRUE(loaded.headings_rad.empty());
  EXPECT_FALSE(loaded.separations.has_value());
}

}  // namespace
}  // namespace umbra::sim
