#include "umbra/core/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

namespace umbra {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kTolerance = 1e-12;
const char* const kSource = "test.yaml";

// A valid mission with one top-level key per line, so a key's line is its
// position + 1. Tests edit single keys of it.
const std::vector<std::pair<std::string, std::string>> kBaseKeys = {
    {"name", "test"},
    {"region", "[[0, 0], [10, 0], [10, 10], [0, 10]]"},
    {"k1", "1.0"},
    {"k2", "2.0"},
    {"interest", "[{mean: [2, 7], sigma2: 0.5}]"},
    {"interest_floor", "0.0"},
    {"avoid", "[{mean: [8, 8], sigma2: 0.1}]"},
    {"avoid_floor", "0.0"},
    {"robots", "[{id: 1, start: [1, 1]}, {id: 2, start: [2, 1]}]"},
    {"controller", "{gain: 1.0}"},
    {"hardware", "{max_speed_mps: 0.5}"},
};

// Replaces (or appends) top-level `key` with `value`; a null value removes it.
struct Edit {
  std::string key;
  const char* value;
};

struct Document {
  std::string text;
  int line_of_edit = -1;  ///< line of the first edited key, -1 if removed
};

Document Build(const std::vector<Edit>& edits = {}) {
  std::vector<std::pair<std::string, std::string>> keys = kBaseKeys;
  for (const Edit& edit : edits) {
    auto it =
        std::find_if(keys.begin(), keys.end(), [&](const auto& k) { return k.first == edit.key; });
    if (edit.value == nullptr) {
      if (it != keys.end()) keys.erase(it);
    } else if (it != keys.end()) {
      it->second = edit.value;
    } else {
      keys.emplace_back(edit.key, edit.value);
    }
  }
  Document doc;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    doc.text += keys[k].first + ": " + keys[k].second + "\n";
    if (!edits.empty() && keys[k].first == edits.front().key) doc.line_of_edit = int(k) + 1;
  }
  return doc;
}

