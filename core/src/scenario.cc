#include "umbra/core/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "ros2_links_yaml.h"
#include "yaml_reader.h"

namespace umbra {
namespace {

using internal::Bound;
using internal::CheckBound;
using internal::Format;
using internal::NumberField;
using internal::Reader;

// The YAML `controller:` keys (`gain` is ControllerOptions::gain_per_s);
// ControllerOptions::Validate checks the same table.
constexpr NumberField<ControllerOptions> kControllerFields[] = {
    {"gain", Bound::kPositive, &ControllerOptions::gain_per_s},
    {"rate_hz", Bound::kPositive, &ControllerOptions::rate_hz},
    {"tolerance", Bound::kOpenUnit, &ControllerOptions::tolerance},
    {"max_time_s", Bound::kPositive, &ControllerOptions::max_time_s},
    {"path_exposure_weight", Bound::kNonNegative, &ControllerOptions::path_exposure_weight},
    {"transit_exposure_weight", Bound::kNonNegative, &ControllerOptions::transit_exposure_weight},
};

// The YAML `hardware:` keys; HardwareOptions::Validate checks the same table.
constexpr NumberField<HardwareOptions> kHardwareFields[] = {
    {"max_speed_mps", Bound::kPositive, &HardwareOptions::max_speed_mps},
    {"max_accel_mps2", Bound::kPositive, &HardwareOptions::max_accel_mps2},
    {"cmd_loss", Bound::kProbability, &HardwareOptions::cmd_loss},
    {"pose_loss", Bound::kProbability, &HardwareOptions::pose_loss},
    {"cmd_timeout_s", Bound::kPositive, &HardwareOptions::cmd_timeout_s},
    {"rate_hz", Bound::kPositive, &HardwareOptions::rate_hz},
    {"pose_rate_hz", Bound::kPositive, &HardwareOptions::pose_rate_hz},
    {"max_turn_rate_rps", Bound::kPositive, &HardwareOptions::max_turn_rate_rps},
    {"lookahead_m", Bound::kPositive, &HardwareOptions::lookahead_m},
};

// Top-level keys.
const std::set<std::string> kTopLevelKeys = {
    "name",           "region",   "k1",          "k2",     "interest",
    "interest_floor", "avoid",    "avoid_floor", "robots", "robot_radius_m",
    "controller",     "hardware", "faults"};
const std::set<std::string> kFaultKeys = {"at_s",  "kill", "restart",  "pause",
                                          "for_s", "loss", "kill_sim", "restart_sim"};
const std::set<std::string> kLossKeys = {"cmd", "pose"};
const std::set<std::string> kComponentKeys = {"mean", "sigma2", "cov", "weight"};
const std::set<std::string> kRobotKeys = {"id", "start", "max_speed_mps", "radius_m",
                                          "heading_rad"};

// A robot rule broken: robots[index].key, and why.
struct RobotProblem {
  std::size_t index;
  std::string key;
  std::string message;
};

std::string Describe(const Vec2& p) { return "[" + Format(p.x()) + ", " + Format(p.y()) + "]"; }

// Why robot i's body is not inside the region (an edge closer than its radius).
std::optional<std::string> BodyOutside(const Scenario& s, std::size_t i, double tolerance_m) {
  const Vec2& start = s.robots[i].start;
  if (!start.allFinite() || !s.region.Contains(start, tolerance_m))
    return Describe(start) + " is outside the region";
  const double radius_m = s.RadiusOf(i);
  for (std::size_t k = 0; k < s.region.size(); ++k) {
    const double slack_m = s.region.EdgeHalfPlane(k).Slack(start);
    if (slack_m < radius_m - tolerance_m) {
      return Describe(start) + " is " + Format(slack_m) + " m from region edge " +
             std::to_string(k) + ", closer than the robot's radius " + Format(radius_m) + " m";
    }
  }
  return std::nullopt;
}

// Why robot i's start clashes with an earlier robot's: the same point, or
// bodies that overlap.
std::optional<std::string> StartsClash(const Scenario& s, std::size_t i, double tolerance_m) {
  const RobotSpec& robot = s.robots[i];
  for (std::size_t j = 0; j < i; ++j) {
    const double distance_m = (s.robots[j].start - robot.start).norm();
    const double radii_m = s.RadiusOf(i) + s.RadiusOf(j);
    const std::string other =
        "robots[" + std::to_string(j) + "] (id " + s.robots[j].id.ToString() + ")";
    if (distance_m <= tolerance_m) return Describe(robot.start) + " is also the start of " + other;
    if (distance_m < radii_m - tolerance_m) {
      return Describe(robot.start) + " overlaps " + other + ": the starts are " +
             Format(distance_m) + " m apart, less than the radii " + Format(s.RadiusOf(i)) + " + " +
             Format(s.RadiusOf(j)) + " m";
    }
  }
  return std::nullopt;
}

// The first robot that breaks a cross-field rule (ids positive and unique,
// radii and speed limits valid, bodies inside the region, starts apart).
std::optional<RobotProblem> FindRobotProblem(const Scenario& s) {
  // Round-off slack: a start on the boundary counts as inside.
  const double tolerance_m = ActiveTolerance(s.region);
  std::set<RobotId> ids;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& robot = s.robots[i];
    if (!robot.id.valid()) return RobotProblem{i, "id", "must be > 0, got " + robot.id.ToString()};
    if (!ids.insert(robot.id).second) {
      return RobotProblem{i, "id", "repeats robot id " + robot.id.ToString()};
    }
    if (robot.radius_m) {
      if (auto why = CheckBound(*robot.radius_m, Bound::kNonNegative))
        return RobotProblem{i, "radius_m", *why};
    }
    if (auto why = CheckBound(robot.heading_rad, Bound::kAny))
      return RobotProblem{i, "heading_rad", *why};
    if (auto why = BodyOutside(s, i, tolerance_m)) return RobotProblem{i, "start", *why};
    if (auto why = StartsClash(s, i, tolerance_m)) return RobotProblem{i, "start", *why};
    if (robot.max_speed_mps) {
      if (auto why = CheckBound(*robot.max_speed_mps, Bound::kPositive)) {
        return RobotProblem{i, "max_speed_mps", *why};
      }
    }
  }
  return std::nullopt;
}

// Why no robot of the largest radius fits in the region, or nullopt.
std::optional<std::string> ErodedRegionProblem(const Scenario& s) {
  double largest_m = 0.0;
  for (std::size_t i = 0; i < s.robots.size(); ++i) largest_m = std::max(largest_m, s.RadiusOf(i));
  if (largest_m <= 0.0 || !s.region.Eroded(largest_m).empty()) return std::nullopt;
  return "the region eroded by the largest robot radius (" + Format(largest_m) +
         " m) is empty: no robot that large fits";
}

bool IsZero(const GaussianMixture& m) { return m.components.empty() && m.floor <= 0.0; }

ConvexPolygon ReadRegion(const Reader& r, const YAML::Node& root) {
  const YAML::Node node = root["region"];
  if (!node) r.Fail(root, "region", "is required");
  r.ExpectList(node, "region");
  std::vector<Vec2> vertices;
  for (std::size_t k = 0; k < node.size(); ++k) {
    vertices.push_back(r.Point(node[k], "region[" + std::to_string(k) + "]"));
  }
  try {
    return ConvexPolygon::FromVertices(std::move(vertices));
  } catch (const std::invalid_argument& e) {
    r.Fail(node, "region", e.what());
  }
}

GaussianComponent ReadComponent(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.ExpectMap(node, field, kComponentKeys);
  if (!node["mean"]) r.Fail(node, field + ".mean", "is required");
  if (!node["sigma2"] == !node["cov"]) {
    r.Fail(node, field, "give exactly one of sigma2 (isotropic) or cov (2x2 matrix)");
  }
  GaussianComponent c;
  c.mean = r.Point(node["mean"], field + ".mean");
  if (node["weight"]) c.weight = r.Number(node["weight"], field + ".weight", Bound::kPositive);
  if (node["sigma2"]) {
    const double s = r.Number(node["sigma2"], field + ".sigma2", Bound::kPositive);
    c.covariance = s * Eigen::Matrix2d::Identity();
    return c;
  }
  const YAML::Node cov = node["cov"];
  if (!cov.IsSequence() || cov.size() != 2) {
    r.Fail(cov, field + ".cov", "expected [[a, b], [b, c]]");
  }
  c.covariance.row(0) = r.Point(cov[0], field + ".cov[0]").transpose();
  c.covariance.row(1) = r.Point(cov[1], field + ".cov[1]").transpose();
  try {
    c.Validate();  // only the covariance can still be wrong
  } catch (const std::invalid_argument& e) {
    r.Fail(cov, field + ".cov", e.what());
  }
  return c;
}

GaussianMixture ReadMixture(const Reader& r, const YAML::Node& root, const std::string& key) {
  GaussianMixture mixture;
  const std::string floor_key = key + "_floor";
  if (root[floor_key]) mixture.floor = r.Number(root[floor_key], floor_key, Bound::kNonNegative);
  const YAML::Node list = root[key];
  if (!list) return mixture;
  r.ExpectList(list, key);
  for (std::size_t j = 0; j < list.size(); ++j) {
    mixture.components.push_back(ReadComponent(r, list[j], key + "[" + std::to_string(j) + "]"));
  }
  return mixture;
}

std::vector<RobotSpec> ReadRobots(const Reader& r, const YAML::Node& root) {
  const YAML::Node list = root["robots"];
  if (!list) r.Fail(root, "robots", "is required");
  r.ExpectList(list, "robots");
  if (list.size() == 0) r.Fail(list, "robots", "needs at least one robot");
  std::vector<RobotSpec> robots;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node node = list[i];
    const std::string field = "robots[" + std::to_string(i) + "]";
    r.ExpectMap(node, field, kRobotKeys);
    if (!node["id"]) r.Fail(node, field + ".id", "is required");
    if (!node["start"]) r.Fail(node, field + ".start", "is required");
    RobotSpec robot;
    robot.id = RobotId(r.Integer(node["id"], field + ".id"));
    robot.start = r.Point(node["start"], field + ".start");
    if (node["max_speed_mps"]) {
      robot.max_speed_mps = r.Number(node["max_speed_mps"], field + ".max_speed_mps", Bound::kAny);
    }
    if (node["radius_m"])
      robot.radius_m = r.Number(node["radius_m"], field + ".radius_m", Bound::kNonNegative);
    if (node["heading_rad"])
      robot.heading_rad = r.Number(node["heading_rad"], field + ".heading_rad", Bound::kAny);
    robots.push_back(robot);
  }
  return robots;
}

