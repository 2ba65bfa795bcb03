#include "live_dashboard.h"

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "scenario_watch.h"
#include "umbra/core/contact_safety.h"
#include "umbra/dashboard/page.h"
#include "umbra/report/json_encoding.h"
#include "umbra/transport/convert.h"

namespace umbra::supervisor {
namespace {

using nlohmann::json;

json Components(const GaussianMixture& mixture) {
  json out = json::array();
  for (const GaussianComponent& g : mixture.components) {
    const Eigen::Matrix2d& s = g.covariance;
    out.push_back({{"mean", report::ToJson(g.mean)},
                   {"cov", {s(0, 0), s(0, 1), s(1, 1)}},
                   {"weight", g.weight}});
  }
  return out;
}

// live; lost (silent for longer than stale_s, or its writer gone: out of
// the team's H either way); stale (heard, but on another mission version);
// waiting (never heard).
std::string StateOf(const AgentRecord* agent, const LiveFrame& frame) {
  if (agent == nullptr) return "waiting";
  if (!agent->alive || frame.now_s - agent->heard_s > frame.stale_s) return "lost";
  if (agent->mission_version != frame.mission_version) return "stale";
  return "live";
}

json OrNull(double value, bool known) { return known ? json(value) : json(nullptr); }

}  // namespace

LiveDashboard::LiveDashboard(const dashboard::ServerOptions& options, TeamMonitor& monitor,
                             std::atomic<bool>& stop, bool control)
    : monitor_(monitor), stop_(stop), control_(control) {
  server_ = std::make_unique<dashboard::Server>(
      options, dashboard::Page(),
      [this](std::string_view verb, std::string_view body) { return OnControl(verb, body); });
  const std::string url = server_->url();
  std::fprintf(stderr, "dashboard: %s\n",
               control ? url.c_str() : url.substr(0, url.find('?')).c_str());
}

LiveDashboard::~LiveDashboard() = default;

void LiveDashboard::OnMission(const Scenario& scenario, std::uint32_t version, double t_s) {
  auto kept = std::make_shared<const Scenario>(scenario);
  json robots = json::array();
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    robots.push_back({{"id", scenario.robots[i].id.value()}, {"r", scenario.RadiusOf(i)}});
  }
  const json mission = {{"name", scenario.name},
                        {"version", version},
                        {"region", report::ToJson(scenario.region)},
                        {"k1", scenario.k1},
                        {"k2", scenario.k2},
                        {"interest", Components(scenario.interest)},
                        {"avoid", Components(scenario.avoid)},
                        {"robots", robots},
                        {"touching", TouchingGap_m(scenario)}};
  {
    std::lock_guard lock(mutex_);
    scenario_ = kept;
  }
  server_->PublishMission(mission.dump());
  OnEvent(t_s, "mission version " + std::to_string(version) + " (" + scenario.name + ", " +
                   std::to_string(scenario.robots.size()) + " robots)");
}

std::optional<Scenario> LiveDashboard::TakeMissionChange() {
  std::lock_guard lock(mutex_);
  std::optional<Scenario> change;
  change.swap(pending_mission_);
  return change;
}

namespace {

// {"mean": [x, y], "cov": [sxx, sxy, syy], "weight": w} each; throws
// std::invalid_argument naming the entry.
std::vector<GaussianComponent> ComponentsFrom(const json& list, const std::string& field) {
  if (!list.is_array()) throw std::invalid_argument("\"" + field + "\" must be a list");
  std::vector<GaussianComponent> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const json& g = list[k];
    const std::string where = field + "[" + std::to_string(k) + "]";
    const auto numbers = [&](const char* key, std::size_t n) {
      if (!g.is_object() || !g.contains(key) || !g[key].is_array() || g[key].size() != n) {
        throw std::invalid_argument(where + "." + key + " must be a list of " + std::to_string(n) +
                                    " numbers");
      }
      for (const json& v : g[key]) {
        if (!v.is_number()) throw std::invalid_argument(where + "." + key + " must hold numbers");
      }
      return g[key];
    };
    GaussianComponent c;
    const json mean = numbers("mean", 2), cov = numbers("cov", 3);
    c.mean = Vec2(mean[0].get<double>(), mean[1].get<double>());
    c.covariance << cov[0].get<double>(), cov[1].get<double>(), cov[1].get<double>(),
        cov[2].get<double>();
    if (!g.contains("weight") || !g["weight"].is_number())
      throw std::invalid_argument(where + ".weight must be a number");
    c.weight = g["weight"].get<double>();
    out.push_back(c);
  }
  return out;
}

}  // namespace