// Parses text that must be rejected and returns the error.
ScenarioError ParseError(const std::string& text) {
  try {
    ParseScenario(text, kSource);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return ScenarioError("", "", -1, "");
}

// ---------------------------------------------------------------------------
// Families of rejected single-key edits.

struct BadEdit {
  const char* name;     ///< test-name suffix
  const char* key;      ///< top-level key edited
  const char* value;    ///< its new value, nullptr to remove it
  const char* field;    ///< field path the error must name
  const char* problem;  ///< words the problem must contain
};

class ScenarioRejectsEdit : public ::testing::TestWithParam<BadEdit> {};

TEST_P(ScenarioRejectsEdit, NamingTheFieldAndLine) {
  const BadEdit& c = GetParam();
  const Document doc = Build({{c.key, c.value}});
  const ScenarioError e = ParseError(doc.text);
  EXPECT_EQ(e.field(), c.field) << e.what();
  EXPECT_THAT(e.what(), StartsWith(std::string(kSource) + ": " + c.field));
  EXPECT_THAT(e.what(), HasSubstr(c.problem));
  if (c.value != nullptr) {
    EXPECT_EQ(e.line(), doc.line_of_edit) << e.what();
  }
}

std::string EditName(const ::testing::TestParamInfo<BadEdit>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(
    BadFaults, ScenarioRejectsEdit,
    ::testing::Values(
        BadEdit{"FaultUnknownRobot", "faults", "[{at_s: 1, kill: 9}]", "faults[0]",
                "robot 9, which is not in the mission"},
        BadEdit{"FaultNegativeTime", "faults", "[{at_s: -1, kill: 1}]", "faults[0].at_s", ">= 0"},
        BadEdit{"FaultsOutOfOrder", "faults", "[{at_s: 5, kill: 1}, {at_s: 2, restart: 1}]",
                "faults[1]", "comes before"},
        BadEdit{"FaultRestartWithoutKill", "faults", "[{at_s: 1, restart: 2}]", "faults[0]",
                "was not killed"},
        BadEdit{"FaultPauseWithoutDuration", "faults", "[{at_s: 1, pause: 1}]", "faults[0]",
                "for_s > 0"},
        BadEdit{"FaultLossOutOfRange", "faults", "[{at_s: 1, loss: {cmd: 1.5}}]",
                "faults[0].loss.cmd", "probability"},
        BadEdit{"FaultTwoKinds", "faults", "[{at_s: 1, kill: 1, kill_sim: true}]", "faults[0]",
                "exactly one of"},
        BadEdit{"FaultUnknownKey", "faults", "[{at_s: 1, explode: 1}]", "faults[0].explode",
                "unknown key"},
        BadEdit{"FaultRestartSimWhileUp", "faults", "[{at_s: 1, restart_sim: true}]", "faults[0]",
                "not killed before"}),
    EditName);

TEST(Scenario, ParsesAFaultSchedule) {
  const Document doc =
      Build({{"faults",
              "[{at_s: 2, loss: {cmd: 0.3, pose: 0.1}}, {at_s: 4, pause: 2, for_s: 3},"
              " {at_s: 5, kill: 1}, {at_s: 9, restart: 1},"
              " {at_s: 10, kill_sim: true}, {at_s: 12, restart_sim: true}]"}});
  const Scenario s = ParseScenario(doc.text, kSource);
  ASSERT_EQ(s.faults.size(), 6u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kLoss);
  EXPECT_DOUBLE_EQ(s.faults[0].cmd_loss, 0.3);
  EXPECT_DOUBLE_EQ(s.faults[0].pose_loss, 0.1);
  EXPECT_EQ(s.faults[1].kind, FaultKind::kPause);
  EXPECT_EQ(s.faults[1].robot, RobotId(2));
  EXPECT_DOUBLE_EQ(s.faults[1].for_s, 3.0);
  EXPECT_EQ(s.faults[3].kind, FaultKind::kRestart);
  EXPECT_EQ(s.faults[5].kind, FaultKind::kRestartSim);
}

INSTANTIATE_TEST_SUITE_P(
    BadRegion, ScenarioRejectsEdit,
    ::testing::Values(
        BadEdit{"NonConvex", "region", "[[0, 0], [10, 0], [5, 2], [10, 10], [0, 10]]", "region",
                "not convex"},
        BadEdit{"SelfIntersecting", "region", "[[0, 0], [10, 10], [10, 0], [0, 10]]", "region",
                "self-intersecting"},
        BadEdit{"FewerThanThreeVertices", "region", "[[0, 0], [10, 0]]", "region", "at least 3"},
        BadEdit{"RepeatedVertex", "region", "[[0, 0], [10, 0], [10, 0], [10, 10], [0, 10]]",
                "region", "repeated"},
        BadEdit{"CollinearVertices", "region", "[[0, 0], [5, 0], [10, 0], [10, 10], [0, 10]]",
                "region", "collinear"}),
    EditName);

INSTANTIATE_TEST_SUITE_P(
    OutOfRange, ScenarioRejectsEdit,
    ::testing::Values(
        BadEdit{"ZeroK1", "k1", "0", "k1", "> 0"}, BadEdit{"NegativeK1", "k1", "-1", "k1", "> 0"},
        BadEdit{"ZeroK2", "k2", "0", "k2", "> 0"}, BadEdit{"NegativeK2", "k2", "-2", "k2", "> 0"},
        BadEdit{"ZeroInterestWeight", "interest", "[{mean: [2, 7], sigma2: 0.5, weight: 0}]",
                "interest[0].weight", "> 0"},
        BadEdit{"NegativeAvoidWeight", "avoid",
                "[{mean: [8, 8], sigma2: 0.1}, {mean: [1, 8], sigma2: 0.1, weight: -1}]",
                "avoid[1].weight", "> 0"},
        BadEdit{"ZeroSigma2", "interest", "[{mean: [2, 7], sigma2: 0}]", "interest[0].sigma2",
                "> 0"},
        BadEdit{"NegativeSigma2", "avoid", "[{mean: [8, 8], sigma2: -0.1}]", "avoid[0].sigma2",
                "> 0"},
        BadEdit{"AsymmetricCov", "interest", "[{mean: [2, 7], cov: [[1, 0.2], [0.1, 1]]}]",
                "interest[0].cov", "symmetric"},
        BadEdit{"IndefiniteCov", "interest", "[{mean: [2, 7], cov: [[1, 2], [2, 1]]}]",
                "interest[0].cov", "positive definite"},
        BadEdit{"NegativeDefiniteCov", "avoid", "[{mean: [8, 8], cov: [[-1, 0], [0, -1]]}]",
                "avoid[0].cov", "positive definite"},
        BadEdit{"NegativeInterestFloor", "interest_floor", "-1", "interest_floor", ">= 0"},
        BadEdit{"NegativeAvoidFloor", "avoid_floor", "-0.5", "avoid_floor", ">= 0"},
        BadEdit{"ZeroControllerGain", "controller", "{gain: 0}", "controller.gain", "> 0"},
        BadEdit{"ZeroControllerRate", "controller", "{rate_hz: 0}", "controller.rate_hz", "> 0"},
        BadEdit{"NegativeControllerRate", "controller", "{rate_hz: -20}", "controller.rate_hz",
                "> 0"},
        BadEdit{"ZeroTolerance", "controller", "{tolerance: 0}", "controller.tolerance", "(0, 1)"},
        BadEdit{"ToleranceOfOne", "controller", "{tolerance: 1}", "controller.tolerance", "(0, 1)"},
        BadEdit{"ToleranceAboveOne", "controller", "{tolerance: 2.5}", "controller.tolerance",
                "(0, 1)"},
        BadEdit{"ZeroMaxTime", "controller", "{max_time_s: 0}", "controller.max_time_s", "> 0"},
        BadEdit{"NegativePathExposureWeight", "controller", "{path_exposure_weight: -0.5}",
                "controller.path_exposure_weight", ">= 0"},
        BadEdit{"ZeroHardwareSpeed", "hardware", "{max_speed_mps: 0}", "hardware.max_speed_mps",
                "> 0"},
        BadEdit{"NegativeAcceleration", "hardware", "{max_accel_mps2: -1}",
                "hardware.max_accel_mps2", "> 0"},
        BadEdit{"CmdLossOfOne", "hardware", "{cmd_loss: 1.0}", "hardware.cmd_loss", "[0, 1)"},
        BadEdit{"NegativeCmdLoss", "hardware", "{cmd_loss: -0.1}", "hardware.cmd_loss", "[0, 1)"},
        BadEdit{"PoseLossAboveOne", "hardware", "{pose_loss: 1.5}", "hardware.pose_loss", "[0, 1)"},
        BadEdit{"ZeroCmdTimeout", "hardware", "{cmd_timeout_s: 0}", "hardware.cmd_timeout_s",
                "> 0"},
        BadEdit{"ZeroHardwareRate", "hardware", "{rate_hz: 0}", "hardware.rate_hz", "> 0"},
        BadEdit{"ZeroRobotSpeed", "robots", "[{id: 1, start: [1, 1], max_speed_mps: 0}]",
                "robots[0].max_speed_mps", "> 0"}),
    EditName);

INSTANTIATE_TEST_SUITE_P(
    UnknownKey, ScenarioRejectsEdit,
    ::testing::Values(
        BadEdit{"AtTopLevel", "colour", "red", "colour", "unknown key"},
        BadEdit{"InInterestComponent", "interest", "[{mean: [2, 7], sigma2: 0.5, sigma: 1}]",
                "interest[0].sigma", "unknown key"},
        BadEdit{"InAvoidComponent", "avoid", "[{mean: [8, 8], sigma2: 0.1, height: 3}]",
                "avoid[0].height", "unknown key"},
        BadEdit{"InRobot", "robots", "[{id: 1, start: [1, 1], speed: 0.2}]", "robots[0].speed",
                "unknown key"},
        BadEdit{"InController", "controller", "{gain: 1.0, rate: 20}", "controller.rate",
                "unknown key"},
        BadEdit{"InHardware", "hardware", "{max_speed: 0.5}", "hardware.max_speed", "unknown key"},
        BadEdit{"GivenTwice", "controller", "{gain: 1.0, gain: 2.0}", "controller.gain", "twice"}),
    EditName);

INSTANTIATE_TEST_SUITE_P(
    WrongType, ScenarioRejectsEdit,
    ::testing::Values(
        BadEdit{"StringForK1", "k1", "large", "k1", "expected a number"},
        BadEdit{"QuotedNumberForK1", "k1", "\"1.0\"", "k1", "expected a number"},
        BadEdit{"BooleanForK2", "k2", "true", "k2", "expected a number"},
        BadEdit{"NullForK2", "k2", "~", "k2", "expected a number"},
        BadEdit{"ListForK1", "k1", "[1.0]", "k1", "expected a number"},
        BadEdit{"ListForName", "name", "[a, b]", "name", "string"},
        BadEdit{"ScalarForRegion", "region", "10", "region", "expected a list"},
        BadEdit{"VertexWithThreeNumbers", "region", "[[0, 0], [10, 0, 1], [10, 10]]", "region[1]",
                "point"},
        BadEdit{"VertexWithOneNumber", "region", "[[0, 0], [10], [10, 10]]", "region[1]", "point"},
        BadEdit{"StringInVertex", "region", "[[0, 0], [ten, 0], [10, 10]]", "region[1][0]",
                "expected a number"},
        BadEdit{"ScalarForInterest", "interest", "3", "interest", "expected a list"},
        BadEdit{"MappingForAvoid", "avoid", "{mean: [8, 8], sigma2: 0.1}", "avoid",
                "expected a list"},
        BadEdit{"ScalarForComponent", "interest", "[5]", "interest[0]", "mapping"},
        BadEdit{"ScalarForMean", "interest", "[{mean: 2, sigma2: 0.5}]", "interest[0].mean",
                "point"},
        BadEdit{"ScalarForCov", "interest", "[{mean: [2, 7], cov: 1}]", "interest[0].cov",
                "[[a, b], [b, c]]"},
        BadEdit{"LongCovRow", "interest", "[{mean: [2, 7], cov: [[1, 0, 0], [0, 1]]}]",
                "interest[0].cov[0]", "point"},
        BadEdit{"MappingForRobots", "robots", "{id: 1, start: [1, 1]}", "robots",
                "expected a list"},
        BadEdit{"StringForRobotId", "robots", "[{id: one, start: [1, 1]}]", "robots[0].id",
                "integer"},
        BadEdit{"FractionalRobotId", "robots", "[{id: 1.5, start: [1, 1]}]", "robots[0].id",
                "integer"},
        BadEdit{"HexRobotId", "robots", "[{id: 0x1, start: [1, 1]}]", "robots[0].id", "integer"},
        BadEdit{"ScalarForStart", "robots", "[{id: 1, start: 1}]", "robots[0].start", "point"},
        BadEdit{"ListForController", "controller", "[1, 2]", "controller", "mapping"},
        BadEdit{"ScalarForHardware", "hardware", "fast", "hardware", "mapping"},
        BadEdit{"StringForControllerRate", "controller", "{rate_hz: fast}", "controller.rate_hz",
                "expected a number"}),
    EditName);

INSTANTIATE_TEST_SUITE_P(
    MissingOrEmpty, ScenarioRejectsEdit,
    ::testing::Values(
        BadEdit{"MissingRegion", "region", nullptr, "region", "required"},
        BadEdit{"MissingRobots", "robots", nullptr, "robots", "required"},
        BadEdit{"EmptyRobotList", "robots", "[]", "robots", "at least one robot"},
        BadEdit{"ComponentWithoutMean", "interest", "[{sigma2: 0.5}]", "interest[0].mean",
                "required"},
        BadEdit{"ComponentWithSigma2AndCov", "interest",
                "[{mean: [2, 7], sigma2: 0.5, cov: [[1, 0], [0, 1]]}]", "interest[0]",
                "exactly one of sigma2"},
        BadEdit{"ComponentWithoutSpread", "avoid", "[{mean: [8, 8]}]", "avoid[0]",
                "exactly one of sigma2"},
        BadEdit{"RobotWithoutId", "robots", "[{start: [1, 1]}]", "robots[0].id", "required"},
        BadEdit{"RobotWithoutStart", "robots", "[{id: 1}]", "robots[0].start", "required"},
        BadEdit{"EmptyInterestWithoutFloor", "interest", "[]", "interest", "must not vanish"}),
    EditName);

INSTANTIATE_TEST_SUITE_P(
    BadRobots, ScenarioRejectsEdit,
    ::testing::Values(
        BadEdit{"DuplicateIds", "robots", "[{id: 4, start: [1, 1]}, {id: 4, start: [2, 1]}]",
                "robots[1].id", "repeats robot id 4"},
        BadEdit{"ZeroId", "robots", "[{id: 0, start: [1, 1]}]", "robots[0].id", "> 0"},
        BadEdit{"NegativeId", "robots", "[{id: 1, start: [1, 1]}, {id: -3, start: [2, 1]}]",
                "robots[1].id", "> 0"},
        BadEdit{"StartOutsideRegion", "robots", "[{id: 1, start: [1, 1]}, {id: 2, start: [11, 1]}]",
                "robots[1].start", "outside the region"},
        BadEdit{"SharedStart", "robots", "[{id: 1, start: [1, 1]}, {id: 2, start: [1.0, 1.0]}]",
                "robots[1].start", "also the start of robots[0]"}),
    EditName);

// ---------------------------------------------------------------------------
// NaN and infinity are rejected in every numeric field.

struct NumericSite {
  const char* name;
  const char* key;
  const char* value;  ///< with X where the number goes
  const char* field;
};

class ScenarioRejectsNonFinite : public ::testing::TestWithParam<
                                     std::tuple<NumericSite, std::pair<const char*, const char*>>> {
};

TEST_P(ScenarioRejectsNonFinite, NamingTheField) {
  const auto& [site, spelling] = GetParam();
  std::string value = site.value;
  value.replace(value.find('X'), 1, spelling.second);
  const ScenarioError e = ParseError(Build({{site.key, value.c_str()}}).text);
  EXPECT_EQ(e.field(), site.field) << e.what();
  EXPECT_THAT(e.what(), HasSubstr("must be a finite number"));
}

const NumericSite kNumericSites[] = {
    {"K1", "k1", "X", "k1"},
    {"K2", "k2", "X", "k2"},
    {"RegionVertex", "region", "[[0, 0], [X, 0], [10, 10]]", "region[1][0]"},
    {"Mean", "interest", "[{mean: [2, X], sigma2: 0.5}]", "interest[0].mean[1]"},
    {"Sigma2", "avoid", "[{mean: [8, 8], sigma2: X}]", "avoid[0].sigma2"},
    {"Cov", "interest", "[{mean: [2, 7], cov: [[1, 0], [0, X]]}]", "interest[0].cov[1][1]"},
    {"Weight", "interest", "[{mean: [2, 7], sigma2: 0.5, weight: X}]", "interest[0].weight"},
    {"InterestFloor", "interest_floor", "X", "interest_floor"},
    {"AvoidFloor", "avoid_floor", "X", "avoid_floor"},
    {"Start", "robots", "[{id: 1, start: [X, 1]}]", "robots[0].start[0]"},
    {"RobotSpeed", "robots", "[{id: 1, start: [1, 1], max_speed_mps: X}]",
     "robots[0].max_speed_mps"},
    {"Gain", "controller", "{gain: X}", "controller.gain"},
    {"ControllerRate", "controller", "{rate_hz: X}", "controller.rate_hz"},
    {"Tolerance", "controller", "{tolerance: X}", "controller.tolerance"},
    {"MaxTime", "controller", "{max_time_s: X}", "controller.max_time_s"},
    {"PathExposureWeight", "controller", "{path_exposure_weight: X}",
     "controller.path_exposure_weight"},
    {"TransitExposureWeight", "controller", "{transit_exposure_weight: X}",
     "controller.transit_exposure_weight"},
    {"HardwareSpeed", "hardware", "{max_speed_mps: X}", "hardware.max_speed_mps"},
    {"Acceleration", "hardware", "{max_accel_mps2: X}", "hardware.max_accel_mps2"},
    {"CmdLoss", "hardware", "{cmd_loss: X}", "hardware.cmd_loss"},
    {"PoseLoss", "hardware", "{pose_loss: X}", "hardware.pose_loss"},
    {"CmdTimeout", "hardware", "{cmd_timeout_s: X}", "hardware.cmd_timeout_s"},
    {"HardwareRate", "hardware", "{rate_hz: X}", "hardware.rate_hz"},
};

INSTANTIATE_TEST_SUITE_P(EveryNumericField, ScenarioRejectsNonFinite,
                         ::testing::Combine(::testing::ValuesIn(kNumericSites),
                                            ::testing::Values(std::pair{"Nan", ".nan"},
                                                              std::pair{"Inf", ".inf"},
                                                              std::pair{"NegativeInf", "-.inf"})),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).name) +
                                  std::get<1>(info.param).first;
                         });

