#include "team_start.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>

#include "umbra/core/team_timing.h"
#include "umbra/transport/convert.h"

namespace umbra::supervisor {

void HoldTeam(TeamMonitor& monitor, const Scenario& scenario, std::uint32_t version) {
  constexpr double kHour_s = 3600.0;
  monitor.PublishMission(scenario, version,
                         transport::NowNs() + static_cast<std::int64_t>(kHour_s * 1e9));
}

TeamStart StartTogether(const Scenario& scenario, TeamMonitor& monitor, std::uint32_t holding,
                        const TeamStartOptions& options, const std::atomic<bool>& stop) {
  const auto begin = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  const std::size_t expected = options.expected ? options.expected : scenario.robots.size();
  const std::size_t robots = scenario.robots.size();
  const double deadline_s = options.deadline_s.value_or(TeamTiming::kTeamStartDeadline.For(robots));
  const double delay_s = options.delay_s.value_or(TeamTiming::kStartDelay.For(robots));
  std::size_t heard = 0;
  std::size_t posed = 0;
  while (!stop && elapsed_s() < deadline_s) {
    const std::map<RobotId, AgentRecord> agents = monitor.Agents();
    const std::map<RobotId, Vec2> poses = monitor.LatestPoses();
    heard = posed = 0;
    for (const RobotSpec& robot : scenario.robots) {
      const auto agent = agents.find(robot.id);
      heard += agent != agents.end() && agent->second.mission_version == holding;
      posed += poses.count(robot.id);
    }
    if (heard >= expected && posed >= expected) break;
    if (options.on_tick) options.on_tick();
    std::this_thread::sleep_for(
        std::chrono::milliseconds(50));  // polling interval, not synchronisation
  }
  if (heard < expected || posed < expected) {
    spdlog::warn("starting with {} of {} agents and {} of {} poses heard after {:.1f} s", heard,
                 expected, posed, expected, elapsed_s());
  } else {
    spdlog::info("all {} agents and their poses heard after {:.1f} s; starting in {:.1f} s", heard,
                 elapsed_s(), delay_s);
  }
  const TeamStart start{holding, transport::NowNs() + static_cast<std::int64_t>(delay_s * 1e9)};
  monitor.PublishMission(scenario, start.version, start.start_ns);
  return start;
}

}  // namespace umbra::supervisor
