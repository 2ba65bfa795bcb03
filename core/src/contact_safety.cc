#include "umbra/core/contact_safety.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "nonnegative_qp.h"
#include "umbra/core/control_law.h"

namespace umbra {

// 0.8 of the delay equation's limit 1/(2e·D) leaves room for what the
// delayed gap misses: this robot's own approach since the neighbour's data.
double ClosingRate_per_s(double delay_s) { return 0.8 / (2.0 * std::numbers::e * delay_s); }

namespace {

// How far a robot can get from where it was measured within t_s, m.
double Reach_m(double speed_mps, double max_speed_mps, double accel_mps2, double t_s) {
  return std::min(max_speed_mps * t_s, speed_mps * t_s + 0.5 * accel_mps2 * t_s * t_s);
}

// How far this robot can have got from its pose within the last t_s: its
// commands may say it was slower than its acceleration limit allows.
double OwnReach_m(const OwnMotion& self, double accel_mps2, double t_s) {
  const double reach_m = Reach_m(self.speed_mps, self.max_speed_mps, accel_mps2, t_s);
  for (const RecentSpeed& recent : self.recent_speeds) {
    if (recent.window_s >= t_s) return std::min(reach_m, recent.top_speed_mps * t_s);
  }
  return reach_m;
}

// One neighbour's bound n̂·u + κ·|t̂·u| <= b for a robot that would move at
// `speed_mps`: in the plane it is exactly the two half-planes
// (n̂ ± κt̂)·u <= b.
struct Bound {
  Vec2 normal;       ///< n̂, towards the neighbour
  double turn;       ///< κ: how much sideways motion may turn towards it
  double limit_mps;  ///< b = c·Ĝ >= 0
};

Bound NeighbourBound(const OwnMotion& self, const NeighbourMotion& other, double speed_mps,
                     const SafetyOptions& o) {
  const Vec2 apart = other.position - self.position;
  const double distance = apart.norm();
  const double radii = self.radius_m + other.radius_m;
  // How far the line of sight can have swung by the time this command stops
  // acting: the neighbour's unknown displacement and this robot's own since
  // its pose. (Its own straight move under the command only swings the line
  // away from the direction it closes along.)
  // Over this command's horizon the neighbour is taken to keep its speed: it
  // obeys these bounds too, so near this robot it cannot speed up sideways
  // much faster than it closes in.
  const double horizon_s = o.command_valid_s + speed_mps / o.max_accel_mps2;
  const double drift_m =
      Reach_m(other.speed_mps, other.max_speed_mps, o.max_accel_mps2, other.age_s) +
      other.speed_mps * horizon_s + OwnReach_m(self, o.max_accel_mps2, self.age_s);
  const double near_m = std::max(distance - drift_m, radii);
  // The gap is measured from this robot's position now to the neighbour's
  // then; this robot's sideways motion since then overstates it, to second order.
  const double moved_m = OwnReach_m(self, o.max_accel_mps2, other.age_s + self.age_s);
  const double gap_m =
      std::max(0.0, distance - radii - moved_m * moved_m / (2.0 * std::max(distance, radii)));
  const double delay_s = other.age_s + self.age_s + o.command_valid_s;
  double limit = ClosingRate_per_s(delay_s) * gap_m;
  // A robot moving faster than that needs time to slow down: a longer delay.
  const double slowing_s = std::max(0.0, self.speed_mps - limit) / o.max_accel_mps2;
  limit = ClosingRate_per_s(delay_s + slowing_s) * gap_m;
  const Vec2 normal = distance > 0.0 ? Vec2(apart / distance) : Vec2::UnitX();
  return {normal, drift_m / std::max(near_m, 1e-12), limit};
}

// The velocity closest to `desired` among those of speed <= speed_mps that
// obey the bounds computed for that speed; nullopt if the solver failed.
std::optional<SafeVelocity> ProjectAtSpeed(const OwnMotion& self, const Vec2& desired,
                                           double speed_mps,
                                           std::span<const NeighbourMotion> neighbours,
                                           const SafetyOptions& options) {
  const Vec2 wanted =
      desired.norm() > speed_mps ? Vec2(desired * (speed_mps / desired.norm())) : desired;
  std::vector<Bound> planes;
  for (const NeighbourMotion& other : neighbours) {
    if (self.radius_m + other.radius_m <= 0.0) continue;
    const Bound b = NeighbourBound(self, other, speed_mps, options);
    if (b.limit_mps >= speed_mps * std::hypot(1.0, b.turn))
      continue;  // it cannot bind at this speed
    const Vec2 side(-b.normal.y(), b.normal.x());
    planes.push_back({b.normal + b.turn * side, 0.0, b.limit_mps});
    planes.push_back({b.normal - b.turn * side, 0.0, b.limit_mps});
  }
  const std::size_t neighbour_planes = planes.size();
  if (neighbour_planes > 0) {
    // No further into a wall than the command can go before it expires.
    const double horizon_s = options.command_valid_s + speed_mps / options.max_accel_mps2;
    for (const HalfPlane& wall : self.walls) {
      const double limit = std::max(0.0, wall.Slack(self.position)) / horizon_s;
      if (limit < speed_mps) planes.push_back({wall.normal, 0.0, limit});
    }
  }
  // min |u - wanted|² s.t. a_j·u <= b_j, through the dual. Every b_j >= 0,
  // so u = 0 is feasible and |u| <= |wanted| <= speed_mps: the bounds hold.
  const auto k = static_cast<Eigen::Index>(planes.size());
  Eigen::MatrixXd q(k, k);
  Eigen::VectorXd c(k);
  for (Eigen::Index a = 0; a < k; ++a) {
    c(a) = planes[a].normal.dot(wanted) - planes[a].limit_mps;
    for (Eigen::Index b = 0; b < k; ++b) q(a, b) = planes[a].normal.dot(planes[b].normal);
  }
  const internal::NonnegativeQpResult dual =
      internal::SolveNonnegativeQp(q, c, 1e-12, 20 * static_cast<int>(k) + 20);
  SafeVelocity out{wanted, 0};
  for (Eigen::Index a = 0; a < k; ++a) out.velocity_mps -= dual.nu(a) * planes[a].normal;
  bool feasible = dual.converged;
  for (const Bound& b : planes)
    feasible = feasible && b.normal.dot(out.velocity_mps) <= b.limit_mps + 1e-9;
  if (!feasible) return std::nullopt;
  for (std::size_t a = 0; a + 1 < neighbour_planes; a += 2)
    out.limiting += dual.nu(a) > 0.0 || dual.nu(a + 1) > 0.0;
  if (desired.norm() > speed_mps) out.limiting = std::max(out.limiting, 1);
  return out;
}

}  // namespace

SafeVelocity LimitApproach(const OwnMotion& measured_self, const Vec2& desired_mps,
                           std::span<const NeighbourMotion> measured,
                           const SafetyOptions& options) {
  OwnMotion self = measured_self;
  self.age_s = std::max(self.age_s, options.min_own_age_s);
  std::vector<NeighbourMotion> neighbours(measured.begin(), measured.end());
  for (NeighbourMotion& n : neighbours) n.age_s = std::max(n.age_s, options.min_neighbour_age_s);
  // The bounds loosen as the robot slows (less can drift), so try the desired
  // speed and a ladder of lower ones, and keep what comes closest.
  SafeVelocity best{Vec2::Zero(), 0};
  double best_miss = desired_mps.norm();
  for (double speed_mps = desired_mps.norm(); speed_mps > 1e-4 * desired_mps.norm();
       speed_mps *= 0.5) {
    const std::optional<SafeVelocity> candidate =
        ProjectAtSpeed(self, desired_mps, speed_mps, neighbours, options);
    if (!candidate) continue;
    const double miss = (candidate->velocity_mps - desired_mps).norm();
    if (miss < best_miss) {
      best = *candidate;
      best_miss = miss;
    }
    if (candidate->limiting == 0) break;  // nothing binds: slower cannot come closer
  }
  if (best_miss >= desired_mps.norm() && desired_mps.norm() > 0.0)
    best.limiting = std::max(best.limiting, 1);
  return best;
}

Vec2 LargestSafeShare(const OwnMotion& self, const Vec2& wanted_mps,
                      std::span<const NeighbourMotion> neighbours, const SafetyOptions& options) {
  constexpr int kHalvings = 20;
  Vec2 share = wanted_mps;
  for (int k = 0; k < kHalvings; ++k) {
    share *= 0.5;
    const Vec2 safe = LimitApproach(self, share, neighbours, options).velocity_mps;
    if ((safe - share).norm() <= 1e-12 * share.norm()) return share;
  }
  return Vec2::Zero();
}

double CommandValidity_s(const Scenario& scenario) {
  const std::vector<double> radii = scenario.Radii();
  if (std::all_of(radii.begin(), radii.end(), [](double r) { return r <= 0.0; })) return 0.0;
  return std::min(1.5 * scenario.controller.period_s(), scenario.hardware.cmd_timeout_s);
}

SafetyOptions SafetyOptionsFor(const Scenario& scenario) {
  const double period_s = scenario.controller.period_s();
  const double pose_period_s = 1.0 / scenario.hardware.pose_rate_hz;
  return {scenario.hardware.max_accel_mps2, std::max(CommandValidity_s(scenario), period_s),
          period_s + pose_period_s + 0.01, pose_period_s + 0.005};
}

double ContactClearance_m(const Scenario& scenario) {
  if (CommandValidity_s(scenario) <= 0.0) return 0.0;  // point robots
  return 0.5 * ContactTolerance(scenario.region, scenario.controller);
}

ContactKeeping ContactKeepingFor(const Scenario& scenario) {
  const double standoff_m = ContactClearance_m(scenario);
  if (standoff_m <= 0.0) return {};
  const SafetyOptions o = SafetyOptionsFor(scenario);
  return {standoff_m,
          ClosingRate_per_s(o.min_neighbour_age_s + o.min_own_age_s + o.command_valid_s)};
}

double TouchingGap_m(const Scenario& scenario) {
  return ContactClearance_m(scenario) + ContactTolerance(scenario.region, scenario.controller);
}

double SafetyRange_m(double largest_radii_sum_m, double top_speed_mps, const SafetyOptions& options,
                     double information_age_s) {
  const double delay_s =
      information_age_s + options.command_valid_s + 2.0 * top_speed_mps / options.max_accel_mps2;
  // A bound binds only below the top speed: gap < top_speed / c; plus a
  // second in which both robots may come closer at top speed.
  return largest_radii_sum_m + top_speed_mps / ClosingRate_per_s(delay_s) +
         2.0 * top_speed_mps * 1.0;
}

}  // namespace umbra