// ---------------------------------------------------------------------------
// Whole documents and files.

TEST(Scenario, RejectsYamlSyntaxErrorAtItsLine) {
  const ScenarioError e = ParseError("name: x\nk1: 1\nregion: [[0, 0], [1, 0]\nk2: 2\n");
  EXPECT_EQ(e.field(), "<syntax>");
  EXPECT_GE(e.line(), 3) << e.what();
  EXPECT_THAT(e.what(), StartsWith("test.yaml: <syntax> (line "));
}

TEST(Scenario, RejectsDocumentThatIsNotAMapping) {
  EXPECT_EQ(ParseError("- 1\n- 2\n").field(), "<document>");
  EXPECT_EQ(ParseError("").field(), "<document>");
}

TEST(Scenario, RejectsKeyThatIsNotAName) {
  const ScenarioError e = ParseError("[a, b]: 1\n");
  EXPECT_EQ(e.field(), "<document>");
  EXPECT_THAT(e.what(), HasSubstr("plain names"));
}

TEST(Scenario, ReportsTheLineOfANestedValue) {
  const std::string text =
      "region: [[0, 0], [10, 0], [10, 10], [0, 10]]\n"
      "interest:\n"
      "  - mean: [2, 7]\n"
      "    sigma2: 0.5\n"
      "robots:\n"
      "  - id: 1\n"
      "    start: [1, 1]\n"
      "  - id: 2\n"
      "    start: [2, 1]\n"
      "  - id: two\n"
      "    start: [3, 1]\n";
  const ScenarioError e = ParseError(text);
  EXPECT_EQ(e.field(), "robots[2].id");
  EXPECT_EQ(e.line(), 10);
  EXPECT_THAT(e.what(), HasSubstr("test.yaml: robots[2].id (line 10): expected an integer"));
}

