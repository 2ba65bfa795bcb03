#include "umbra/core/voronoi.h"

#include <gtest/gtest.h>

#include <string>

#include "test_support.h"

namespace umbra {
namespace {

// Cells of sites within a 10 m region agree to this, metres (clipping round-off).
constexpr double kLengthTolerance = 1e-9;
// Relative tolerance of sums of cell areas.
constexpr double kAreaTolerance = 1e-12;

struct Configuration {
  std::string name;
  ConvexPolygon region;
  std::vector<Vec2> sites;
};

void PrintTo(const Configuration& c, std::ostream* out) { *out << c.name; }

std::vector<Configuration> Configurations() {
  test::Rng rng(42);
  std::vector<Configuration> out;
  const ConvexPolygon square = test::Square(10.0);
  const ConvexPolygon hexagon = test::Hexagon(6.0, Vec2(1.0, -2.0));
  out.push_back({"OneSite", square, {Vec2(3.0, 4.0)}});
  out.push_back({"TwoSites", hexagon, {Vec2(0.0, -2.0), Vec2(2.5, 0.0)}});
  std::vector<Vec2> collinear;
  for (int i = 0; i < 6; ++i) collinear.push_back(Vec2(1.0 + 1.5 * i, 2.0 + 0.75 * i));
  out.push_back({"CollinearSites", square, collinear});
  out.push_back({"GridSites", square, {{2.5, 2.5}, {7.5, 2.5}, {2.5, 7.5}, {7.5, 7.5}}});
  for (int n : {5, 17, 60}) {
    for (const auto& [label, region] :
         {std::pair{"Square", square}, std::pair{"Hexagon", hexagon}}) {
      std::vector<Vec2> sites;
      while (static_cast<int>(sites.size()) < n) {
        const Vec2 q = test::UniformIn(rng, region.BoundingBox());
        if (region.Contains(q)) sites.push_back(q);
      }
      out.push_back({std::string("Random") + std::to_string(n) + label, region, sites});
    }
  }
  return out;
}

class VoronoiCells : public ::testing::TestWithParam<Configuration> {};

TEST_P(VoronoiCells, EqualBruteForceClippingByEveryOtherSite) {
  const Configuration& c = GetParam();
  const std::vector<ConvexPolygon> cells = ComputeVoronoiCells(c.region, c.sites);
  ASSERT_EQ(cells.size(), c.sites.size());
  for (std::size_t i = 0; i < c.sites.size(); ++i) {
    const ConvexPolygon brute = ComputeVoronoiCell(c.region, c.sites[i], c.sites);
    EXPECT_LE(test::PolygonMismatch(cells[i], brute), kLengthTolerance) << "site " << i;
    EXPECT_NEAR(cells[i].Area(), brute.Area(), kAreaTolerance * c.region.Area()) << "site " << i;
  }
}

TEST_P(VoronoiCells, AreCounterClockwiseAndPartitionTheRegion) {
  const Configuration& c = GetParam();
  double total = 0.0;
  for (const ConvexPolygon& cell : ComputeVoronoiCells(c.region, c.sites)) {
    ASSERT_FALSE(cell.empty());
    for (std::size_t k = 0; k < cell.size(); ++k) {
      const Vec2& a = cell.vertex(k);
      const Vec2& b = cell.vertex((k + 1) % cell.size());
      const Vec2& d = cell.vertex((k + 2) % cell.size());
      EXPECT_GE(Cross(b - a, d - b), -kAreaTolerance * c.region.Area()) << "turn at " << k;
    }
    EXPECT_GT(cell.Area(), 0.0);
    total += cell.Area();
  }
  EXPECT_NEAR(total, c.region.Area(), kAreaTolerance * c.region.Area());
}

TEST_P(VoronoiCells, ContainTheirOwnSite) {
  const Configuration& c = GetParam();
  const std::vector<ConvexPolygon> cells = ComputeVoronoiCells(c.region, c.sites);
  for (std::size_t i = 0; i < c.sites.size(); ++i) {
    EXPECT_TRUE(cells[i].Contains(c.sites[i], kLengthTolerance)) << "site " << i;
  }
}

TEST_P(VoronoiCells, AreUnchangedBySitesBeyondTheCertificateRadius) {
  const Configuration& c = GetParam();
  test::Rng rng(7);
  const std::vector<ConvexPolygon> cells = ComputeVoronoiCells(c.region, c.sites);
  for (std::size_t i = 0; i < c.sites.size(); ++i) {
    const double radius = CertificateRadius(cells[i], c.sites[i]);
    ASSERT_GT(radius, 0.0);
    // Sites just beyond the radius, in every direction, plus the cell's own neighbours.
    std::vector<Vec2> others = c.sites;
    for (int k = 0; k < 24; ++k) {
      const double angle = test::Uniform(rng, 0.0, 2.0 * M_PI);
      const double distance = radius * test::Uniform(rng, 1.0 + 1e-6, 1.5);
      others.push_back(c.sites[i] + distance * Vec2(std::cos(angle), std::sin(angle)));
    }
    const ConvexPolygon with_far = ComputeVoronoiCell(c.region, c.sites[i], others);
    EXPECT_LE(test::PolygonMismatch(with_far, cells[i]), kLengthTolerance) << "site " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Configurations, VoronoiCells, ::testing::ValuesIn(Configurations()),
                         [](const ::testing::TestParamInfo<Configuration>& info) {
                           return info.param.name;
                         });

TEST(VoronoiCell, CertificateRadiusIsTwiceTheFarthestCellVertex) {
  const ConvexPolygon square = test::Square(2.0);
  EXPECT_DOUBLE_EQ(CertificateRadius(square, Vec2(0.5, 0.5)), 2.0 * std::hypot(1.5, 1.5));
  EXPECT_EQ(CertificateRadius(ConvexPolygon(), Vec2(0.5, 0.5)), 0.0);
}

TEST(VoronoiCell, SiteJustInsideTheCertificateRadiusCanCutTheCell) {
  // The bound is sharp up to its factor: a site at 0.9 of the radius, beyond the
  // farthest vertex, cuts that vertex off.
  const ConvexPolygon region = test::Square(10.0);
  const Vec2 site(5.0, 5.0);
  const ConvexPolygon cell = ComputeVoronoiCell(region, site, {});
  const double radius = CertificateRadius(cell, site);
  const Vec2 corner(10.0, 10.0);
  const Vec2 near = site + 0.9 * radius * (corner - site).normalized();
  EXPECT_GT(test::PolygonMismatch(ComputeVoronoiCell(region, site, std::vector<Vec2>{near}), cell),
            kLengthTolerance);
}

TEST(VoronoiCell, OfCoincidentSitesOnlyOneKeepsTheCell) {
  const ConvexPolygon region = test::Square(10.0);
  const std::vector<Vec2> sites = {{3.0, 3.0}, {3.0, 3.0}, {7.0, 6.0}};
  const std::vector<ConvexPolygon> cells = ComputeVoronoiCells(region, sites);
  EXPECT_NE(cells[0].empty(), cells[1].empty());
  EXPECT_NEAR(cells[0].Area() + cells[1].Area() + cells[2].Area(), region.Area(),
              kAreaTolerance * region.Area());
}

TEST(VoronoiCell, BisectorHalfPlaneHoldsThePointsCloserToTheSite) {
  const Vec2 site(1.0, 2.0);
  const Vec2 other(4.0, -1.0);
  const HalfPlane h = BisectorHalfPlane(site, other);
  EXPECT_NEAR(h.normal.norm(), 1.0, kAreaTolerance);
  EXPECT_NEAR(h.Slack(0.5 * (site + other)), 0.0, kLengthTolerance);
  EXPECT_GT(h.Slack(site), 0.0);
  EXPECT_LT(h.Slack(other), 0.0);
  // Slack is the signed distance to the bisector: (|q-o|² - |q-s|²) / (2|o-s|).
  const Vec2 q(-2.0, 0.5);
  EXPECT_NEAR(
      h.Slack(q),
      ((q - other).squaredNorm() - (q - site).squaredNorm()) / (2.0 * (other - site).norm()),
      kLengthTolerance);
}

}  // namespace
}  // namespace umbra

namespace umbra {
namespace {

// ClipByAll keeps two buffers instead of a polygon per step; it must give
// exactly what clipping one half-plane after the other gives, empty included.
TEST(ConvexPolygon, ClipByAllEqualsClippingOneAfterTheOther) {
  test::Rng rng(20261224);
  const ConvexPolygon square = test::Square(10.0);
  int emptied = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<HalfPlane> planes;
    ConvexPolygon one_by_one = square;
    const int count = 1 + trial % 8;
    for (int k = 0; k < count; ++k) {
      const double angle = test::Uniform(rng, 0.0, 2.0 * M_PI);
      const Vec2 normal(std::cos(angle), std::sin(angle));
      const Vec2 through(test::Uniform(rng, 0.0, 10.0), test::Uniform(rng, 0.0, 10.0));
      planes.push_back({normal, normal.dot(through)});
      one_by_one = one_by_one.ClipBy(planes.back());
    }
    const ConvexPolygon all = square.ClipByAll(planes);
    ASSERT_EQ(all.vertices(), one_by_one.vertices()) << "trial " << trial;
    emptied += all.empty() ? 1 : 0;
  }
  EXPECT_GT(emptied, 10);  // the empty case was reached
  EXPECT_LT(emptied, 490);
}

}  // namespace
}  // namespace umbra
