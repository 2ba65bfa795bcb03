#include "umbra/core/objective.h"

#include <gtest/gtest.h>

#include <string>

#include "reference_quadrature.h"
#include "test_support.h"
#include "umbra/core/voronoi.h"

namespace umbra {
namespace {

// Central-difference step, as a fraction of the region's diameter.
constexpr double kStepFraction = 1e-5;
// Agreement of the Eq. 7 gradient with central differences of H, relative to
// the largest gradient of the configuration.
constexpr double kGradientTolerance = 1e-6;
// Round-off of sums of n cell integrals, relative to their magnitude.
constexpr double kRoundoff = 1e-12;
// The reference quadrature against the library's H, relative to |H|.
constexpr double kQuadratureTolerance = 1e-11;

struct ObjectiveCase {
  std::string name;
  bool hexagon = false;
  int robots = 5;
  double floor = 0.0;
  std::uint64_t seed = 1;
};

void PrintTo(const ObjectiveCase& c, std::ostream* out) { *out << c.name; }

// A random problem and robots at least 0.3 m apart and 1e-2·diameter inside.
struct Configuration {
  CoverageProblem problem;
  GaussianMixture interest;
  GaussianMixture avoid;
  std::vector<Vec2> positions;
};

Configuration MakeConfiguration(const ObjectiveCase& c) {
  test::Rng rng(c.seed);
  Configuration out;
  const ConvexPolygon region = c.hexagon ? test::Hexagon(6.0, Vec2(1.0, 2.0)) : test::Square(10.0);
  const Box box = region.BoundingBox();
  const int interest_count = std::uniform_int_distribution<int>(2, 3)(rng);
  const int avoid_count = std::uniform_int_distribution<int>(2, 3)(rng);
  out.interest = test::RandomMixture(rng, interest_count, box, 0.3, 2.0, c.floor);
  out.avoid = test::RandomMixture(rng, avoid_count, box, 0.3, 2.0, 0.5 * c.floor);
  out.problem = {region, PreparedMixture::From(out.interest), PreparedMixture::From(out.avoid),
                 test::Uniform(rng, 0.5, 2.0), test::Uniform(rng, 0.5, 2.0)};
  const double margin = 1e-2 * region.Diameter();
  while (static_cast<int>(out.positions.size()) < c.robots) {
    const Vec2 q = test::UniformIn(rng, box);
    bool ok = region.Contains(q, -margin);
    for (const Vec2& x : out.positions) ok = ok && (q - x).norm() > 0.3;
    if (ok) out.positions.push_back(q);
  }
  return out;
}

class Objective : public ::testing::TestWithParam<ObjectiveCase> {};

// Each robot's gradient against central differences of the objective the
// controller ascends (J, which is H when k3 = 0).
void ExpectGradientsMatchCentralDifferences(const Configuration& c) {
  const Evaluation eval = Evaluate(c.problem, c.positions);
  double largest = 0.0;
  for (const AgentTerms& a : eval.agents) largest = std::max(largest, a.gradient.norm());
  ASSERT_GT(largest, 0.0);
  const double h = kStepFraction * c.problem.region.Diameter();
  for (std::size_t i = 0; i < c.positions.size(); ++i) {
    Vec2 difference;
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<Vec2> plus = c.positions, minus = c.positions;
      plus[i][axis] += h;
      minus[i][axis] -= h;
      difference[axis] = (Evaluate(c.problem, plus).J - Evaluate(c.problem, minus).J) / (2.0 * h);
    }
    EXPECT_LE((difference - eval.agents[i].gradient).norm(), kGradientTolerance * largest)
        << "robot " << i << " gradient " << eval.agents[i].gradient.transpose()
        << " central difference " << difference.transpose();
  }
}

TEST_P(Objective, GradientMatchesCentralDifferencesOfH) {
  const Configuration c = MakeConfiguration(GetParam());
  ASSERT_EQ(c.problem.k3, 0.0);
  ExpectGradientsMatchCentralDifferences(c);
}

// Beyond the paper: J = H - k3·Σ φ2(x_i) (path_exposure_weight).
TEST_P(Objective, GradientWithPathExposureMatchesCentralDifferencesOfJ) {
  Configuration c = MakeConfiguration(GetParam());
  c.problem.k3 = 1.5;
  ExpectGradientsMatchCentralDifferences(c);
}

TEST_P(Objective, PointExposureIsPhi2AtTheRobotWithItsGradient) {
  Configuration c = MakeConfiguration(GetParam());
  c.problem.k3 = 0.5;
  const Evaluation eval = Evaluate(c.problem, c.positions);
  const double h = kStepFraction * c.problem.region.Diameter();
  double sum = 0.0;
  for (std::size_t i = 0; i < c.positions.size(); ++i) {
    const Vec2& x = c.positions[i];
    const AgentTerms& a = eval.agents[i];
    // GaussianMixture::Evaluate inverts each covariance: an independent path.
    const double phi2 = c.avoid.Evaluate(x);
    EXPECT_NEAR(a.point_exposure, phi2, kRoundoff * phi2) << "robot " << i;
    const Vec2 dx(h, 0.0), dy(0.0, h);
    const Vec2 difference((c.avoid.Evaluate(x + dx) - c.avoid.Evaluate(x - dx)) / (2.0 * h),
                          (c.avoid.Evaluate(x + dy) - c.avoid.Evaluate(x - dy)) / (2.0 * h));
    EXPECT_LE((a.point_exposure_gradient - difference).norm(),
              kGradientTolerance * (difference.norm() + phi2))
        << "robot " << i << " gradient " << a.point_exposure_gradient.transpose()
        << " central difference " << difference.transpose();
    sum += phi2;
  }
  EXPECT_NEAR(eval.point_exposure, sum, kRoundoff * sum);
  EXPECT_NEAR(eval.J, eval.H - 0.5 * sum, kRoundoff * (std::abs(eval.H) + sum));
}

TEST_P(Objective, HIsK1CoverageMinusK2ExposureWithBothNonPositive) {
  const Configuration c = MakeConfiguration(GetParam());
  const Evaluation eval = Evaluate(c.problem, c.positions);
  double coverage = 0.0, exposure = 0.0;
  for (const AgentTerms& a : eval.agents) {
    EXPECT_LE(a.coverage(), 0.0);
    EXPECT_LE(a.exposure(), 0.0);
    coverage += a.coverage();
    exposure += a.exposure();
  }
  EXPECT_LT(eval.coverage, 0.0);
  EXPECT_LT(eval.exposure, 0.0);
  EXPECT_NEAR(eval.coverage, coverage, kRoundoff * std::abs(coverage));
  EXPECT_NEAR(eval.exposure, exposure, kRoundoff * std::abs(exposure));
  EXPECT_NEAR(eval.H, c.problem.k1 * coverage - c.problem.k2 * exposure,
              kRoundoff * (c.problem.k1 * std::abs(coverage) + c.problem.k2 * std::abs(exposure)));
}

TEST_P(Objective, ResidualAndZetaFollowEquationsEightAndNine) {
  const Configuration c = MakeConfiguration(GetParam());
  const Evaluation eval = Evaluate(c.problem, c.positions);
  const double k1 = c.problem.k1, k2 = c.problem.k2;
  for (std::size_t i = 0; i < eval.agents.size(); ++i) {
    const AgentTerms& a = eval.agents[i];
    const Vec2& x = c.positions[i];
    ASSERT_TRUE(a.zeta.has_value() && a.residual.has_value()) << "robot " << i;
    const double a1 = a.interest.mass, a2 = a.avoid.mass;
    EXPECT_NEAR(*a.zeta, k2 * a2 / (k1 * a1), kRoundoff * *a.zeta);
    const double unit = a.gradient.norm() / (2.0 * k1 * a1) + c.problem.region.Diameter();
    EXPECT_LE((*a.residual - a.gradient / (2.0 * k1 * a1)).norm(), kRoundoff * unit);
    // Eq. 8's form: CM1 - x - ζ(CM2 - x).
    const Vec2 eq8 = (*a.interest.Centroid() - x) - *a.zeta * (*a.avoid.Centroid() - x);
    EXPECT_LE((*a.residual - eq8).norm(), kRoundoff * (1.0 + *a.zeta) * unit) << "robot " << i;
  }
}

TEST_P(Objective, CellsPartitionTheRegionAndItsMass) {
  const Configuration c = MakeConfiguration(GetParam());
  const Evaluation eval = Evaluate(c.problem, c.positions);
  double area = 0.0, mass1 = 0.0, mass2 = 0.0;
  for (const AgentTerms& a : eval.agents) {
    area += a.cell.Area();
    mass1 += a.interest.mass;
    mass2 += a.avoid.mass;
  }
  const ConvexPolygon& region = c.problem.region;
  EXPECT_NEAR(area, region.Area(), kRoundoff * region.Area());
  const Vec2 origin = Vec2::Zero();
  EXPECT_NEAR(mass1, IntegrateMixture(region, c.problem.interest, origin).mass, kRoundoff * mass1);
  EXPECT_NEAR(mass2, IntegrateMixture(region, c.problem.avoid, origin).mass, kRoundoff * mass2);
}

INSTANTIATE_TEST_SUITE_P(
    Configurations, Objective,
    ::testing::Values(ObjectiveCase{"FiveInSquare", false, 5, 0.0, 1},
                      ObjectiveCase{"EightInSquareWithFloor", false, 8, 0.02, 2},
                      ObjectiveCase{"TwelveInSquare", false, 12, 0.0, 3},
                      ObjectiveCase{"FiveInHexagonWithFloor", true, 5, 0.05, 4},
                      ObjectiveCase{"NineInHexagon", true, 9, 0.0, 5},
                      ObjectiveCase{"TwelveInHexagonWithFloor", true, 12, 0.01, 6}),
    [](const ::testing::TestParamInfo<ObjectiveCase>& info) { return info.param.name; });

// Σ_i ∫_{V_i} |q - x_i|² φ over brute-force cells, by the reference quadrature.
double ReferenceSecondMomentSum(const ConvexPolygon& region, const GaussianMixture& mixture,
                                const std::vector<Vec2>& positions) {
  double sum = 0.0;
  for (const Vec2& x : positions) {
    const ConvexPolygon cell = ComputeVoronoiCell(region, x, positions);
    for (const GaussianComponent& g : mixture.components) {
      sum += reference::IntegrateByQuadrature(cell.vertices(), g.mean, g.covariance, g.weight, x)
                 .second_moment;
    }
  }
  return sum;
}

TEST(ObjectiveValue, MatchesReferenceQuadratureOfEquationThree) {
  for (const ObjectiveCase& oc :
       {ObjectiveCase{"Square", false, 7, 0.0, 11}, ObjectiveCase{"Hexagon", true, 6, 0.0, 12}}) {
    const Configuration c = MakeConfiguration(oc);
    const Evaluation eval = Evaluate(c.problem, c.positions);
    const double coverage = -ReferenceSecondMomentSum(c.problem.region, c.interest, c.positions);
    const double exposure = -ReferenceSecondMomentSum(c.problem.region, c.avoid, c.positions);
    EXPECT_NEAR(eval.coverage, coverage, kQuadratureTolerance * std::abs(coverage)) << oc.name;
    EXPECT_NEAR(eval.exposure, exposure, kQuadratureTolerance * std::abs(exposure)) << oc.name;
    const double h = c.problem.k1 * coverage - c.problem.k2 * exposure;
    EXPECT_NEAR(eval.H, h, kQuadratureTolerance * (std::abs(coverage) + std::abs(exposure)))
        << oc.name;
  }
}

TEST(ObjectiveValue, CellWithoutInterestMassHasNoZetaOrResidual) {
  // φ1's only component sits far beyond the cut-off of the robot's cell.
  GaussianMixture interest{0.0, {{Vec2(500.0, 500.0), Eigen::Matrix2d::Identity(), 1.0}}};
  GaussianMixture avoid{0.0, {{Vec2(5.0, 5.0), Eigen::Matrix2d::Identity(), 1.0}}};
  const CoverageProblem problem{test::Square(10.0), PreparedMixture::From(interest),
                                PreparedMixture::From(avoid), 1.0, 2.0};
  const std::vector<Vec2> positions = {Vec2(3.0, 4.0)};
  const AgentTerms a = Evaluate(problem, positions).agents.front();
  EXPECT_EQ(a.interest.mass, 0.0);
  EXPECT_GT(a.avoid.mass, 0.0);
  EXPECT_FALSE(a.zeta.has_value());
  EXPECT_FALSE(a.residual.has_value());
  // Only the avoid term pushes: -2k2(∫qφ2 - x A2).
  const Vec2 push = a.avoid.first_moment - a.avoid.mass * positions[0];
  EXPECT_LE((a.gradient + 2.0 * problem.k2 * push).norm(), kRoundoff * push.norm());
}

}  // namespace
}  // namespace umbra
