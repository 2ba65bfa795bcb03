// The joint projection of robots with bodies (joint_projection.h) against an
// independent brute force, and the contact cases the issue names.
#include "umbra/core/joint_projection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <limits>
#include <optional>

#include "test_support.h"

namespace umbra {
namespace {

using ::testing::SizeIs;

// Displacements agree with the brute force to this, m.
constexpr double kStepTolerance_m = 1e-9;
// Multipliers agree to this, gradient units.
constexpr double kMultiplierTolerance = 1e-7;

ClusterOptions Options() { return {0.05, 1.0, 1e-9}; }

// A linearised constraint written out independently: coefficients on the
// stacked displacements and its bound.
struct Linear {
  Eigen::VectorXd row;
  double bound;
};

std::vector<Linear> Constraints(const ConvexPolygon& region, const std::vector<ClusterMember>& m,
                                double period_s) {
  const int n = static_cast<int>(m.size());
  std::vector<Linear> out;
  for (int i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < region.size(); ++k) {
      const Vec2 a = region.vertex(k), b = region.vertex((k + 1) % region.size());
      const Vec2 outward = Vec2((b - a).y(), -(b - a).x()).normalized();
      Linear c{Eigen::VectorXd::Zero(2 * n),
               std::max(0.0, outward.dot(a) - m[i].radius_m - outward.dot(m[i].position))};
      c.row.segment<2>(2 * i) = outward;
      out.push_back(c);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Vec2 apart = m[j].position - m[i].position;
      const double gap = apart.norm() - m[i].radius_m - m[j].radius_m;
      if (gap > (m[i].max_speed_mps + m[j].max_speed_mps) * period_s) continue;
      Linear c{Eigen::VectorXd::Zero(2 * n), gap};
      c.row.segment<2>(2 * i) = apart.normalized();
      c.row.segment<2>(2 * j) = -apart.normalized();
      out.push_back(c);
    }
  }
  return out;
}

// min Σ (s_i/2τ)|Δ_i|² - g·Δ s.t. the constraints, by trying every active set.
Eigen::VectorXd BruteForceStep(const std::vector<ClusterMember>& m,
                               const std::vector<Linear>& constraints, double tau) {
  const int n = static_cast<int>(m.size());
  Eigen::VectorXd stiffness(2 * n), g(2 * n);
  for (int i = 0; i < n; ++i) {
    stiffness.segment<2>(2 * i).setConstant(m[i].gradient_scale / tau);
    g.segment<2>(2 * i) = m[i].gradient;
  }
  const auto objective = [&](const Eigen::VectorXd& d) {
    return 0.5 * d.dot(stiffness.cwiseProduct(d)) - g.dot(d);
  };
  std::optional<Eigen::VectorXd> best;
  const int k = static_cast<int>(constraints.size());
  for (long mask = 0; mask < (1L << k); ++mask) {
    std::vector<int> active;
    for (int r = 0; r < k; ++r) {
      if (mask & (1L << r)) active.push_back(r);
    }
    const int a = static_cast<int>(active.size());
    if (a > 2 * n) continue;
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(2 * n + a, 2 * n + a);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n + a);
    kkt.topLeftCorner(2 * n, 2 * n) = stiffness.asDiagonal();
    rhs.head(2 * n) = g;
    for (int r = 0; r < a; ++r) {
      kkt.block(0, 2 * n + r, 2 * n, 1) = constraints[active[r]].row;
      kkt.block(2 * n + r, 0, 1, 2 * n) = constraints[active[r]].row.transpose();
      rhs(2 * n + r) = constraints[active[r]].bound;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
    if (lu.rank() < 2 * n + a) continue;
    const Eigen::VectorXd solution = lu.solve(rhs);
    const Eigen::VectorXd d = solution.head(2 * n);
    bool feasible = a == 0 || solution.tail(a).minCoeff() >= -1e-12;
    for (const Linear& c : constraints) feasible = feasible && c.row.dot(d) <= c.bound + 1e-12;
    if (feasible && (!best || objective(d) < objective(*best) - 1e-15)) best = d;
  }
  return *best;
}

void ExpectMatchesBruteForce(const ConvexPolygon& region,
                             const std::vector<ClusterMember>& members) {
  const ClusterStep step = SolveClusterStep(region, members, Options());
  ASSERT_TRUE(step.solved);
  const Eigen::VectorXd expected =
      BruteForceStep(members, Constraints(region, members, Options().period_s), step.step_size_s);
  for (std::size_t i = 0; i < members.size(); ++i) {
    EXPECT_NEAR(step.members[i].displacement_m.x(), expected(2 * i), kStepTolerance_m)
        << "member " << i;
    EXPECT_NEAR(step.members[i].displacement_m.y(), expected(2 * i + 1), kStepTolerance_m)
        << "member " << i;
  }
}

ClusterMember Robot(const Vec2& at, const Vec2& gradient, double radius_m = 0.5,
                    double scale = 2.0) {
  return {at, radius_m, gradient, scale, 1.0};
}

TEST(JointProjection, MatchesBruteForceOnRandomClustersOfTwoToFourRobots) {
  test::Rng rng(20261215);
  // A triangle keeps the brute force at 2^15 active sets for four robots.
  const ConvexPolygon region = ConvexPolygon::FromVertices({{0, 0}, {4, 0}, {0, 4}});
  int checked = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int n = 2 + trial % 3;
    // A touching chain, bent at random, some of it against the walls.
    std::vector<ClusterMember> members;
    Vec2 at(test::Uniform(rng, 0.2, 1.0), test::Uniform(rng, 0.2, 1.0));
    for (int i = 0; i < n; ++i) {
      const double radius = test::Uniform(rng, 0.2, 0.4);
      if (i > 0) {
        const double angle = test::Uniform(rng, -1.0, 1.0);
        at += (members.back().radius_m + radius + test::Uniform(rng, 0.0, 0.02)) *
              Vec2(std::cos(angle), std::sin(angle));
      }
      const Vec2 push(test::Uniform(rng, -0.3, 0.3), test::Uniform(rng, -0.3, 0.3));
      members.push_back(Robot(at, push, radius, test::Uniform(rng, 1.0, 3.0)));
    }
    bool apart = true;
    for (const ClusterMember& m : members) {
      for (std::size_t k = 0; k < region.size(); ++k)
        apart = apart && region.EdgeHalfPlane(k).Slack(m.position) >= m.radius_m;
    }
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        apart = apart && BodyGap(members[i].position, members[i].radius_m, members[j].position,
                                 members[j].radius_m) >= 0.0;
      }
    }
    if (!apart) continue;  // a body outside the region, or two bent onto each other
    ++checked;
    ExpectMatchesBruteForce(region, members);
  }
  EXPECT_GE(checked, 20);
}