// POST /api/mission {"k1", "k2", "interest", "avoid"} (each optional): the
// current mission with those replaced, validated as a YAML mission; the team
// takes it at the supervisor's next tick.
dashboard::Reply LiveDashboard::OnMissionEdit(const json& request) {
  std::lock_guard lock(mutex_);
  if (!scenario_) return {409, R"({"error":"no mission yet"})"};
  Scenario edited = *scenario_;
  try {
    for (const char* key : {"k1", "k2"}) {
      if (!request.contains(key)) continue;
      if (!request[key].is_number())
        throw std::invalid_argument(std::string(key) + " must be a number");
      (std::string_view(key) == "k1" ? edited.k1 : edited.k2) = request[key].get<double>();
    }
    if (request.contains("interest"))
      edited.interest.components = ComponentsFrom(request["interest"], "interest");
    if (request.contains("avoid"))
      edited.avoid.components = ComponentsFrom(request["avoid"], "avoid");
    pending_mission_ = Redeployed(std::move(edited), *scenario_, seen_at_);
  } catch (const std::exception& e) {
    return {400, json{{"error", e.what()}}.dump()};
  }
  return {202, R"({"done":"the team takes the new mission at the next tick"})"};
}

void LiveDashboard::OnEventRow(const std::string& csv_row) {
  const std::size_t comma = csv_row.find(',');
  char* end = nullptr;
  const double t_s = std::strtod(csv_row.c_str(), &end);
  if (comma == std::string::npos || end != csv_row.c_str() + comma) return OnEvent(0.0, csv_row);
  std::string text = csv_row.substr(comma + 1);
  for (char& c : text) c = c == ',' ? ' ' : c;
  OnEvent(t_s, text);
}

void LiveDashboard::OnEvent(double t_s, const std::string& text) {
  server_->PublishEvent(json{{"t", t_s}, {"text", text}}.dump());
}

void LiveDashboard::OnFrame(const LiveFrame& frame) {
  std::shared_ptr<const Scenario> scenario;
  {
    std::lock_guard lock(mutex_);
    scenario = scenario_;
  }
  if (!scenario || frame.agents == nullptr || frame.poses == nullptr) return;
  std::map<RobotId, const ConvexPolygon*> cells;
  if (frame.evaluation != nullptr) {
    for (std::size_t k = 0; k < frame.team.size() && k < frame.evaluation->agents.size(); ++k) {
      cells[frame.team[k]] = &frame.evaluation->agents[k].cell;
    }
  }
  json robots = json::array();
  std::map<RobotId, Vec2> seen_at;
  for (std::size_t i = 0; i < scenario->robots.size(); ++i) {
    const RobotId id = scenario->robots[i].id;
    const auto a = frame.agents->find(id);
    const AgentRecord* agent = a == frame.agents->end() ? nullptr : &a->second;
    const auto pose = frame.poses->find(id);
    const Vec2 at = pose != frame.poses->end() ? pose->second
                    : agent                    ? agent->position
                                               : scenario->robots[i].start;
    const auto cell = cells.find(id);
    if (pose != frame.poses->end() || agent) seen_at[id] = at;
    robots.push_back(
        {{"id", id.value()},
         {"x", at.x()},
         {"y", at.y()},
         {"r", scenario->RadiusOf(i)},
         {"state", StateOf(agent, frame)},
         {"converged", agent != nullptr && agent->converged},
         {"d", OrNull(agent ? agent->direction_m : 0.0, agent != nullptr)},
         {"heard_ago", OrNull(agent ? frame.now_s - agent->heard_s : 0.0, agent != nullptr)},
         {"version", agent ? json(agent->mission_version) : json(nullptr)},
         {"contacts", agent ? json(agent->contacts) : json::array()},
         {"restarts", restarts_.contains(id) ? restarts_.at(id) : 0},
         {"cell", cell == cells.end() ? json(nullptr) : report::ToJson(*cell->second)}});
  }
  const Evaluation* e = frame.evaluation;
  const json out = {{"t", frame.t_s},
                    {"stamp_unix_s", 1e-9 * static_cast<double>(transport::NowNs())},
                    {"version", frame.mission_version},
                    {"H", e ? e->H : 0.0},
                    {"coverage_term", e ? scenario->k1 * e->coverage : 0.0},
                    {"exposure_term", e ? -scenario->k2 * e->exposure : 0.0},
                    {"live", frame.live},
                    {"expected", frame.expected},
                    {"converged", frame.team_converged},
                    {"robots", robots}};
  server_->PublishFrame(out.dump());
  if (e) KeepHistory(frame.t_s, e->H, scenario->k1 * e->coverage, -scenario->k2 * e->exposure);
  {
    std::lock_guard lock(mutex_);
    seen_at_ = std::move(seen_at);
  }
  NoteChanges(frame);
}

