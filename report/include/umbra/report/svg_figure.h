// figure.svg in the style of the paper's Fig. 3.
#pragma once

#include <string>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"
#include "umbra/core/scenario.h"

namespace umbra::report {

/// One robot's path for the figure.
struct RobotTrack {
  RobotId id;
  std::vector<Vec2> path;  ///< first = start, last = final position; non-empty
};

struct FigureOptions {
  int width_px = 720;
  /// Shade k1·φ1 - k2·φ2 on a grid of this many cells per side (0 = off).
  int shading_cells = 0;
  std::string title;
  /// Appended to the caption (the run's H, J and cumulative exposure).
  std::string note;
};

/// Red region outline, blue final Voronoi partition, black trajectories
/// overdrawn in shades of red where an observer sees them (φ2 on the path,
/// with a legend), ▽ at the interest means, △ at the avoid means, and the
/// robots' numbers.
/// The caption's note for a run: "H -3.556, seen 0.3120" (the team's
/// cumulative exposure Σ_i ∫φ2 dt), with ", J ..." when k3 > 0.
std::string RunNote(const Scenario& scenario, double h_final, double j_final,
                    double cumulative_exposure);

std::string RenderFigure(const Scenario& scenario, const std::vector<ConvexPolygon>& final_cells,
                         const std::vector<RobotTrack>& tracks, const FigureOptions& options);

}  // namespace umbra::report
