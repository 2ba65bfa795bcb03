// The command line against misuse, and what a killed run leaves behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "umbra/supervisor/child_process.h"

namespace umbra::testing {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path Dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("umbra-cli-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream all;
  all << in.rdbuf();
  return all.str();
}

struct Outcome {
  int status = -1;
  std::string output;
};

Outcome RunProgram(const std::string& program, const std::vector<std::string>& args,
                   const fs::path& dir) {
  std::vector<std::string> argv{(fs::path(UMBRA_BIN_DIR) / program).string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const fs::path log = dir / "out.log";
  fs::remove(log);
  supervisor::ChildProcess child(argv, log);
  Outcome o;
  o.status = child.WaitFor(60s).value_or(-1);
  o.output = Read(log);
  return o;
}

const std::string kDefault = std::string(UMBRA_SOURCE_DIR) + "/scenarios/default.yaml";

struct Misuse {
  const char* name;
  const char* program;
  std::vector<std::string> args;
  const char* message;
};

class CliRejects : public ::testing::TestWithParam<Misuse> {};

TEST_P(CliRejects, WithExitCode2AndAClearMessage) {
  const Misuse& m = GetParam();
  const fs::path dir = Dir(m.name);
  std::vector<std::string> args;
  for (const std::string& a : m.args) args.push_back(a == "$DIR" ? dir.string() : a);
  const Outcome o = RunProgram(m.program, args, dir);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr(m.message));
}

INSTANTIATE_TEST_SUITE_P(
    Misuse, CliRejects,
    ::testing::Values(
        Misuse{"UnknownVerb", "umbra", {"fly"}, "fly"},
        Misuse{"UnknownFlag", "umbra", {"simulate", kDefault, "--bogus"}, "bogus"},
        Misuse{
            "MissingScenario", "umbra", {"simulate", "/nonexistent/x.yaml"}, "/nonexistent/x.yaml"},
        Misuse{"UnwritableOut",
               "umbra",
               {"simulate", kDefault, "--out", "/proc/umbra/out"},
               "cannot create output directory /proc/umbra/out"},
        Misuse{"EvalWithoutMission", "umbra", {"eval"}, "--mission"},
        Misuse{"EvalMissingPositions",
               "umbra",
               {"eval", "--mission", kDefault, "--positions", "/nonexistent.csv"},
               "cannot read positions file /nonexistent.csv"},
        Misuse{"LaunchUnwritableOut",
               "umbra",
               {"launch", kDefault, "--out", "/proc/umbra/out"},
               "cannot create output directory"},
        Misuse{
            "LaunchMissingScenario", "umbra", {"launch", "/nonexistent.yaml"}, "/nonexistent.yaml"},
        Misuse{"LaunchTilesWithoutFilter",
               "umbra",
               {"launch", kDefault, "--all-states", "--tile-partitions"},
               "--tile-partitions needs the neighbour filter"},
        Misuse{"LaunchAgentNiceOutOfRange",
               "umbra",
               {"launch", kDefault, "--agent-nice", "20"},
               "--agent-nice"},
        Misuse{"AgentBadId", "umbra-agent", {"--id", "-3"}, "--id"},
        Misuse{"AgentTilesWithoutFilter",
               "umbra-agent",
               {"--id", "1", "--tile-partitions", "--all-states"},
               "--tile-partitions needs the neighbour filter"},
        Misuse{"AgentUnknownFlag", "umbra-agent", {"--id", "1", "--fast"}, "fast"},
        Misuse{"SimBadDomain", "umbra-sim", {"--domain", "999"}, "999"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, EvalRejectsAPositionsFileWithNaNNamingTheLine) {
  const fs::path dir = Dir("nan");
  std::ofstream(dir / "p.csv") << "id,x,y\n1,1.0,1.0\n2,nan,1.0\n";
  const Outcome o = RunProgram(
      "umbra", {"eval", "--mission", kDefault, "--positions", (dir / "p.csv").string()}, dir);
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("p.csv:3"));
}

TEST(Cli, AKilledSimulationLeavesReadableData) {
  const fs::path dir = Dir("killed");
  // A run that cannot converge (tolerance far below reach) and takes minutes.
  std::string scenario = Read(kDefault);
  scenario = scenario.substr(0, scenario.find("controller:")) +
             "controller: {gain: 1.0, rate_hz: 20, tolerance: 1.0e-15, max_time_s: 100000}\n";
  std::ofstream(dir / "long.yaml") << scenario;
  supervisor::ChildProcess run(
      {(fs::path(UMBRA_BIN_DIR) / "umbra").string(), "simulate", (dir / "long.yaml").string(),
       "--out", (dir / "run").string(), "--quiet"},
      dir / "run.log");
  const auto rows = [&] {
    std::ifstream in(dir / "run/trajectory.csv");
    return std::count(std::istreambuf_iterator<char>(in), {}, '\n');
  };
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (rows() < 5000 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  ASSERT_GE(rows(), 5000) << "the run wrote nothing";
  run.Signal(SIGKILL);
  ASSERT_EQ(run.WaitFor(10s).value_or(0), 128 + SIGKILL);
  // Every row that reached the file is whole; summary.json is valid JSON.
  std::ifstream in(dir / "run/trajectory.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,id,x,y");
  while (std::getline(in, line)) ASSERT_EQ(std::count(line.begin(), line.end(), ','), 3) << line;
  const nlohmann::json summary = nlohmann::json::parse(Read(dir / "run/summary.json"));
  EXPECT_EQ(summary["mode"], "simulate");
  EXPECT_FALSE(summary["converged"].get<bool>());
  EXPECT_FALSE(fs::exists(dir / "run/.summary.json.tmp"));
}

}  // namespace
}  // namespace umbra::testing
