// The launcher's rejoin when it hears nothing (supervisor/src/deaf_rejoin.h)
// on a fake clock: when it rejoins, how the wait grows, that anything heard
// puts it off, and that it gives up after max_rejoins.
#include "deaf_rejoin.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fleet_fake.h"

namespace umbra::supervisor {
namespace {

using ::testing::HasSubstr;

class DeafMonitorRejoinerTest : public ::testing::Test {
 protected:
  DeafMonitorRejoiner Make(double after_s, int max_rejoins) {
    return DeafMonitorRejoiner({[this] { return heard_s_; }, [this] { return clock_s_; },
                                [this] { rejoin_times_.push_back(clock_s_); }},
                               events_, after_s, max_rejoins);
  }
  // Ticks every 0.5 s up to `t_s`.
  void RunUntil(DeafMonitorRejoiner* rejoiner, double t_s) {
    while (clock_s_ < t_s - 1e-9) {
      clock_s_ += 0.5;
      rejoiner->OnTick(clock_s_);
    }
  }
  std::string Events() {
    events_.Flush();
    std::ifstream in(events_path_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::optional<double> heard_s_;
  double clock_s_ = 0.0;
  std::vector<double> rejoin_times_;
  std::filesystem::path events_path_ =
      test::EventsFile(::testing::UnitTest::GetInstance()->current_test_info()->name());
  report::CsvLog events_{events_path_, "t,event,target,detail"};
};

TEST_F(DeafMonitorRejoinerTest, RejoinsAfterTheSilenceThenWaitsTwiceAsLongAndGivesUp) {
  DeafMonitorRejoiner rejoiner = Make(10.0, 2);
  RunUntil(&rejoiner, 9.5);
  EXPECT_TRUE(rejoin_times_.empty()) << "nothing heard for 9.5 s of 10";
  RunUntil(&rejoiner, 10.0);
  EXPECT_EQ(rejoin_times_, std::vector<double>{10.0});
  RunUntil(&rejoiner, 29.5);
  EXPECT_EQ(rejoin_times_.size(), 1u) << "the second wait is 20 s";
  RunUntil(&rejoiner, 30.0);
  EXPECT_EQ(rejoin_times_, (std::vector<double>{10.0, 30.0}));
  RunUntil(&rejoiner, 200.0);
  EXPECT_EQ(rejoin_times_.size(), 2u) << "max_rejoins";
  EXPECT_EQ(rejoiner.rejoins(), 2);
  EXPECT_THAT(Events(), HasSubstr("10,launcher_rejoin,0,heard nothing for 10 s"));
}

TEST_F(DeafMonitorRejoinerTest, AnythingHeardPutsItOff) {
  DeafMonitorRejoiner rejoiner = Make(10.0, 3);
  RunUntil(&rejoiner, 5.0);
  heard_s_ = 5.0;
  RunUntil(&rejoiner, 14.5);
  EXPECT_TRUE(rejoin_times_.empty()) << "heard at 5 s";
  RunUntil(&rejoiner, 15.0);
  EXPECT_EQ(rejoin_times_, std::vector<double>{15.0});
  // Heard again soon after joining again: the next silence counts from then.
  heard_s_ = 16.0;
  RunUntil(&rejoiner, 35.5);
  EXPECT_EQ(rejoin_times_.size(), 1u);
  RunUntil(&rejoiner, 36.0);
  EXPECT_EQ(rejoin_times_, (std::vector<double>{15.0, 36.0}));
}

TEST_F(DeafMonitorRejoinerTest, RejectsAWaitThatIsNotPositive) {
  EXPECT_THROW(Make(0.0, 1), std::invalid_argument);
  EXPECT_THROW(Make(10.0, -1), std::invalid_argument);
}

}  // namespace
}  // namespace umbra::supervisor
