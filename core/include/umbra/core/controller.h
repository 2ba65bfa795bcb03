// The paper's gradient-projection controller (Sec. V.A), per robot.
#pragma once

#include <vector>

#include "umbra/core/geometry.h"

namespace umbra {

/// Controller parameters, from the scenario's `controller:` section.
struct ControllerOptions {
  /// Commanded velocity per metre of normalised direction (see
  /// NormalizedDirection), 1/s.
  double gain_per_s = 1.0;
  double rate_hz = 20.0;  ///< control rate; the step is Δt = 1/rate_hz
  /// Convergence: |d̂_i| <= tolerance · diameter(E), with d̂ the normalised direction.
  double tolerance = 1e-4;
  double max_time_s = 300.0;  ///< simulated time budget
  /// k3 >= 0, beyond the paper: the robots ascend J = H - k3·Σ_i φ2(x_i), so
  /// that being where the observers look costs while on the way (0: the
  /// paper's H). Units: H's per unit of φ2.
  double path_exposure_weight = 0.0;
  /// k3t >= 0, beyond the paper: how hard a robot bends around observers in
  /// transit. Until J's direction first asks it for at most 0.1·diameter(E),
  /// robot i ascends ∇_iJ + k3t·(-∇φ2(x_i))⊥, the part of -∇φ2 across ∇_iJ,
  /// turned at most 30° off ∇_iJ: J still rises, and the robot ends at a KKT
  /// point of J. Same units as k3; it bites once k3t·|∇φ2| nears |∇_iJ|.
  double transit_exposure_weight = 0.0;

  double period_s() const { return 1.0 / rate_hz; }
  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// Result of projecting one robot's gradient onto its active constraints.
struct Projection {
  Vec2 direction = Vec2::Zero();  ///< d_i = P_i ∇_i H (Sec. V.A), gradient units
  std::vector<int> active_edges;  ///< region edges still active after any drops
  /// λ = -(AAᵀ)⁻¹A∇_iH for `active_edges` (same order), gradient units.
  std::vector<double> multipliers;
  std::vector<int> dropped_edges;  ///< edges released because their λ was positive
  /// True when d_i vanished (within tolerance) and every λ <= 0: a KKT point.
  bool kkt = false;
};

/// The half-plane the centre of a robot of radius `radius_m` must stay in so
/// that its body stays inside edge k of the region: n_k·x <= c_k - r.
HalfPlane BodyHalfPlane(const ConvexPolygon& region, std::size_t k, double radius_m);

/// Region edges whose body half-plane (radius_m; 0 for a point robot) has
/// its line within `tolerance_m` of x (at most the two closest). Edge k
/// joins region vertex k to k+1.
std::vector<int> FindActiveEdges(const ConvexPolygon& region, const Vec2& x, double tolerance_m,
                                 double radius_m = 0.0);

/// The active-set tolerance used everywhere: 1e-9 × diameter(E), metres.
double ActiveTolerance(const ConvexPolygon& region);

/// Gradient projection (Sec. V.A): d = P∇H with P = I - Aᵀ(AAᵀ)⁻¹A; where d
/// vanishes, λ = -(AAᵀ)⁻¹A∇H; stop if every λ <= 0, else drop the most
/// positive and recompute. `zero_threshold` is the |d| below which d counts as
/// zero (gradient units); λ <= zero_threshold counts as non-positive.
Projection ProjectGradient(const ConvexPolygon& region, const std::vector<int>& active_edges,
                           const Vec2& gradient, double zero_threshold);

/// Gradient units per metre for robot i: 2(k1·A1(V_i) + k2·A2(V_i)). Dividing
/// ∇_iH by it gives a displacement (for k2 = 0, exactly CM1 - x_i, Lloyd's step).
double GradientScale(double k1, double mass1, double k2, double mass2);

/// Velocity command u = clamp(gain · d / scale, max_speed), m/s. Zero when
/// scale is zero (a robot whose cell carries no density has nothing to do).
Vec2 CommandVelocity(const Vec2& direction, double scale, double gain_per_s, double max_speed_mps);

/// x + dt·u, stopped on the boundary if the segment would leave the region
/// (for a robot of radius_m: the region eroded by it, edge by edge). Edges in
/// `sliding_edges` are tangent to u and ignored for the stop, then the result
/// is projected onto them so round-off cannot drift it off the edge.
Vec2 StepInside(const ConvexPolygon& region, const Vec2& x, const Vec2& velocity_mps, double dt_s,
                const std::vector<int>& sliding_edges, double radius_m = 0.0);

/// The active edges among `active_edges` that velocity u slides along (does
/// not leave): the ones StepInside must ignore for its stop.
std::vector<int> SlidingEdges(const ConvexPolygon& region, const std::vector<int>& active_edges,
                              const Vec2& velocity_mps);

/// The velocity that takes a robot in dt_s where StepInside(region, x, u,
/// dt_s, SlidingEdges(...), radius_m) takes it: u, slowed so that the robot
/// arrives at the first edge in its way at the end of the period instead of
/// pressing on. A robot whose speed lags its command (acceleration limits)
/// would otherwise run into the edge at full speed and bounce along it.
Vec2 VelocityStoppingAtEdges(const ConvexPolygon& region, const Vec2& x, const Vec2& velocity_mps,
                             double dt_s, const std::vector<int>& active_edges, double radius_m);

}  // namespace umbra