// A member whose cell holds almost no density (s = 1e-9 against the
// cluster's 2) is judged in the cluster's units, 1e-5 of its largest s, as
// the independent check (joint_kkt.h) judges it: a push of 1e-7 left on it is
// 5 mm still to go, one of 1e-13 is nothing. Its own s would make the first
// 50 m and the second 0.1 mm; exempting it would make both nothing.
TEST(JointProjection, AMemberWithoutDensityIsJudgedInTheClustersUnits) {
  const ConvexPolygon region = test::Square(10.0);
  const auto cluster = [](double push) {
    return std::vector<ClusterMember>{Robot({4.5, 5.0}, {0.8, 0.0}), Robot({5.5, 5.0}, {-0.8, 0.0}),
                                      Robot({4.5, 6.001}, {0.0, push}, 0.5, 1e-9)};
  };
  const ClusterStep pushed = SolveClusterStep(region, cluster(1e-7), Options());
  ASSERT_TRUE(pushed.solved);
  EXPECT_NEAR(pushed.members[2].normalized_direction_m, 1e-7 / (1e-5 * 2.0), 1e-9);
  const ClusterStep resting = SolveClusterStep(region, cluster(1e-13), Options());
  EXPECT_LT(resting.members[2].normalized_direction_m, 1e-7);
  for (const ClusterStep& step : {pushed, resting})
    EXPECT_LT(step.members[0].normalized_direction_m, 1e-12);
}

