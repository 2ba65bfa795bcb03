// Keeping bodies apart when every robot decides alone on old information
// (umbra-agent). Each robot limits how fast it closes on each neighbour to a
// rate proportional to the gap it last heard of:
//
//     n̂·u + κ·|t̂·u| <= c·Ĝ,   c = 0.8 / (2e·D),
//
// n̂ pointing at the neighbour's last heard position (t̂ across it), Ĝ the
// gap there, D the age of the information the motion rests on by the time
// the command can last act (the neighbour's data, this robot's pose, the
// command's validity and the time the bridge needs to slow down), and κ·|t̂·u|
// the part of a sideways motion that the robots' unknown displacements could
// turn towards each other.
// If both robots obey this, the gap G(t) satisfies G' >= -c_i·G(t - D_i) -
// c_j·G(t - D_j) with c_i·D_i + c_j·D_j <= 1/e, whose solutions stay
// positive: two robots can close in on each other at any speed while far
// apart, slow down as they meet, and touch only in the limit. Staying still
// is always allowed.
#pragma once

#include <span>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/joint_projection.h"
#include "umbra/core/own_speed_history.h"
#include "umbra/core/scenario.h"

namespace umbra {

/// A neighbour as last heard.
struct NeighbourMotion {
  Vec2 position = Vec2::Zero();  ///< where it was measured, m
  double radius_m = 0.0;         ///< >= 0
  double age_s = 0.0;            ///< how long ago it was there, s (>= 0)
  double speed_mps = 0.0;        ///< its measured speed then, m/s
  double max_speed_mps = 1.0;    ///< its speed limit, m/s (> 0)
};

/// This robot: its pose and how fresh it is.
struct OwnMotion {
  Vec2 position = Vec2::Zero();  ///< m
  double radius_m = 0.0;         ///< >= 0
  double age_s = 0.0;            ///< age of the pose, s (>= 0)
  double speed_mps = 0.0;        ///< measured with the pose, m/s
  double max_speed_mps = 1.0;    ///< m/s (> 0)
  /// The half-planes its centre must stay in (its body inside the region):
  /// the bridge stops a robot there, so the velocity chosen must not lean
  /// on them (what a wall takes off could turn it towards a neighbour).
  std::vector<HalfPlane> walls;
  /// What its own commands bound its speed by (OwnSpeedHistory), windows
  /// ascending; where none covers a span, its acceleration limit does.
  std::vector<RecentSpeed> recent_speeds;
};

struct SafetyOptions {
  double max_accel_mps2 = 2.0;  ///< the bridge's acceleration limit (> 0)
  /// How long a command acts at most before the bridge stops the robot: its
  /// valid_for_s, s (> 0).
  double command_valid_s = 0.125;
  /// Ages below these count as these, s (>= 0): bounds fixed by design (a
  /// control period, the pose period, the transport's latency), so that the
  /// bounds do not jitter with the measured ages and `umbra simulate`, whose
  /// information is fresh, takes the paths `umbra launch` takes.
  double min_neighbour_age_s = 0.0;
  double min_own_age_s = 0.0;
};

struct SafeVelocity {
  Vec2 velocity_mps = Vec2::Zero();
  int limiting = 0;  ///< neighbours whose constraint cut the desired velocity
};

/// c = 0.8/(2e·delay_s): the closing rate per metre of gap, 1/s, that two
/// robots acting on information delay_s old may both use (the delay
/// equation's limit is 1/(2e·delay_s)). Precondition: delay_s > 0.
double ClosingRate_per_s(double delay_s);

/// The velocity closest to `desired_mps` that obeys every neighbour's bound
/// (robots with r + r_j = 0 are ignored); zero when the bounds contradict
/// each other (staying still is always safe). Preconditions: options valid.
SafeVelocity LimitApproach(const OwnMotion& self, const Vec2& desired_mps,
                           std::span<const NeighbourMotion> neighbours,
                           const SafetyOptions& options);

/// For a robot alone whose bounds turn `wanted_mps` (its projected gradient)
/// against its gradient, so that LimitApproach's velocity would lower H (off
/// an edge its gradient presses it into, past a neighbour lower on that
/// edge): the largest of wanted/2, wanted/4, …, wanted/2^20 that every bound
/// leaves as it is, or zero. A share of the projected gradient raises H, and
/// such a robot slides on at a safe speed instead of freezing short of the
/// neighbour (docs/paper.md). Preconditions: as LimitApproach.
Vec2 LargestSafeShare(const OwnMotion& self, const Vec2& wanted_mps,
                      std::span<const NeighbourMotion> neighbours, const SafetyOptions& options);

/// How long a command is valid at the bridge: 2.5 control periods (one lost
/// command is bridged, two stop the robot), at most the watchdog's timeout;
/// 0 (the watchdog alone) for missions of point robots.
double CommandValidity_s(const Scenario& scenario);

/// The bounds' options for a mission: the bridge's acceleration limit, how
/// long a command stays valid (CommandValidity_s, at least a period), and
/// the design ages: a neighbour's state one period plus one pose period plus
/// 10 ms old, this robot's pose one pose period plus 5 ms.
SafetyOptions SafetyOptionsFor(const Scenario& scenario);

/// The clearance bodies keep, m: half the contact tolerance (tolerance ·
/// diameter(E)), so that touching robots can still slide past each other
/// under their bounds; 0 for missions of point robots. `umbra simulate` and
/// the agents keep it alike.
double ContactClearance_m(const Scenario& scenario);

/// How the joint step keeps bodies apart in a mission: the clearance, and the
/// closing rate of the bounds at the design ages (ClosingRate_per_s of the
/// neighbour's, the own pose's and the command's ages); zeros for point
/// robots. `umbra simulate` and the agents use the same.
ContactKeeping ContactKeepingFor(const Scenario& scenario);

/// Bodies this close (gap to r_i + r_j) count as touching, m: the clearance
/// plus tolerance·diameter(E).
double TouchingGap_m(const Scenario& scenario);

/// How far away a neighbour can be and still constrain a robot in the next
/// second (both at top speed), m: the box an agent must hear for safety.
double SafetyRange_m(double largest_radii_sum_m, double top_speed_mps, const SafetyOptions& options,
                     double information_age_s);

}  // namespace umbra
