#include "umbra/core/controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <limits>

#include "test_support.h"
#include "umbra/core/control_law.h"

namespace umbra {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

// |d| below this counts as zero in ProjectGradient (gradient units).
constexpr double kZeroThreshold = 1e-12;
// Round-off of a 2x2 projection of O(1) vectors.
constexpr double kProjectionTolerance = 1e-14;
// A point projected onto a line is on it to this fraction of its norm.
constexpr double kOnLineTolerance = 4.0 * std::numeric_limits<double>::epsilon();
// Positions agree to this fraction of the region's diameter.
constexpr double kPositionTolerance = 1e-12;

// The square [0,4]²: edge 0 bottom (normal -y), 1 right (+x), 2 top (+y), 3 left (-x).
class SquareController : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(region_.EdgeHalfPlane(0).normal.isApprox(Vec2(0, -1)));
    ASSERT_TRUE(region_.EdgeHalfPlane(3).normal.isApprox(Vec2(-1, 0)));
  }
  Projection Project(const Vec2& x, const Vec2& gradient) const {
    return ProjectGradient(region_, FindActiveEdges(region_, x, ActiveTolerance(region_)), gradient,
                           kZeroThreshold);
  }
  ConvexPolygon region_ = test::Square(4.0);
};

TEST_F(SquareController, InteriorRobotFollowsItsGradient) {
  const Vec2 x(1.5, 2.5), g(0.3, -0.7);
  EXPECT_THAT(FindActiveEdges(region_, x, ActiveTolerance(region_)), IsEmpty());
  const Projection p = Project(x, g);
  EXPECT_EQ(p.direction, g);
  EXPECT_THAT(p.active_edges, IsEmpty());
  EXPECT_THAT(p.multipliers, IsEmpty());
  EXPECT_THAT(p.dropped_edges, IsEmpty());
  EXPECT_FALSE(p.kkt);
}

TEST_F(SquareController, EdgeRobotWithOutwardGradientSlidesAlongTheEdge) {
  const Vec2 g(1.5, -2.0);  // out through the bottom edge
  const Projection p = Project(Vec2(2.0, 0.0), g);
  EXPECT_THAT(p.active_edges, ElementsAre(0));
  EXPECT_NEAR(p.direction.dot(region_.EdgeHalfPlane(0).normal), 0.0, kProjectionTolerance);
  EXPECT_LE((p.direction - Vec2(1.5, 0.0)).norm(), kProjectionTolerance);
  ASSERT_EQ(p.multipliers.size(), 1u);
  EXPECT_NEAR(p.multipliers[0], -2.0, kProjectionTolerance);  // λ = -n·∇H
  EXPECT_FALSE(p.kkt);
}

TEST_F(SquareController, VertexRobotWithGradientInTheNormalConeStops) {
  const Projection p = Project(Vec2(0.0, 0.0), Vec2(-1.0, -2.0));
  EXPECT_THAT(p.active_edges, ElementsAre(0, 3));
  EXPECT_LE(p.direction.norm(), kZeroThreshold);
  EXPECT_TRUE(p.kkt);
  ASSERT_EQ(p.multipliers.size(), 2u);
  EXPECT_NEAR(p.multipliers[0], -2.0, kProjectionTolerance);
  EXPECT_NEAR(p.multipliers[1], -1.0, kProjectionTolerance);
  EXPECT_THAT(p.dropped_edges, IsEmpty());
}

TEST_F(SquareController, VertexRobotDropsTheConstraintWithPositiveMultiplierAndSlides) {
  // Out through the bottom edge, into the region across the left edge.
  const Projection p = Project(Vec2(0.0, 0.0), Vec2(1.0, -1.0));
  EXPECT_THAT(p.dropped_edges, ElementsAre(3));
  EXPECT_THAT(p.active_edges, ElementsAre(0));
  EXPECT_LE((p.direction - Vec2(1.0, 0.0)).norm(), kProjectionTolerance);
  EXPECT_LT(p.direction.dot(region_.EdgeHalfPlane(3).normal), 0.0);  // feasible: inward
  EXPECT_NEAR(p.direction.dot(region_.EdgeHalfPlane(0).normal), 0.0, kProjectionTolerance);
  EXPECT_FALSE(p.kkt);
}

TEST_F(SquareController, EdgeRobotWithObliqueInwardGradientKeepsTheEdgeAndSlides) {
  // Rosen's method keeps the constraint while its projection d ≠ 0.
  const Projection p = Project(Vec2(2.0, 0.0), Vec2(1.0, 1.0));
  EXPECT_THAT(p.active_edges, ElementsAre(0));
  EXPECT_THAT(p.dropped_edges, IsEmpty());
  EXPECT_LE((p.direction - Vec2(1.0, 0.0)).norm(), kProjectionTolerance);
  EXPECT_FALSE(p.kkt);
}

