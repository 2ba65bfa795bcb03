#include "umbra/core/random_mission.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>

#include "umbra/core/check.h"

namespace umbra {
namespace {

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int Integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }

 private:
  std::mt19937_64 rng_;
};

ConvexPolygon RandomRegion(Draw& draw) {
  while (true) {
    const int n = draw.Integer(3, 8);
    const double a = draw.Uniform(3.0, 6.0), b = draw.Uniform(3.0, 6.0),
                 turn = draw.Uniform(0.0, std::numbers::pi);
    std::vector<double> angles;
    for (int k = 0; k < n; ++k) angles.push_back(draw.Uniform(0.0, 2.0 * std::numbers::pi));
    std::sort(angles.begin(), angles.end());
    std::vector<Vec2> v;
    for (double t : angles) {
      const Vec2 p(a * std::cos(t), b * std::sin(t));
      v.emplace_back(5.0 + std::cos(turn) * p.x() - std::sin(turn) * p.y(),
                     5.0 + std::sin(turn) * p.x() + std::cos(turn) * p.y());
    }
    try {
      ConvexPolygon region = ConvexPolygon::FromVertices(v);
      // Slivers make missions no user would draw; ask for a fair share of the ellipse.
      if (region.Area() > 0.25 * std::numbers::pi * a * b) return region;
    } catch (const std::invalid_argument&) {
      // points too close or collinear: draw again
    }
  }
}

// A point of `region` at least `margin_m` inside every edge (rejection sampling).
std::optional<Vec2> PointInside(Draw& draw, const ConvexPolygon& region, double margin_m) {
  const Box box = region.BoundingBox();
  for (int attempt = 0; attempt < 2000; ++attempt) {
    const Vec2 q(draw.Uniform(box.lo.x(), box.hi.x()), draw.Uniform(box.lo.y(), box.hi.y()));
    bool inside = true;
    for (std::size_t k = 0; k < region.size() && inside; ++k)
      inside = region.EdgeHalfPlane(k).Slack(q) >= margin_m;
    if (inside) return q;
  }
  return std::nullopt;
}

GaussianMixture RandomMixture(Draw& draw, const ConvexPolygon& region, double sigma2_lo,
                              double sigma2_hi, double weight_lo, double weight_hi) {
  GaussianMixture mixture;
  const int count = draw.Integer(1, 5);
  for (int j = 0; j < count; ++j) {
    GaussianComponent c;
    c.mean = PointInside(draw, region, 0.0).value_or(region.Centroid());
    c.covariance = draw.Uniform(sigma2_lo, sigma2_hi) * Eigen::Matrix2d::Identity();
    c.weight = draw.Uniform(weight_lo, weight_hi);
    mixture.components.push_back(c);
  }
  return mixture;
}

void PlaceRobots(Draw& draw, const RandomMissionOptions& o, Scenario& s) {
  s.robot_radius_m = draw.Uniform(o.min_radius_m, o.max_radius_m);
  const int wanted = draw.Integer(o.min_robots, o.max_robots);
  for (int i = 0; i < wanted; ++i) {
    RobotSpec robot;
    robot.id = RobotId(static_cast<std::int32_t>(s.robots.size() + 1));
    if (draw.Chance(o.own_radius_share))
      robot.radius_m = draw.Uniform(o.min_radius_m, o.max_radius_m);
    const double radius_m =
        robot.radius_m.value_or(s.robot_radius_m) +
        (s.hardware.model == DriveModel::kUnicycle ? s.hardware.lookahead_m : 0.0);
    for (int attempt = 0; attempt < 200; ++attempt) {
      const std::optional<Vec2> start = PointInside(draw, s.region, radius_m);
      if (!start) break;
      bool apart = true;
      for (std::size_t j = 0; j < s.robots.size() && apart; ++j) {
        apart = (s.robots[j].start - *start).norm() >= radius_m + s.RadiusOf(j) + 0.05;
      }
      if (!apart) continue;
      robot.start = *start;
      if (s.hardware.model == DriveModel::kUnicycle)
        robot.heading_rad = draw.Uniform(-std::numbers::pi, std::numbers::pi);
      s.robots.push_back(robot);
      break;
    }
  }
}

}  // namespace

void RandomMissionOptions::Validate() const {
  const auto field = [](const char* name) { return std::string("RandomMissionOptions.") + name; };
  ThrowUnless(min_robots >= 1, field("min_robots"), ">= 1", min_robots);
  ThrowUnless(max_robots >= min_robots, field("max_robots"), ">= min_robots", max_robots);
  RequireFiniteNonNegative(field("min_radius_m"), min_radius_m);
  ThrowUnless(std::isfinite(max_radius_m) && max_radius_m >= min_radius_m, field("max_radius_m"),
              ">= min_radius_m", max_radius_m);
  ThrowUnless(max_radius_m <= 1.0, field("max_radius_m"), "<= 1 (regions are 6-12 m across)",
              max_radius_m);
  ThrowUnless(own_radius_share >= 0.0 && own_radius_share <= 1.0, field("own_radius_share"),
              "in [0, 1]", own_radius_share);
  RequireFinitePositive(field("min_k2"), min_k2);
  ThrowUnless(std::isfinite(max_k2) && max_k2 >= min_k2, field("max_k2"), ">= min_k2", max_k2);
  RequireFinitePositive(field("max_time_s"), max_time_s);
}

Scenario RandomMission(std::uint64_t seed, const RandomMissionOptions& options) {
  Draw draw(seed);
  Scenario s;
  s.name = "random-" + std::to_string(seed);
  while (s.robots.empty()) {  // a region too thin for any robot: draw another
    s.region = RandomRegion(draw);
    s.k1 = 1.0;
    s.k2 = draw.Uniform(options.min_k2, options.max_k2);
    s.interest = RandomMixture(draw, s.region, 0.2, 1.5, 0.5, 2.0);
    s.avoid = RandomMixture(draw, s.region, 0.1, 1.0, 0.3, 2.0);
    s.hardware.model = options.drive_model;
    PlaceRobots(draw, options, s);
  }
  s.controller.max_time_s = options.max_time_s;
  s.Validate();
  return s;
}

}  // namespace umbra
