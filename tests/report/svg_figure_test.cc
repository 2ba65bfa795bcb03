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

// Robot 3 passes over the observer at (1, 1); robot 7 stays far from it.
TEST_F(SvgFigure, PathsAreShadedRedWhereTheObserverSeesThemWithALegend) {
  const std::vector<RobotTrack> tracks{
      {RobotId(3), {Vec2(0.2, 0.2), Vec2(1.0, 1.0), Vec2(1.8, 1.8)}},
      {RobotId(7), {Vec2(3.5, 0.5), Vec2(3.8, 2.5)}}};
  const std::string svg = RenderFigure(scenario_, cells_, tracks, FigureOptions{});
  EXPECT_EQ(Count(svg, "class=\"track\""), 2);
  // Both segments of robot 3 touch the peak's neighbourhood, robot 7's none.
  EXPECT_EQ(Count(svg, "class=\"seen\""), 1);
  EXPECT_THAT(svg, HasSubstr("seen: \u03c6\u2082 on the path, to "));
  EXPECT_EQ(Count(svg, "<rect x="), 8);  // the legend's shades
}

TEST_F(SvgFigure, PathsFarFromEveryObserverAreNotShaded) {
  const std::vector<RobotTrack> tracks{{RobotId(7), {Vec2(3.5, 0.5), Vec2(3.8, 2.5)}}};
  const std::string svg = RenderFigure(scenario_, cells_, tracks, FigureOptions{});
  EXPECT_EQ(Count(svg, "class=\"seen\""), 0);
  EXPECT_THAT(svg, ::testing::Not(HasSubstr("seen: ")));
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

namespace umbra::report {
namespace {

TEST(SvgFigureBodies, DrawsEachBodyToScaleAndABarAcrossEachContact) {
  const Scenario scenario = ParseScenario(R"(
region: [[0, 0], [4, 0], [4, 3], [0, 3]]
interest: [{mean: [2.0, 1.5], sigma2: 0.5}]
robot_radius_m: 0.5
robots:
  - {id: 1, start: [0.5, 0.5]}
  - {id: 2, start: [2.5, 0.5], radius_m: 0.25}
  - {id: 3, start: [3.5, 2.5]}
)",
                                          "bodies");
  // Robots 1 and 2 end touching: 0.75 m apart, radii 0.5 + 0.25.
  const std::vector<RobotTrack> tracks{{RobotId(1), {Vec2(0.5, 0.5), Vec2(1.5, 1.5)}},
                                       {RobotId(2), {Vec2(2.5, 0.5), Vec2(2.25, 1.5)}},
                                       {RobotId(3), {Vec2(3.5, 2.5), Vec2(3.4, 2.4)}}};
  FigureOptions options;
  options.width_px = 400;  // 4 m wide: 100 px per metre less the margins
  const std::string svg = RenderFigure(scenario, {}, tracks, options);
  EXPECT_EQ(Count(svg, "class=\"body\""), 3);
  EXPECT_EQ(Count(svg, "class=\"contact\""), 1);
  // The 0.25 m body is drawn half as wide as the 0.5 m ones.
  const auto radius_of = [&svg](std::size_t nth) {
    std::size_t at = 0;
    for (std::size_t k = 0; k <= nth; ++k) at = svg.find("class=\"body\"", at + 1);
    const std::size_t r = svg.find(" r=\"", at) + 4;
    return std::stod(svg.substr(r, svg.find('"', r) - r));
  };
  EXPECT_NEAR(radius_of(1), 0.5 * radius_of(0), 1e-6 * radius_of(0));
}

}  // namespace
}  // namespace umbra::report
