#include "umbra/core/neighbourhood.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "test_support.h"
#include "umbra/core/voronoi.h"

namespace umbra {
namespace {

constexpr double kLengthTolerance = 1e-9;

std::vector<Vec2> Inside(const Box& box, const std::vector<Vec2>& sites, std::size_t skip) {
  std::vector<Vec2> out;
  for (std::size_t j = 0; j < sites.size(); ++j) {
    if (j != skip && Contains(box, sites[j])) out.push_back(sites[j]);
  }
  return out;
}

// The agent's protocol: hear the robots in a box, compute the cell from them,
// and trust it when the box holds the cell's certificate box. Whenever it
// does, the cell is the one computed from every robot.
TEST(Neighbourhood, CertifiedCellsFromABoxEqualCellsFromEveryRobot) {
  test::Rng rng(2026);
  const ConvexPolygon region = test::Hexagon(20.0);
  const Box bounds = region.BoundingBox();
  int certified = 0;
  int uncertified = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 10 + 10 * (trial % 10);
    std::vector<Vec2> sites;
    while (static_cast<int>(sites.size()) < n) {
      const Vec2 q = test::UniformIn(rng, bounds);
      if (region.Contains(q)) sites.push_back(q);
    }
    const std::vector<ConvexPolygon> full = ComputeVoronoiCells(region, sites);
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const Box box = SquareAround(sites[i], test::Uniform(rng, 0.5, 25.0));
      const ConvexPolygon cell = ComputeVoronoiCell(region, sites[i], Inside(box, sites, i));
      if (!Contains(box, CertificateBox(cell, sites[i]))) {
        ++uncertified;
        continue;
      }
      ++certified;
      EXPECT_LE(test::PolygonMismatch(cell, full[i]), kLengthTolerance)
          << "trial " << trial << " site " << i;
    }
  }
  // Both branches are exercised, so the check above is not vacuous.
  EXPECT_GT(certified, 500);
  EXPECT_GT(uncertified, 100);
}

TEST(Neighbourhood, TheCertificateBoxOfTheFullCellIsSmallForLargeTeams) {
  // With 100 robots a cell's certificate box holds a handful of them, not
  // the team: what makes the filter worth having.
  test::Rng rng(5);
  const ConvexPolygon region = test::Square(30.0);
  std::vector<Vec2> sites;
  for (int k = 0; k < 100; ++k) sites.push_back(test::UniformIn(rng, region.BoundingBox()));
  const std::vector<ConvexPolygon> cells = ComputeVoronoiCells(region, sites);
  double heard = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    heard += static_cast<double>(Inside(CertificateBox(cells[i], sites[i]), sites, i).size());
  }
  EXPECT_LT(heard / 100.0, 20.0);
  EXPECT_GT(heard / 100.0, 3.0);
}

// No side of the box can move in: a robot just inside its rim, where a
// vertex's disc reaches it, cuts the cell.
TEST(Neighbourhood, ARobotJustInsideTheCertificateBoxRimCutsTheCell) {
  test::Rng rng(11);
  const ConvexPolygon region = test::Square(20.0);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Vec2> sites;
    for (int k = 0; k < 12; ++k) sites.push_back(test::UniformIn(rng, region.BoundingBox()));
    const std::vector<Vec2> others(sites.begin() + 1, sites.end());
    const ConvexPolygon cell = ComputeVoronoiCell(region, sites[0], others);
    const Box box = CertificateBox(cell, sites[0]);
    for (const Vec2& side : {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)}) {
      // The vertex whose disc reaches farthest along `side` makes that rim.
      Vec2 rim = sites[0];
      for (const Vec2& v : cell.vertices()) {
        const Vec2 reach = v + (v - sites[0]).norm() * (1.0 - 1e-3) * side;
        if (reach.dot(side) > rim.dot(side)) rim = reach;
      }
      // 1e-3 of the farthest vertex short of the rim.
      EXPECT_NEAR(rim.dot(side), (side.sum() > 0 ? box.hi : box.lo).dot(side),
                  0.5e-3 * CertificateRadius(cell, sites[0]) + 1e-12);
      std::vector<Vec2> with_rim = others;
      with_rim.push_back(rim);
      EXPECT_LT(ComputeVoronoiCell(region, sites[0], with_rim).Area(), cell.Area())
          << "trial " << trial << " side " << side.transpose();
    }
  }
}

