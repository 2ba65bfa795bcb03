// Helpers of the runtime integration tests: real processes on a private DDS
// domain, loopback and shared memory only (the default "umbra_local" profile).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "umbra/core/scenario.h"
#include "umbra/supervisor/child_process.h"
#include "umbra/supervisor/supervision.h"
#include "umbra/supervisor/team_monitor.h"

namespace umbra::testing {

/// A quick 4-robot mission with one φ1 peak per robot and a weak φ2 in the
/// middle, shared by the runtime and fault tests.
inline constexpr const char* kFourRobots = R"(
name: four-robots
region: [[0, 0], [6, 0], [6, 6], [0, 6]]
k1: 1.0
k2: 1.0
interest:
  - {mean: [1.5, 1.5], sigma2: 0.8}
  - {mean: [4.5, 1.5], sigma2: 0.8}
  - {mean: [4.5, 4.5], sigma2: 0.8}
  - {mean: [1.5, 4.5], sigma2: 0.8}
interest_floor: 0.01
avoid:
  - {mean: [3.0, 3.0], sigma2: 0.3, weight: 0.2}
robots:
  - {id: 1, start: [2.5, 2.8]}
  - {id: 2, start: [3.5, 2.6]}
  - {id: 3, start: [3.2, 3.6]}
  - {id: 4, start: [2.6, 3.4]}
controller: {gain: 2.0, rate_hz: 20, tolerance: 1.0e-4, max_time_s: 150}
hardware: {max_speed_mps: 1.0, max_accel_mps2: 4.0}
)";

// Largest distance between matched robots, pairing the closest first: it tells
// a relabelling of one configuration (small) from another optimum (large).
inline double MatchedDistance(std::vector<Vec2> a, std::vector<Vec2> b) {
  double worst = 0.0;
  while (!a.empty()) {
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j)
        if ((a[i] - b[j]).norm() < (a[bi] - b[bj]).norm()) bi = i, bj = j;
    worst = std::max(worst, (a[bi] - b[bj]).norm());
    a.erase(a.begin() + bi);
    b.erase(b.begin() + bj);
  }
  return worst;
}

inline std::filesystem::path BinDir() { return UMBRA_BIN_DIR; }
inline std::filesystem::path SourceDir() { return UMBRA_SOURCE_DIR; }
inline std::string ProfilesFile() {
  return (SourceDir() / "transport/profiles/umbra_profiles.xml").string();
}

/// Removes the directories TestDir made for a test once it has passed; a
/// failed test keeps them, for its logs.
class TestDirCleaner : public ::testing::EmptyTestEventListener {
 public:
  static std::vector<std::filesystem::path>& Made() {
    static std::vector<std::filesystem::path> made;
    return made;
  }
  void OnTestEnd(const ::testing::TestInfo& info) override {
    std::error_code ignored;  // a directory that cannot go stays behind
    if (info.result()->Passed()) {
      for (const std::filesystem::path& dir : Made()) std::filesystem::remove_all(dir, ignored);
    }
    Made().clear();
  }
};

