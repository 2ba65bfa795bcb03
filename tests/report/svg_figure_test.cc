// figure.svg: the elements of the paper's Fig. 3.
#include "umbra/report/svg_figure.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace umbra::report {
namespace {

using ::testing::HasSubstr;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class SvgFigure : public ::testing::Test {
 protected:
  Scenario scenario_ = ParseScenario(R"(
name: two
region: [[0, 0], [4, 0], [4, 3], [0, 3]]
interest:
  - {mean: [3.0, 2.0], sigma2: 0.5}
  - {mean: [1.0, 2.0], sigma2: 0.5}
avoid:
  - {mean: [1.0, 1.0], sigma2: 0.1, weight: 0.1}
robots:
  - {id: 3, start: [0.5, 0.5]}
  - {id: 7, start: [2.5, 0.5]}
)",
                                     "two");
  std::vector<ConvexPolygon> cells_{
      ConvexPolygon::FromVertices({Vec2(0, 0), Vec2(2, 0), Vec2(2, 3), Vec2(0, 3)}),
      ConvexPolygon::FromVertices({Vec2(2, 0), Vec2(4, 0), Vec2(4, 3), Vec2(2, 3)})};
  std::vector<RobotTrack> tracks_{{RobotId(3), {Vec2(0.5, 0.5), Vec2(1, 2)}},
                                  {RobotId(7), {Vec2(2.5, 0.5), Vec2(3, 2)}}};
};

TEST_F(SvgFigure, DrawsRegionCellsTracksMarkersAndNumbers) {
  FigureOptions options;
  options.title = "two";
  const std::string svg = RenderFigure(scenario_, cells_, tracks_, options);
  EXPECT_EQ(Count(svg, "class=\"region\""), 1);
  EXPECT_EQ(Count(svg, "class=\"cell\""), 2);
  EXPECT_EQ(Count(svg, "class=\"track\""), 2);
  EXPECT_EQ(Count(svg, "class=\"interest\""), 2);
  EXPECT_EQ(Count(svg, "class=\"avoid\""), 1);
  EXPECT_EQ(Count(svg, "class=\"start\""), 2);
  EXPECT_THAT(svg, HasSubstr(">3</text>"));
  EXPECT_THAT(svg, HasSubstr(">7</text>"));
  EXPECT_THAT(svg, HasSubstr("two  (k1 = 1, k2 = 1, 2 robots)"));
  EXPECT_EQ(Count(svg, "id=\"shading\""), 0);
}

TEST_F(SvgFigure, ShadingIsOpaqueAndClippedToTheRegion) {
  FigureOptions options;
  options.shading_cells = 20;
  const std::string svg = RenderFigure(scenario_, cells_, tracks_, options);
  EXPECT_THAT(svg, HasSubstr("clip-path=\"url(#region-clip)\""));
  EXPECT_GT(Count(svg, "<rect x="), 20);
  EXPECT_EQ(Count(svg, "fill-opacity"), 0);
}

}  // namespace
}  // namespace umbra::report
