// A FleetControl that records what supervision asked of the processes, for
// the fault injector's and the restarter's tests.
#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fleet_control.h"
#include "umbra/core/scenario.h"

namespace umbra::supervisor::test {

class FakeFleet final : public FleetControl {
 public:
  void SignalAgent(RobotId id, int signal) override {
    Record("signal " + id.ToString() + " " + std::to_string(signal));
  }
  void TerminateAgent(RobotId id, std::chrono::milliseconds grace) override {
    Record("terminate " + id.ToString() + " " + std::to_string(grace.count()) + " ms");
  }
  void StartAgent(RobotId id) override { Record("start " + id.ToString()); }
  void SignalSim(int signal) override { Record("signal sim " + std::to_string(signal)); }
  void StartSim() override { Record("start sim"); }

  /// The calls since the last Take, oldest first.
  std::vector<std::string> Take() {
    std::vector<std::string> taken;
    taken.swap(calls_);
    return taken;
  }

 private:
  void Record(std::string call) { calls_.push_back(std::move(call)); }
  std::vector<std::string> calls_;
};

/// Four robots in a 10 m square; the caller adds faults and validates.
inline Scenario FourRobots() {
  Scenario scenario;
  scenario.name = "faults";
  scenario.region = ConvexPolygon::FromVertices({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  scenario.interest.components.push_back({Vec2(5, 5), Eigen::Matrix2d::Identity(), 1.0});
  scenario.avoid.components.push_back({Vec2(1, 1), Eigen::Matrix2d::Identity(), 0.5});
  for (int i = 1; i <= 4; ++i) scenario.robots.push_back({RobotId(i), Vec2(2.0 * i, 3.0), {}, {}});
  return scenario;
}

/// Lines of a file after its header.
inline std::vector<std::string> DataLines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

/// A fresh file path for this test's events.csv.
inline std::filesystem::path EventsFile(const std::string& test_name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "umbra-supervisor-tests";
  std::filesystem::create_directories(dir);
  return dir / (test_name + "-" + std::to_string(::getpid()) + ".csv");
}

}  // namespace umbra::supervisor::test