TEST_F(SquareController, EdgeRobotWithInwardNormalGradientDropsTheEdgeAndFollowsIt) {
  // d = 0 with λ = 1 > 0: the edge is released and d = ∇H.
  const Vec2 g(0.0, 1.0);
  const Projection p = Project(Vec2(2.0, 0.0), g);
  EXPECT_THAT(p.dropped_edges, ElementsAre(0));
  EXPECT_THAT(p.active_edges, IsEmpty());
  EXPECT_EQ(p.direction, g);
  EXPECT_FALSE(p.kkt);
}

TEST_F(SquareController, ZeroGradientIsAKktPointAnywhere) {
  for (const Vec2& x : {Vec2(1.0, 1.0), Vec2(2.0, 0.0), Vec2(4.0, 4.0)}) {
    const Projection p = Project(x, Vec2::Zero());
    EXPECT_TRUE(p.kkt) << x.transpose();
    EXPECT_EQ(p.direction, Vec2::Zero());
  }
}

TEST_F(SquareController, ActiveEdgesAreThoseWithinTheTolerance) {
  const double tol = ActiveTolerance(region_);
  EXPECT_DOUBLE_EQ(tol, 1e-9 * region_.Diameter());
  EXPECT_THAT(FindActiveEdges(region_, Vec2(4.0, 4.0), tol), ElementsAre(1, 2));
  EXPECT_THAT(FindActiveEdges(region_, Vec2(2.0, 0.5 * tol), tol), ElementsAre(0));
  EXPECT_THAT(FindActiveEdges(region_, Vec2(2.0, 2.0 * tol), tol), IsEmpty());
  // A wide tolerance still reports at most the two closest edges.
  EXPECT_THAT(FindActiveEdges(region_, Vec2(1.9, 2.5), 10.0), ElementsAre(2, 3));
}

// Random hexagon vertices: a gradient in the normal cone stops the robot, one
// outside it makes it slide along the edge it keeps, always feasibly.
TEST(HexagonController, VertexProjectionIsAKktStopOrAFeasibleSlide) {
  const ConvexPolygon region = test::Hexagon(3.0, Vec2(1.0, -1.0));
  test::Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t k = trial % region.size();
    const Vec2 x = region.vertex(k);
    const std::vector<int> active = FindActiveEdges(region, x, ActiveTolerance(region));
    ASSERT_EQ(active.size(), 2u);
    const Vec2 g(test::Uniform(rng, -1, 1), test::Uniform(rng, -1, 1));
    const Projection p = ProjectGradient(region, active, g, kZeroThreshold);
    if (p.kkt) {
      EXPECT_LE(p.direction.norm(), kZeroThreshold);
      for (double lambda : p.multipliers) EXPECT_LE(lambda, kZeroThreshold);
      // Independently: g = μ0 n0 + μ1 n1 with μ >= 0, so no feasible ascent exists.
      Eigen::Matrix2d normals;
      normals << region.EdgeHalfPlane(active[0]).normal, region.EdgeHalfPlane(active[1]).normal;
      const Vec2 mu = normals.inverse() * g;
      EXPECT_GE(mu.minCoeff(), -kProjectionTolerance) << "trial " << trial;
      continue;
    }
    EXPECT_GT(g.dot(p.direction), 0.0);  // an ascent direction
    for (int e : active) {
      EXPECT_LE(region.EdgeHalfPlane(e).normal.dot(p.direction), kProjectionTolerance)
          << "edge " << e << " trial " << trial;
    }
  }
}

TEST(StepInside, NeverLeavesTheRegionAndStopsOnTheBoundary) {
  const ConvexPolygon region = test::Hexagon(5.0, Vec2(2.0, 3.0));
  const double tol = kPositionTolerance * region.Diameter();
  test::Rng rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    Vec2 x = test::UniformIn(rng, region.BoundingBox());
    if (!region.Contains(x)) continue;
    const Vec2 u =
        test::Uniform(rng, 0.0, 20.0) * Vec2(test::Uniform(rng, -1, 1), test::Uniform(rng, -1, 1));
    const double dt = 0.5;
    const Vec2 next = StepInside(region, x, u, dt, {});
    ASSERT_TRUE(region.Contains(next, tol)) << "trial " << trial;
    const Vec2 free = x + dt * u;
    if (region.Contains(free, -tol)) {
      EXPECT_LE((next - free).norm(), tol);
      continue;
    }
    double min_slack = HUGE_VAL;
    for (std::size_t k = 0; k < region.size(); ++k) {
      min_slack = std::min(min_slack, region.EdgeHalfPlane(k).Slack(next));
    }
    EXPECT_NEAR(min_slack, 0.0, tol) << "trial " << trial;   // on the boundary
    EXPECT_NEAR(Cross(next - x, u.normalized()), 0.0, tol);  // along u
    EXPECT_GE((next - x).dot(u), 0.0);
    EXPECT_LE((next - x).norm(), (free - x).norm() + tol);
  }
}

