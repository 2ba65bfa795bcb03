// The closing-speed bounds of contact_safety.h, played out: robots that each
// decide alone on delayed, lossy information, through a bridge with speed and
// acceleration limits and expiring commands, must never overlap.
#include "umbra/core/contact_safety.h"

#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "test_support.h"

namespace umbra {
namespace {

// The bridge's integration step and the agents' control period, s.
constexpr double kBridgeStep_s = 0.01;
constexpr double kPeriod_s = 0.05;

struct Body {
  Vec2 position, velocity = Vec2::Zero(), setpoint = Vec2::Zero();
  double radius_m;
  double expires_s = 0.0;
  Vec2 goal;  ///< where it wants to go (straight at the others, at top speed)
};

Body MakeBody(const Vec2& at, double radius_m, const Vec2& goal) {
  return {at, Vec2::Zero(), Vec2::Zero(), radius_m, 0.0, goal};
}

struct Heard {
  double measured_s;
  Vec2 position;
  double speed_mps;
};

struct Outcome {
  double min_gap_m = 1e9;
  double final_gap_m = 0.0;
};

// n robots with their goals on the far side of each other; each agent steps
// every period at its own phase on the others' last heard states (which arrive
// `delay_s` late and are lost with probability `loss`), and its commands are
// lost with the same probability. Each robot also bounds its own speed by
// the commands it sent (OwnSpeedHistory, applied at once here: no latency).
Outcome Play(std::vector<Body> bodies, double delay_s, double loss, std::uint64_t seed,
             double duration_s, double accel_mps2 = 2.0) {
  const SafetyOptions options{accel_mps2, 2.5 * kPeriod_s};
  const double top_speed = 0.5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const std::size_t n = bodies.size();
  std::vector<std::deque<Heard>> in_flight(n);  // states published by robot j, in flight
  std::vector<std::vector<std::optional<Heard>>> heard(n, std::vector<std::optional<Heard>>(n));
  std::vector<double> phase(n);
  for (std::size_t i = 0; i < n; ++i) phase[i] = u01(rng) * kPeriod_s;
  std::vector<double> next_step = phase;
  std::vector<OwnSpeedHistory> own_speeds(
      n, OwnSpeedHistory({.command_valid_s = options.command_valid_s, .command_latency_s = 0.0}));
  Outcome run;
  for (double t = 0.0; t < duration_s; t += kBridgeStep_s) {
    for (std::size_t i = 0; i < n; ++i) {
      while (!in_flight[i].empty() && in_flight[i].front().measured_s + delay_s <= t) {
        const Heard h = in_flight[i].front();
        in_flight[i].pop_front();
        for (std::size_t j = 0; j < n; ++j) {
          if (j != i && u01(rng) >= loss) heard[j][i] = h;
        }
      }
      if (t < next_step[i]) continue;
      next_step[i] += kPeriod_s;
      Body& b = bodies[i];
      const Vec2 to_goal = b.goal - b.position;
      const Vec2 desired =
          to_goal.norm() > 1e-9 ? Vec2(top_speed * to_goal.normalized()) : Vec2::Zero();
      std::vector<NeighbourMotion> others;
      for (std::size_t j = 0; j < n; ++j) {
        if (heard[i][j])
          others.push_back({heard[i][j]->position, bodies[j].radius_m, t - heard[i][j]->measured_s,
                            heard[i][j]->speed_mps, top_speed});
      }
      own_speeds[i].RecordMeasured(t, b.velocity.norm());
      const OwnMotion self{b.position,
                           b.radius_m,
                           0.0,
                           b.velocity.norm(),
                           top_speed,
                           {},
                           own_speeds[i].Bounds(t, kRecentSpeedWindows_s)};
      const Vec2 command = LimitApproach(self, desired, others, options).velocity_mps;
      own_speeds[i].RecordCommand(t, command.norm());
      if (u01(rng) >= loss) {
        b.setpoint = command;
        b.expires_s = t + options.command_valid_s;
      }
      in_flight[i].push_back({t, b.position, b.velocity.norm()});
    }
    for (Body& b : bodies) {  // the bridge
      const Vec2 target = t > b.expires_s ? Vec2::Zero() : b.setpoint;
      Vec2 dv = target - b.velocity;
      if (dv.norm() > options.max_accel_mps2 * kBridgeStep_s)
        dv *= options.max_accel_mps2 * kBridgeStep_s / dv.norm();
      b.velocity += dv;
      b.position += kBridgeStep_s * b.velocity;
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const double gap = (bodies[i].position - bodies[j].position).norm() - bodies[i].radius_m -
                           bodies[j].radius_m;
        run.min_gap_m = std::min(run.min_gap_m, gap);
      }
    }
  }
  run.final_gap_m = 1e9;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      run.final_gap_m = std::min(run.final_gap_m, (bodies[i].position - bodies[j].position).norm() -
                                                      bodies[i].radius_m - bodies[j].radius_m);
    }
  }
  return run;
}

