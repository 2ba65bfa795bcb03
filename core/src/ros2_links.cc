#include "umbra/core/ros2_links.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "ros2_links_yaml.h"

namespace umbra {
namespace {

bool IsTokenStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsTokenChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Why `tokens` ("a/b_1") is not a '/'-separated list of ROS name tokens.
std::optional<std::string> TokensProblem(std::string_view tokens) {
  std::size_t start = 0;
  while (start <= tokens.size()) {
    const std::size_t end = std::min(tokens.find('/', start), tokens.size());
    const std::string_view token = tokens.substr(start, end - start);
    if (token.empty()) return std::string("has an empty token (\"//\" or a trailing \"/\")");
    if (!IsTokenStart(token[0]))
      return "token '" + std::string(token) + "' must start with a letter or '_'";
    if (!std::all_of(token.begin(), token.end(), IsTokenChar)) {
      return "token '" + std::string(token) + "' may hold only letters, digits and '_'";
    }
    start = end + 1;
  }
  return std::nullopt;
}

}  // namespace

const char* ToString(Ros2PoseSource source) {
  return source == Ros2PoseSource::kOdometry ? "odometry" : "pose_stamped";
}
const char* ToString(Ros2CommandSink sink) {
  return sink == Ros2CommandSink::kTwist ? "twist" : "twist_stamped";
}
const char* ToString(Ros2Qos qos) { return qos == Ros2Qos::kDefault ? "default" : "sensor_data"; }

Vec2 PlanarTransform::Apply(const Vec2& point_own_m) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * point_own_m.x() - s * point_own_m.y() + x_m,
          s * point_own_m.x() + c * point_own_m.y() + y_m};
}

Vec2 PlanarTransform::RotateToOwn(const Vec2& vector_mission) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * vector_mission.x() + s * vector_mission.y(),
          -s * vector_mission.x() + c * vector_mission.y()};
}

std::string Ros2RobotLink::PoseTopicDds() const { return "rt" + ros_namespace + "/" + pose_topic; }
std::string Ros2RobotLink::CommandTopicDds() const {
  return "rt" + ros_namespace + "/" + command_topic;
}

Ros2RobotLink Ros2Links::LinkOf(RobotId id) const {
  for (const Ros2RobotLink& link : robots) {
    if (link.id == id) return link;
  }
  Ros2RobotLink link;
  link.id = id;
  link.ros_namespace = "/robot" + id.ToString();
  link.pose_topic = "odom";
  return link;
}

std::optional<std::string> Ros2NamespaceProblem(std::string_view name) {
  if (name.empty() || name[0] != '/') return std::string("must be absolute (start with '/')");
  if (name == "/") return std::nullopt;
  return TokensProblem(name.substr(1));
}

std::optional<std::string> Ros2TopicProblem(std::string_view name) {
  if (name.empty()) return std::string("must not be empty");
  if (name[0] == '/' || name[0] == '~')
    return std::string("must be relative to the robot's namespace");
  return TokensProblem(name);
}

namespace internal {
namespace {

const std::set<std::string> kRos2Keys = {"domain_id", "qos", "pose_timeout_s", "robots"};
const std::set<std::string> kLinkKeys = {
    "id", "namespace", "pose_source", "pose_topic", "command_sink", "command_topic", "frame"};
const std::set<std::string> kFrameKeys = {"x_m", "y_m", "yaw_rad"};

std::string Choice(const Reader& r, const YAML::Node& node, const std::string& field,
                   const std::vector<std::string>& allowed) {
  const std::string value = node.IsScalar() ? node.Scalar() : "";
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : " or ") + a;
    r.Fail(node, field, "expected " + list + ", got '" + value + "'");
  }
  return value;
}

std::string Name(const Reader& r, const YAML::Node& node, const std::string& field,
                 bool is_namespace) {
  if (!node.IsScalar()) r.Fail(node, field, "expected a string");
  const std::string name = node.Scalar();
  if (auto why = is_namespace ? Ros2NamespaceProblem(name) : Ros2TopicProblem(name)) {
    r.Fail(node, field, "'" + name + "' " + *why);
  }
  return name;
}

PlanarTransform ReadFrame(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.ExpectMap(node, field, kFrameKeys);
  PlanarTransform frame;
  if (node["x_m"]) frame.x_m = r.Number(node["x_m"], field + ".x_m", Bound::kAny);
  if (node["y_m"]) frame.y_m = r.Number(node["y_m"], field + ".y_m", Bound::kAny);
  if (node["yaw_rad"]) frame.yaw_rad = r.Number(node["yaw_rad"], field + ".yaw_rad", Bound::kAny);
  return frame;
}