TEST(JointProjection, SymmetricPressedPairStopsWithOneSharedMultiplier) {
  const ConvexPolygon region = test::Square(10.0);
  // Each pushes into the other equally: g_1 = μn, g_2 = -μn with μ = 0.8.
  const std::vector<ClusterMember> pair = {Robot({4.5, 5.0}, {0.8, 0.0}),
                                           Robot({5.5, 5.0}, {-0.8, 0.0})};
  const ClusterStep step = SolveClusterStep(region, pair, Options());
  for (const MemberStep& s : step.members) {
    EXPECT_LT(s.displacement_m.norm(), 1e-12);
    EXPECT_LT(s.normalized_direction_m, 1e-12);
    ASSERT_THAT(s.constraints, SizeIs(1));
    EXPECT_EQ(s.constraints[0].ref.kind, ConstraintRef::Kind::kRobot);
    EXPECT_NEAR(s.constraints[0].multiplier, -0.8, kMultiplierTolerance);
  }
  EXPECT_EQ(step.members[0].constraints[0].ref.index, 1);
  EXPECT_EQ(step.members[1].constraints[0].ref.index, 0);
}

TEST(JointProjection, AsymmetricPressedPairSlidesTogether) {
  const ConvexPolygon region = test::Square(10.0);
  // Robot 0 pushes right three times harder than robot 1 pushes left: the
  // pair moves right together, robot 1 against its own gradient (a wall
  // model would stop both: not a KKT point).
  const std::vector<ClusterMember> pair = {Robot({4.5, 5.0}, {0.3, 0.0}),
                                           Robot({5.5, 5.0}, {-0.1, 0.0})};
  const ClusterStep step = SolveClusterStep(region, pair, Options());
  const Vec2 first = step.members[0].displacement_m, second = step.members[1].displacement_m;
  EXPECT_GT(first.x(), 1e-4);
  EXPECT_NEAR(first.x(), second.x(), 1e-12);
  EXPECT_NEAR(first.y(), 0.0, 1e-12);
  EXPECT_NEAR(step.members[0].constraints.at(0).multiplier, -0.2, kMultiplierTolerance);
  // Equal stiffness: Δ = τ(g - νn)/s for both, ν = (0.3 + 0.1)/2.
  EXPECT_NEAR(first.x(), step.step_size_s * 0.1 / 2.0, 1e-12);
}

TEST(JointProjection, ClosingPairSharesThePushAndClosesAtTheBoundedRate) {
  const ConvexPolygon region = test::Square(10.0);
  // Robot 0 pulls towards robot 1, 5 mm ahead, whose own pull is slight. Its
  // free step (2 mm) does not reach robot 1: unbounded, the pair closes
  // 1.75 mm and robot 1 moves 0.25 mm on its own. At 0.8/s robot 0 may
  // close 4% of the gap per step: the pair's constraint binds and the push
  // is shared, ν = 0.031 (equal stiffness s/τ = 40), robot 1 moving 1.025 mm.
  const std::vector<ClusterMember> pair = {Robot({4.5, 5.0}, {0.08, 0.0}),
                                           Robot({5.505, 5.0}, {0.01, 0.0})};
  ClusterOptions bounded = Options();
  bounded.closing_rate_per_s = 0.8;
  const ClusterStep free_step = SolveClusterStep(region, pair, Options());
  const ClusterStep step = SolveClusterStep(region, pair, bounded);
  const double closing_free =
      free_step.members[0].displacement_m.x() - free_step.members[1].displacement_m.x();
  const double closing = step.members[0].displacement_m.x() - step.members[1].displacement_m.x();
  EXPECT_NEAR(closing_free, 0.00175, 1e-12);
  EXPECT_NEAR(free_step.members[1].displacement_m.x(), 0.00025, 1e-12);
  EXPECT_NEAR(closing, 0.8 * 0.05 * 0.005, 1e-12);
  EXPECT_NEAR(step.members[1].displacement_m.x(), 0.001025, 1e-12);
  ASSERT_THAT(step.members[1].constraints, SizeIs(1));
  EXPECT_NEAR(step.members[1].constraints[0].multiplier, -0.031, kMultiplierTolerance);
  // Touching, the bound is the contact itself: the pair slides as before.
  const std::vector<ClusterMember> touching = {Robot({4.5, 5.0}, {0.3, 0.0}),
                                               Robot({5.5, 5.0}, {-0.1, 0.0})};
  const ClusterStep a = SolveClusterStep(region, touching, Options());
  const ClusterStep b = SolveClusterStep(region, touching, bounded);
  EXPECT_NEAR((a.members[0].displacement_m - b.members[0].displacement_m).norm(), 0.0, 1e-12);
}

