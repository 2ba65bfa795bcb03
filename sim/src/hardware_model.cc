#include "umbra/sim/hardware_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "umbra/core/controller.h"

namespace umbra::sim {
namespace {

// A wall absorbs the velocity's outward part and keeps the tangential part,
// so a robot pressed against an edge slides along it and never creeps out.
// Returns the edges the velocity now runs along.
std::vector<int> AbsorbWallContact(const ConvexPolygon& region, const Vec2& position, Vec2* velocity) {
  std::vector<int> sliding;
  const std::vector<int> touching = FindActiveEdges(region, position, ActiveTolerance(region));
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
    if (const SimRobot* existing = Find(spec.id)) robot = *existing;
    else robot.position = spec.start;
    robot.id = spec.id;
    robot.max_speed_mps = scenario.MaxSpeedOf(i);
    // A robot carried over from another region is brought inside this one.
    if (!scenario.region.Contains(robot.position)) {
      robot.position = StepInside(scenario.region, scenario.region.Centroid(),
                                  robot.position - scenario.region.Centroid(), 1.0, {});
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
  const auto it = std::find_if(robots_.begin(), robots_.end(),
                               [id](const SimRobot& r) { return r.id == id; });
  return it == robots_.end() ? nullptr : &*it;
}

bool HardwareModel::OfferCommand(RobotId id, const Vec2& velocity_mps, double now_s) {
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
  ++counters_.commands_accepted;
  return true;
}

void HardwareModel::Step(double now_s, double dt_s) {
  const HardwareOptions& hw = scenario_.hardware;
  const double max_dv = hw.max_accel_mps2 * dt_s;
  for (SimRobot& robot : robots_) {
    if (now_s - robot.last_command_s > hw.cmd_timeout_s && robot.setpoint != Vec2::Zero()) {
      robot.setpoint = Vec2::Zero();
      ++counters_.watchdog_stops;
    }
    Vec2 target = robot.setpoint;
    if (target.norm() > robot.max_speed_mps) target *= robot.max_speed_mps / target.norm();
    Vec2 dv = target - robot.velocity;
    if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
    robot.velocity += dv;
    const std::vector<int> sliding = AbsorbWallContact(scenario_.region, robot.position, &robot.velocity);
    robot.position = StepInside(scenario_.region, robot.position, robot.velocity, dt_s, sliding);
    AbsorbWallContact(scenario_.region, robot.position, &robot.velocity);
  }
}

bool HardwareModel::DropPose() {
  const bool drop = uniform_(rng_) < pose_loss_;
  if (drop) ++counters_.poses_dropped;
  return drop;
}

void HardwareModel::RestorePositions(const std::map<RobotId, Vec2>& positions) {
  for (const auto& [id, position] : positions) {
    SimRobot* robot = Find(id);
    if (robot && position.allFinite() && scenario_.region.Contains(position, ActiveTolerance(scenario_.region))) {
      robot->position = position;
      robot->velocity = robot->setpoint = Vec2::Zero();
    }
  }
}

void HardwareModel::SetLoss(double cmd_loss, double pose_loss) {
  for (double p : {cmd_loss, pose_loss}) {
    if (!(p >= 0.0 && p < 1.0)) {
      throw std::invalid_argument("loss must be in [0, 1), got " + std::to_string(p));
    }
  }
  cmd_loss_ = cmd_loss;
  pose_loss_ = pose_loss;
}

}  // namespace umbra::sim
