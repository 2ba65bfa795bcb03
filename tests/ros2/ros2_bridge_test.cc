// umbra-ros2-bridge against fake TurtleBot-style robots on Cyclone DDS (another
// vendor, sharing no code with Umbra's transport): the team converges where
// `umbra simulate` does, the wire is ROS 2's, and the bridge stops a robot
// whose agent dies, whose pose stops, and on `umbra stop`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "runtime_support.h"
#include "umbra/core/simulation.h"

namespace umbra::testing {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

constexpr double kLookahead_m = 0.05;

struct Start {
  int id;
  Vec2 point;
  double heading_rad;
};

const std::vector<Start> kStarts = {
    {1, {2.5, 2.8}, 0.0}, {2, {3.5, 2.6}, 1.57}, {3, {3.2, 3.6}, 3.14}, {4, {2.6, 3.4}, -1.57}};

// Four unicycles, each robot's odometry frame where it boots (its axle at the
// start, facing its heading). `extra_links` adds keys to each link; `faults`
// and the speed limit shape the safety test.
std::string Mission(int ros_domain, const std::vector<std::string>& extra_links,
                    double max_speed_mps, const std::string& faults = "") {
  std::ostringstream yaml;
  yaml.precision(17);
  yaml
      << "name: four-turtlebots\nregion: [[0, 0], [6, 0], [6, 6], [0, 6]]\nk1: 1.0\nk2: 1.0\n"
      << "interest:\n  - {mean: [1.5, 1.5], sigma2: 0.8}\n  - {mean: [4.5, 1.5], sigma2: 0.8}\n"
      << "  - {mean: [4.5, 4.5], sigma2: 0.8}\n  - {mean: [1.5, 4.5], sigma2: "
         "0.8}\ninterest_floor: 0.01\n"
      << "avoid:\n  - {mean: [3.0, 3.0], sigma2: 0.3, weight: 0.2}\nrobot_radius_m: 0.1\nrobots:\n";
  for (const Start& s : kStarts) {
    yaml << "  - {id: " << s.id << ", start: [" << s.point.x() << ", " << s.point.y()
         << "], heading_rad: " << s.heading_rad << "}\n";
  }
  yaml << "controller: {gain: 2.0, rate_hz: 20, tolerance: 1.0e-4, max_time_s: 150}\n"
       << "hardware:\n  max_speed_mps: " << max_speed_mps
       << "\n  max_accel_mps2: 2.0\n  model: unicycle\n"
       << "  lookahead_m: " << kLookahead_m << "\n  ros2:\n    domain_id: " << ros_domain
       << "\n    robots:\n";
  for (std::size_t i = 0; i < kStarts.size(); ++i) {
    const Start& s = kStarts[i];
    const Vec2 axle =
        s.point - kLookahead_m * Vec2(std::cos(s.heading_rad), std::sin(s.heading_rad));
    yaml << "      - {id: " << s.id << ", namespace: /tb" << s.id << ", frame: {x_m: " << axle.x()
         << ", y_m: " << axle.y() << ", yaw_rad: " << s.heading_rad << "}"
         << (i < extra_links.size() && !extra_links[i].empty() ? ", " + extra_links[i] : "")
         << "}\n";
  }
  yaml << faults;
  return yaml.str();
}

std::string Text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The unix time of the first `event` line ("stopped", "moving") after `after_unix_s`.
std::optional<double> EventAfter(const std::filesystem::path& log, const std::string& event,
                                 double after_unix_s) {
  std::istringstream lines(Text(log));
  std::string line;
  const std::string prefix = event + " unix_s=";
  while (std::getline(lines, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    const double t = std::stod(line.substr(prefix.size()));
    if (t > after_unix_s) return t;
  }
  return std::nullopt;
}

double UnixNowS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

class FakeRobots {
 public:
  // One Cyclone robot per start, on loopback only (cyclonedds_loopback.xml).
  FakeRobots(const std::filesystem::path& dir, int ros_domain,
             const std::vector<std::vector<std::string>>& flags, int umbra_domain = -1) {
    setenv("CYCLONEDDS_URI", "file://" UMBRA_CYCLONE_CONFIG, 1);
    for (std::size_t i = 0; i < kStarts.size(); ++i) {
      std::vector<std::string> argv{(BinDir() / "fake_ros2_robot").string(), "--domain",
                                    std::to_string(ros_domain), "--namespace",
                                    "/tb" + std::to_string(kStarts[i].id)};
      if (umbra_domain >= 0) {
        for (const std::string& a : {std::string("--umbra-domain"), std::to_string(umbra_domain),
                                     std::string("--umbra-id"), std::to_string(kStarts[i].id)}) {
          argv.push_back(a);
        }
      }
      if (i < flags.size()) argv.insert(argv.end(), flags[i].begin(), flags[i].end());
      logs_.push_back(dir / ("robot-" + std::to_string(kStarts[i].id) + ".log"));
      robots_.push_back(std::make_unique<supervisor::ChildProcess>(argv, logs_.back()));
    }
  }
  const std::filesystem::path& log(std::size_t i) const { return logs_.at(i); }
  supervisor::ChildProcess& robot(std::size_t i) { return *robots_.at(i); }
  // Ends every robot (SIGTERM: it prints its final pose) and waits.
  void EndAll() {
    for (auto& r : robots_) r->Terminate(5s);
  }

 private:
  std::vector<std::filesystem::path> logs_;
  std::vector<std::unique_ptr<supervisor::ChildProcess>> robots_;
};

supervisor::ChildProcess Launch(const std::filesystem::path& dir, const std::string& scenario_file,
                                int domain) {
  return supervisor::ChildProcess({(BinDir() / "umbra").string(), "launch", scenario_file,
                                   "--bridge", "ros2", "--out", (dir / "run").string(), "--domain",
                                   std::to_string(domain), "--quiet", "--profiles", ProfilesFile()},
                                  dir / "launch.log");
}

std::filesystem::path Write(const std::filesystem::path& dir, const std::string& yaml) {
  const std::filesystem::path file = dir / "mission.yaml";
  std::ofstream(file) << yaml;
  return file;
}

TEST(Ros2Bridge, CycloneTurtlebotsConvergeWhereSimulateDoesOverTheRos2Wire) {
  const std::filesystem::path dir = TestDir("ros2-converge");
  // Robot 3 is tracked by motion capture (PoseStamped), robot 4 takes TwistStamped.
  const std::string yaml =
      Mission(168, {"", "", "pose_source: pose_stamped", "command_sink: twist_stamped"}, 0.5);
  const std::filesystem::path file = Write(dir, yaml);
  FakeRobots robots(dir, 168, {{}, {}, {"--pose-stamped"}, {"--twist-stamped"}}, 167);
  supervisor::ChildProcess launch = Launch(dir, file.string(), 167);
  const std::optional<int> status = launch.WaitFor(200s);
  robots.EndAll();
  ASSERT_TRUE(status.has_value()) << "umbra launch did not finish";
  ASSERT_EQ(*status, 0) << "see " << (dir / "launch.log");

  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  EXPECT_EQ(summary["outcome"], "converged");
  EXPECT_EQ(summary["overlaps"], 0);
  EXPECT_GT(summary["min_separation_m"].get<double>(), 0.0);
  // Where the robots are, by their own odometry through each frame.
  const Scenario scenario = ParseScenario(yaml, file.string());
  std::vector<Vec2> launched;
  for (std::size_t i = 0; i < kStarts.size(); ++i) {
    const std::string log = Text(robots.log(i));
    double x = 0, y = 0, yaw = 0;
    const std::size_t at = log.find("final x=");
    ASSERT_NE(at, std::string::npos) << robots.log(i);
    ASSERT_EQ(std::sscanf(log.c_str() + at, "final x=%lf y=%lf yaw=%lf", &x, &y, &yaw), 3);
    const PlanarTransform& frame = scenario.hardware.ros2.LinkOf(RobotId(kStarts[i].id)).frame;
    launched.push_back(frame.Apply(Vec2(x, y)) +
                       kLookahead_m *
                           Vec2(std::cos(yaw + frame.yaw_rad), std::sin(yaw + frame.yaw_rad)));
    // The same point, as Umbra's own umbra_pose told a Cyclone reader.
    double ux = 0, uy = 0;
    int id = 0;
    const std::size_t umbra_at = log.find("umbra last_pose");
    ASSERT_NE(umbra_at, std::string::npos) << "no Umbra pose decoded: " << robots.log(i);
    ASSERT_EQ(
        std::sscanf(log.c_str() + umbra_at, "umbra last_pose id=%d x=%lf y=%lf", &id, &ux, &uy), 3);
    EXPECT_EQ(id, kStarts[i].id);
    EXPECT_NEAR(ux, launched.back().x(), 1e-3) << robots.log(i);
    EXPECT_NEAR(uy, launched.back().y(), 1e-3) << robots.log(i);
    // The wire as the Cyclone robot saw it: ROS 2's names, types and QoS.
    const std::string ns = "/tb" + std::to_string(kStarts[i].id);
    const std::string type =
        i == 3 ? "geometry_msgs::msg::dds_::TwistStamped_" : "geometry_msgs::msg::dds_::Twist_";
    EXPECT_THAT(log, HasSubstr("wire publication topic=rt" + ns + "/cmd_vel type=" + type +
                               " reliability=reliable durability=volatile"));
    EXPECT_THAT(log, HasSubstr("wire participant user_data=enclave=/;"));
  }
  Simulation sim(scenario);
  while (sim.time_s() < scenario.controller.max_time_s && sim.Step()) {
  }
  ASSERT_TRUE(sim.converged());
  const double gap = MatchedDistance(launched, sim.positions());
  EXPECT_LT(gap, 1e-3 * scenario.region.Diameter())
      << "launch and simulate differ by " << gap << " m";
  RecordProperty("launch_vs_simulate_m", std::to_string(gap));
}

TEST(Ros2Bridge, StopsARobotWhoseAgentDiesWhosePoseStopsAndTheTeamOnUmbraStop) {
  const std::filesystem::path dir = TestDir("ros2-safety");
  // Slow robots, so that each is still moving when its turn comes; agent 1 is killed 4 s in (they
  // start moving after about 2.5 s).
  const std::filesystem::path file =
      Write(dir, Mission(170, {}, 0.1, "faults:\n  - {at_s: 4.0, kill: 1}\n"));
  FakeRobots robots(dir, 170, {});
  const double started_unix_s = UnixNowS();
  supervisor::ChildProcess launch = Launch(dir, file.string(), 169);
  const std::filesystem::path bridge_log = dir / "run/logs/sim.log";

  // 1. The agent dies: its robot gets a zero Twist from the bridge's watchdog.
  ASSERT_TRUE(WaitUntil(
      [&] { return EventAfter(robots.log(0), "moving", started_unix_s).has_value(); }, 60s))
      << robots.log(0);
  ASSERT_TRUE(WaitUntil(
      [&] { return EventAfter(robots.log(0), "stopped", started_unix_s).has_value(); }, 60s))
      << "robot 1 kept moving after its agent was killed; see " << bridge_log;
  // (A robot's hold changes are logged at most once a second.)
  EXPECT_TRUE(WaitUntil(
      [&] {
        return Text(bridge_log).find("robot 1: zero Twist: no valid command (watchdog)") !=
               std::string::npos;
      },
      30s))
      << bridge_log;
  EXPECT_THAT(Text(dir / "run/events.csv"), HasSubstr(",fault,1,kill robot 1"));

  // 2. Robot 2's pose stops (a dead sensor): the bridge stops it.
  ASSERT_FALSE(EventAfter(robots.log(1), "stopped", started_unix_s).has_value())
      << "robot 2 stopped too early";
  const double paused_unix_s = UnixNowS();
  robots.robot(1).Signal(SIGUSR1);
  ASSERT_TRUE(WaitUntil(
      [&] { return EventAfter(robots.log(1), "stopped", paused_unix_s).has_value(); }, 30s))
      << "robot 2 kept moving without a pose; see " << bridge_log;
  // Its agent, short of poses too, lets its commands expire first; the
  // bridge's own pose timeout holds the robot as well.
  EXPECT_TRUE(WaitUntil(
      [&] {
        return Text(bridge_log).find("robot 2: zero Twist: its pose stopped") != std::string::npos;
      },
      30s))
      << bridge_log;
  RecordProperty(
      "pose_stop_to_zero_twist_s",
      std::to_string(*EventAfter(robots.log(1), "stopped", paused_unix_s) - paused_unix_s));

  // 3. `umbra stop`: the bridge stops every robot before it exits.
  // Robots 3 and 4 may stop on their own first (they keep clear of robot 1,
  // silent since its agent died): the stop is judged on those still moving.
  std::vector<std::size_t> moving;
  for (std::size_t i : {2, 3}) {
    if (!EventAfter(robots.log(i), "stopped", started_unix_s)) moving.push_back(i);
  }
  ASSERT_FALSE(moving.empty()) << "robots 3 and 4 stopped before umbra stop: " << robots.log(2)
                               << " " << robots.log(3);
  const double stop_unix_s = UnixNowS();
  supervisor::ChildProcess stop(
      {(BinDir() / "umbra").string(), "stop", "--domain", "169", "--profiles", ProfilesFile()},
      dir / "stop.log");
  ASSERT_EQ(stop.WaitFor(60s), std::optional<int>(0)) << dir / "stop.log";
  for (std::size_t i : moving) {
    ASSERT_TRUE(WaitUntil(
        [&] { return EventAfter(robots.log(i), "stopped", stop_unix_s).has_value(); }, 30s))
        << robots.log(i);
  }
  ASSERT_TRUE(launch.WaitFor(60s).has_value());
  EXPECT_THAT(Text(bridge_log), HasSubstr("zero Twist sent to 4 robots, acknowledged by 4"));
  robots.EndAll();
  // How long the stop took, for docs/ros2.md (not a test goal).
  RecordProperty("umbra_stop_to_zero_twist_s",
                 std::to_string(*EventAfter(robots.log(moving.front()), "stopped", stop_unix_s) -
                                stop_unix_s));
}

// A robot whose frame is set wrong (its odometry lands 20 m off the region) is
// never driven; the others are.
TEST(Ros2Bridge, NeverDrivesARobotWhosePoseIsOutsideTheRegion) {
  const std::filesystem::path dir = TestDir("ros2-outside");
  std::string yaml = Mission(172, {}, 0.5);
  const std::string wrong = "      - {id: 4, namespace: /tb4, frame: {x_m: ";
  const std::size_t at = yaml.find(wrong);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at + wrong.size(), yaml.find(',', at + wrong.size()) - at - wrong.size(), "22.6");
  const std::filesystem::path file = Write(dir, yaml);
  FakeRobots robots(dir, 172, {});
  const double started_unix_s = UnixNowS();
  supervisor::ChildProcess launch = Launch(dir, file.string(), 171);
  const std::filesystem::path bridge_log = dir / "run/logs/sim.log";
  ASSERT_TRUE(WaitUntil(
      [&] {
        return Text(bridge_log).find("robot 4: zero Twist: its pose is outside the region") !=
               std::string::npos;
      },
      60s))
      << bridge_log;
  for (std::size_t i : {0, 1, 2}) {
    ASSERT_TRUE(WaitUntil(
        [&] { return EventAfter(robots.log(i), "moving", started_unix_s).has_value(); }, 60s))
        << robots.log(i);
  }
  EXPECT_FALSE(EventAfter(robots.log(3), "moving", started_unix_s).has_value()) << robots.log(3);
  EXPECT_THAT(Text(bridge_log), ::testing::Not(HasSubstr("robot 4: driven")));
  supervisor::ChildProcess stop(
      {(BinDir() / "umbra").string(), "stop", "--domain", "171", "--profiles", ProfilesFile()},
      dir / "stop.log");
  ASSERT_EQ(stop.WaitFor(60s), std::optional<int>(0)) << dir / "stop.log";
  ASSERT_TRUE(launch.WaitFor(60s).has_value());
  robots.EndAll();
  EXPECT_FALSE(EventAfter(robots.log(3), "moving", started_unix_s).has_value()) << robots.log(3);
}

}  // namespace
}  // namespace umbra::testing