/// A fresh directory in the temporary directory for one test; removed when
/// the test passes.
inline std::filesystem::path TestDir(const std::string& name) {
  static const bool cleaner_installed = [] {
    ::testing::UnitTest::GetInstance()->listeners().Append(new TestDirCleaner);  // gtest owns it
    return true;
  }();
  (void)cleaner_installed;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("umbra-it-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  TestDirCleaner::Made().push_back(dir);
  return dir;
}

/// Polls `condition` every 50 ms until it holds or `deadline` passes.
inline bool WaitUntil(const std::function<bool()>& condition, std::chrono::seconds deadline) {
  const auto end = std::chrono::steady_clock::now() + deadline;
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return condition();
}

/// The whole text of `file` ("" when it cannot be read).
inline std::string Slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::vector<std::string> DdsArgs(int domain) {
  return {"--domain", std::to_string(domain), "--transport", "local", "--profiles", ProfilesFile()};
}

/// A test monitor's participant on `domain`, loopback and shared memory only.
inline transport::ParticipantOptions MonitorOptions(int domain,
                                                    const std::string& name = "test-monitor") {
  transport::ParticipantOptions options;
  options.domain_id = domain;
  options.name = name;
  options.profile = "umbra_local";
  options.profiles_file = ProfilesFile();
  return options;
}

/// A team started by hand (no launcher): bridge, agents and a monitor.
class ManualTeam {
 public:
  ManualTeam(const Scenario& scenario, int domain, const std::filesystem::path& dir)
      : scenario_(scenario), domain_(domain), dir_(dir) {
    monitor_ = std::make_unique<supervisor::TeamMonitor>(MonitorOptions(domain));
    version_ = 7;
    monitor_->PublishMission(scenario, version_);
    std::vector<std::string> sim{(BinDir() / "umbra-sim").string()};
    for (const std::string& a : DdsArgs(domain)) sim.push_back(a);
    sim_ = std::make_unique<supervisor::ChildProcess>(sim, dir / "sim.log");
  }

  void StartAgent(RobotId id) {
    std::vector<std::string> args{(BinDir() / "umbra-agent").string(), "--id", id.ToString(),
                                  "--stats", StatsFile(id).string()};
    for (const std::string& a : DdsArgs(domain_)) args.push_back(a);
    agents_[id] = std::make_unique<supervisor::ChildProcess>(
        args, dir_ / ("agent-" + id.ToString() + ".log"));
  }

  /// Starts the agents of `ids` and waits until exactly they are live and converged.
  bool StartConverged(const std::vector<RobotId>& ids, std::chrono::seconds deadline) {
    for (RobotId id : ids) StartAgent(id);
    return WaitConverged(ids, deadline);
  }

  /// Waits until every agent in `ids` has been heard at least once.
  bool WaitHeard(const std::vector<RobotId>& ids) {
    return umbra::testing::WaitUntil(
        [&] {
          const auto agents = monitor_->Agents();
          for (RobotId id : ids)
            if (!agents.count(id)) return false;
          return true;
        },
        std::chrono::seconds(30));
  }

  /// Publishes `scenario` as mission `version`; WaitConverged then waits
  /// for that version when it is newer than the current one.
  void PublishMission(const Scenario& scenario, std::uint32_t version) {
    monitor_->PublishMission(scenario, version);
    version_ = std::max(version_, version);
  }
  supervisor::ChildProcess& agent(RobotId id) { return *agents_.at(id); }
  /// Where robot id's agent writes its stats when it stops (SIGTERM, SHUTDOWN).
  std::filesystem::path StatsFile(RobotId id) const {
    return dir_ / ("agent-" + id.ToString() + ".stats.json");
  }
  supervisor::TeamMonitor& monitor() { return *monitor_; }

  /// Waits until exactly the agents `live` are live and all converged.
  bool WaitConverged(const std::vector<RobotId>& live, std::chrono::seconds deadline) {
    return WaitUntil(
        [&] {
          const auto agents = monitor_->Agents();
          const double now_s = monitor_->NowS();
          for (RobotId id : live) {
            const auto it = agents.find(id);
            if (it == agents.end() || !it->second.alive || now_s - it->second.heard_s > 1.0)
              return false;
          }
          return supervisor::TeamConverged(agents, now_s, 1.0, version_, live.size());
        },
        deadline);
  }

  /// Latest positions (from the agents' states) of the given robots.
  std::vector<Vec2> Positions(const std::vector<RobotId>& ids) {
    const auto agents = monitor_->Agents();
    std::vector<Vec2> out;
    for (RobotId id : ids) out.push_back(agents.at(id).position);
    return out;
  }

 private:
  Scenario scenario_;
  int domain_;
  std::filesystem::path dir_;
  std::uint32_t version_ = 0;
  std::unique_ptr<supervisor::TeamMonitor> monitor_;
  std::unique_ptr<supervisor::ChildProcess> sim_;
  std::map<RobotId, std::unique_ptr<supervisor::ChildProcess>> agents_;
};

}  // namespace umbra::testing
