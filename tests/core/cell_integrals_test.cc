#include "umbra/core/cell_integrals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

#include <boost/math/special_functions/owens_t.hpp>

#include "reference_quadrature.h"
#include "test_support.h"

namespace umbra {
namespace {

using reference::Moments;
using reference::RotatedRectangleCase;

// The library's accuracy contract: errors relative to w (mass), w·scale (first
// moment) and w·scale² (second moment), scale = the cell's size or distance.
constexpr double kLibraryTolerance = 1e-12;
// The reference quadrature's own accuracy against exact erf products.
constexpr double kReferenceTolerance = 1e-14;
// Round-off of a few additions of terms of size w·scale^k.
constexpr double kRoundoff = 1e-14;
// Random polygons per family.
constexpr int kInstances = 40;

WhitenedGaussian Prepare(const Vec2& mean, const Eigen::Matrix2d& covariance, double weight) {
  GaussianMixture mixture;
  mixture.components.push_back({mean, covariance, weight});
  mixture.Validate();
  return PreparedMixture::From(mixture).components.front();
}

// max(diameter, |vertex|, |vertex - p|, |mean|): the length that moments scale with.
double MomentScale(const std::vector<Vec2>& v, const Vec2& mean, const Vec2& p) {
  double scale = mean.norm();
  for (const Vec2& a : v) {
    scale = std::max({scale, a.norm(), (a - p).norm()});
    for (const Vec2& b : v) scale = std::max(scale, (a - b).norm());
  }
  return scale;
}

// Errors of `got` against `want` in units of w, w·scale and w·scale².
struct NormalisedErrors {
  double mass = 0.0;
  double first = 0.0;
  double second = 0.0;
  /// The largest of the three; NaN if any is NaN, so that a NaN fails every bound.
  double Max() const {
    if (std::isnan(mass) || std::isnan(first) || std::isnan(second)) return std::nan("");
    return std::max({mass, first, second});
  }
};

NormalisedErrors Compare(const Moments& got, const Moments& want, double weight, double scale) {
  return {std::abs(got.mass - want.mass) / weight,
          (got.first_moment - want.first_moment).cwiseAbs().maxCoeff() / (weight * scale),
          std::abs(got.second_moment - want.second_moment) / (weight * scale * scale)};
}

// std::max that keeps a NaN instead of dropping it.
double MaxOrNan(double a, double b) {
  return (std::isnan(a) || std::isnan(b)) ? std::nan("") : std::max(a, b);
}

std::string Scientific(double value) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << value;
  return out.str();
}

Moments FromLibrary(const CellIntegrals& c) { return {c.mass, c.first_moment, c.second_moment}; }

// Hand-picked rectangles: inside, tiny and huge σ, mean on an edge or vertex
// (exactly, in the unrotated frame), far away, anisotropic, and a square that
// holds essentially the whole Gaussian.
std::vector<RotatedRectangleCase> RectangleCases() {
  std::vector<RotatedRectangleCase> cases;
  auto add = [&](double angle, Vec2 lo, Vec2 hi, Vec2 mean, double sx, double sy, Vec2 p) {
    cases.push_back({Vec2(2.0, -1.0), angle, lo, hi, mean, sx, sy, 1.7, p});
  };
  add(0.3, {-1, -0.5}, {1.5, 2}, {0.2, 0.1}, 0.7, 0.4, {0.5, 0.5});        // inside
  add(0.0, {-1, -1}, {1, 1}, {0.1, -0.2}, 1e-3, 2e-3, {0.3, 0.0});         // tiny σ
  add(0.0, {-1, -1}, {1, 1}, {-1.0, 0.25}, 1e-3, 5e-4, {0.0, 0.0});        // tiny, on edge
  add(0.0, {-1, -1}, {1, 1}, {1.0, 1.0}, 2e-3, 1e-3, {0.2, 0.0});          // tiny, on vertex
  add(1.1, {-1, -1}, {1, 1}, {1.0, 0.3}, 0.5, 0.05, {0.0, 1.0});           // on edge, κ = 100
  add(0.7, {-1, -1}, {2, 1}, {-1.0, 1.0}, 0.3, 0.9, {4.0, 0.0});           // on vertex
  add(0.2, {-1, -1}, {1, 1}, {1.0 + 5 * 0.4, 0.0}, 0.4, 0.3, {0.0, 0.0});  // 5σ away
  add(2.5, {-1, -1}, {1, 1}, {0.0, -1.0 - 20 * 0.1}, 0.5, 0.1, {1, 1});    // 20σ away
  add(0.4, {-1, -1}, {1, 1}, {0.5, 0.5}, 1e3, 2e3, {0.0, 0.0});            // huge σ
  add(0.0, {-40, -40}, {40, 40}, {0.3, -0.2}, 1.0, 1.0, {0.0, 0.0});       // holds everything
  return cases;
}

TEST(ReferenceQuadrature, MatchesErfProductsOnRotatedRectangles) {
  double worst = 0.0;
  for (const RotatedRectangleCase& c : RectangleCases()) {
    const Moments exact = reference::IntegrateRectangleExactly(c);
    const Moments quadrature =
        reference::IntegrateByQuadrature(c.Vertices(), c.Mean(), c.Covariance(), c.weight, c.p);
    const double scale = MomentScale(c.Vertices(), c.Mean(), c.p);
    const NormalisedErrors e = Compare(quadrature, exact, c.weight, scale);
    worst = MaxOrNan(worst, e.Max());
    EXPECT_LE(e.Max(), kReferenceTolerance)
        << "sigma " << c.sigma_x << " mean_local " << c.mean_local.transpose() << ": mass "
        << e.mass << " first " << e.first << " second " << e.second;
  }
  RecordProperty("max_error", Scientific(worst));
}

TEST(ReferenceQuadrature, FindsTheWholeWeightInAHugeSquare) {
  const RotatedRectangleCase c = RectangleCases().back();
  const Moments quadrature =
      reference::IntegrateByQuadrature(c.Vertices(), c.Mean(), c.Covariance(), c.weight, c.p);
  EXPECT_NEAR(quadrature.mass, c.weight, kReferenceTolerance * c.weight);
}

TEST(CellIntegrals, MatchErfProductsOnRotatedRectangles) {
  double worst = 0.0;
  for (const RotatedRectangleCase& c : RectangleCases()) {
    const Moments exact = reference::IntegrateRectangleExactly(c);
    const ConvexPolygon cell = ConvexPolygon::FromVertices(c.Vertices());
    const Moments got =
        FromLibrary(IntegrateGaussian(cell, Prepare(c.Mean(), c.Covariance(), c.weight), c.p));
    const NormalisedErrors e =
        Compare(got, exact, c.weight, MomentScale(c.Vertices(), c.Mean(), c.p));
    worst = MaxOrNan(worst, e.Max());
    EXPECT_LE(e.Max(), kLibraryTolerance)
        << "sigma " << c.sigma_x << " mean_local " << c.mean_local.transpose() << ": mass "
        << e.mass << " first " << e.first << " second " << e.second;
  }
  RecordProperty("max_error", Scientific(worst));
}

enum class Placement { kInside, kOutside, kOnEdge, kOnVertex };

struct Family {
  const char* name;
  Placement placement;
  double sigma_over_size;    // σ (major axis) / cell diameter
  double sigmas_away = 0.0;  // kOutside: Mahalanobis distance from the nearest edge line
};

void PrintTo(const Family& family, std::ostream* out) { *out << family.name; }

class CellIntegralsVsQuadrature : public ::testing::TestWithParam<Family> {};

// A mean placed per the family, relative to a random edge of `cell`.
Vec2 PlaceMean(test::Rng& rng, const Family& f, const ConvexPolygon& cell,
               const Eigen::Matrix2d& covariance) {
  const std::size_t k = std::uniform_int_distribution<std::size_t>(0, cell.size() - 1)(rng);
  const Vec2 a = cell.vertex(k);
  const Vec2 b = cell.vertex((k + 1) % cell.size());
  switch (f.placement) {
    case Placement::kInside: {
      Vec2 sum = Vec2::Zero();
      double total = 0.0;
      for (const Vec2& v : cell.vertices()) {
        const double w = test::Uniform(rng, 0.1, 1.0);
        sum += w * v;
        total += w;
      }
      return sum / total;
    }
    case Placement::kOutside: {
      // Along the outward normal, σ_n·d beyond the edge line: Mahalanobis distance d.
      const Vec2 normal = cell.EdgeHalfPlane(k).normal;
      const double sigma_n = std::sqrt(normal.dot(covariance * normal));
      return 0.5 * (a + b) + f.sigmas_away * sigma_n * normal;
    }
    case Placement::kOnEdge:
      return a + test::Uniform(rng, 0.1, 0.9) * (b - a);
    case Placement::kOnVertex:
      return a;
  }
  return a;
}

TEST_P(CellIntegralsVsQuadrature, MatchesReferenceOnRandomPolygons) {
  const Family& family = GetParam();
  std::uint64_t seed = 1469598103934665603ull;  // FNV-1a of the family's name
  for (const char* c = family.name; *c != '\0'; ++c) seed = (seed ^ *c) * 1099511628211ull;
  test::Rng rng(seed);
  NormalisedErrors worst;
  for (int instance = 0; instance < kInstances; ++instance) {
    const Vec2 centre(test::Uniform(rng, -5.0, 5.0), test::Uniform(rng, -5.0, 5.0));
    const int count = std::uniform_int_distribution<int>(5, 12)(rng);
    const ConvexPolygon cell = test::RandomConvexPolygon(rng, count, 1.0, centre);
    const double sigma = family.sigma_over_size * cell.Diameter();
    const Eigen::Matrix2d covariance = test::RandomCovariance(rng, sigma, 100.0);
    const Vec2 mean = PlaceMean(rng, family, cell, covariance);
    const double weight = test::Uniform(rng, 0.2, 5.0);
    const Vec2 p = centre + Vec2(test::Uniform(rng, -1.5, 1.5), test::Uniform(rng, -1.5, 1.5));

    const Moments want =
        reference::IntegrateByQuadrature(cell.vertices(), mean, covariance, weight, p);
    const Moments got = FromLibrary(IntegrateGaussian(cell, Prepare(mean, covariance, weight), p));
    const NormalisedErrors e = Compare(got, want, weight, MomentScale(cell.vertices(), mean, p));
    EXPECT_LE(e.Max(), kLibraryTolerance)
        << "instance " << instance << " mean " << mean.transpose() << " sigma " << sigma
        << ": mass " << got.mass << " vs " << want.mass << ", first "
        << got.first_moment.transpose() << " vs " << want.first_moment.transpose() << ", second "
        << got.second_moment << " vs " << want.second_moment;
    worst = {MaxOrNan(worst.mass, e.mass), MaxOrNan(worst.first, e.first),
             MaxOrNan(worst.second, e.second)};
  }
  RecordProperty("max_mass_error_over_weight", Scientific(worst.mass));
  RecordProperty("max_first_error_over_weight_scale", Scientific(worst.first));
  RecordProperty("max_second_error_over_weight_scale2", Scientific(worst.second));
}

INSTANTIATE_TEST_SUITE_P(
    Families, CellIntegralsVsQuadrature,
    ::testing::Values(Family{"Inside", Placement::kInside, 0.3},
                      Family{"InsideTinySigma", Placement::kInside, 1e-3},
                      Family{"InsideHugeSigma", Placement::kInside, 1e3},
                      Family{"FiveSigmaAway", Placement::kOutside, 0.3, 5.0},
                      Family{"TwentySigmaAway", Placement::kOutside, 0.3, 20.0},
                      Family{"FiveSigmaAwayTinySigma", Placement::kOutside, 1e-3, 5.0},
                      Family{"FiveSigmaAwayHugeSigma", Placement::kOutside, 1e3, 5.0},
                      Family{"OnEdge", Placement::kOnEdge, 0.3},
                      Family{"OnEdgeTinySigma", Placement::kOnEdge, 1e-3},
                      Family{"OnEdgeHugeSigma", Placement::kOnEdge, 1e3},
                      Family{"OnVertex", Placement::kOnVertex, 0.3},
                      Family{"OnVertexTinySigma", Placement::kOnVertex, 1e-3},
                      Family{"OnVertexHugeSigma", Placement::kOnVertex, 1e3}),
    [](const ::testing::TestParamInfo<Family>& info) { return std::string(info.param.name); });

TEST(CellIntegrals, MassOverACellHoldingTheWholeGaussianIsTheWeight) {
  test::Rng rng(7);
  for (int instance = 0; instance < 20; ++instance) {
    const double sigma = std::exp(test::Uniform(rng, std::log(1e-3), std::log(1e3)));
    const Eigen::Matrix2d covariance = test::RandomCovariance(rng, sigma, 100.0);
    const Vec2 mean(test::Uniform(rng, -3.0, 3.0), test::Uniform(rng, -3.0, 3.0));
    const double weight = test::Uniform(rng, 0.2, 5.0);
    const Vec2 p = mean + sigma * Vec2(test::Uniform(rng, -1, 1), test::Uniform(rng, -1, 1));
    // A hexagon whose inscribed circle is 40σ: the tail outside is ~e^-800.
    const ConvexPolygon cell = test::Hexagon(40.0 * sigma / std::cos(M_PI / 6.0), mean);
    const CellIntegrals got = IntegrateGaussian(cell, Prepare(mean, covariance, weight), p);
    const double scale = MomentScale(cell.vertices(), mean, p);
    EXPECT_NEAR(got.mass, weight, kLibraryTolerance * weight);
    EXPECT_LE((got.first_moment - weight * mean).norm(), kLibraryTolerance * weight * scale);
    // ∫|q - p|² N = tr Σ + |μ - p|².
    const double second = weight * (covariance.trace() + (mean - p).squaredNorm());
    EXPECT_NEAR(got.second_moment, second, kLibraryTolerance * weight * scale * scale);
  }
}

// The mass of the triangle (0, a, b) under N(0, I), with a and b on the line
// y = -h at x = sa and sb: atan angle minus Owen's T terms, in long double.
double TriangleMassInLongDouble(double h, double sa, double sb) {
  const long double h_l = h;
  const auto right_triangle = [&](long double s) {
    return std::atan(s / h_l) / (2.0L * M_PIl) - boost::math::owens_t(h_l, s / h_l);
  };
  return static_cast<double>(right_triangle(sb) - right_triangle(sa));
}

// Triangles with a vertex on the mean carry exactly one edge's term, so this
// checks each way an edge is integrated (Gauss–Legendre up to a whitened
// length of 4.5, Owen's T beyond) far below the 1e-12 contract.
TEST(CellIntegrals, TriangleOnTheMeanMatchesOwensTInLongDouble) {
  test::Rng rng(31);
  double worst = 0.0;
  for (int instance = 0; instance < 20000; ++instance) {
    const double h =
        instance % 3 == 0 ? test::Uniform(rng, 1e-3, 1.0) : test::Uniform(rng, 0.0, 9.0);
    const double sa = test::Uniform(rng, -10.0, 10.0);
    const double sb = sa + test::Uniform(rng, 1e-3, 8.0);
    // Quarter turns keep the vertices exact; the edges through the mean then
    // differ from h = 0 by round-off only.
    const int quarter_turns = instance % 4;
    const auto turn = [&](Vec2 v) {
      for (int k = 0; k < quarter_turns; ++k) v = Vec2(-v.y(), v.x());
      return v;
    };
    const ConvexPolygon cell =
        ConvexPolygon::FromVertices({Vec2::Zero(), turn(Vec2(sa, -h)), turn(Vec2(sb, -h))});
    const CellIntegrals got = IntegrateGaussian(
        cell, Prepare(Vec2::Zero(), Eigen::Matrix2d::Identity(), 1.0), Vec2::Zero());
    const double error = std::abs(got.mass - TriangleMassInLongDouble(h, sa, sb));
    worst = std::max(worst, error);
    ASSERT_LE(error, 1e-15) << "h " << h << " sa " << sa << " sb " << sb;
  }
  std::ostringstream text;
  text << worst;
  RecordProperty("worst_absolute_error", text.str());
}

// Cells of more than 32 vertices take the heap path: a 48-gon's integrals
// are the sums of its two halves' (25 vertices each, on the stack).
TEST(CellIntegrals, ALargePolygonIsTheSumOfItsHalves) {
  std::vector<Vec2> ring;
  for (int k = 0; k < 48; ++k) {
    const double angle = 2.0 * M_PI * k / 48;
    ring.emplace_back(3.0 * std::cos(angle), 2.0 * std::sin(angle));
  }
  std::vector<Vec2> upper(ring.begin(), ring.begin() + 25), lower(ring.begin() + 24, ring.end());
  lower.push_back(ring[0]);
  Eigen::Matrix2d covariance;
  covariance << 1.2, 0.3, 0.3, 0.7;
  const WhitenedGaussian g = Prepare(Vec2(0.4, -0.2), covariance, 2.0);
  const Vec2 p(0.1, 0.3);
  const CellIntegrals whole = IntegrateGaussian(ConvexPolygon::FromVertices(ring), g, p);
  CellIntegrals halves = IntegrateGaussian(ConvexPolygon::FromVertices(upper), g, p);
  halves += IntegrateGaussian(ConvexPolygon::FromVertices(lower), g, p);
  ASSERT_GT(whole.mass, 1.0);
  EXPECT_NEAR(whole.mass, halves.mass, 1e-14);
  EXPECT_NEAR((whole.first_moment - halves.first_moment).norm(), 0.0, 1e-14);
  EXPECT_NEAR(whole.second_moment, halves.second_moment, 1e-13);
}

TEST(CellIntegrals, AreZeroForAnEmptyCell) {
  GaussianMixture mixture{0.5, {{Vec2(0.1, 0.2), Eigen::Matrix2d::Identity(), 2.0}}};
  const PreparedMixture prepared = PreparedMixture::From(mixture);
  for (const CellIntegrals& c :
       {IntegrateGaussian(ConvexPolygon(), prepared.components[0], Vec2::Zero()),
        IntegrateMixture(ConvexPolygon(), prepared, Vec2(0.1, 0.2))}) {
    EXPECT_EQ(c.mass, 0.0);
    EXPECT_EQ(c.first_moment, Vec2::Zero());
    EXPECT_EQ(c.second_moment, 0.0);
    EXPECT_FALSE(c.Centroid().has_value());
  }
}

TEST(CellIntegrals, FloorAddsItsUniformMomentsToTheComponents) {
  test::Rng rng(11);
  const ConvexPolygon cell = test::RandomConvexPolygon(rng, 9, 2.0, Vec2(1.0, -2.0));
  const GaussianMixture mixture = test::RandomMixture(rng, 3, cell.BoundingBox(), 0.2, 1.5, 0.37);
  const PreparedMixture prepared = PreparedMixture::From(mixture);
  const Vec2 p(0.5, -1.0);
  const UniformMoments uniform = ComputeUniformMoments(cell, p);
  CellIntegrals expected{mixture.floor * uniform.area_m2, mixture.floor * uniform.first_moment,
                         mixture.floor * uniform.second_moment};
  for (const WhitenedGaussian& g : prepared.components) expected += IntegrateGaussian(cell, g, p);
  const CellIntegrals got = IntegrateMixture(cell, prepared, p);
  const double scale = MomentScale(cell.vertices(), Vec2::Zero(), p);
  EXPECT_NEAR(got.mass, expected.mass, kRoundoff * std::abs(expected.mass));
  EXPECT_LE((got.first_moment - expected.first_moment).norm(), kRoundoff * expected.mass * scale);
  EXPECT_NEAR(got.second_moment, expected.second_moment, kRoundoff * expected.second_moment);
  // The floor alone is its uniform moments, which for a rectangle are known exactly.
  const ConvexPolygon rectangle = ConvexPolygon::FromVertices({{1, 2}, {4, 2}, {4, 3}, {1, 3}});
  const CellIntegrals floor_only = IntegrateMixture(rectangle, PreparedMixture{0.37, {}}, p);
  const double x2 = (std::pow(4.0 - p.x(), 3) - std::pow(1.0 - p.x(), 3)) / 3.0;  // ∫(x-px)² dx
  const double y2 = (std::pow(3.0 - p.y(), 3) - std::pow(2.0 - p.y(), 3)) / 3.0;
  EXPECT_NEAR(floor_only.mass, 0.37 * 3.0, kRoundoff);
  EXPECT_LE((floor_only.first_moment - 0.37 * 3.0 * Vec2(2.5, 2.5)).norm(), kRoundoff * 10.0);
  EXPECT_NEAR(floor_only.second_moment, 0.37 * (x2 * 1.0 + 3.0 * y2), kRoundoff * 100.0);
}

TEST(CellIntegrals, CentroidIsFirstMomentOverMassAndNulloptWithoutMass) {
  EXPECT_FALSE(CellIntegrals{}.Centroid().has_value());
  const CellIntegrals some{2.0, Vec2(1.0, -4.0), 3.0};
  ASSERT_TRUE(some.Centroid().has_value());
  EXPECT_EQ(*some.Centroid(), Vec2(0.5, -2.0));
  // A cell far beyond the component's cut-off has no mass and no centroid.
  const ConvexPolygon far = ConvexPolygon::FromVertices({{100, 0}, {101, 0}, {101, 1}, {100, 1}});
  const CellIntegrals none =
      IntegrateGaussian(far, Prepare(Vec2::Zero(), Eigen::Matrix2d::Identity(), 1.0), Vec2::Zero());
  EXPECT_EQ(none.mass, 0.0);
  EXPECT_FALSE(none.Centroid().has_value());
}

}  // namespace
}  // namespace umbra