TEST(JointProjection, APairStillClosingUnderItsBoundHasNotConverged) {
  const ConvexPolygon region = test::Square(10.0);
  // Pulled into each other 5 mm apart, at 0.01/s they may close 0.05% of the
  // gap a step: the bound holds them almost still, but it is no contact of
  // the joint problem, so the direction judged is the whole pull, 0.8/s_i.
  const std::vector<ClusterMember> apart = {Robot({4.5, 5.0}, {0.8, 0.0}),
                                            Robot({5.505, 5.0}, {-0.8, 0.0})};
  ClusterOptions bounded = Options();
  bounded.closing_rate_per_s = 0.01;
  const ClusterStep closing = SolveClusterStep(region, apart, bounded);
  ASSERT_TRUE(closing.solved);
  EXPECT_NEAR(closing.members[0].displacement_m.x() - closing.members[1].displacement_m.x(),
              0.01 * 0.05 * 0.005, 1e-12);
  for (const MemberStep& s : closing.members) {
    EXPECT_NEAR(s.normalized_direction_m, 0.8 / 2.0, 1e-9);
    ASSERT_THAT(s.constraints, SizeIs(1));  // it binds
    EXPECT_LT(s.constraints[0].multiplier, -0.79);
  }
  // In contact the same pull is held by the contact: converged.
  const std::vector<ClusterMember> touching = {Robot({4.5, 5.0}, {0.8, 0.0}),
                                               Robot({5.5, 5.0}, {-0.8, 0.0})};
  for (const MemberStep& s : SolveClusterStep(region, touching, bounded).members)
    EXPECT_LT(s.normalized_direction_m, 1e-12);
}

TEST(JointProjection, TouchingPairSlidesPastEachOtherTangentially) {
  const ConvexPolygon region = test::Square(10.0);
  // Pressed together and pulled in opposite directions along the contact.
  const std::vector<ClusterMember> pair = {Robot({4.5, 5.0}, {0.2, 0.3}),
                                           Robot({5.5, 5.0}, {-0.2, -0.3})};
  const ClusterStep step = SolveClusterStep(region, pair, Options());
  EXPECT_GT(step.members[0].displacement_m.y(), 1e-4);
  EXPECT_LT(step.members[1].displacement_m.y(), -1e-4);
  EXPECT_NEAR(step.members[0].displacement_m.x(), step.members[1].displacement_m.x(), 1e-12);
  ExpectMatchesBruteForce(region, pair);
}

TEST(JointProjection, RobotInACornerTouchingANeighbourHoldsThreeConstraints) {
  const ConvexPolygon region = test::Square(10.0);
  // Robot 0 sits in the corner (0.5, 0.5) pushed into it; robot 1 touches it
  // along the diagonal and pushes it into the corner too.
  const Vec2 diagonal = Vec2(1.0, 1.0).normalized();
  const std::vector<ClusterMember> pair = {Robot({0.5, 0.5}, {-0.2, -0.1}),
                                           Robot(Vec2(0.5, 0.5) + 1.0 * diagonal, -0.3 * diagonal)};
  const ClusterStep step = SolveClusterStep(region, pair, Options());
  EXPECT_LT(step.members[0].displacement_m.norm(), 1e-12);
  EXPECT_LT(step.members[1].displacement_m.norm(), 1e-12);
  EXPECT_THAT(step.members[0].constraints, SizeIs(3));  // two edges and the neighbour
  for (const ActiveConstraint& a : step.members[0].constraints) EXPECT_LT(a.multiplier, 0.0);
  ExpectMatchesBruteForce(region, pair);
}

