// The independent KKT check (tests/support/joint_kkt.h) that the sweeps
// judge their end points by: it must accept a body pressed into an edge it
// was left a hair short of, and refuse one that could still slide or close in.
#include "../support/joint_kkt.h"

#include <gtest/gtest.h>

#include "test_support.h"
#include "umbra/core/contact_safety.h"

namespace umbra {
namespace {

constexpr double kRadius_m = 0.2;
constexpr double kTolerance = 1e-4;

// A 10 m square with one interest peak 1 m beyond its top edge (σ² = 0.09):
// the centroid of any cell reaching the top lies about 9.9 m up, above where
// a body of 0.2 m can go (9.8 m), so the gradient presses it into the edge.
Scenario PeakBeyondTheTopEdge(const std::vector<Vec2>& starts) {
  Scenario s;
  s.region = test::Square(10.0);
  s.interest.components = {{{5.0, 11.0}, 0.09 * Eigen::Matrix2d::Identity(), 1.0}};
  s.avoid.components = {{{5.0, -20.0}, Eigen::Matrix2d::Identity(), 1.0}};
  for (std::size_t i = 0; i < starts.size(); ++i) {
    s.robots.push_back(
        {RobotId(static_cast<std::int32_t>(i + 1)), starts[i], std::nullopt, std::nullopt});
  }
  s.robot_radius_m = kRadius_m;
  s.controller.tolerance = kTolerance;
  return s;
}

test::JointKkt Check(const Scenario& s) {
  std::vector<Vec2> x;
  for (const RobotSpec& r : s.robots) x.push_back(r.start);
  const double tolerance_m = kTolerance * s.region.Diameter();
  return test::CheckJointKkt(s, x, TouchingGap_m(s), tolerance_m);
}

TEST(JointKktCheck, AcceptsABodyPressedIntoAnEdgeItStopped1e7MetresShortOf) {
  // Centred, so the push is along the edge's normal; 1e-7 m is the slack a
  // cluster's shortened steps left in the seed-14 jam (docs/paper.md).
  const test::JointKkt kkt = Check(PeakBeyondTheTopEdge({{5.0, 10.0 - kRadius_m - 1e-7}}));
  EXPECT_TRUE(kkt.kkt) << "worst residual " << kkt.worst_residual_m << " m";
  EXPECT_EQ(kkt.constraints, 1);
}

TEST(JointKktCheck, RefusesABodyOnTheEdgeThatCanStillSlideAlongIt) {
  // Off centre, the push has a component along the edge: about 2 m of it.
  const test::JointKkt kkt = Check(PeakBeyondTheTopEdge({{3.0, 10.0 - kRadius_m}}));
  EXPECT_FALSE(kkt.kkt);
  EXPECT_GT(kkt.worst_residual_m, 1.0);
}

TEST(JointKktCheck, RefusesABodyACentimetreShortOfTheEdgeItIsPushedTo) {
  const test::JointKkt kkt = Check(PeakBeyondTheTopEdge({{5.0, 10.0 - kRadius_m - 0.01}}));
  EXPECT_FALSE(kkt.kkt);
  EXPECT_EQ(kkt.constraints, 0);
}

TEST(JointKktCheck, AcceptsTwoBodiesPressedTogetherSymmetricallyAndRefusesThemApart) {
  // Two 1 m bodies either side of a central peak: each cell's centroid lies
  // nearer the middle than its robot, so they press into each other with
  // equal and opposite pushes, one multiplier shared.
  Scenario s = PeakBeyondTheTopEdge({{4.0, 5.0}, {6.0, 5.0}});
  s.interest.components = {{{5.0, 5.0}, Eigen::Matrix2d::Identity(), 1.0}};
  s.robot_radius_m = 1.0;
  const test::JointKkt touching = Check(s);
  EXPECT_TRUE(touching.kkt) << "worst residual " << touching.worst_residual_m << " m";
  EXPECT_EQ(touching.constraints, 1);
  s.robots[0].start.x() = 3.9;
  s.robots[1].start.x() = 6.1;
  EXPECT_FALSE(Check(s).kkt);
}

}  // namespace
}  // namespace umbra