namespace umbra {
namespace {

// Far from the mean the mass is tiny (e^-d²/2), so an absolute bound of
// 1e-12·w would accept zero. Each moment must be within 1e-9 of its own size,
// or within the round-off of the O(w) Owen's T terms whose difference it is
// (64ε·w, measured ~3e-17·w): zero fails wherever the mass exceeds 1.4e-14·w,
// i.e. out to about 7.5σ. Measured worst relative errors: 7e-8 at 6σ (mass
// 8e-10·w), 7% at 8σ (mass 5e-16·w, absolute error 3.6e-17·w).
TEST(CellIntegrals, TailCellsAreAccurateRelativeToTheirSizeDownToRoundOff) {
  constexpr double kRelative = 1e-9;
  constexpr double kRoundoffOfTerms = 64.0 * std::numeric_limits<double>::epsilon();
  double worst_relative_mass = 0.0;
  for (double distance_sigma : {1.0, 2.0, 4.0, 6.0, 7.0, 8.0}) {
    for (double angle : {0.0, 0.4, 1.3}) {
      for (double sigma : {0.05, 0.5, 3.0}) {
        // A rectangle 2σ wide whose nearest edge is `distance_sigma` σ from the mean.
        reference::RotatedRectangleCase c;
        c.centre = Vec2(1.0, 2.0);
        c.angle_rad = angle;
        c.sigma_x = sigma;
        c.sigma_y = 0.7 * sigma;
        c.lo_local = Vec2(distance_sigma * sigma, -sigma);
        c.hi_local = Vec2((distance_sigma + 2.0) * sigma, sigma);
        c.weight = 1.7;
        c.p = c.centre;
        const Moments want = reference::IntegrateRectangleExactly(c);
        const ConvexPolygon cell = ConvexPolygon::FromVertices(c.Vertices());
        const Moments got =
            FromLibrary(IntegrateGaussian(cell, Prepare(c.Mean(), c.Covariance(), c.weight), c.p));
        const double scale = MomentScale(c.Vertices(), c.Mean(), c.p);
        const double floor = kRoundoffOfTerms * c.weight;
        const std::string where = std::to_string(distance_sigma) + "σ away, σ " +
                                  std::to_string(sigma) + ", angle " + std::to_string(angle);
        EXPECT_LE(std::abs(got.mass - want.mass), kRelative * want.mass + floor) << where;
        EXPECT_LE((got.first_moment - want.first_moment).norm(),
                  kRelative * want.first_moment.norm() + floor * scale)
            << where;
        EXPECT_LE(std::abs(got.second_moment - want.second_moment),
                  kRelative * want.second_moment + floor * scale * scale)
            << where;
        worst_relative_mass = MaxOrNan(worst_relative_mass, std::abs(got.mass / want.mass - 1.0));
      }
    }
  }
  RecordProperty("max_relative_mass_error", Scientific(worst_relative_mass));
}

}  // namespace
}  // namespace umbra
