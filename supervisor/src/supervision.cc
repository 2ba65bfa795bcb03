#include "umbra/supervisor/supervision.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <thread>

#include "umbra/core/path_exposure.h"
#include "umbra/core/simulation.h"
#include "umbra/report/exit_codes.h"
#include "umbra/report/run_summary.h"

namespace umbra::supervisor {
namespace {

bool Live(const AgentRecord& r, double now_s, double stale_s, std::uint32_t version) {
  return r.alive && now_s - r.heard_s <= stale_s && r.mission_version == version;
}

// The positions H is evaluated at: every robot of the mission whose agent is
// live, plus those whose agent has not reported yet (at their last pose, or
// their start), so H covers the whole team from the first row; robots whose
// agent died or went stale leave the team.
std::vector<std::pair<RobotId, Vec2>> TeamPositions(const Scenario& scenario,
                                                    const std::map<RobotId, Vec2>& poses,
                                                    const std::map<RobotId, AgentRecord>& agents,
                                                    double now_s, double stale_s,
                                                    std::uint32_t version) {
  std::vector<std::pair<RobotId, Vec2>> team;
  for (const RobotSpec& r : scenario.robots) {
    const auto agent = agents.find(r.id);
    if (agent != agents.end() && !Live(agent->second, now_s, stale_s, version)) continue;
    const auto pose = poses.find(r.id);
    team.emplace_back(r.id, pose != poses.end() ? pose->second : r.start);
  }
  return team;
}

// Rows carry seconds since supervision started (start_s on the monitor's
// clock), as objective.csv and events.csv do; samples from the start-up hold
// before it get negative times.
// Cumulative exposure counts from t = 0, as in umbra simulate.
void Record(TeamMonitor& monitor, double start_s, report::RunDirectory* run,
            SupervisionResult& result, std::map<RobotId, std::size_t>& track_index,
            const std::map<RobotId, std::size_t>& robot_index, PathExposure& exposure) {
  for (const PoseSample& p : monitor.DrainPoses()) {
    auto [it, inserted] = track_index.emplace(p.id, result.tracks.size());
    if (inserted) result.tracks.push_back({p.id, {}});
    result.tracks[it->second].path.push_back(p.position);
    if (run) run->AppendPose(p.t_s - start_s, p.id, p.position);
    const auto robot = robot_index.find(p.id);
    if (robot != robot_index.end() && p.t_s >= start_s)
      exposure.Sample(robot->second, p.t_s - start_s, p.position);
  }
  const std::vector<AgentRecord> states = monitor.DrainStates();
  if (!run) return;
  for (const AgentRecord& s : states) {
    run->AppendState(s.heard_s - start_s, {s.id, s.position, s.velocity_mps, s.mass1, s.mass2,
                                           s.direction_m, s.converged, s.kkt, s.seq});
  }
}

}  // namespace

bool TeamConverged(const std::map<RobotId, AgentRecord>& agents, double now_s, double stale_s,
                   std::uint32_t mission_version, std::size_t expected, bool exact) {
  std::size_t live = 0;
  for (const auto& [id, r] : agents) {
    if (!Live(r, now_s, stale_s, mission_version)) continue;
    if (!r.converged) return false;
    ++live;
  }
  return live > 0 && (exact ? live == expected : live >= expected);
}

namespace {

// A new mission version from here on: published, recorded, announced.
void TakeMission(MissionChange next, double t_s, TeamMonitor& monitor, report::RunDirectory* run,
                 const SupervisionOptions& options, Scenario& scenario, CoverageProblem& problem,
                 PathExposure& exposure, std::uint32_t& mission_version,
                 SupervisionResult& result) {
  scenario = std::move(next.scenario);
  problem = MakeProblem(scenario);
  exposure.SetDensity(problem.avoid);
  if (next.heard_version == 0) {
    ++mission_version;
    monitor.PublishMission(scenario, mission_version, 0);  // start at once, from where they are
  } else {
    mission_version = next.heard_version;
  }
  result.missions.emplace_back(t_s, mission_version);
  if (run) run->RecordMission(mission_version, t_s, ScenarioToYaml(scenario));
  if (options.on_mission) options.on_mission(scenario, mission_version, t_s);
}

}  // namespace

int RunExitCode(const SupervisionResult& result) {
  if (result.converged) return report::kConverged;
  return result.coincident.empty() ? report::kNotConverged : report::kSingular;
}

bool ReportSingular(const char* verb, const SupervisionResult& result) {
  if (result.coincident.empty()) return false;
  std::fprintf(
      stderr, "umbra %s: singular: %s\n", verb,
      report::SingularMessage(result.coincident, result.singular_time_s.value_or(0.0)).c_str());
  return true;
}

std::vector<std::pair<RobotId, RobotId>> CoincidentPointRobots(
    const Scenario& scenario, const std::map<RobotId, Vec2>& poses) {
  const double coincide_m = kCoincidentFraction * scenario.region.Diameter();
  std::vector<std::pair<RobotId, Vec2>> points;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const auto pose = poses.find(scenario.robots[i].id);
    if (pose != poses.end() && scenario.RadiusOf(i) <= 0.0) points.emplace_back(*pose);
  }
  std::vector<std::pair<RobotId, RobotId>> met;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      if ((points[i].second - points[j].second).norm() <= coincide_m)
        met.emplace_back(std::min(points[i].first, points[j].first),
                         std::max(points[i].first, points[j].first));
    }
  }
  std::sort(met.begin(), met.end());
  return met;
}

