#include "umbra/sim/hardware_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "umbra/core/check.h"
#include "umbra/core/controller.h"
#include "umbra/core/unicycle.h"

namespace umbra::sim {
namespace {

// A wall absorbs the velocity's outward part and keeps the tangential part,
// so a robot pressed against an edge slides along it and never creeps out.
// Returns the edges the velocity now runs along.
std::vector<int> AbsorbWallContact(const ConvexPolygon& region, const Vec2& position,
                                   double radius_m, Vec2* velocity) {
  std::vector<int> sliding;
  const std::vector<int> touching =
      FindActiveEdges(region, position, ActiveTolerance(region), radius_m);
  for (int pass = 0; pass < 2; ++pass) {
    for (int k : touching) {
      const Vec2 normal = region.EdgeHalfPlane(k).normal;
      const double outward = normal.dot(*velocity);
      if (outward > 0.0) {
        *velocity -= outward * normal;
        if (std::find(sliding.begin(), sliding.end(), k) == sliding.end()) sliding.push_back(k);
      }
    }
  }
  return sliding;
}

}  // namespace

HardwareModel::HardwareModel(const Scenario& scenario, std::uint64_t seed) : rng_(seed) {
  ApplyMission(scenario);
}

void HardwareModel::ApplyMission(const Scenario& scenario) {
  std::vector<SimRobot> next;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const RobotSpec& spec = scenario.robots[i];
    SimRobot robot;
    if (const SimRobot* existing = Find(spec.id))
      robot = *existing;
    else {
      robot.position = spec.start;
      robot.heading_rad = spec.heading_rad;
    }
    robot.id = spec.id;
    robot.max_speed_mps = scenario.MaxSpeedOf(i);
    robot.radius_m = scenario.RadiusOf(i);
    // A robot carried over from another region is brought inside this one.
    const ConvexPolygon room = scenario.region.Eroded(robot.radius_m);
    if (!room.empty() && !room.Contains(robot.position)) {
      robot.position = StepInside(scenario.region, room.Centroid(),
                                  robot.position - room.Centroid(), 1.0, {}, robot.radius_m);
      robot.velocity = robot.setpoint = Vec2::Zero();
    }
    next.push_back(robot);
  }
  robots_ = std::move(next);
  scenario_ = scenario;
  cmd_loss_ = scenario.hardware.cmd_loss;
  pose_loss_ = scenario.hardware.pose_loss;
}

SimRobot* HardwareModel::Find(RobotId id) {
  const auto it =
      std::find_if(robots_.begin(), robots_.end(), [id](const SimRobot& r) { return r.id == id; });
  return it == robots_.end() ? nullptr : &*it;
}

bool HardwareModel::OfferCommand(RobotId id, const Vec2& velocity_mps, double now_s,
                                 double valid_for_s) {
  SimRobot* robot = Find(id);
  if (robot == nullptr || !velocity_mps.allFinite()) {
    ++counters_.commands_unknown;
    return false;
  }
  if (uniform_(rng_) < cmd_loss_) {
    ++counters_.commands_dropped;
    return false;
  }
  robot->setpoint = velocity_mps;
  robot->last_command_s = now_s;
  robot->command_expires_s = valid_for_s > 0.0 ? now_s + valid_for_s : 1e300;
  ++counters_.commands_accepted;
  return true;
}

void HardwareModel::Step(double now_s, double dt_s) {
  const HardwareOptions& hw = scenario_.hardware;
  const double max_dv = hw.max_accel_mps2 * dt_s;
  for (SimRobot& robot : robots_) {
    const bool silent =
        now_s - robot.last_command_s > hw.cmd_timeout_s || now_s > robot.command_expires_s;
    if (silent && robot.setpoint != Vec2::Zero()) {
      robot.setpoint = Vec2::Zero();
      ++counters_.watchdog_stops;
    }
    Vec2 target = robot.setpoint;
    if (target.norm() > robot.max_speed_mps) target *= robot.max_speed_mps / target.norm();
    Vec2 dv = target - robot.velocity;
    if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
    robot.velocity += dv;
    const std::vector<int> sliding =
        AbsorbWallContact(scenario_.region, robot.position, robot.radius_m, &robot.velocity);
    if (hw.model == DriveModel::kUnicycle) {
      const UnicycleCommand wheels =
          ToUnicycle(robot.velocity, robot.heading_rad, hw.lookahead_m, hw.max_turn_rate_rps);
      robot.velocity *= wheels.scale;
      robot.heading_rad =
          std::remainder(robot.heading_rad + wheels.turn_rps * dt_s, 2.0 * std::numbers::pi);
    }
    robot.position =
        StepInside(scenario_.region, robot.position, robot.velocity, dt_s, sliding, robot.radius_m);
    AbsorbWallContact(scenario_.region, robot.position, robot.radius_m, &robot.velocity);
  }
  CheckSeparations(now_s);
}

void HardwareModel::CheckSeparations(double now_s) {
  std::vector<BodyAt> bodies;
  bodies.reserve(robots_.size());
  for (const SimRobot& r : robots_) bodies.push_back({r.id, r.position, r.radius_m});
  separations_.Check(now_s, bodies, ActiveTolerance(scenario_.region));
}

bool HardwareModel::DropPose() {
  const bool drop = uniform_(rng_) < pose_loss_;
  if (drop) ++counters_.poses_dropped;
  return drop;
}

void HardwareModel::RestorePoses(const std::map<RobotId, Vec2>& positions_m,
                                 const std::map<RobotId, double>& headings_rad) {
  for (const auto& [id, position] : positions_m) {
    SimRobot* robot = Find(id);
    const double tolerance_m = ActiveTolerance(scenario_.region);
    bool inside = robot && position.allFinite();
    for (std::size_t k = 0; inside && k < scenario_.region.size(); ++k) {
      inside = BodyHalfPlane(scenario_.region, k, robot->radius_m).Slack(position) >= -tolerance_m;
    }
    if (!inside) continue;
    robot->position = position;
    robot->velocity = robot->setpoint = Vec2::Zero();
    if (const auto heading = headings_rad.find(id);
        heading != headings_rad.end() && std::isfinite(heading->second)) {
      robot->heading_rad = std::remainder(heading->second, 2.0 * std::numbers::pi);
    }
  }
}

void HardwareModel::SetLoss(double cmd_loss, double pose_loss) {
  for (double p : {cmd_loss, pose_loss}) {
    ThrowUnless(p >= 0.0 && p < 1.0, "loss", "in [0, 1)", p);
  }
  cmd_loss_ = cmd_loss;
  pose_loss_ = pose_loss;
}

}  // namespace umbra::sim
