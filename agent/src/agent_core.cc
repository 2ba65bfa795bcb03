#include "umbra/agent/agent_core.h"

#include "umbra/core/voronoi.h"

namespace umbra::agent {

bool AgentCore::SetMission(const Scenario& scenario, std::uint32_t version) {
  if (scenario_ && version <= mission_version_) return false;
  std::optional<std::size_t> index;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    if (scenario.robots[i].id == self_) index = i;
  }
  if (!index) return false;
  scenario_ = scenario;
  problem_ = MakeProblem(scenario);
  mission_version_ = version;
  max_speed_mps_ = scenario.MaxSpeedOf(*index);
  peers_ = PeerTable(self_);
  return true;
}

void AgentCore::SetPose(const Vec2& position, double now_s) {
  pose_ = position;
  pose_heard_s_ = now_s;
}

std::optional<StepOutput> AgentCore::Step(double now_s, double peer_timeout_s) {
  if (!problem_ || !pose_) return std::nullopt;
  peers_.ExpireOlderThan(now_s, peer_timeout_s);
  StepOutput out;
  out.position = *pose_;
  const std::vector<Vec2> others = peers_.Positions();
  out.terms = EvaluateAgent(*problem_, out.position,
                            ComputeVoronoiCell(problem_->region, out.position, others));
  out.control = ComputeAgentControl(*problem_, out.terms, out.position, scenario_->controller,
                                    max_speed_mps_);
  out.h_i = problem_->k1 * out.terms.coverage() - problem_->k2 * out.terms.exposure();
  out.velocity_mps = mode_ == RunMode::kRunning ? out.control.velocity_mps : Vec2::Zero();
  return out;
}

}  // namespace umbra::agent