Fault ReadFault(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.ExpectMap(node, field, kFaultKeys);
  if (!node["at_s"]) r.Fail(node, field + ".at_s", "is required");
  Fault f;
  f.at_s = r.Number(node["at_s"], field + ".at_s", Bound::kNonNegative);
  int kinds = 0;
  for (const auto& [key, kind] : {std::pair{"kill", FaultKind::kKill},
                                  {"restart", FaultKind::kRestart},
                                  {"pause", FaultKind::kPause},
                                  {"loss", FaultKind::kLoss},
                                  {"kill_sim", FaultKind::kKillSim},
                                  {"restart_sim", FaultKind::kRestartSim}}) {
    if (!node[key]) continue;
    ++kinds;
    f.kind = kind;
  }
  if (kinds != 1)
    r.Fail(node, field, "give exactly one of kill, restart, pause, loss, kill_sim, restart_sim");
  const std::string key = ToString(f.kind);
  const YAML::Node value = node[key];
  if (f.kind == FaultKind::kKill || f.kind == FaultKind::kRestart || f.kind == FaultKind::kPause) {
    f.robot = RobotId(r.Integer(value, field + "." + key));
  } else if (f.kind == FaultKind::kLoss) {
    r.ExpectMap(value, field + ".loss", kLossKeys);
    if (value["cmd"]) f.cmd_loss = r.Number(value["cmd"], field + ".loss.cmd", Bound::kProbability);
    if (value["pose"])
      f.pose_loss = r.Number(value["pose"], field + ".loss.pose", Bound::kProbability);
  } else if (!value.IsScalar() || value.Scalar() != "true") {
    r.Fail(value, field + "." + key, "expected true");
  }
  if (node["for_s"]) {
    if (f.kind != FaultKind::kPause)
      r.Fail(node["for_s"], field + ".for_s", "only a pause takes for_s");
    f.for_s = r.Number(node["for_s"], field + ".for_s", Bound::kPositive);
  }
  return f;
}