TEST(StepInside, SlidingAlongAnEdgeStaysOnItsLineAndStopsAtTheVertex) {
  const ConvexPolygon region = test::Hexagon(5.0, Vec2(2.0, 3.0));
  const double tol = kPositionTolerance * region.Diameter();
  const std::size_t k = 1;  // a slanted edge
  const Vec2 a = region.vertex(k), b = region.vertex(k + 1);
  const HalfPlane edge = region.EdgeHalfPlane(k);
  const Vec2 tangent = (b - a).normalized();
  Vec2 x = a + 0.2 * (b - a);
  for (int step = 0; step < 40; ++step) {
    x = StepInside(region, x, 0.7 * tangent, 0.25, {static_cast<int>(k)});
    EXPECT_NEAR(edge.Slack(x), 0.0, kOnLineTolerance * x.norm());
    ASSERT_TRUE(region.Contains(x, tol));
  }
  // 40 steps of 0.175 m overshoot the 4 m left to vertex b, where the robot waits.
  EXPECT_LE((x - b).norm(), tol);
}

TEST(VelocityStoppingAtEdges, ArrivesAtTheEdgeInItsWayAtTheEndOfThePeriod) {
  const ConvexPolygon region = test::Square(4.0);
  const double dt_s = 0.05;
  // Sliding along the bottom edge towards the right one, 2 mm away, at
  // 0.5 m/s (25 mm per period): slowed to 40 mm/s, it ends on the corner.
  const Vec2 x(3.998, 0.0);
  const Vec2 u = VelocityStoppingAtEdges(region, x, {0.5, 0.0}, dt_s, {0}, 0.0);
  EXPECT_NEAR(u.x(), 0.002 / dt_s, 1e-12);
  EXPECT_NEAR(u.y(), 0.0, 1e-12);
  // Far from every edge in its way, the command is kept.
  const Vec2 free = VelocityStoppingAtEdges(region, {2.0, 0.0}, {0.5, 0.0}, dt_s, {0}, 0.0);
  EXPECT_NEAR((free - Vec2(0.5, 0.0)).norm(), 0.0, 1e-12);
  // A body of radius 0.5 m stops 0.5 m short of the edge.
  const Vec2 body = VelocityStoppingAtEdges(region, {3.49, 2.0}, {0.5, 0.0}, dt_s, {}, 0.5);
  EXPECT_NEAR(body.x(), 0.01 / dt_s, 1e-12);
}

TEST(StepDamping, ALimitCycleIsDampedAtEveryFlipAndCalmLetsItRecover) {
  // A robot whose direction turns back every 4 steps along x.
  StepDamping damping;
  Vec2 previous(1.0, 0.5);
  for (int step = 1; step <= 40; ++step) {
    const Vec2 current = (step / 4) % 2 == 0 ? Vec2(1.0, 0.5) : Vec2(-1.0, 0.5);
    damping = NextStepDamping(damping, previous, current);
    previous = current;
  }
  // Ten flips: W along x at the floor, across it untouched.
  EXPECT_NEAR(damping.metric(0, 0), 1.0 / 64.0, 1e-12);
  EXPECT_NEAR(damping.metric(1, 1), 1.0, 1e-12);
  // Calm: nothing for kCalmStepsBeforeRecovery steps, then growth.
  for (int step = 0; step < kCalmStepsBeforeRecovery; ++step)
    damping = NextStepDamping(damping, previous, previous);
  EXPECT_NEAR(damping.metric(0, 0), 1.0 / 64.0, 1e-12);
  damping = NextStepDamping(damping, previous, previous);
  EXPECT_NEAR(damping.metric(0, 0), 1.0 / 64.0 + 0.25 * (1.0 - 1.0 / 64.0), 1e-12);
}

TEST(CommandVelocity, IsGainTimesDirectionOverScaleClampedToMaxSpeed) {
  const Vec2 d(3.0, -4.0);
  EXPECT_LE((CommandVelocity(d, 10.0, 0.5, 1.0) - 0.05 * d).norm(), kProjectionTolerance);
  const Vec2 clamped = CommandVelocity(d, 1.0, 2.0, 0.5);
  EXPECT_NEAR(clamped.norm(), 0.5, kProjectionTolerance);
  EXPECT_NEAR(Cross(clamped, d), 0.0, kProjectionTolerance);
  EXPECT_GT(clamped.dot(d), 0.0);
  EXPECT_EQ(CommandVelocity(d, 0.0, 2.0, 0.5), Vec2::Zero());
}

TEST(GradientScale, IsTwiceTheWeightedMasses) {
  EXPECT_DOUBLE_EQ(GradientScale(1.5, 2.0, 3.0, 0.25), 2.0 * (1.5 * 2.0 + 3.0 * 0.25));
}

}  // namespace
}  // namespace umbra
