// Umbra's content filter class on real serialized samples (no participant).
#include "field_filter.h"

#include <gtest/gtest.h>

#include <atomic>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <string>
#include <thread>
#include <vector>

#include "umbra/idl/messagesPubSubTypes.h"
#include "umbra/transport/endpoint.h"

namespace umbra::transport::internal {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::types::ReturnCode_t;

template <class PubSubType, class Msg>
SerializedPayload_t Serialize(Msg sample) {
  PubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return payload;
}

SerializedPayload_t State(double x, double y) {
  msg::AgentState s;
  s.id(7);
  s.mission_version(3);
  s.x(x);
  s.y(y);
  s.active_edges({1, 2});
  return Serialize<msg::AgentStatePubSubType>(s);
}

class FieldFilterTest : public ::testing::Test {
 protected:
  ~FieldFilterTest() override {
    if (filter_ != nullptr)
      FieldFilterFactory::Instance().delete_content_filter(kFieldFilterClass, filter_);
  }
  ReturnCode_t Create(const char* type, const char* expression,
                      std::vector<const char*> parameters) {
    using Seq = dds::LoanableSequence<const char*>;
    const auto n = static_cast<Seq::size_type>(parameters.size());
    Seq seq(n);
    seq.length(n);
    for (Seq::size_type i = 0; i < n; ++i) seq[i] = parameters[static_cast<std::size_t>(i)];
    return FieldFilterFactory::Instance().create_content_filter(kFieldFilterClass, type, nullptr,
                                                                expression, seq, filter_);
  }
  bool Passes(const SerializedPayload_t& payload) const {
    return filter_->evaluate(payload, dds::IContentFilter::FilterSampleInfo{},
                             eprosima::fastrtps::rtps::GUID_t{});
  }
  dds::IContentFilter* filter_ = nullptr;
};

TEST_F(FieldFilterTest, BoxKeepsStatesInsideItBoundariesIncluded) {
  ASSERT_EQ(Create("umbra::msg::AgentState", kBoxFilterExpression, {"-1.5", "2", "0", "4.25"}),
            ReturnCode_t::RETCODE_OK);
  EXPECT_TRUE(Passes(State(0.0, 1.0)));
  EXPECT_TRUE(Passes(State(-1.5, 4.25)));
  EXPECT_FALSE(Passes(State(2.000001, 1.0)));
  EXPECT_FALSE(Passes(State(0.0, -0.1)));
  // New parameters (a null expression: same filter) move the box.
  ASSERT_EQ(Create("umbra::msg::AgentState", nullptr, {"10", "20", "10", "20"}),
            ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(Passes(State(0.0, 1.0)));
  EXPECT_TRUE(Passes(State(15.0, 12.0)));
}

TEST_F(FieldFilterTest, IdKeepsOneRobotOfAnyKeyedType) {
  ASSERT_EQ(Create("umbra::msg::Pose", kIdFilterExpression, {"7"}), ReturnCode_t::RETCODE_OK);
  msg::Pose pose;
  pose.id(7);
  EXPECT_TRUE(Passes(Serialize<msg::PosePubSubType>(pose)));
  pose.id(8);
  EXPECT_FALSE(Passes(Serialize<msg::PosePubSubType>(pose)));
  EXPECT_TRUE(Passes(State(0, 0)));  // AgentState of robot 7
}

TEST_F(FieldFilterTest, RejectsBadParametersAndKeepsTheOldOnes) {
  EXPECT_EQ(Create("umbra::msg::AgentState", kBoxFilterExpression, {"0", "1", "0"}),
            ReturnCode_t::RETCODE_BAD_PARAMETER);
  EXPECT_EQ(filter_, nullptr);
  ASSERT_EQ(Create("umbra::msg::AgentState", kBoxFilterExpression, {"0", "1", "0", "1"}),
            ReturnCode_t::RETCODE_OK);
  for (const std::vector<const char*>& bad :
       std::vector<std::vector<const char*>>{{"0", "1", "0", "one"},
                                             {"2", "1", "0", "1"},
                                             {"0", "1", "0", "inf"},
                                             {"0", "1", "", "1"}}) {
    EXPECT_EQ(Create("umbra::msg::AgentState", nullptr, bad), ReturnCode_t::RETCODE_BAD_PARAMETER)
        << bad[3];
  }
  EXPECT_TRUE(Passes(State(0.5, 0.5)));  // the box is still [0, 1]²
  EXPECT_EQ(Create("umbra::msg::Pose", kBoxFilterExpression, {"0", "1", "0", "1"}),
            ReturnCode_t::RETCODE_BAD_PARAMETER);  // Pose has no x, y after the version
  EXPECT_EQ(Create("umbra::msg::AgentState", "x > %0", {"1"}), ReturnCode_t::RETCODE_BAD_PARAMETER);
  EXPECT_FALSE(IsFieldFilterExpression("x > %0"));
  EXPECT_TRUE(IsFieldFilterExpression(kIdFilterExpression));
}

TEST_F(FieldFilterTest, ShortPayloadsPassToTheReadersValidation) {
  ASSERT_EQ(Create("umbra::msg::AgentState", kBoxFilterExpression, {"0", "1", "0", "1"}),
            ReturnCode_t::RETCODE_OK);
  SerializedPayload_t tiny(8);
  tiny.length = 8;
  EXPECT_TRUE(Passes(tiny));
}

// Fast DDS re-parameterises a filter while its receive threads evaluate it.
TEST_F(FieldFilterTest, ReparameterisingWhileEvaluatingIsSafe) {
  ASSERT_EQ(Create("umbra::msg::AgentState", kBoxFilterExpression, {"0", "1", "0", "1"}),
            ReturnCode_t::RETCODE_OK);
  const SerializedPayload_t inside_both = State(0.5, 0.5);
  std::atomic<bool> done{false};
  std::atomic<long> wrong{0};
  std::thread evaluator([&] {
    while (!done) wrong += !Passes(inside_both);
  });
  for (int i = 0; i < 20000; ++i) {
    const std::string hi = std::to_string(1.0 + (i % 7));
    ASSERT_EQ(Create("umbra::msg::AgentState", nullptr, {"0", hi.c_str(), "-1", hi.c_str()}),
              ReturnCode_t::RETCODE_OK);
  }
  done = true;
  evaluator.join();
  EXPECT_EQ(wrong, 0);  // every box held (0.5, 0.5)
}

}  // namespace
}  // namespace umbra::transport::internal