std::vector<Fault> ReadFaults(const Reader& r, const YAML::Node& root,
                              const std::vector<RobotSpec>& robots) {
  std::vector<Fault> faults;
  const YAML::Node list = root["faults"];
  if (!list) return faults;
  r.ExpectList(list, "faults");
  for (std::size_t i = 0; i < list.size(); ++i) {
    faults.push_back(ReadFault(r, list[i], "faults[" + std::to_string(i) + "]"));
  }
  if (const auto problem = FindFaultProblem(faults, robots)) {
    r.Fail(list[problem->index], "faults[" + std::to_string(problem->index) + "]",
           problem->message);
  }
  return faults;
}

HardwareOptions ReadHardware(const Reader& r, const YAML::Node& root) {
  HardwareOptions hardware = r.Section(root, "hardware", kHardwareFields, {"model", "ros2"});
  if (!root["hardware"] || !root["hardware"]["model"]) return hardware;
  const YAML::Node model = root["hardware"]["model"];
  const std::string name = model.IsScalar() ? model.Scalar() : "";
  if (name == ToString(DriveModel::kUnicycle))
    hardware.model = DriveModel::kUnicycle;
  else if (name != ToString(DriveModel::kSingleIntegrator)) {
    r.Fail(model, "hardware.model", "expected single_integrator or unicycle, got '" + name + "'");
  }
  return hardware;
}