TEST(Scenario, ErrorMessageReadsFileFieldLineProblem) {
  EXPECT_STREQ(ScenarioError("a.yaml", "k1", 3, "must be > 0").what(),
               "a.yaml: k1 (line 3): must be > 0");
  EXPECT_STREQ(ScenarioError("a.yaml", "<file>", -1, "cannot be opened").what(),
               "a.yaml: <file>: cannot be opened");
}

TEST(Scenario, LoadRejectsMissingFile) {
  const std::filesystem::path path = "/nonexistent/umbra/nowhere.yaml";
  try {
    LoadScenario(path);
    FAIL() << "loaded a missing file";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "<file>");
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("cannot be opened"));
  }
}

TEST(Scenario, LoadRejectsDirectory) {
  try {
    LoadScenario(::testing::TempDir());
    FAIL() << "loaded a directory";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "<file>");
    EXPECT_THAT(e.what(), HasSubstr("directory"));
  }
}

TEST(Scenario, LoadNamesTheFileInParseErrors) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / "umbra_scenario_bad_k1.yaml";
  std::ofstream(path) << Build({{"k1", "-1"}}).text;
  try {
    LoadScenario(path);
    FAIL() << "loaded k1 = -1";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), StartsWith(path.string() + ": k1 (line 3): must be > 0"));
  }
  std::filesystem::remove(path);
}