TEST(ContactSafety, HeadOnPairNeverOverlapsAndEndsTouching) {
  for (double delay_s : {0.0, 0.02, 0.08}) {
    const Outcome run = Play({MakeBody({0, 0}, 0.2, {10, 0}), MakeBody({3, 0}, 0.3, {-7, 0})},
                             delay_s, 0.0, 1, 30.0);
    EXPECT_GE(run.min_gap_m, 0.0) << "delay " << delay_s;
    EXPECT_LT(run.final_gap_m, 1e-3) << "delay " << delay_s;  // pressed together in the end
  }
}

TEST(ContactSafety, CrowdsRushingThroughOneAnotherWithTenPercentLossNeverOverlap) {
  test::Rng rng(99);
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Body> bodies;
    while (bodies.size() < 6) {
      const Vec2 at(test::Uniform(rng, 0, 4), test::Uniform(rng, 0, 4));
      const double radius = test::Uniform(rng, 0.1, 0.3);
      bool apart = true;
      for (const Body& b : bodies)
        apart = apart && (b.position - at).norm() > b.radius_m + radius + 0.05;
      if (apart)
        bodies.push_back(MakeBody(at, radius, Vec2(4, 4) - at + Vec2(2, 2)));  // through the middle
    }
    const Outcome run = Play(bodies, 0.03, 0.1, 1000 + trial, 20.0);
    EXPECT_GE(run.min_gap_m, 0.0) << "trial " << trial;
    // Agile robots (max_accel 10 m/s²) are bounded by what they were told.
    const Outcome agile = Play(bodies, 0.03, 0.1, 2000 + trial, 20.0, 10.0);
    EXPECT_GE(agile.min_gap_m, 0.0) << "agile, trial " << trial;
  }
}

TEST(ContactSafety, StayingStillIsAlwaysAllowed) {
  const std::vector<NeighbourMotion> around = {{{0.5, 0}, 0.25, 0.1, 0.3, 0.5},
                                               {{-0.5, 0}, 0.25, 0.1, 0.3, 0.5}};
  const OwnMotion self{{0, 0}, 0.25, 0.0, 0.0, 0.5, {}, {}};
  EXPECT_EQ(LimitApproach(self, Vec2::Zero(), around, {}).velocity_mps, Vec2::Zero());
  // Pinned between two touching neighbours and asked to go through one.
  EXPECT_LE(LimitApproach(self, {0.5, 0}, around, {}).velocity_mps.x(), 1e-12);
}

TEST(ContactSafety, FarNeighboursAndPointRobotsDoNotConstrain) {
  const OwnMotion self{{0, 0}, 0.2, 0.0, 0.5, 0.5, {}, {}};
  const std::vector<NeighbourMotion> far = {{{20, 0}, 0.2, 0.05, 0.5, 0.5}};
  EXPECT_EQ(LimitApproach(self, {0.5, 0}, far, {}).velocity_mps, Vec2(0.5, 0));
  const OwnMotion point{{0, 0}, 0.0, 0.0, 0.5, 0.5, {}, {}};
  const std::vector<NeighbourMotion> near_point = {{{0.01, 0}, 0.0, 0.05, 0.5, 0.5}};
  EXPECT_EQ(LimitApproach(point, {0.5, 0}, near_point, {}).velocity_mps, Vec2(0.5, 0));
}