std::string ReadName(const Reader& r, const YAML::Node& root) {
  const YAML::Node node = root["name"];
  if (!node) return Scenario{}.name;
  if (!node.IsScalar() || node.Scalar().empty()) {
    r.Fail(node, "name", "expected a non-empty string");
  }
  return node.Scalar();
}

Scenario ParseRoot(const Reader& r, const YAML::Node& root) {
  if (!root.IsMap()) r.Fail(root, "<document>", "expected a mapping of top-level keys");
  r.ExpectMap(root, "", kTopLevelKeys);
  Scenario s;
  s.name = ReadName(r, root);
  s.region = ReadRegion(r, root);
  if (root["k1"]) s.k1 = r.Number(root["k1"], "k1", Bound::kPositive);
  if (root["k2"]) s.k2 = r.Number(root["k2"], "k2", Bound::kPositive);
  s.interest = ReadMixture(r, root, "interest");
  if (IsZero(s.interest)) {
    r.Fail(root["interest"] ? root["interest"] : root, "interest",
           "phi_1 must not vanish: give at least one component or interest_floor > 0");
  }
  s.avoid = ReadMixture(r, root, "avoid");
  if (root["robot_radius_m"]) {
    s.robot_radius_m = r.Number(root["robot_radius_m"], "robot_radius_m", Bound::kNonNegative);
  }
  s.controller = r.Section(root, "controller", kControllerFields);
  s.hardware = ReadHardware(r, root);
  s.robots = ReadRobots(r, root);
  if (root["hardware"])
    s.hardware.ros2 = internal::ReadRos2Links(r, root["hardware"]["ros2"], s.robots);
  if (auto problem = FindRobotProblem(s)) {
    r.Fail(root["robots"][problem->index][problem->key],
           "robots[" + std::to_string(problem->index) + "]." + problem->key, problem->message);
  }
  if (auto why = ErodedRegionProblem(s)) r.Fail(root["robots"], "robots", *why);
  s.faults = ReadFaults(r, root, s.robots);
  return s;
}

}  // namespace