// ---------------------------------------------------------------------------
// Accepted documents.

const char* const kIssueExample = R"(name: default
region: [[0, 0], [10, 0], [10, 10], [0, 10]]   # convex polygon, counter-clockwise
k1: 1.0
k2: 2.0
interest:                      # phi_1
  - {mean: [2, 7], sigma2: 0.5, weight: 1.0}
  - {mean: [7, 3], cov: [[0.6, 0.1], [0.1, 0.3]], weight: 2.0}
interest_floor: 0.0            # optional constant added to phi_1 over E (>= 0)
avoid:                         # phi_2
  - {mean: [8, 8], sigma2: 0.1, weight: 1.0}
avoid_floor: 0.0
robots:
  - {id: 1, start: [1, 1]}
  - {id: 2, start: [2, 1], max_speed_mps: 0.3}
controller: {gain: 1.0, rate_hz: 20, tolerance: 1.0e-4, max_time_s: 300}
hardware: {max_speed_mps: 0.5, max_accel_mps2: 2.0, cmd_loss: 0.0, pose_loss: 0.0, cmd_timeout_s: 0.5}
)";

TEST(Scenario, ParsesTheIssueExample) {
  const Scenario s = ParseScenario(kIssueExample, kSource);
  EXPECT_EQ(s.name, "default");
  ASSERT_EQ(s.region.size(), 4u);
  EXPECT_NEAR(s.region.Area(), 100.0, kTolerance);
  EXPECT_DOUBLE_EQ(s.k1, 1.0);
  EXPECT_DOUBLE_EQ(s.k2, 2.0);

  ASSERT_EQ(s.interest.components.size(), 2u);
  EXPECT_TRUE(s.interest.components[0].mean.isApprox(Vec2(2, 7)));
  EXPECT_TRUE(s.interest.components[0].covariance.isApprox(0.5 * Eigen::Matrix2d::Identity()));
  Eigen::Matrix2d cov;
  cov << 0.6, 0.1, 0.1, 0.3;
  EXPECT_TRUE(s.interest.components[1].covariance.isApprox(cov));
  EXPECT_DOUBLE_EQ(s.interest.components[1].weight, 2.0);
  EXPECT_DOUBLE_EQ(s.interest.floor, 0.0);
  ASSERT_EQ(s.avoid.components.size(), 1u);
  EXPECT_TRUE(s.avoid.components[0].covariance.isApprox(0.1 * Eigen::Matrix2d::Identity()));

  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[1].id, RobotId(2));
  EXPECT_TRUE(s.robots[1].start.isApprox(Vec2(2, 1)));
  EXPECT_FALSE(s.robots[0].max_speed_mps.has_value());
  EXPECT_DOUBLE_EQ(s.MaxSpeedOf(0), 0.5);
  EXPECT_DOUBLE_EQ(s.MaxSpeedOf(1), 0.3);

  EXPECT_DOUBLE_EQ(s.controller.gain_per_s, 1.0);
  EXPECT_DOUBLE_EQ(s.controller.rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(s.controller.tolerance, 1e-4);
  EXPECT_DOUBLE_EQ(s.controller.max_time_s, 300.0);
  EXPECT_DOUBLE_EQ(s.hardware.max_accel_mps2, 2.0);
  EXPECT_DOUBLE_EQ(s.hardware.cmd_timeout_s, 0.5);
  EXPECT_DOUBLE_EQ(s.hardware.rate_hz, HardwareOptions{}.rate_hz);  // absent: default
}

