#include "umbra/core/controller.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace umbra {
namespace {

// d = (I - Aᵀ(AAᵀ)⁻¹A) g and λ = -(AAᵀ)⁻¹A g for the given rows.
void ProjectOnto(const ConvexPolygon& region, const std::vector<int>& edges, const Vec2& g, Vec2* d,
                 std::vector<double>* lambda) {
  lambda->clear();
  if (edges.empty()) {
    *d = g;
    return;
  }
  Eigen::MatrixXd a(edges.size(), 2);
  for (std::size_t r = 0; r < edges.size(); ++r) {
    a.row(r) = region.EdgeHalfPlane(edges[r]).normal.transpose();
  }
  const Eigen::MatrixXd gram = a * a.transpose();
  const Eigen::VectorXd mu = gram.ldlt().solve(a * g);
  *d = g - a.transpose() * mu;
  for (Eigen::Index r = 0; r < mu.size(); ++r) lambda->push_back(-mu(r));
}

}  // namespace

double ActiveTolerance(const ConvexPolygon& region) { return 1e-9 * region.Diameter(); }

HalfPlane BodyHalfPlane(const ConvexPolygon& region, std::size_t k, double radius_m) {
  HalfPlane h = region.EdgeHalfPlane(k);
  h.offset -= radius_m;
  return h;
}

std::vector<int> FindActiveEdges(const ConvexPolygon& region, const Vec2& x, double tolerance_m,
                                 double radius_m) {
  std::vector<std::pair<double, int>> near;
  for (std::size_t k = 0; k < region.size(); ++k) {
    const double slack = BodyHalfPlane(region, k, radius_m).Slack(x);
    if (slack <= tolerance_m) near.emplace_back(slack, static_cast<int>(k));
  }
  // In the plane at most two independent constraints can be active.
  std::sort(near.begin(), near.end());
  if (near.size() > 2) near.resize(2);
  std::vector<int> edges;
  for (const auto& [slack, k] : near) edges.push_back(k);
  std::sort(edges.begin(), edges.end());
  return edges;
}

Projection ProjectGradient(const ConvexPolygon& region, const std::vector<int>& active_edges,
                           const Vec2& gradient, double zero_threshold) {
  Projection out;
  out.active_edges = active_edges;
  while (true) {
    ProjectOnto(region, out.active_edges, gradient, &out.direction, &out.multipliers);
    const bool vanished = out.direction.norm() <= zero_threshold;
    if (!vanished || out.active_edges.empty()) {
      out.kkt = vanished;
      return out;
    }
    const auto most = std::max_element(out.multipliers.begin(), out.multipliers.end());
    if (*most <= zero_threshold) {
      out.kkt = true;  // no feasible ascent direction: Sec. V.A's stopping rule
      return out;
    }
    const auto index = most - out.multipliers.begin();
    out.dropped_edges.push_back(out.active_edges[index]);
    out.active_edges.erase(out.active_edges.begin() + index);
  }
}

double GradientScale(double k1, double mass1, double k2, double mass2) {
  return 2.0 * (k1 * mass1 + k2 * mass2);
}

Vec2 CommandVelocity(const Vec2& direction, double scale, double gain_per_s, double max_speed_mps) {
  if (!(scale > 0.0)) return Vec2::Zero();
  Vec2 u = (gain_per_s / scale) * direction;
  const double speed = u.norm();
  if (speed > max_speed_mps) u *= max_speed_mps / speed;
  return u;
}

Vec2 StepInside(const ConvexPolygon& region, const Vec2& x, const Vec2& velocity_mps, double dt_s,
                const std::vector<int>& sliding_edges, double radius_m) {
  double t_stop = dt_s;
  int stop_edge = -1;
  for (std::size_t k = 0; k < region.size(); ++k) {
    if (std::find(sliding_edges.begin(), sliding_edges.end(), static_cast<int>(k)) !=
        sliding_edges.end()) {
      continue;
    }
    const HalfPlane h = BodyHalfPlane(region, k, radius_m);
    const double rate = h.normal.dot(velocity_mps);
    if (rate <= 0.0) continue;
    const double t = std::max(0.0, h.Slack(x)) / rate;
    if (t < t_stop) {
      t_stop = t;
      stop_edge = static_cast<int>(k);
    }
  }
  Vec2 next = x + t_stop * velocity_mps;
  // Land exactly on the lines we slide along or stopped at, and undo any
  // round-off that left the region.
  for (std::size_t k = 0; k < region.size(); ++k) {
    const HalfPlane h = BodyHalfPlane(region, k, radius_m);
    const bool pinned =
        static_cast<int>(k) == stop_edge || std::find(sliding_edges.begin(), sliding_edges.end(),
                                                      static_cast<int>(k)) != sliding_edges.end();
    const double slack = h.Slack(next);
    if (pinned || slack < 0.0) next += slack * h.normal;
  }
  return next;
}

std::vector<int> SlidingEdges(const ConvexPolygon& region, const std::vector<int>& active_edges,
                              const Vec2& velocity_mps) {
  std::vector<int> sliding;
  for (int k : active_edges) {
    const double outward = region.EdgeHalfPlane(k).normal.dot(velocity_mps);
    if (outward >= -1e-9 * velocity_mps.norm()) sliding.push_back(k);
  }
  return sliding;
}

Vec2 VelocityStoppingAtEdges(const ConvexPolygon& region, const Vec2& x, const Vec2& velocity_mps,
                             double dt_s, const std::vector<int>& active_edges, double radius_m) {
  const std::vector<int> sliding = SlidingEdges(region, active_edges, velocity_mps);
  return (StepInside(region, x, velocity_mps, dt_s, sliding, radius_m) - x) / dt_s;
}

}  // namespace umbra