ScenarioError::ScenarioError(const std::string& file, const std::string& field, int line,
                             const std::string& problem)
    : std::runtime_error(file + ": " + field +
                         (line >= 0 ? " (line " + std::to_string(line) + ")" : "") + ": " +
                         problem),
      field_(field),
      line_(line) {}

void ControllerOptions::Validate() const {
  for (const auto& f : kControllerFields) {
    if (auto why = CheckBound(this->*f.member, f.bound)) {
      throw std::invalid_argument(std::string("controller.") + f.key + " " + *why);
    }
  }
}

void HardwareOptions::Validate() const {
  for (const auto& f : kHardwareFields) {
    if (auto why = CheckBound(this->*f.member, f.bound)) {
      throw std::invalid_argument(std::string("hardware.") + f.key + " " + *why);
    }
  }
  if (pose_rate_hz > rate_hz) {
    throw std::invalid_argument("hardware.pose_rate_hz must be <= hardware.rate_hz (" +
                                std::to_string(rate_hz) + "), got " + std::to_string(pose_rate_hz));
  }
}

double Scenario::MaxSpeedOf(std::size_t index) const {
  return robots.at(index).max_speed_mps.value_or(hardware.max_speed_mps);
}

const char* ToString(DriveModel model) {
  return model == DriveModel::kUnicycle ? "unicycle" : "single_integrator";
}

double Scenario::BodyRadiusOf(std::size_t index) const {
  return robots.at(index).radius_m.value_or(robot_radius_m);
}

double Scenario::RadiusOf(std::size_t index) const {
  return BodyRadiusOf(index) +
         (hardware.model == DriveModel::kUnicycle ? hardware.lookahead_m : 0.0);
}

std::vector<double> Scenario::Radii() const {
  std::vector<double> radii;
  for (std::size_t i = 0; i < robots.size(); ++i) radii.push_back(RadiusOf(i));
  return radii;
}

void Scenario::Validate() const {
  for (const auto& [key, k] : {std::pair{"k1", k1}, std::pair{"k2", k2}}) {
    if (auto why = CheckBound(k, Bound::kPositive)) throw std::invalid_argument(key + (" " + *why));
  }
  if (region.empty()) throw std::invalid_argument("region is empty");
  for (const auto& [key, m] : {std::pair{"interest", &interest}, std::pair{"avoid", &avoid}}) {
    try {
      m->Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(key + (": " + std::string(e.what())));
    }
  }
  if (IsZero(interest)) throw std::invalid_argument("interest (phi_1) is identically zero");
  if (robots.empty()) throw std::invalid_argument("robots is empty");
  if (auto why = CheckBound(robot_radius_m, Bound::kNonNegative)) {
    throw std::invalid_argument("robot_radius_m " + *why);
  }
  hardware.Validate();
  if (auto p = FindRobotProblem(*this)) {
    throw std::invalid_argument("robots[" + std::to_string(p->index) + "]." + p->key + " (id " +
                                robots[p->index].id.ToString() + ") " + p->message);
  }
  if (auto why = ErodedRegionProblem(*this)) throw std::invalid_argument("robots: " + *why);
  controller.Validate();
  ValidateFaults(faults, robots);
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& source) {
  Reader reader(source);
  Scenario scenario;
  try {
    scenario = ParseRoot(reader, YAML::Load(yaml_text));
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : -1;
    throw ScenarioError(source, "<syntax>", line, e.msg);
  }
  // Every rule was checked where it was read; this catches any that drifts.
  try {
    scenario.Validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(source, "<scenario>", -1, e.what());
  }
  return scenario;
}

Scenario LoadScenario(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw ScenarioError(file, "<file>", -1, "is a directory, not a scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(file, "<file>", -1, "cannot be opened (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(file, "<file>", -1, "could not be read");
  return ParseScenario(text.str(), file);
}

}  // namespace umbra