// Rows at least history_step_s_ apart; when there are kHistoryRows, every
// other one goes and the step doubles, so a long run keeps its whole curve.
// The page fetches it (GET /api/history) once it connects; kept once a second.
void LiveDashboard::KeepHistory(double t_s, double h, double coverage_term, double exposure_term) {
  constexpr std::size_t kHistoryRows = 2000;
  if (!history_.empty() && t_s - history_.back()[0] < history_step_s_) return;
  history_.push_back({t_s, h, coverage_term, exposure_term});
  if (history_.size() >= kHistoryRows) {
    std::vector<std::array<double, 4>> halved;
    for (std::size_t k = 0; k < history_.size(); k += 2) halved.push_back(history_[k]);
    history_ = std::move(halved);
    history_step_s_ *= 2.0;
  }
  if (t_s - history_kept_at_s_ < 1.0 && history_kept_at_s_ >= 0.0) return;
  history_kept_at_s_ = t_s;
  server_->Keep("history", json(history_).dump());
}

// Events for the page: an agent lost, back, restarted (a new writer), and the
// team's convergence.
void LiveDashboard::NoteChanges(const LiveFrame& frame) {
  for (const auto& [id, agent] : *frame.agents) {
    const std::string state = StateOf(&agent, frame);
    std::string& shown = state_of_[id];
    std::string& writer = writer_of_[id];
    if (!writer.empty() && writer != agent.writer_guid) {
      ++restarts_[id];
      OnEvent(frame.t_s, "robot " + id.ToString() + " restarted");
    }
    writer = agent.writer_guid;
    if (shown != state) {
      if (state == "lost" || state == "stale")
        OnEvent(frame.t_s, "robot " + id.ToString() + " " + state);
      if (state == "live" && !shown.empty()) OnEvent(frame.t_s, "robot " + id.ToString() + " back");
      shown = state;
    }
  }
  if (frame.team_converged != converged_shown_) {
    converged_shown_ = frame.team_converged;
    OnEvent(frame.t_s, frame.team_converged ? "team converged" : "team moving");
  }
}

dashboard::Reply LiveDashboard::OnControl(std::string_view verb, std::string_view body) {
  if (!control_) return {403, R"({"error":"this dashboard only watches the team"})"};
  const json request = json::parse(body, nullptr, false);
  if (request.is_discarded() || !request.is_object())
    return {400, R"({"error":"the body must be a JSON object"})"};
  if (verb == "command") return OnCommand(request);
  if (verb == "mission") return OnMissionEdit(request);
  return {404, R"({"error":"no such control; use /api/command or /api/mission"})"};
}

// POST /api/command {"action": "pause" | "resume" | "stop", "robot": id or 0}.
// "stop" ends the run (as Ctrl-C does); pause and resume go to the agents.
dashboard::Reply LiveDashboard::OnCommand(const json& request) {
  if (!request.contains("action") || !request["action"].is_string()) {
    return {400, R"({"error":"the body must be a JSON object with a string \"action\""})"};
  }
  const std::string action = request["action"].get<std::string>();
  const json robot_field = request.value("robot", json(0));
  if (!robot_field.is_number_integer())
    return {400, R"({"error":"\"robot\" must be an integer id, or 0 for all"})"};
  const int robot = robot_field.get<int>();
  {
    std::lock_guard lock(mutex_);
    bool known = robot == 0;
    for (const RobotSpec& r : scenario_ ? scenario_->robots : std::vector<RobotSpec>{})
      known |= r.id.value() == robot;
    if (!known)
      return {400, json{{"error", "no robot " + std::to_string(robot) + " in the mission"}}.dump()};
  }
  if (action == "stop") {
    stop_ = true;
    return {200, R"({"done":"the run stops"})"};
  }
  if (action != "pause" && action != "resume") {
    return {400, json{{"error", "unknown action '" + action + "' (pause, resume, stop)"}}.dump()};
  }
  monitor_.SendCommand(
      action == "pause" ? transport::CommandKind::kPause : transport::CommandKind::kResume, robot,
      std::chrono::milliseconds(200));
  return {200, json{{"done", action}, {"robot", robot}}.dump()};
}

}  // namespace umbra::supervisor
