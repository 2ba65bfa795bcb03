// The near-identity transform (core/unicycle.h): the controlled point moves
// at the commanded velocity while the turn rate allows, and along it, slower,
// where the limit binds; a group shares one slowdown.
#include "umbra/core/unicycle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace umbra {
namespace {

constexpr double kLookahead_m = 0.05;
constexpr double kMaxTurn_rps = 2.0;

// ṗ for wheel speeds (v, ω): v·h + l·ω·h⊥, written out independently.
Vec2 PointVelocity(const UnicycleCommand& c, double heading_rad) {
  return {
      c.forward_mps * std::cos(heading_rad) - kLookahead_m * c.turn_rps * std::sin(heading_rad),
      c.forward_mps * std::sin(heading_rad) + kLookahead_m * c.turn_rps * std::cos(heading_rad)};
}

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

TEST(Unicycle, WithinTheTurnLimitThePointMovesExactlyAsCommanded) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-0.07, 0.07);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec2 u(speed(rng), speed(rng));  // |u| < 0.099 < l·ω_max = 0.1 m/s: never limited
    const double heading = angle(rng);
    const UnicycleCommand c = ToUnicycle(u, heading, kLookahead_m, kMaxTurn_rps);
    ASSERT_EQ(c.scale, 1.0);
    EXPECT_LT((PointVelocity(c, heading) - u).norm(), 1e-15) << "trial " << trial;
  }
}

TEST(Unicycle, AtTheTurnLimitThePointMovesAlongTheCommandSlower) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-1.0, 1.0);
  int limited = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec2 u(speed(rng), speed(rng));
    const double heading = angle(rng);
    const UnicycleCommand c = ToUnicycle(u, heading, kLookahead_m, kMaxTurn_rps);
    EXPECT_LE(std::abs(c.turn_rps), kMaxTurn_rps * (1 + 1e-15));
    EXPECT_GT(c.scale, 0.0);
    EXPECT_LE(c.scale, 1.0);
    if (c.scale < 1.0) {
      ++limited;
      EXPECT_DOUBLE_EQ(std::abs(c.turn_rps), kMaxTurn_rps);
    }
    const Vec2 moved = PointVelocity(c, heading);
    EXPECT_LT((moved - c.scale * u).norm(), 1e-14 * (1 + u.norm())) << "trial " << trial;
    EXPECT_NEAR(Cross(moved, u), 0.0, 1e-14);
  }
  EXPECT_GT(limited, 500);  // most random commands at these speeds need a turn
}

TEST(Unicycle, ARobotCommandedSidewaysTurnsTowardsTheCommandAndThenFollowsIt) {
  const std::vector<double> heading{0.0};
  const std::vector<Vec2> north{Vec2(0, 0.5)};
  // One second at 100 Hz: the heading turns at the limit, the point is slowed.
  const UnicycleGroupMotion first =
      AdvanceUnicycleGroup(heading, north, 1.0, 100, kLookahead_m, kMaxTurn_rps);
  EXPECT_GT(first.headings_rad[0], 1.2);
  EXPECT_LT(first.headings_rad[0], M_PI / 2 + 1e-9);
  EXPECT_LT(first.fraction, 0.6);  // turning cost the point about 46 % of its move
  // Facing the command, nothing limits it any more.
  const UnicycleGroupMotion later = AdvanceUnicycleGroup(std::vector<double>{M_PI / 2}, north, 1.0,
                                                         100, kLookahead_m, kMaxTurn_rps);
  EXPECT_DOUBLE_EQ(later.fraction, 1.0);
  EXPECT_NEAR(later.headings_rad[0], M_PI / 2, 1e-12);
}

TEST(Unicycle, AGroupMovesByOneFractionTheSlowestMembersOwn) {
  const std::vector<Vec2> east{Vec2(0.3, 0), Vec2(0.3, 0)};
  const std::vector<double> aligned_and_crossed{0.0, M_PI / 2};
  const UnicycleGroupMotion group =
      AdvanceUnicycleGroup(aligned_and_crossed, east, 0.5, 50, kLookahead_m, kMaxTurn_rps);
  const UnicycleGroupMotion crossed_alone =
      AdvanceUnicycleGroup(std::vector<double>{M_PI / 2}, std::vector<Vec2>{east[1]}, 0.5, 50,
                           kLookahead_m, kMaxTurn_rps);
  EXPECT_LT(group.fraction, 1.0);
  EXPECT_DOUBLE_EQ(group.fraction, crossed_alone.fraction);
  EXPECT_NEAR(group.headings_rad[0], 0.0, 1e-15);  // already facing east: it only waits
  EXPECT_DOUBLE_EQ(group.headings_rad[1], crossed_alone.headings_rad[0]);
}

}  // namespace
}  // namespace umbra
