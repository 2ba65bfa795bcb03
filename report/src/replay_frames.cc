// replay.html's frames: the run resampled on one time grid and thinned.
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "markup.h"
#include "umbra/core/check.h"
#include "umbra/report/replay_html.h"

namespace umbra::report {
namespace {

// Two frame times closer than this are the same sample, s.
constexpr double kSameTime_s = 1e-9;

std::vector<double> SortedUnique(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  std::vector<double> out;
  for (double t : times) {
    if (out.empty() || t - out.back() > kSameTime_s) out.push_back(t);
  }
  return out;
}

}  // namespace

void ReplayOptions::Validate() const {
  ThrowUnless(max_frames >= 2, "ReplayOptions.max_frames", ">= 2", static_cast<double>(max_frames));
}

ReplayFrames ResampleFrames(const ReplayInput& input, std::size_t max_frames) {
  ReplayFrames frames;
  std::map<RobotId, std::vector<PoseRow>> tracks;
  for (const PoseRow& p : input.poses) tracks[p.id].push_back(p);
  std::vector<double> grid;
  for (const ObjectiveRow& o : input.objective) grid.push_back(o.t_s);
  double last_pose_s = -INFINITY;
  for (auto& [id, rows] : tracks) {
    frames.ids.push_back(id);
    std::stable_sort(rows.begin(), rows.end(),
                     [](const PoseRow& a, const PoseRow& b) { return a.t_s < b.t_s; });
    last_pose_s = std::max(last_pose_s, rows.back().t_s);
    if (input.objective.empty()) {
      for (const PoseRow& p : rows) grid.push_back(p.t_s);
    }
  }
  grid = SortedUnique(std::move(grid));
  if (!tracks.empty() && (grid.empty() || last_pose_s > grid.back() + kSameTime_s))
    grid.push_back(last_pose_s);
  std::vector<ObjectiveRow> objective = input.objective;
  std::stable_sort(objective.begin(), objective.end(),
                   [](const ObjectiveRow& a, const ObjectiveRow& b) { return a.t_s < b.t_s; });
  std::vector<std::size_t> next(frames.ids.size(), 0);  // per robot: first row after the frame
  std::size_t next_objective = 0;
  for (std::size_t k : internal::EvenIndices(grid.size(), max_frames)) {
    const double t = grid[k];
    frames.t_s.push_back(t);
    std::vector<std::optional<Vec2>> row;
    std::size_t r = 0;
    for (const auto& [id, rows] : tracks) {
      while (next[r] < rows.size() && rows[next[r]].t_s <= t + kSameTime_s) ++next[r];
      row.push_back(next[r] > 0 ? std::optional<Vec2>(rows[next[r] - 1].position) : std::nullopt);
      ++r;
    }
    frames.positions.push_back(std::move(row));
    while (next_objective < objective.size() && objective[next_objective].t_s <= t + kSameTime_s)
      ++next_objective;
    frames.h.push_back(next_objective > 0 ? std::optional<double>(objective[next_objective - 1].h)
                                          : std::nullopt);
  }
  return frames;
}

}  // namespace umbra::report
