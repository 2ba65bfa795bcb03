#include "writer_tracker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "dds_endpoints.h"

namespace umbra::transport::internal {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

TEST(WriterTracker, ReportsTheRobotsOfAWriterThatLostLiveliness) {
  WriterTracker tracker;
  tracker.OnMatched("sim");
  tracker.OnSample("sim", RobotId(3));
  tracker.OnSample("sim", RobotId(1));
  tracker.OnSample("sim", RobotId(3));
  const auto loss = tracker.OnLivelinessLost("sim");
  ASSERT_TRUE(loss.has_value());
  EXPECT_EQ(loss->writer_guid, "sim");
  EXPECT_THAT(loss->ids, ElementsAre(RobotId(1), RobotId(3)));
  EXPECT_EQ(loss->reason, LossReason::kLivelinessLost);
}

TEST(WriterTracker, ReportsALossOnceUntilTheWriterSendsAgain) {
  WriterTracker tracker;
  tracker.OnSample("a", RobotId(2));
  EXPECT_TRUE(tracker.OnLivelinessLost("a").has_value());
  EXPECT_FALSE(tracker.OnLivelinessLost("a").has_value());
  EXPECT_FALSE(tracker.OnUnmatched("a").has_value());
  EXPECT_EQ(tracker.writer_count(), 0u);
}

TEST(WriterTracker, ReportsAgainAfterTheWriterCameBack) {
  WriterTracker tracker;
  tracker.OnSample("a", RobotId(2));
  ASSERT_TRUE(tracker.OnLivelinessLost("a").has_value());
  tracker.OnSample("a", RobotId(2));
  const auto loss = tracker.OnUnmatched("a");
  ASSERT_TRUE(loss.has_value());
  EXPECT_EQ(loss->reason, LossReason::kUnmatched);
  EXPECT_THAT(loss->ids, ElementsAre(RobotId(2)));
}

TEST(WriterTracker, RegainedLivelinessRearmsTheReport) {
  WriterTracker tracker;
  tracker.OnSample("a", RobotId(2));
  ASSERT_TRUE(tracker.OnLivelinessLost("a").has_value());
  tracker.OnLivelinessRegained("a");
  EXPECT_TRUE(tracker.OnLivelinessLost("a").has_value());
}

TEST(WriterTracker, AnIdMovesToTheWriterThatSentItLast) {
  WriterTracker tracker;
  tracker.OnSample("old", RobotId(5));
  tracker.OnSample("old", RobotId(6));
  tracker.OnSample("new", RobotId(5));  // agent 5 restarted
  EXPECT_THAT(tracker.IdsOf("old"), ElementsAre(RobotId(6)));
  const auto loss = tracker.OnUnmatched("old");
  ASSERT_TRUE(loss.has_value());
  EXPECT_THAT(loss->ids, ElementsAre(RobotId(6)));
  EXPECT_THAT(tracker.IdsOf("new"), ElementsAre(RobotId(5)));
}

TEST(WriterTracker, UnkeyedWritersAreReportedWithoutIds) {
  WriterTracker tracker;
  tracker.OnMatched("supervisor");
  tracker.OnSample("supervisor", std::nullopt);
  const auto loss = tracker.OnUnmatched("supervisor");
  ASSERT_TRUE(loss.has_value());
  EXPECT_THAT(loss->ids, IsEmpty());
}

TEST(WriterTracker, IgnoresUnknownWriters) {
  WriterTracker tracker;
  EXPECT_FALSE(tracker.OnLivelinessLost("ghost").has_value());
  EXPECT_FALSE(tracker.OnUnmatched("ghost").has_value());
  tracker.OnLivelinessRegained("ghost");
  EXPECT_EQ(tracker.writer_count(), 0u);
}

// Writers are keyed by this string everywhere, and by Fast DDS's operator<<
// in the discovery callbacks: both must print every GUID alike.
TEST(GuidString, PrintsEveryGuidAsFastDdsDoes) {
  using eprosima::fastrtps::rtps::GUID_t;
  std::mt19937 rng(17);
  std::vector<GUID_t> guids{GUID_t::unknown()};
  for (int n = 0; n < 2000; ++n) {
    GUID_t guid;
    for (auto& byte : guid.guidPrefix.value)
      byte = static_cast<unsigned char>(rng() % (n % 3 == 0 ? 16 : 256));
    for (auto& byte : guid.entityId.value)
      byte = static_cast<unsigned char>(rng() % (n % 2 == 0 ? 16 : 256));
    guids.push_back(guid);
  }
  for (const GUID_t& guid : guids) {
    std::ostringstream fast_dds;
    fast_dds << guid;
    ASSERT_EQ(GuidString(guid), fast_dds.str());
  }
}

}  // namespace
}  // namespace umbra::transport::internal
