// replay.html: a self-contained animated replay of a run (the paper's
// "companion video"). One file, no network: the frames are embedded as JSON and
// drawn by vanilla JavaScript on canvases.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"
#include "umbra/core/scenario.h"
#include "umbra/report/run_directory.h"

namespace umbra::report {

/// One row of trajectory.csv: robot `id` was at `position` (metres) at `t_s`.
struct PoseRow {
  double t_s = 0.0;
  RobotId id;
  Vec2 position = Vec2::Zero();
};

/// One row of objective.csv: H (Eq. 1) at `t_s`.
struct ObjectiveRow {
  double t_s = 0.0;
  double h = 0.0;
};

/// What a replay is made from, in any order.
struct ReplayInput {
  std::vector<PoseRow> poses;
  std::vector<ObjectiveRow> objective;
};

struct ReplayOptions {
  /// At most this many frames are embedded (>= 2); longer runs are decimated
  /// evenly, keeping the first and last frame.
  std::size_t max_frames = 2000;
  /// The page's heading; empty means the scenario's name.
  std::string title;

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// The run resampled on a common time grid.
struct ReplayFrames {
  std::vector<RobotId> ids;  ///< every robot that has a pose, ascending
  std::vector<double> t_s;   ///< frame times, ascending
  /// positions[f][r]: robot ids[r] at t_s[f], its last known pose at or before
  /// that time; nullopt before its first pose.
  std::vector<std::vector<std::optional<Vec2>>> positions;
  /// H at t_s[f]: the last objective row at or before it; nullopt before the first.
  std::vector<std::optional<double>> h;
};

/// Resamples the poses on the objective's times (on the poses' own times when
/// there is no objective row), adding the last pose time when it comes later,
/// then keeps at most `max_frames` of them, evenly spaced in index, first and
/// last included. Empty input gives no frames. Precondition: max_frames >= 2.
ReplayFrames ResampleFrames(const ReplayInput& input, std::size_t max_frames);

/// The HTML page: region, interest (▽) and avoid (△) means, the Voronoi cells
/// of the current frame (computed in the page by half-plane clipping), the
/// trajectories so far, play/pause, a time slider (a URL hash `#t=F` with F in
/// [0, 1] sets it on load and keeps the replay paused) and H(t) with a marker.
/// The body carries data-robots and data-frames; the page writes uncaught
/// script errors into the body's data-errors. Throws std::invalid_argument
/// when `options` is invalid.
std::string RenderReplay(const Scenario& scenario, const ReplayInput& input,
                         const ReplayOptions& options);

/// Reads trajectory.csv (`t,id,x,y`) and objective.csv (`t,H,...`) of a run
/// directory. Lines that do not parse (a run killed mid-row) are skipped.
/// Throws std::runtime_error naming a file that is missing or has no header.
ReplayInput ReadReplayInput(const std::filesystem::path& run_dir);

/// Reads the run's trajectory.csv and objective.csv (flush them first) and
/// writes replay.html into the run directory atomically. Throws
/// std::runtime_error when a file cannot be read or written.
void WriteReplay(const RunDirectory& run, const Scenario& scenario,
                 const ReplayOptions& options = {});

}  // namespace umbra::report
