// A team of AgentCores (no DDS) stepped together, each on one-period-old
// states of the others, driving umbra-sim's HardwareModel (acceleration
// limits, expiring commands, walls, loss): what `umbra launch` does, without
// the transport's timing, so that a run is deterministic and fast.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "umbra/agent/agent_core.h"
#include "umbra/core/scenario.h"
#include "umbra/sim/hardware_model.h"

namespace umbra::test {

struct LockstepResult {
  bool converged = false;       ///< every agent KKT, certified, for 20 periods
  double time_s = 0.0;          ///< when it stopped, s
  std::vector<Vec2> positions;  ///< where the bridge's robots ended, m
  sim::SeparationRecord separations;
};

/// Runs until every agent reports KKT for 20 consecutive periods or
/// controller.max_time_s passes. `loss` is the bridge's command and pose loss.
/// `observe` (optional) sees every agent's step: time, robot index, output.
/// The robots (indices) in `dead_at_s` lose their agent at that time (0: it
/// never ran): from then on nobody hears them, and the bridge stops them
/// when their last command expires (they do not count for convergence).
using StepObserver = std::function<void(double, std::size_t, const agent::StepOutput&)>;

inline LockstepResult RunLockstepTeam(const Scenario& scenario, double loss = 0.0,
                                      std::uint64_t seed = 1, const StepObserver& observe = {},
                                      const std::map<std::size_t, double>& dead_at_s = {}) {
  struct Published {
    Vec2 position;
    agent::PeerMotion motion;
  };
  const double dt_s = scenario.controller.period_s();
  const std::size_t n = scenario.robots.size();
  sim::HardwareModel bridge(scenario, seed);
  bridge.SetLoss(loss, loss);
  std::vector<agent::AgentCore> agents;
  std::vector<Published> published;
  for (const RobotSpec& robot : scenario.robots) {
    agents.emplace_back(robot.id);
    agents.back().SetMission(scenario, 1, 0.0);
    published.push_back({robot.start, {}});
  }
  std::vector<std::optional<Vec2>> pose(n);
  int converged_steps = 0;
  const int substeps = static_cast<int>(std::round(scenario.hardware.rate_hz * dt_s));
  const int last_step = static_cast<int>(scenario.controller.max_time_s / dt_s);
  LockstepResult result;
  const auto is_dead = [&](std::size_t i, double now_s) {
    const auto death = dead_at_s.find(i);
    return death != dead_at_s.end() && now_s >= death->second;
  };
  int step = 1;
  for (; step <= last_step && converged_steps < 20; ++step) {
    const double now_s = step * dt_s;
    std::vector<Published> next = published;
    bool all_converged = true;
    for (std::size_t i = 0; i < n; ++i) {
      if (is_dead(i, now_s)) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i || is_dead(j, now_s)) continue;
        agent::PeerMotion motion = published[j].motion;
        motion.age_when_heard_s = dt_s;
        agents[i].HearPeer({scenario.robots[j].id, "", published[j].position,
                            static_cast<std::uint64_t>(step), 1, false, motion},
                           now_s);
      }
      const sim::SimRobot& robot = bridge.robots()[i];
      if (!bridge.DropPose()) agents[i].SetPose(robot.position, now_s, robot.velocity.norm(), 0.0);
      const std::optional<agent::StepOutput> out = agents[i].Step(now_s, 10.0);
      if (!out) {  // no pose yet (lost): it neither moves nor is converged
        all_converged = false;
        continue;
      }
      if (observe) observe(now_s, i, *out);
      all_converged =
          all_converged && out->control.projection.kkt && out->certified && out->released;
      bridge.OfferCommand(robot.id, out->velocity_mps, now_s, out->command_valid_s);
      next[i] = {out->position,
                 {out->terms.gradient, out->control.gradient_scale, robot.velocity.norm(), 0.0}};
    }
    published = next;
    for (int k = 1; k <= substeps; ++k) bridge.Step(now_s + k * dt_s / substeps, dt_s / substeps);
    converged_steps = all_converged ? converged_steps + 1 : 0;
  }
  result.converged = converged_steps >= 20;
  result.time_s = (step - 1) * dt_s;
  for (const sim::SimRobot& robot : bridge.robots()) result.positions.push_back(robot.position);
  result.separations = bridge.separations();
  return result;
}

}  // namespace umbra::test