Ros2RobotLink ReadLink(const Reader& r, const YAML::Node& node, const std::string& field,
                       const std::vector<RobotSpec>& robots) {
  r.ExpectMap(node, field, kLinkKeys);
  if (!node["id"]) r.Fail(node, field + ".id", "missing");
  const RobotId id(r.Integer(node["id"], field + ".id"));
  if (std::none_of(robots.begin(), robots.end(), [&](const RobotSpec& s) { return s.id == id; })) {
    r.Fail(node["id"], field + ".id", "robot " + id.ToString() + " is not in robots");
  }
  Ros2RobotLink link = Ros2Links{}.LinkOf(id);
  if (node["namespace"])
    link.ros_namespace = Name(r, node["namespace"], field + ".namespace", true);
  if (node["pose_source"]) {
    const std::string s =
        Choice(r, node["pose_source"], field + ".pose_source", {"odometry", "pose_stamped"});
    link.pose_source = s == "odometry" ? Ros2PoseSource::kOdometry : Ros2PoseSource::kPoseStamped;
    link.pose_topic = link.pose_source == Ros2PoseSource::kOdometry ? "odom" : "pose";
  }
  if (node["pose_topic"])
    link.pose_topic = Name(r, node["pose_topic"], field + ".pose_topic", false);
  if (node["command_sink"]) {
    const std::string s =
        Choice(r, node["command_sink"], field + ".command_sink", {"twist", "twist_stamped"});
    link.command_sink = s == "twist" ? Ros2CommandSink::kTwist : Ros2CommandSink::kTwistStamped;
  }
  if (node["command_topic"])
    link.command_topic = Name(r, node["command_topic"], field + ".command_topic", false);
  if (node["frame"]) link.frame = ReadFrame(r, node["frame"], field + ".frame");
  return link;
}

}  // namespace

Ros2Links ReadRos2Links(const Reader& r, const YAML::Node& node,
                        const std::vector<RobotSpec>& robots) {
  Ros2Links links;
  if (!node) return links;
  r.ExpectMap(node, "hardware.ros2", kRos2Keys);
  if (node["domain_id"]) {
    const int domain = r.Integer(node["domain_id"], "hardware.ros2.domain_id");
    // 232 is the highest domain id whose RTPS ports fit (ROS 2 documents 0-101 and 215-232 as
    // safe).
    if (domain < 0 || domain > 232) {
      r.Fail(node["domain_id"], "hardware.ros2.domain_id",
             "must be in [0, 232], got " + std::to_string(domain));
    }
    links.domain_id = domain;
  }
  if (node["qos"]) {
    links.pose_qos =
        Choice(r, node["qos"], "hardware.ros2.qos", {"default", "sensor_data"}) == "default"
            ? Ros2Qos::kDefault
            : Ros2Qos::kSensorData;
  }
  if (node["pose_timeout_s"]) {
    links.pose_timeout_s =
        r.Number(node["pose_timeout_s"], "hardware.ros2.pose_timeout_s", Bound::kPositive);
  }
  if (!node["robots"]) return links;
  r.ExpectList(node["robots"], "hardware.ros2.robots");
  std::map<std::string, RobotId> namespaces;
  for (std::size_t i = 0; i < node["robots"].size(); ++i) {
    const std::string field = "hardware.ros2.robots[" + std::to_string(i) + "]";
    const Ros2RobotLink link = ReadLink(r, node["robots"][i], field, robots);
    for (const Ros2RobotLink& earlier : links.robots) {
      if (earlier.id == link.id)
        r.Fail(node["robots"][i]["id"], field + ".id",
               "robot " + link.id.ToString() + " is listed twice");
    }
    links.robots.push_back(link);
  }
  for (const RobotSpec& robot : robots) {
    const Ros2RobotLink link = links.LinkOf(robot.id);
    const auto [it, fresh] = namespaces.emplace(link.ros_namespace, robot.id);
    if (!fresh) {
      r.Fail(node["robots"], "hardware.ros2.robots",
             "robots " + it->second.ToString() + " and " + robot.id.ToString() +
                 " share the namespace " + link.ros_namespace);
    }
  }
  return links;
}

}  // namespace internal
}  // namespace umbra
