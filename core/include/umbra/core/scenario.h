// The scenario file (docs/scenario.md): region, densities, robots and options.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "umbra/core/controller.h"
#include "umbra/core/fault_schedule.h"
#include "umbra/core/gaussian_mixture.h"
#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"
#include "umbra/core/ros2_links.h"

namespace umbra {

/// One robot of the mission.
struct RobotSpec {
  RobotId id;
  Vec2 start = Vec2::Zero();            ///< metres, inside the region
  std::optional<double> max_speed_mps;  ///< overrides hardware.max_speed_mps
  std::optional<double> radius_m;       ///< body radius, >= 0; overrides robot_radius_m
  double heading_rad = 0.0;             ///< start heading of a unicycle, rad (finite)
};

/// How the hardware turns a velocity command into motion.
enum class DriveModel {
  kSingleIntegrator,  ///< the robot moves at the commanded velocity (holonomic)
  kUnicycle,          ///< differential drive: (v, ω) by the near-identity transform (unicycle.h)
};

/// "single_integrator" or "unicycle".
const char* ToString(DriveModel model);

/// The simulated hardware bridge's parameters (used by umbra-sim).
struct HardwareOptions {
  double max_speed_mps = 0.5;   ///< > 0
  double max_accel_mps2 = 2.0;  ///< > 0
  double cmd_loss = 0.0;        ///< probability in [0, 1)
  double pose_loss = 0.0;       ///< probability in [0, 1)
  double cmd_timeout_s = 0.5;   ///< > 0; watchdog zeroes the velocity after this
  double rate_hz = 100.0;       ///< > 0; integration rate
  /// > 0 and <= rate_hz; how often each robot's pose is published. Agents
  /// control at controller.rate_hz, so a pose rate of about twice that keeps
  /// them fed without flooding the bus.
  double pose_rate_hz = 50.0;
  DriveModel model = DriveModel::kSingleIntegrator;
  /// Unicycle: the turn-rate limit, rad/s (> 0; a TurtleBot3 Burger's 2.84).
  double max_turn_rate_rps = 2.84;
  /// Unicycle: how far ahead of the wheel axis the controlled point is, m
  /// (> 0). The robot's position is that point, and its footprint grows by
  /// this much (Scenario::RadiusOf).
  double lookahead_m = 0.05;
  /// umbra-ros2-bridge's endpoints per robot (`hardware.ros2`; not sent on
  /// the wire: the bridge reads the scenario file).
  Ros2Links ros2;

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// A validated mission. Every field has passed its check.
struct Scenario {
  std::string name = "unnamed";
  ConvexPolygon region;
  double k1 = 1.0;           ///< > 0, weight of coverage (φ1)
  double k2 = 1.0;           ///< > 0, weight of exposure (φ2)
  GaussianMixture interest;  ///< φ1
  GaussianMixture avoid;     ///< φ2
  std::vector<RobotSpec> robots;
  /// Body radius of every robot without its own radius_m, m (>= 0; 0: points).
  double robot_radius_m = 0.0;
  ControllerOptions controller;
  HardwareOptions hardware;
  std::vector<Fault> faults;  ///< executed by `umbra launch`, in time order

  /// The speed limit of robot `index`: its own, else the hardware's. m/s.
  double MaxSpeedOf(std::size_t index) const;
  /// The body radius of robot `index`: its own, else robot_radius_m. m.
  double BodyRadiusOf(std::size_t index) const;
  /// The disc around robot `index`'s position that its body never leaves:
  /// its body radius, plus hardware.lookahead_m for a unicycle (the body is
  /// centred on the wheel axis, the position is the point ahead of it). Every
  /// contact, edge and overlap rule uses this radius. m.
  double RadiusOf(std::size_t index) const;
  /// Every robot's RadiusOf, in robot order, m.
  std::vector<double> Radii() const;
  /// Checks cross-field rules (ids unique and positive; every body inside the
  /// region, starts at least r_i + r_j apart and distinct; the region eroded
  /// by the largest radius not empty). Throws std::invalid_argument naming
  /// the robot.
  void Validate() const;
};

/// A scenario that could not be read. what() reads
/// "FILE: FIELD (line L): PROBLEM".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& file, const std::string& field, int line,
                const std::string& problem);
  const std::string& field() const { return field_; }
  int line() const { return line_; }

 private:
  std::string field_;
  int line_;
};

/// Parses and validates YAML text. `source` names the file in errors.
/// Throws ScenarioError.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source);

/// The scenario as scenario-file YAML that parses back to the same scenario
/// (numbers with 17 significant digits). Precondition: scenario validated.
std::string ScenarioToYaml(const Scenario& scenario);

/// Reads and parses a file. Throws ScenarioError (also when unreadable).
Scenario LoadScenario(const std::filesystem::path& path);

}  // namespace umbra