TEST(Scenario, FillsDefaultsForOptionalKeys) {
  const Scenario s = ParseScenario(
      "region: [[0, 0], [4, 0], [0, 4]]\n"
      "interest: [{mean: [1, 1], sigma2: 0.5}]\n"
      "robots: [{id: 7, start: [1, 1]}]\n",
      kSource);
  EXPECT_EQ(s.name, Scenario{}.name);
  EXPECT_DOUBLE_EQ(s.k1, Scenario{}.k1);
  EXPECT_DOUBLE_EQ(s.k2, Scenario{}.k2);
  EXPECT_DOUBLE_EQ(s.interest.components[0].weight, 1.0);
  EXPECT_TRUE(s.avoid.components.empty());
  EXPECT_DOUBLE_EQ(s.avoid.floor, 0.0);
  EXPECT_DOUBLE_EQ(s.controller.rate_hz, ControllerOptions{}.rate_hz);
  EXPECT_DOUBLE_EQ(s.controller.tolerance, ControllerOptions{}.tolerance);
  EXPECT_DOUBLE_EQ(s.hardware.max_speed_mps, HardwareOptions{}.max_speed_mps);
  EXPECT_DOUBLE_EQ(s.hardware.cmd_loss, HardwareOptions{}.cmd_loss);
}

TEST(Scenario, ReorientsClockwiseRegion) {
  const Scenario s =
      ParseScenario(Build({{"region", "[[0, 0], [0, 10], [10, 10], [10, 0]]"}}).text, kSource);
  EXPECT_NEAR(s.region.Area(), 100.0, kTolerance);  // positive only when counter-clockwise
}

TEST(Scenario, AcceptsInterestFloorWithoutComponents) {
  const Scenario s =
      ParseScenario(Build({{"interest", "[]"}, {"interest_floor", "0.2"}}).text, kSource);
  EXPECT_TRUE(s.interest.components.empty());
  EXPECT_DOUBLE_EQ(s.interest.floor, 0.2);
}

TEST(Scenario, AcceptsMissingAvoid) {
  const Scenario s = ParseScenario(Build({{"avoid", nullptr}}).text, kSource);
  EXPECT_TRUE(s.avoid.components.empty());
}

TEST(Scenario, AcceptsStartOnTheBoundary) {
  const Scenario s = ParseScenario(Build({{"robots", "[{id: 1, start: [0, 5]}]"}}).text, kSource);
  EXPECT_TRUE(s.robots[0].start.isApprox(Vec2(0, 5)));
}

TEST(Scenario, LoadsTheDefaultScenario) {
  const Scenario s =
      LoadScenario(std::filesystem::path(UMBRA_SOURCE_DIR) / "scenarios/default.yaml");
  EXPECT_EQ(s.name, "default");
  ASSERT_EQ(s.robots.size(), 10u);
  for (std::size_t i = 0; i < s.robots.size(); ++i) EXPECT_EQ(s.robots[i].id, RobotId(int(i) + 1));
  EXPECT_DOUBLE_EQ(s.k1, 1.0);
  EXPECT_GT(s.k2, 0.0);
  EXPECT_GE(s.interest.components.size(), 3u);
  for (const auto& c : s.interest.components) EXPECT_DOUBLE_EQ(c.covariance(0, 0), 0.5);
  EXPECT_FALSE(s.avoid.components.empty());
  for (const auto& c : s.avoid.components) EXPECT_DOUBLE_EQ(c.covariance(0, 0), 0.1);
}

