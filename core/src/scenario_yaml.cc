// ScenarioToYaml: the writer beside the reader in scenario.cc.
#include <yaml-cpp/yaml.h>

#include "umbra/core/scenario.h"

namespace umbra {
namespace {

YAML::Emitter& operator<<(YAML::Emitter& out, const Vec2& p) {
  return out << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << YAML::EndSeq;
}

void WriteMixture(YAML::Emitter& out, const char* key, const GaussianMixture& mixture) {
  out << YAML::Key << (std::string(key) + "_floor") << YAML::Value << mixture.floor;
  out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (const GaussianComponent& c : mixture.components) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "mean" << YAML::Value << c.mean;
    out << YAML::Key << "cov" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int r = 0; r < 2; ++r) out << Vec2(c.covariance(r, 0), c.covariance(r, 1));
    out << YAML::EndSeq << YAML::Key << "weight" << YAML::Value << c.weight << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void WriteRobots(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "robot_radius_m" << YAML::Value << s.robot_radius_m;
  out << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
  for (const RobotSpec& r : s.robots) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << r.id.value();
    out << YAML::Key << "start" << YAML::Value << r.start;
    if (r.radius_m) out << YAML::Key << "radius_m" << YAML::Value << *r.radius_m;
    if (r.max_speed_mps) out << YAML::Key << "max_speed_mps" << YAML::Value << *r.max_speed_mps;
    if (r.heading_rad != 0.0) out << YAML::Key << "heading_rad" << YAML::Value << r.heading_rad;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

// hardware.ros2, when the scenario has one (every field, defaults included).
void WriteRos2(YAML::Emitter& out, const Ros2Links& links) {
  const Ros2Links none;
  if (links.robots.empty() && !links.domain_id && links.pose_qos == none.pose_qos &&
      links.pose_timeout_s == none.pose_timeout_s) {
    return;
  }
  out << YAML::Key << "ros2" << YAML::Value << YAML::BeginMap;
  if (links.domain_id) out << YAML::Key << "domain_id" << YAML::Value << *links.domain_id;
  out << YAML::Key << "qos" << YAML::Value << ToString(links.pose_qos);
  out << YAML::Key << "pose_timeout_s" << YAML::Value << links.pose_timeout_s;
  out << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
  for (const Ros2RobotLink& l : links.robots) {
    out << YAML::BeginMap << YAML::Key << "id" << YAML::Value << l.id.value();
    out << YAML::Key << "namespace" << YAML::Value << l.ros_namespace;
    out << YAML::Key << "pose_source" << YAML::Value << ToString(l.pose_source);
    out << YAML::Key << "pose_topic" << YAML::Value << l.pose_topic;
    out << YAML::Key << "command_sink" << YAML::Value << ToString(l.command_sink);
    out << YAML::Key << "command_topic" << YAML::Value << l.command_topic;
    out << YAML::Key << "frame" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x_m"
        << YAML::Value << l.frame.x_m << YAML::Key << "y_m" << YAML::Value << l.frame.y_m
        << YAML::Key << "yaw_rad" << YAML::Value << l.frame.yaw_rad << YAML::EndMap;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

void WriteOptions(YAML::Emitter& out, const Scenario& s) {
  const ControllerOptions& c = s.controller;
  out << YAML::Key << "controller" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "gain" << YAML::Value << c.gain_per_s << YAML::Key << "rate_hz" << YAML::Value
      << c.rate_hz;
  out << YAML::Key << "tolerance" << YAML::Value << c.tolerance << YAML::Key << "max_time_s"
      << YAML::Value << c.max_time_s;
  if (c.path_exposure_weight > 0.0)
    out << YAML::Key << "path_exposure_weight" << YAML::Value << c.path_exposure_weight;
  if (c.transit_exposure_weight > 0.0) {
    out << YAML::Key << "transit_exposure_weight" << YAML::Value << c.transit_exposure_weight;
  }
  out << YAML::EndMap;
  const HardwareOptions& h = s.hardware;
  out << YAML::Key << "hardware" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [key, value] : {std::pair{"max_speed_mps", h.max_speed_mps},
                                   {"max_accel_mps2", h.max_accel_mps2},
                                   {"cmd_loss", h.cmd_loss},
                                   {"pose_loss", h.pose_loss},
                                   {"cmd_timeout_s", h.cmd_timeout_s},
                                   {"rate_hz", h.rate_hz},
                                   {"pose_rate_hz", h.pose_rate_hz},
                                   {"max_turn_rate_rps", h.max_turn_rate_rps},
                                   {"lookahead_m", h.lookahead_m}}) {
    out << YAML::Key << key << YAML::Value << value;
  }
  out << YAML::Key << "model" << YAML::Value << ToString(h.model);
  WriteRos2(out, h.ros2);
  out << YAML::EndMap;
}

void WriteFaults(YAML::Emitter& out, const std::vector<Fault>& faults) {
  if (faults.empty()) return;
  out << YAML::Key << "faults" << YAML::Value << YAML::BeginSeq;
  for (const Fault& f : faults) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "at_s" << YAML::Value << f.at_s;
    out << YAML::Key << ToString(f.kind) << YAML::Value;
    switch (f.kind) {
      case FaultKind::kKill:
      case FaultKind::kRestart:
        out << f.robot.value();
        break;
      case FaultKind::kPause:
        out << f.robot.value() << YAML::Key << "for_s" << YAML::Value << f.for_s;
        break;
      case FaultKind::kLoss:
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "cmd" << YAML::Value << f.cmd_loss
            << YAML::Key << "pose" << YAML::Value << f.pose_loss << YAML::EndMap;
        break;
      case FaultKind::kKillSim:
      case FaultKind::kRestartSim:
        out << true;
        break;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace

std::string ScenarioToYaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "region" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const Vec2& v : s.region.vertices()) out << v;
  out << YAML::EndSeq;
  out << YAML::Key << "k1" << YAML::Value << s.k1 << YAML::Key << "k2" << YAML::Value << s.k2;
  WriteMixture(out, "interest", s.interest);
  WriteMixture(out, "avoid", s.avoid);
  WriteRobots(out, s);
  WriteOptions(out, s);
  WriteFaults(out, s.faults);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace umbra