SupervisionResult Supervise(const Scenario& first_scenario, std::uint32_t first_version,
                            TeamMonitor& monitor, report::RunDirectory* run,
                            const SupervisionOptions& options, const std::atomic<bool>& stop,
                            const std::function<void(const Tick&)>& on_tick) {
  SupervisionResult result;
  Scenario scenario = first_scenario;
  std::uint32_t mission_version = first_version;
  CoverageProblem problem = MakeProblem(scenario);
  result.missions.emplace_back(0.0, mission_version);
  if (run) run->RecordMission(mission_version, 0.0, ScenarioToYaml(scenario));
  if (options.on_mission) options.on_mission(scenario, mission_version, 0.0);
  std::vector<Vec2> starts;
  for (const RobotSpec& r : scenario.robots) starts.push_back(r.start);
  const Evaluation initial = Evaluate(problem, starts);
  result.h_initial = result.h_final = initial.H;
  result.j_initial = result.j_final = initial.J;
  std::map<RobotId, std::size_t> robot_index;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) robot_index[scenario.robots[i].id] = i;
  PathExposure exposure(problem.avoid, scenario.robots.size());
  std::size_t expected = options.expected_agents ? options.expected_agents : scenario.robots.size();
  std::map<RobotId, std::size_t> track_index;
  const double start_s = monitor.NowS();
  result.startup_s = start_s;
  double converged_since_s = -1.0;
  auto next_tick = std::chrono::steady_clock::now();
  while (!stop) {
    const double now_s = monitor.NowS();
    result.time_s = now_s - start_s;
    if (options.expected_now) expected = options.expected_now();
    Record(monitor, start_s, run, result, track_index, robot_index, exposure);
    if (options.next_mission) {
      if (std::optional<MissionChange> next = options.next_mission()) {
        TakeMission(std::move(*next), result.time_s, monitor, run, options, scenario, problem,
                    exposure, mission_version, result);
        converged_since_s = -1.0;
      }
    }
    result.agents = monitor.Agents();
    const std::map<RobotId, Vec2> poses = monitor.LatestPoses();
    if (auto met = CoincidentPointRobots(scenario, poses); !met.empty()) {
      result.coincident = std::move(met);
      result.singular_time_s = result.time_s;
      break;  // as simulate: a pile-up is reported, not run to max_time_s
    }
    std::vector<Vec2> positions;
    LiveFrame frame;
    for (const auto& [id, x] :
         TeamPositions(scenario, poses, result.agents, now_s, options.stale_s, mission_version)) {
      positions.push_back(x);
      frame.team.push_back(id);
    }
    double max_direction_m = 0.0;
    std::size_t live = 0, converged = 0;
    for (const auto& [id, r] : result.agents) {
      if (!Live(r, now_s, options.stale_s, mission_version)) continue;
      ++live;
      converged += r.converged;
      max_direction_m = std::max(max_direction_m, r.direction_m);
    }
    std::optional<Evaluation> evaluation;
    if (!positions.empty()) {
      const Evaluation& e = evaluation.emplace(Evaluate(problem, positions));
      result.h_final = e.H;
      result.j_final = e.J;
      if (run)
        run->AppendObjective(result.time_s, e.H, e.coverage, e.exposure, e.point_exposure, e.J);
      result.final_cells.clear();
      for (const AgentTerms& a : e.agents) result.final_cells.push_back(a.cell);
    }
    if (run) run->Flush();
    if (options.progress) {
      std::fprintf(stderr,
                   "\r[%s] t %7.1f s  live %zu/%zu  converged %zu  H %.8g  max|d| %.2e m   ",
                   options.label.c_str(), result.time_s, live, expected, converged, result.h_final,
                   max_direction_m);
    }
    const bool team_converged = TeamConverged(result.agents, now_s, options.stale_s,
                                              mission_version, expected, options.exact_expected);
    if (options.on_frame) {
      frame.t_s = result.time_s;
      frame.now_s = now_s;
      frame.stale_s = options.stale_s;
      frame.mission_version = mission_version;
      frame.live = live;
      frame.expected = expected;
      frame.team_converged = team_converged;
      frame.agents = &result.agents;
      frame.poses = &poses;
      frame.evaluation = evaluation ? &*evaluation : nullptr;
      options.on_frame(frame);
    }
    if (on_tick) on_tick({result.time_s, team_converged});
    const bool may_finish = !options.may_finish || options.may_finish();
    if (team_converged && may_finish) {
      if (converged_since_s < 0) converged_since_s = now_s;
      if (now_s - converged_since_s >= options.hold_s) {
        result.converged = true;
        break;
      }
    } else {
      converged_since_s = -1.0;
    }
    if (result.time_s >= options.max_time_s) break;
    next_tick += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options.tick_s));
    std::this_thread::sleep_until(next_tick);  // the loop's period, not a synchronisation
  }
  result.interrupted = stop.load();
  if (options.progress) std::fprintf(stderr, "\n");
  Record(monitor, start_s, run, result, track_index, robot_index, exposure);
  result.cumulative_exposure.clear();
  for (std::size_t i = 0; i < scenario.robots.size(); ++i)
    result.cumulative_exposure.push_back(exposure.cumulative(i));
  if (run) run->Flush();
  result.final_positions = monitor.LatestPoses();
  result.final_version = mission_version;
  return result;
}

}  // namespace umbra::supervisor