TEST(Scenario, LoadsTheTwoRobotScenario) {
  const Scenario s =
      LoadScenario(std::filesystem::path(UMBRA_SOURCE_DIR) / "scenarios/two-robots.yaml");
  EXPECT_EQ(s.robots.size(), 2u);
}

// ---------------------------------------------------------------------------
// Validate() on structs built in code.

Scenario SmallScenario() { return ParseScenario(Build().text, kSource); }

TEST(Scenario, ValidateNamesTheRobotWithARepeatedId) {
  Scenario s = SmallScenario();
  s.robots[1].id = s.robots[0].id;
  try {
    s.Validate();
    FAIL() << "accepted a repeated id";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("robots[1].id"));
  }
}

TEST(Scenario, ValidateRejectsNonPositiveK2) {
  Scenario s = SmallScenario();
  s.k2 = 0.0;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
}

TEST(Scenario, MaxSpeedOfRejectsAnIndexPastTheEnd) {
  EXPECT_THROW(SmallScenario().MaxSpeedOf(2), std::out_of_range);
}

TEST(HardwareOptions, ValidateNamesTheFieldAndValue) {
  HardwareOptions options;
  options.pose_loss = 1.0;
  try {
    options.Validate();
    FAIL() << "accepted pose_loss = 1";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("hardware.pose_loss"));
    EXPECT_THAT(e.what(), HasSubstr("got 1"));
  }
}

TEST(HardwareOptions, DefaultsAreValid) { EXPECT_NO_THROW(HardwareOptions{}.Validate()); }

}  // namespace
}  // namespace umbra

namespace umbra {
namespace {

INSTANTIATE_TEST_SUITE_P(
    BadBodies, ScenarioRejectsEdit,
    ::testing::Values(
        BadEdit{"NegativeRobotRadius", "robot_radius_m", "-0.1", "robot_radius_m", "must be >= 0"},
        BadEdit{"NonFiniteRobotRadius", "robot_radius_m", ".inf", "robot_radius_m", "finite"},
        BadEdit{"NegativeOwnRadius", "robots",
                "[{id: 1, start: [1, 1], radius_m: -1}, {id: 2, start: [5, 5]}]",
                "robots[0].radius_m", "must be >= 0"},
        BadEdit{"BodyThroughAnEdge", "robots",
                "[{id: 1, start: [0.1, 5], radius_m: 0.2}, {id: 2, start: [5, 5]}]",
                "robots[0].start",
                "is 0.1 m from region edge 3, closer than the robot's radius 0.2 m"},
        BadEdit{"OverlappingStarts", "robots",
                "[{id: 1, start: [1, 1], radius_m: 0.6}, {id: 2, start: [2, 1], radius_m: 0.6}]",
                "robots[1].start",
                "overlaps robots[0] (id 1): the starts are 1 m apart, less than the radii 0.6 + "
                "0.6 m"}),
    EditName);

TEST(ScenarioBodies, TouchingStartsAndBodiesOnTheBoundaryAreAccepted) {
  const Scenario s = ParseScenario(
      Build({{"robots", "[{id: 1, start: [0.5, 5], radius_m: 0.5}, {id: 2, start: [1.5, 5]}]"},
             {"robot_radius_m", "0.5"}})
          .text,
      kSource);
  EXPECT_EQ(s.RadiusOf(0), 0.5);
  EXPECT_EQ(s.RadiusOf(1), 0.5);  // the mission's robot_radius_m
}

TEST(ScenarioBodies, ARegionTooSmallForTheLargestBodyIsRejected) {
  // The incircle of this right triangle has radius 2 - √2: a body a
  // nanometre larger starts at its centre within the boundary's round-off
  // tolerance, but fits nowhere, so the eroded region is empty.
  const double centre = 2.0 - std::sqrt(2.0);
  char text[256];
  std::snprintf(text, sizeof text,
                "region: [[0, 0], [2, 0], [0, 2]]\ninterest: [{mean: [0.5, 0.5], sigma2: 0.5}]\n"
                "robots: [{id: 1, start: [%.17g, %.17g], radius_m: %.17g}]\n",
                centre, centre, centre + 1e-9);
  const ScenarioError e = ParseError(text);
  EXPECT_THAT(e.what(), HasSubstr("eroded by the largest robot radius"));
}

TEST(ScenarioBodies, RoundTripsThroughYamlWithRadii) {
  const Scenario s = ParseScenario(
      Build({{"robots", "[{id: 1, start: [1, 1], radius_m: 0.25}, {id: 2, start: [3, 1]}]"},
             {"robot_radius_m", "0.4"}})
          .text,
      kSource);
  const Scenario back = ParseScenario(ScenarioToYaml(s), "back.yaml");
  EXPECT_EQ(back.Radii(), s.Radii());
  EXPECT_EQ(back.robots[1].start, s.robots[1].start);
  EXPECT_EQ(back.k2, s.k2);
}

TEST(ScenarioPathExposure, WeightIsReadDefaultsToThePaperAndRoundTrips) {
  EXPECT_EQ(ParseScenario(Build({}).text, kSource).controller.path_exposure_weight, 0.0);
  const Scenario s = ParseScenario(
      Build({{"controller", "{path_exposure_weight: 2.5, transit_exposure_weight: 300}"}}).text,
      kSource);
  EXPECT_EQ(s.controller.path_exposure_weight, 2.5);
  EXPECT_EQ(s.controller.transit_exposure_weight, 300.0);
  const Scenario back = ParseScenario(ScenarioToYaml(s), "back.yaml");
  EXPECT_EQ(back.controller.path_exposure_weight, 2.5);
  EXPECT_EQ(back.controller.transit_exposure_weight, 300.0);
}

}  // namespace
}  // namespace umbra

