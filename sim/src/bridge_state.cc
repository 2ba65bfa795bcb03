#include "umbra/sim/bridge_state.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

namespace umbra::sim {

BridgeState LoadBridgeState(const std::filesystem::path& file) {
  BridgeState loaded;
  std::ifstream in(file);
  if (!in) return loaded;
  const nlohmann::json state = nlohmann::json::parse(in, nullptr, false);
  if (!state.is_object() || !state.contains("positions") || !state["positions"].is_object()) {
    spdlog::warn("ignoring unreadable state file {}", file.string());
    return loaded;
  }
  if (state.contains("min_separation_m") && state["min_separation_m"].is_number() &&
      state.contains("overlaps") && state["overlaps"].is_number_unsigned()) {
    loaded.separations = SeparationRecord{state["min_separation_m"].get<double>(),
                                          state["overlaps"].get<std::uint64_t>()};
  }
  for (const auto& [id, xy] : state["positions"].items()) {
    if (xy.is_array() && xy.size() == 2 && xy[0].is_number() && xy[1].is_number()) {
      loaded.positions_m[RobotId(std::atoi(id.c_str()))] =
          Vec2(xy[0].get<double>(), xy[1].get<double>());
    }
  }
  if (state.contains("headings") && state["headings"].is_object()) {
    for (const auto& [id, heading] : state["headings"].items()) {
      if (heading.is_number())
        loaded.headings_rad[RobotId(std::atoi(id.c_str()))] = heading.get<double>();
    }
  }
  spdlog::info("resuming {} robots from {}", loaded.positions_m.size(), file.string());
  return loaded;
}

void SaveBridgeState(const std::filesystem::path& file, const BridgeState& state) {
  if (file.empty()) return;
  nlohmann::json positions = nlohmann::json::object();
  for (const auto& [id, p] : state.positions_m) positions[id.ToString()] = {p.x(), p.y()};
  nlohmann::json headings = nlohmann::json::object();
  for (const auto& [id, h] : state.headings_rad) headings[id.ToString()] = h;
  const SeparationRecord record = state.separations.value_or(SeparationRecord{});
  const nlohmann::json json = {{"positions", positions},
                               {"headings", headings},
                               {"min_separation_m", record.min_separation_m},
                               {"overlaps", record.overlaps}};
  const std::filesystem::path temporary = file.string() + ".tmp";
  std::ofstream(temporary) << json.dump() << '\n';
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
}

void ReportOverlaps(const std::vector<OverlapEvent>& overlaps,
                    const std::filesystem::path& events_file) {
  if (overlaps.empty()) return;
  std::ofstream events;
  if (!events_file.empty()) events.open(events_file, std::ios::app);
  const double unix_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  for (const OverlapEvent& o : overlaps) {
    spdlog::error("bodies of robots {} and {} overlap by {:.6f} m", o.a.value(), o.b.value(),
                  -o.gap_m);
    if (events)
      events << std::fixed << unix_s << ',' << o.a.value() << ',' << o.b.value() << ',' << o.gap_m
             << '\n';
  }
}

}  // namespace umbra::sim