TEST(JointProjection, NoStepLetsBodiesOverlapOrLeaveTheRegion) {
  test::Rng rng(7);
  const ConvexPolygon region = test::Hexagon(3.0, {3.0, 3.0});
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<ClusterMember> members;
    while (members.size() < 4) {
      const Vec2 at(test::Uniform(rng, 0.5, 5.5), test::Uniform(rng, 0.5, 5.5));
      const double radius = test::Uniform(rng, 0.1, 0.4);
      bool fits = true;
      for (std::size_t k = 0; k < region.size(); ++k)
        fits = fits && region.EdgeHalfPlane(k).Slack(at) >= radius;
      for (const ClusterMember& m : members)
        fits = fits && BodyGap(at, radius, m.position, m.radius_m) >= 0.0;
      if (fits)
        members.push_back(
            Robot(at, {test::Uniform(rng, -50, 50), test::Uniform(rng, -50, 50)}, radius));
    }
    const ClusterStep step = SolveClusterStep(region, members, Options());
    for (std::size_t i = 0; i < members.size(); ++i) {
      const Vec2 next = members[i].position + step.members[i].displacement_m;
      EXPECT_LE(step.members[i].displacement_m.norm(),
                members[i].max_speed_mps * Options().period_s + 1e-12);
      for (std::size_t k = 0; k < region.size(); ++k) {
        EXPECT_GE(region.EdgeHalfPlane(k).Slack(next), members[i].radius_m - 1e-12)
            << "trial " << trial;
      }
      for (std::size_t j = 0; j < i; ++j) {
        const Vec2 other = members[j].position + step.members[j].displacement_m;
        EXPECT_GE(BodyGap(next, members[i].radius_m, other, members[j].radius_m), -1e-12)
            << "trial " << trial;
      }
    }
  }
}

TEST(JointProjection, StepRaisesTheLinearisedObjective) {
  test::Rng rng(11);
  const ConvexPolygon region = test::Square(6.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<ClusterMember> members = {
        Robot({2.0, 3.0}, {test::Uniform(rng, -1, 1), test::Uniform(rng, -1, 1)}),
        Robot({3.0 + test::Uniform(rng, 0.0, 0.05), 3.0},
              {test::Uniform(rng, -1, 1), test::Uniform(rng, -1, 1)})};
    const ClusterStep step = SolveClusterStep(region, members, Options());
    double ascent = 0.0;
    for (std::size_t i = 0; i < members.size(); ++i)
      ascent += members[i].gradient.dot(step.members[i].displacement_m);
    EXPECT_GE(ascent, 0.0);
  }
}

TEST(ContactClusters, JoinRobotsWithinReachTransitivelyAndLeavePointRobotsAlone) {
  const std::vector<Vec2> at = {{0, 0}, {1.05, 0}, {2.1, 0}, {5, 5}, {5, 5.6}, {8, 8}, {8.001, 8}};
  const std::vector<double> radii = {0.5, 0.5, 0.5, 0.2, 0.2, 0.0, 0.0};
  const std::vector<double> reach(at.size(), 0.05);
  const auto clusters = FindContactClusters(at, radii, reach);
  ASSERT_THAT(clusters, SizeIs(5));
  EXPECT_EQ(clusters[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(clusters[1], (std::vector<int>{3}));  // 0.2 m apart: beyond 2 × 0.05
  EXPECT_EQ(clusters[2], (std::vector<int>{4}));
  EXPECT_EQ(clusters[3], (std::vector<int>{5}));  // point robots never touch
  EXPECT_EQ(clusters[4], (std::vector<int>{6}));
}

}  // namespace
}  // namespace umbra
