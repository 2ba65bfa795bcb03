#include "umbra/report/run_summary.h"

#include <cstdio>

#include "umbra/report/json_encoding.h"

namespace umbra::report {
namespace {

nlohmann::json Pairs(const std::vector<std::pair<RobotId, RobotId>>& pairs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [a, b] : pairs) out.push_back({a.value(), b.value()});
  return out;
}

template <class T>
void SetIf(nlohmann::json& out, const char* key, const std::optional<T>& value) {
  if (value) out[key] = *value;
}

nlohmann::json AgentToJson(const AgentRunSummary& a) {
  nlohmann::json out = {{"id", a.id.value()},
                        {"radius_m", a.radius_m},
                        {"start", ToJson(a.start)},
                        {"final", a.final_position ? ToJson(*a.final_position) : nullptr},
                        {"kkt", a.kkt}};
  nlohmann::json contacts = nlohmann::json::array();
  for (RobotId id : a.contacts) contacts.push_back(id.value());
  out["contacts"] = contacts;
  SetIf(out, "converged", a.converged);
  SetIf(out, "active_edges", a.active_edges);
  SetIf(out, "multipliers", a.multipliers);
  SetIf(out, "constraints", a.constraints);
  SetIf(out, "normalized_direction_m", a.normalized_direction_m);
  SetIf(out, "cumulative_exposure", a.cumulative_exposure);
  SetIf(out, "guid", a.guid);
  SetIf(out, "alive", a.alive);
  SetIf(out, "pid", a.pid);
  return out;
}

}  // namespace

nlohmann::json RunSummary::ToJson() const {
  nlohmann::json agents_json = nlohmann::json::array();
  for (const AgentRunSummary& a : agents) agents_json.push_back(AgentToJson(a));
  nlohmann::json out = {{"scenario", scenario},
                        {"mode", mode},
                        {"outcome", outcome},
                        {"converged", converged},
                        {"interrupted", interrupted},
                        {"time_s", time_s},
                        {"steps", steps},
                        {"H_initial", h_initial},
                        {"H_final", h_final},
                        {"path_exposure_weight", path_exposure_weight},
                        {"J_initial", j_initial},
                        {"J_final", j_final},
                        {"cumulative_exposure", cumulative_exposure},
                        {"contacts", Pairs(contacts)},
                        {"agents", agents_json}};
  SetIf(out, "wall_time_s", wall_time_s);
  SetIf(out, "startup_s", startup_s);
  SetIf(out, "min_separation_m", min_separation_m);
  SetIf(out, "overlaps", overlaps);
  if (missions) {
    nlohmann::json list = nlohmann::json::array();
    for (const MissionVersionRecord& m : *missions) {
      list.push_back({{"t", m.t_s},
                      {"version", m.version},
                      {"file", "missions/v" + std::to_string(m.version) + ".yaml"}});
    }
    out["missions"] = list;
  }
  if (outcome == "singular") {
    out["coincident"] = Pairs(coincident);
    SetIf(out, "singular_time_s", singular_time_s);
  }
  for (const auto& [key, value] : launch.items()) out[key] = value;
  return out;
}

std::string SingularMessage(const std::vector<std::pair<RobotId, RobotId>>& pairs, double t_s) {
  std::string robots;
  for (const auto& [a, b] : pairs)
    robots += (robots.empty() ? "" : ", ") + a.ToString() + " and " + b.ToString();
  char when[64];
  std::snprintf(when, sizeof(when), "%.2f", t_s);
  return "robots " + robots + " met on one point at t = " + when +
         " s (point robots, radius 0: the paper's flow may bring robots together, Sec. VII); give "
         "the robots a body with robot_radius_m or radius_m to prevent it";
}

}  // namespace umbra::report
