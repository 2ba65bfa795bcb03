// replay.html: frames on a common time grid, a bounded and self-contained page.
#include "umbra/report/replay_html.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace umbra::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kMission = R"(
name: three-robots
region: [[0, 0], [4, 0], [4, 3], [0, 3]]
interest:
  - {mean: [3.0, 2.0], sigma2: 0.5}
avoid:
  - {mean: [1.0, 1.0], sigma2: 0.1, weight: 0.1}
robots:
  - {id: 1, start: [0.5, 0.5]}
  - {id: 4, start: [1.5, 0.5]}
  - {id: 9, start: [2.5, 0.5]}
)";

// The embedded data of a page (the application/json script).
nlohmann::json EmbeddedData(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const std::size_t begin = page.find(open);
  if (begin == std::string::npos) return nullptr;
  const std::size_t end = page.find("</script>", begin);
  return nlohmann::json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

// A run of `robots` robots with `samples` steps of 0.05 s, like `umbra simulate` writes.
ReplayInput SyntheticRun(int robots, int samples) {
  ReplayInput input;
  for (int k = 0; k < samples; ++k) {
    const double t = 0.05 * k;
    for (int r = 1; r <= robots; ++r) {
      input.poses.push_back({t, RobotId(r), Vec2(0.1 + 0.03 * r, 0.1 + 2.0 * k / samples)});
    }
    input.objective.push_back({t, -10.0 + k * 1e-3});
  }
  return input;
}

class ReplayHtml : public ::testing::Test {
 protected:
  Scenario scenario_ = ParseScenario(kMission, "three-robots");
};

TEST_F(ReplayHtml, FramesFollowTheObjectiveTimesAndCarryTheLastKnownPose) {
  ReplayInput input;
  input.objective = {{0.0, -3.0}, {1.0, -2.0}, {2.0, -1.0}};
  input.poses = {{0.0, RobotId(4), Vec2(1, 1)},
                 {0.5, RobotId(4), Vec2(2, 2)},
                 {0.0, RobotId(1), Vec2(3, 1)},
                 {1.5, RobotId(9), Vec2(0.5, 0.5)}};
  const ReplayFrames frames = ResampleFrames(input, 2000);
  ASSERT_EQ(frames.t_s, (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(frames.ids, (std::vector<RobotId>{RobotId(1), RobotId(4), RobotId(9)}));
  ASSERT_EQ(frames.positions.size(), 3u);
  EXPECT_EQ(*frames.positions[1][1], Vec2(2, 2));    // robot 4's pose of t = 0.5, carried to t = 1
  EXPECT_EQ(*frames.positions[2][0], Vec2(3, 1));    // robot 1 never moved
  EXPECT_FALSE(frames.positions[1][2].has_value());  // robot 9 is first seen at t = 1.5
  EXPECT_EQ(*frames.positions[2][2], Vec2(0.5, 0.5));
  EXPECT_EQ(frames.h, (std::vector<std::optional<double>>{-3.0, -2.0, -1.0}));
}

TEST_F(ReplayHtml, ALastPoseAfterTheLastObjectiveRowGetsItsOwnFrame) {
  ReplayInput input;
  input.objective = {{0.0, -3.0}, {1.0, -2.0}};
  input.poses = {{0.0, RobotId(1), Vec2(1, 1)}, {1.4, RobotId(1), Vec2(2, 1)}};
  const ReplayFrames frames = ResampleFrames(input, 2000);
  ASSERT_EQ(frames.t_s, (std::vector<double>{0.0, 1.0, 1.4}));
  EXPECT_EQ(*frames.positions.back()[0], Vec2(2, 1));
  EXPECT_EQ(frames.h.back(), -2.0);
}

TEST_F(ReplayHtml, WithoutObjectiveRowsThePoseTimesAreTheFrames) {
  ReplayInput input;
  input.poses = {
      {0.2, RobotId(1), Vec2(1, 1)}, {0.1, RobotId(2), Vec2(2, 1)}, {0.2, RobotId(2), Vec2(2, 2)}};
  const ReplayFrames frames = ResampleFrames(input, 2000);
  EXPECT_EQ(frames.t_s, (std::vector<double>{0.1, 0.2}));
  EXPECT_FALSE(frames.h[0].has_value());
  EXPECT_FALSE(frames.positions[0][0].has_value());
  EXPECT_EQ(*frames.positions[1][1], Vec2(2, 2));
}

TEST_F(ReplayHtml, LongRunsAreDecimatedToTheBoundKeepingFirstAndLastFrame) {
  const ReplayInput input = SyntheticRun(3, 10000);
  const ReplayFrames frames = ResampleFrames(input, 2000);
  ASSERT_EQ(frames.t_s.size(), 2000u);
  EXPECT_EQ(frames.t_s.front(), 0.0);
  EXPECT_DOUBLE_EQ(frames.t_s.back(), 0.05 * 9999);
  EXPECT_TRUE(std::is_sorted(frames.t_s.begin(), frames.t_s.end()));
  EXPECT_EQ(std::adjacent_find(frames.t_s.begin(), frames.t_s.end()), frames.t_s.end());
}

TEST_F(ReplayHtml, EmptyInputGivesAPageWithNoFrames) {
  const std::string page = RenderReplay(scenario_, {}, {});
  EXPECT_THAT(page, HasSubstr("data-robots=\"0\" data-frames=\"0\""));
  EXPECT_EQ(EmbeddedData(page)["t"].size(), 0u);
}

TEST_F(ReplayHtml, PageReportsTheCountsAndEmbedsMatchingData) {
  const ReplayInput input = SyntheticRun(3, 40);
  const std::string page = RenderReplay(scenario_, input, {});
  EXPECT_THAT(page, HasSubstr("<body data-robots=\"3\" data-frames=\"40\" data-errors=\"\">"));
  EXPECT_THAT(page, HasSubstr("id=\"robot-count\""));
  EXPECT_THAT(page, HasSubstr("id=\"frame-count\""));
  EXPECT_THAT(page, HasSubstr("id=\"slider\""));
  EXPECT_THAT(page, HasSubstr("id=\"play\""));
  EXPECT_THAT(page, HasSubstr("requestAnimationFrame"));
  const nlohmann::json data = EmbeddedData(page);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["ids"], nlohmann::json({1, 2, 3}));
  EXPECT_EQ(data["t"].size(), 40u);
  EXPECT_EQ(data["H"].size(), 40u);
  ASSERT_EQ(data["frames"].size(), 40u);
  EXPECT_EQ(data["frames"][0].size(), 6u);  // x, y per robot
  EXPECT_EQ(data["region"].size(), 4u);
  EXPECT_EQ(data["interest"], nlohmann::json({{3.0, 2.0}}));
  EXPECT_EQ(data["avoid"], nlohmann::json({{1.0, 1.0}}));
  EXPECT_EQ(data["name"], "three-robots");
}

// Robot 1 walks over the observer at (1, 1); robot 4 stays at (3.5, 2.5).
TEST_F(ReplayHtml, EachFrameSaysHowHardTheObserverSeesEachRobot) {
  ReplayInput input;
  for (int k = 0; k <= 10; ++k) {
    input.poses.push_back({0.1 * k, RobotId(1), Vec2(0.2 + 0.16 * k, 0.2 + 0.16 * k)});
    input.poses.push_back({0.1 * k, RobotId(4), Vec2(3.5, 2.5)});
  }
  const nlohmann::json data = EmbeddedData(RenderReplay(scenario_, input, {}));
  ASSERT_EQ(data["seen"].size(), 11u);
  // φ2 peaks at (1, 1), robot 1's position at k = 5: the darkest shade there.
  EXPECT_EQ(data["seen"][5][0], 8);
  EXPECT_EQ(data["seen"][0][0], 0);
  for (const auto& frame : data["seen"]) EXPECT_EQ(frame[1], 0);
  const double peak = 0.1 / (2.0 * M_PI * 0.1);
  EXPECT_NEAR(data["seen_top"].get<double>(), peak, 1e-9 * peak);
}

TEST_F(ReplayHtml, PathsNoObserverSeesCarryNoShades) {
  ReplayInput input;
  for (int k = 0; k <= 10; ++k)
    input.poses.push_back({0.1 * k, RobotId(4), Vec2(3.5, 0.5 + 0.2 * k)});
  const nlohmann::json data = EmbeddedData(RenderReplay(scenario_, input, {}));
  EXPECT_TRUE(data["seen"].empty());
  EXPECT_EQ(data["seen_top"], 0.0);
}

TEST_F(ReplayHtml, PageIsSelfContained) {
  const std::string page = RenderReplay(scenario_, SyntheticRun(3, 40), {});
  EXPECT_THAT(page, Not(HasSubstr("://")));  // no http(s), file or any other URL
  EXPECT_THAT(page, Not(HasSubstr("src=")));
  EXPECT_THAT(page, Not(HasSubstr("href")));
  EXPECT_THAT(page, Not(HasSubstr("<link")));
  EXPECT_THAT(page, Not(HasSubstr("@import")));
  EXPECT_THAT(page, Not(HasSubstr("url(")));
  EXPECT_THAT(page, Not(HasSubstr("fetch(")));
  EXPECT_THAT(page, Not(HasSubstr("XMLHttpRequest")));
  EXPECT_THAT(page, HasSubstr("Content-Security-Policy\" content=\"default-src 'none'"));
  EXPECT_THAT(page, HasSubstr("window.onerror"));
}

TEST_F(ReplayHtml, FiftyRobotsAndTenThousandSamplesStayBounded) {
  const ReplayInput input = SyntheticRun(50, 10000);
  const std::string page = RenderReplay(scenario_, input, {});
  EXPECT_THAT(page, HasSubstr("data-robots=\"50\" data-frames=\"2000\""));
  EXPECT_EQ(EmbeddedData(page)["frames"].size(), 2000u);
  // 2000 frames x 50 robots x 2 coordinates of a few characters each.
  EXPECT_LT(page.size(), 3'000'000u);
}

TEST_F(ReplayHtml, ANameCannotCloseTheScriptOrInjectMarkup) {
  scenario_.name = "</script><b>x</b>";
  const std::string page = RenderReplay(scenario_, SyntheticRun(3, 5), {});
  EXPECT_THAT(page, Not(HasSubstr("<b>x</b>")));
  EXPECT_THAT(page, HasSubstr("&lt;/script&gt;&lt;b&gt;x&lt;/b&gt;"));
  EXPECT_EQ(EmbeddedData(page)["name"], "</script><b>x</b>");
}

TEST_F(ReplayHtml, RejectsAFrameBoundBelowTwo) {
  ReplayOptions options;
  options.max_frames = 1;
  try {
    RenderReplay(scenario_, {}, options);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("max_frames"));
  }
}

class ReplayFiles : public ReplayHtml {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("umbra-replay-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::filesystem::path dir_;
};

TEST_F(ReplayFiles, ReadsTheRunCsvsAndSkipsARowCutShort) {
  Write("trajectory.csv", "t,id,x,y\n0,1,0.5,0.5\n0,4,1.5,0.5\n0.05,1,0.6,0.5\n0.05,4,1.5");
  Write("objective.csv", "t,H,coverage,exposure\n0,-3,-2,1\n0.05,-2.5,-2,0.5\n0.1,-2");
  const ReplayInput input = ReadReplayInput(dir_);
  ASSERT_EQ(input.poses.size(), 3u);
  EXPECT_EQ(input.poses[2].id, RobotId(1));
  EXPECT_EQ(input.poses[2].position, Vec2(0.6, 0.5));
  ASSERT_EQ(input.objective.size(), 2u);
  EXPECT_EQ(input.objective[1].h, -2.5);
}

TEST_F(ReplayFiles, AMissingCsvIsNamed) {
  Write("trajectory.csv", "t,id,x,y\n");
  try {
    ReadReplayInput(dir_);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("objective.csv"));
  }
}

TEST_F(ReplayFiles, WriteReplayPutsThePageInTheRunDirectory) {
  RunDirectory run(dir_);
  run.AppendPose(0.0, RobotId(1), Vec2(0.5, 0.5));
  run.AppendPose(0.0, RobotId(4), Vec2(1.5, 0.5));
  run.AppendObjective(0.0, -3.0, -2.0, 1.0, 0.0, -3.0);
  run.Flush();
  WriteReplay(run, scenario_);
  std::ifstream in(dir_ / "replay.html");
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(page, HasSubstr("data-robots=\"2\" data-frames=\"1\""));
}

}  // namespace
}  // namespace umbra::report