// A team packed in a corner (as at the start of a mission): the robots at its
// rim own long cells, whose square about the robot would hold the whole team.
TEST(Neighbourhood, TheCertificateBoxOfARimRobotHoldsFarFewerThanItsSquare) {
  const ConvexPolygon region = test::Square(22.0);
  std::vector<Vec2> sites;
  for (int k = 0; k < 49; ++k) sites.push_back(Vec2(0.3 + 0.4 * (k % 7), 0.3 + 0.4 * (k / 7)));
  const std::vector<ConvexPolygon> cells = ComputeVoronoiCells(region, sites);
  double in_box = 0.0;
  double in_square = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const Box box = CertificateBox(cells[i], sites[i]);
    const Box square = SquareAround(sites[i], CertificateRadius(cells[i], sites[i]));
    EXPECT_TRUE(Contains(square, box)) << "robot " << i;
    if (cells[i].Area() < 1.0) continue;  // inside the team
    in_box += static_cast<double>(Inside(box, sites, i).size());
    in_square += static_cast<double>(Inside(square, sites, i).size());
  }
  EXPECT_LT(in_box, 0.5 * in_square);
}

TEST(Neighbourhood, BoxesContainAndIntersect) {
  const Box a = SquareAround(Vec2(0.0, 0.0), 2.0);
  const Box b = SquareAround(Vec2(1.0, 1.0), 2.0);
  EXPECT_TRUE(Contains(a, SquareAround(Vec2(0.5, -0.5), 1.0)));
  EXPECT_FALSE(Contains(a, b));
  const Box common = Intersection(a, b);
  EXPECT_EQ(common.lo, Vec2(-1.0, -1.0));
  EXPECT_EQ(common.hi, Vec2(2.0, 2.0));
  const Box empty = Intersection(a, SquareAround(Vec2(10.0, 0.0), 1.0));
  EXPECT_FALSE(Contains(empty, Vec2(9.5, 0.0)));
  EXPECT_FALSE(Contains(empty, Vec2(1.5, 0.0)));
  EXPECT_TRUE(Contains(UnboundedBox(), SquareAround(Vec2(1e6, -1e6), 1e3)));
  EXPECT_TRUE(Contains(a, Vec2(2.0, -2.0)));
  EXPECT_FALSE(Contains(a, Vec2(2.0 + 1e-12, 0.0)));
}

TEST(Neighbourhood, AnEmptyCellNeedsNobody) {
  const Box box = CertificateBox(ConvexPolygon(), Vec2(3.0, 4.0));
  EXPECT_EQ(box.lo, Vec2(3.0, 4.0));
  EXPECT_EQ(box.hi, Vec2(3.0, 4.0));
}

TEST(TileGrid, HasAboutOneCellPerTileFromTheRegionCorner) {
  const ConvexPolygon region = ConvexPolygon::FromVertices({{2, 1}, {42, 1}, {42, 37}, {2, 37}});
  const TileGrid grid = TileGrid::For(region, 90);
  EXPECT_NEAR(grid.side_m, 4.0, kLengthTolerance);  // 40 x 36 m over 90 robots
  EXPECT_NEAR((grid.origin - Vec2(2, 1)).norm(), 0.0, kLengthTolerance);
  EXPECT_THROW(TileGrid::For(region, 0), std::invalid_argument);
}

TEST(TileGrid, EveryPointLiesInItsTileAndTilesMeetingABoxCoverIt) {
  const TileGrid grid{Vec2(-3.0, 2.0), 2.5};
  test::Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 q(test::Uniform(rng, -30.0, 30.0), test::Uniform(rng, -30.0, 30.0));
    const Box bounds = grid.Bounds(grid.TileOf(q));
    EXPECT_TRUE(Contains(bounds, q)) << q.transpose();
    const Box box = SquareAround(q, test::Uniform(rng, 0.0, 9.0));
    const auto tiles = grid.TilesMeeting(box, 1000);
    ASSERT_TRUE(tiles.has_value());
    // Every point of the box is in a listed tile, and every listed tile meets the box.
    for (int k = 0; k < 20; ++k) {
      const Vec2 p = test::UniformIn(rng, box);
      const Tile t = grid.TileOf(p);
      EXPECT_NE(std::find(tiles->begin(), tiles->end(), t), tiles->end()) << p.transpose();
    }
    for (const Tile& t : *tiles) {
      const Box common = Intersection(grid.Bounds(t), box);
      EXPECT_TRUE(common.lo.x() <= common.hi.x() && common.lo.y() <= common.hi.y());
    }
  }
}

TEST(TileGrid, AnUnboundedBoxMeetsTooManyTiles) {
  const TileGrid grid{Vec2::Zero(), 1.0};
  EXPECT_FALSE(grid.TilesMeeting(UnboundedBox(), 256).has_value());
  const auto one = grid.TilesMeeting(Box{Vec2(0.2, 0.2), Vec2(0.8, 0.8)}, 1);
  ASSERT_TRUE(one.has_value());
  EXPECT_EQ(one->size(), 1u);
  EXPECT_FALSE(grid.TilesMeeting(Box{Vec2(0.2, 0.2), Vec2(1.8, 0.8)}, 1).has_value());
}

}  // namespace
}  // namespace umbra