// A robot on the floor of the region, its gradient pressing it down into the
// floor and along it, towards a smaller neighbour standing lower than itself
// on that floor (the freeze of docs/paper.md, 2026-12-17).
struct FloorSlide {
  OwnMotion self{{0.0, 0.3}, 0.3, 0.0, 0.0, 0.5, {HalfPlane{{0.0, -1.0}, -0.3}}, {}};
  Vec2 gradient{0.5, -1.0};
  Vec2 wanted_mps{0.5, 0.0};  ///< the gradient projected onto the floor
  SafetyOptions options{2.0, 2.5 * kPeriod_s};
};

TEST(ContactSafety, ARobotTheBoundsTurnAgainstItsGradientSlidesOnAtASafeShareOfItsStep) {
  const FloorSlide f;
  const std::vector<NeighbourMotion> lower = {{{0.5, 0.1}, 0.1, 0.05, 0.0, 0.5}};
  // The nearest safe velocity lifts it off the floor, lowering H.
  ASSERT_LT(f.gradient.dot(LimitApproach(f.self, f.wanted_mps, lower, f.options).velocity_mps),
            0.0);
  const Vec2 share = LargestSafeShare(f.self, f.wanted_mps, lower, f.options);
  EXPECT_GT(share.x(), 0.0);
  EXPECT_LE(share.x(), 0.5 * f.wanted_mps.x());
  EXPECT_EQ(share.y(), 0.0);
  EXPECT_GT(f.gradient.dot(share), 0.0);
  // Every bound leaves it as it is, and twice as much would not be.
  EXPECT_LE((LimitApproach(f.self, share, lower, f.options).velocity_mps - share).norm(), 1e-12);
  if (share.x() < 0.5 * f.wanted_mps.x()) {
    EXPECT_GT(
        (LimitApproach(f.self, 2.0 * share, lower, f.options).velocity_mps - 2.0 * share).norm(),
        1e-12);
  }
}

TEST(ContactSafety, NoShareIsSafeTowardsANeighbourAlreadyTouchingAhead) {
  const FloorSlide f;
  const std::vector<NeighbourMotion> touching = {{{0.6, 0.3}, 0.3, 0.05, 0.0, 0.5}};
  EXPECT_EQ(LargestSafeShare(f.self, f.wanted_mps, touching, f.options), Vec2::Zero());
}

}  // namespace
}  // namespace umbra

namespace umbra {
namespace {

// Two agile robots (10 m/s²) at rest, 3 mm apart: what the acceleration limit
// alone allows this one to have drifted since the neighbour's state (8 cm)
// swallows the gap, and it may not close in at all; its own commands, which
// kept it still, leave it the gap (the jam of docs/paper.md, "agile robots").
TEST(ContactSafety, AnAgileRobotThatWasToldToStandStillMayCloseOnItsGap) {
  const SafetyOptions agile{10.0, 0.15};
  const std::vector<NeighbourMotion> touching = {{{0.403, 0.0}, 0.2, 0.13, 0.0, 1.0}};
  const Vec2 creep_mps(0.001, 0.0);
  OwnMotion self{{0, 0}, 0.2, 0.0, 0.0, 1.0, {}, {}};
  EXPECT_LE(LimitApproach(self, creep_mps, touching, agile).velocity_mps.x(), 1e-12);
  for (double window_s : kRecentSpeedWindows_s) self.recent_speeds.push_back({window_s, 0.0});
  EXPECT_EQ(LimitApproach(self, creep_mps, touching, agile).velocity_mps, creep_mps);
  // Told to move at 1 m/s, it is as bound as before.
  for (RecentSpeed& recent : self.recent_speeds) recent.top_speed_mps = 1.0;
  EXPECT_LE(LimitApproach(self, creep_mps, touching, agile).velocity_mps.x(), 1e-12);
}

}  // namespace
}  // namespace umbra