namespace umbra {
namespace {

INSTANTIATE_TEST_SUITE_P(
    BadUnicycles, ScenarioRejectsEdit,
    ::testing::Values(BadEdit{"UnknownDriveModel", "hardware", "{model: tank}", "hardware.model",
                              "expected single_integrator or unicycle, got 'tank'"},
                      BadEdit{"ZeroLookahead", "hardware", "{model: unicycle, lookahead_m: 0}",
                              "hardware.lookahead_m", "must be > 0"},
                      BadEdit{"NegativeTurnRate", "hardware",
                              "{model: unicycle, max_turn_rate_rps: -1}",
                              "hardware.max_turn_rate_rps", "must be > 0"},
                      BadEdit{"NonFiniteHeading", "robots",
                              "[{id: 1, start: [1, 1], heading_rad: .nan}, {id: 2, start: [5, 5]}]",
                              "robots[0].heading_rad", "finite"}),
    EditName);

TEST(ScenarioUnicycle, TheLookaheadJoinsTheFootprintAndRoundTrips) {
  const Scenario s = ParseScenario(
      Build({{"robots",
              "[{id: 1, start: [1, 1], radius_m: 0.25, heading_rad: 1.5}, {id: 2, start: [3, 1]}]"},
             {"robot_radius_m", "0.1"},
             {"hardware", "{model: unicycle, lookahead_m: 0.125, max_turn_rate_rps: 1.75}"}})
          .text,
      kSource);
  EXPECT_EQ(s.hardware.model, DriveModel::kUnicycle);
  EXPECT_EQ(s.BodyRadiusOf(0), 0.25);
  EXPECT_EQ(s.RadiusOf(0), 0.375);
  EXPECT_EQ(s.RadiusOf(1), 0.225);
  EXPECT_EQ(s.robots[0].heading_rad, 1.5);
  const Scenario back = ParseScenario(ScenarioToYaml(s), "back.yaml");
  EXPECT_EQ(back.hardware.model, DriveModel::kUnicycle);
  EXPECT_EQ(back.hardware.max_turn_rate_rps, 1.75);
  EXPECT_EQ(back.Radii(), s.Radii());
  EXPECT_EQ(back.robots[0].heading_rad, 1.5);
  EXPECT_EQ(ParseScenario(Build({}).text, kSource).hardware.model, DriveModel::kSingleIntegrator);
}

TEST(ScenarioUnicycle, AStartCloserToAnEdgeThanBodyPlusLookaheadIsRejected) {
  // 0.3 m from edge 3: room for the body (0.25 m), not for the footprint.
  const ScenarioError e = ParseError(
      Build({{"robots", "[{id: 1, start: [0.3, 5], radius_m: 0.25}, {id: 2, start: [5, 5]}]"},
             {"hardware", "{model: unicycle, lookahead_m: 0.1}"}})
          .text);
  EXPECT_THAT(e.what(), HasSubstr("robots[0].start"));
  EXPECT_THAT(e.what(), HasSubstr("closer than the robot's radius 0.35 m"));
}

// The schedule's checker says which entry is wrong as a value, so the YAML
// reader can point at that entry's line without parsing a message.
TEST(FaultSchedule, FindFaultProblemNamesTheFirstFaultyEntry) {
  const std::vector<RobotSpec> robots = {
      RobotSpec{RobotId(1), Vec2(1, 1), std::nullopt, std::nullopt},
      RobotSpec{RobotId(2), Vec2(2, 2), std::nullopt, std::nullopt}};
  Fault kill;
  kill.kind = FaultKind::kKill;
  kill.at_s = 1.0;
  kill.robot = RobotId(2);
  Fault restart_other = kill;
  restart_other.kind = FaultKind::kRestart;
  restart_other.at_s = 2.0;
  restart_other.robot = RobotId(1);  // never killed
  EXPECT_FALSE(FindFaultProblem({kill}, robots));
  const auto problem = FindFaultProblem({kill, restart_other}, robots);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->index, 1u);
  EXPECT_EQ(problem->message, "robot 1 was not killed before");
  EXPECT_EQ(problem->Describe(), "faults[1]: robot 1 was not killed before");
  Fault early = kill;
  early.at_s = 0.5;
  const auto order = FindFaultProblem({kill, early}, robots);
  ASSERT_TRUE(order);
  EXPECT_EQ(order->message,
            "at_s 0.5 comes before the previous fault's 1 (list faults in time order)");
  EXPECT_THROW(ValidateFaults({kill, restart_other}, robots), std::invalid_argument);
}

}  // namespace
}  // namespace umbra
