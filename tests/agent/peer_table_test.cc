// What an agent accepts of its peers' states (agent/peer_table.h): every
// rejection, sequence numbers per writer, expiry and lost writers.
#include "umbra/agent/peer_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace umbra::agent {
namespace {

constexpr std::uint32_t kMission = 3;

PeerSample State(int id, const std::string& writer, std::uint64_t seq,
                 const Vec2& position = Vec2(1, 2)) {
  return {RobotId(id), writer, position, seq, kMission, false, {}};
}

TEST(PeerTable, RefusesItsOwnIdNonFinitePositionsAndOldMissions) {
  PeerTable table(RobotId(1));
  EXPECT_EQ(table.Update(State(1, "w1", 5), kMission, 0.0), PeerRejection::kOwnId);
  EXPECT_EQ(table.Update(State(2, "w2", 5, Vec2(std::nan(""), 0)), kMission, 0.0),
            PeerRejection::kNotFinite);
  EXPECT_EQ(table.Update(State(2, "w2", 5, Vec2(0, INFINITY)), kMission, 0.0),
            PeerRejection::kNotFinite);
  PeerSample old = State(2, "w2", 5);
  old.mission_version = kMission - 1;
  EXPECT_EQ(table.Update(old, kMission, 0.0), PeerRejection::kOldMission);
  EXPECT_EQ(table.size(), 0u);
  PeerSample newer = State(2, "w2", 5);
  newer.mission_version = kMission + 1;  // a peer that adopted the next mission first
  EXPECT_EQ(table.Update(newer, kMission, 0.0), PeerRejection::kNone);
}

TEST(PeerTable, KeepsTheNewestStateOfEachWriterAndRefusesReplays) {
  PeerTable table(RobotId(1));
  ASSERT_EQ(table.Update(State(2, "w2", 10, Vec2(1, 1)), kMission, 1.0), PeerRejection::kNone);
  EXPECT_EQ(table.Update(State(2, "w2", 10, Vec2(9, 9)), kMission, 1.1),
            PeerRejection::kOutOfOrder);
  EXPECT_EQ(table.Update(State(2, "w2", 7, Vec2(9, 9)), kMission, 1.1), PeerRejection::kOutOfOrder);
  EXPECT_EQ(table.Update(State(2, "w2", 1, Vec2(9, 9)), kMission, 1.1), PeerRejection::kOutOfOrder)
      << "seq 1 from the same writer is a replay, not a restart";
  EXPECT_EQ(table.entries().at(RobotId(2)).position, Vec2(1, 1));
  ASSERT_EQ(table.Update(State(2, "w2", 11, Vec2(2, 2)), kMission, 1.2), PeerRejection::kNone);
  EXPECT_EQ(table.entries().at(RobotId(2)).position, Vec2(2, 2));
  EXPECT_DOUBLE_EQ(table.entries().at(RobotId(2)).heard_s, 1.2);
}

TEST(PeerTable, AForgedHugeSeqFromAnotherWriterCannotBlockTheRealRobot) {
  PeerTable table(RobotId(1));
  ASSERT_EQ(table.Update(State(2, "real", 100, Vec2(1, 1)), kMission, 0.0), PeerRejection::kNone);
  ASSERT_EQ(table.Update(State(2, "forger", UINT64_MAX, Vec2(50, 50)), kMission, 0.1),
            PeerRejection::kNone);
  EXPECT_EQ(table.Update(State(2, "real", 101, Vec2(1.1, 1)), kMission, 0.2), PeerRejection::kNone);
  EXPECT_EQ(table.entries().at(RobotId(2)).position, Vec2(1.1, 1));
  EXPECT_EQ(table.entries().at(RobotId(2)).writer, "real");
}

TEST(PeerTable, ARestartedAgentIsANewWriterAndIsHeardAtOnce) {
  PeerTable table(RobotId(1));
  ASSERT_EQ(table.Update(State(3, "first", 5000, Vec2(1, 1)), kMission, 0.0), PeerRejection::kNone);
  EXPECT_EQ(table.Update(State(3, "second", 1, Vec2(2, 2)), kMission, 0.1), PeerRejection::kNone);
  EXPECT_EQ(table.entries().at(RobotId(3)).position, Vec2(2, 2));
}

TEST(PeerTable, ALostWriterTakesOnlyTheStateItSent) {
  PeerTable table(RobotId(1));
  ASSERT_EQ(table.Update(State(2, "old", 9), kMission, 0.0), PeerRejection::kNone);
  ASSERT_EQ(table.Update(State(2, "new", 1), kMission, 0.1), PeerRejection::kNone);
  EXPECT_FALSE(table.ForgetWriter(RobotId(2), "old")) << "robot 2's state came from its new writer";
  EXPECT_TRUE(table.Has(RobotId(2)));
  EXPECT_TRUE(table.ForgetWriter(RobotId(2), "new"));
  EXPECT_FALSE(table.Has(RobotId(2)));
  EXPECT_EQ(table.Update(State(2, "new", 1), kMission, 0.2), PeerRejection::kNone)
      << "a forgotten writer's sequence starts afresh";
  EXPECT_FALSE(table.ForgetWriter(RobotId(7), "w7"));
}

TEST(PeerTable, ExpiresPeersNotHeardForTheTimeoutAndForgetsTheirSequences) {
  PeerTable table(RobotId(1));
  ASSERT_EQ(table.Update(State(2, "w2", 8), kMission, 0.0), PeerRejection::kNone);
  ASSERT_EQ(table.Update(State(3, "w3", 8), kMission, 0.9), PeerRejection::kNone);
  EXPECT_TRUE(table.ExpireOlderThan(1.0, 1.0).empty()) << "exactly the timeout is not older";
  EXPECT_EQ(table.ExpireOlderThan(1.5, 1.0), std::vector<RobotId>{RobotId(2)});
  EXPECT_FALSE(table.Has(RobotId(2)));
  EXPECT_TRUE(table.Has(RobotId(3)));
  EXPECT_EQ(table.Update(State(2, "w2", 2), kMission, 1.6), PeerRejection::kNone);
  table.Remove(RobotId(3));
  EXPECT_EQ(table.size(), 1u);
}

}  // namespace
}  // namespace umbra::agent
