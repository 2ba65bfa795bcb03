#include "umbra/agent/agent_core.h"

#include <algorithm>

#include "umbra/core/controller.h"
#include "umbra/core/voronoi.h"

namespace umbra::agent {

namespace {

double LargestRadius_m(const Scenario& scenario) {
  double largest_m = 0.0;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i)
    largest_m = std::max(largest_m, scenario.RadiusOf(i));
  return largest_m;
}

double TopSpeed_mps(const Scenario& scenario) {
  double top_speed_mps = 0.0;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i)
    top_speed_mps = std::max(top_speed_mps, scenario.MaxSpeedOf(i));
  return top_speed_mps;
}

}  // namespace

NeighbourFilterOptions FilterOptionsFor(const Scenario& scenario) {
  const double period_s = scenario.controller.period_s();
  NeighbourFilterOptions options;
  options.top_speed_mps = TopSpeed_mps(scenario);
  options.period_s = period_s;
  options.settle_s = 2.0 * period_s + 0.05;
  if (const double radius_m = LargestRadius_m(scenario); radius_m > 0.0) {
    options.min_half_width_m = SafetyRange_m(2.0 * radius_m, options.top_speed_mps,
                                             SafetyOptionsFor(scenario), 2.0 * period_s + 0.05);
  }
  return options;
}

bool AgentCore::SetMission(const Scenario& scenario, std::uint32_t version, double now_s) {
  if (mission_ && version <= mission_version_) return false;
  std::optional<std::size_t> index;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    if (scenario.robots[i].id == self_) index = i;
  }
  if (!index) return false;
  mission_.emplace(Mission{scenario, MakeProblem(scenario)});
  mission_version_ = version;
  max_speed_mps_ = scenario.MaxSpeedOf(*index);
  radius_m_ = scenario.RadiusOf(*index);
  bodies_ = LargestRadius_m(scenario) > 0.0;
  keeping_ = ContactKeepingFor(scenario);
  const double command_valid_s = SafetyOptionsFor(scenario).command_valid_s;
  if (own_speeds_.options().command_valid_s != command_valid_s)
    own_speeds_ = OwnSpeedHistory({.command_valid_s = command_valid_s});
  robot_limits_.clear();
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    robot_limits_[scenario.robots[i].id] = {scenario.RadiusOf(i), scenario.MaxSpeedOf(i)};
  }
  peers_ = PeerTable(self_);
  heard_this_mission_.clear();
  hold_.Restart(now_s, scenario.robots.size(), scenario.controller.period_s());
  damping_ = StepDamping{};
  last_direction_ = Vec2::Zero();
  in_transit_ = mission_->problem.k3_transit > 0.0;
  partitions_.SetGrid(SpatialPartitions(TileGrid::For(scenario.region, scenario.robots.size()),
                                        FilterOptionsFor(scenario).top_speed_mps));
  if (use_filter_) {
    const Box subscribed = filter_ ? filter_->box() : UnboundedBox();
    filter_.emplace(FilterOptionsFor(scenario));
    if (!Contains(subscribed, UnboundedBox())) {
      filter_->Restart(now_s, subscribed);
      filter_change_ = filter_->box();
    }
  }
  return true;
}

void AgentCore::SetPose(const Vec2& position, double now_s, double speed_mps, double age_s) {
  pose_ = position;
  pose_heard_s_ = now_s;
  pose_speed_mps_ = speed_mps;
  pose_age_when_heard_s_ = std::max(0.0, age_s);
  own_speeds_.RecordMeasured(now_s - pose_age_when_heard_s_, speed_mps);
}

std::vector<TeamMemberState> AgentCore::TeamView(const StepOutput& out) const {
  std::vector<TeamMemberState> view{
      MakeMemberState(mission_->problem, out.terms, out.position, radius_m_, max_speed_mps_)};
  for (const auto& [id, peer] : peers_.entries()) {
    const auto limits = robot_limits_.find(id);
    if (limits == robot_limits_.end()) continue;  // not a robot of this mission
    view.push_back({peer.position, limits->second.first, limits->second.second,
                    peer.motion.gradient, peer.motion.gradient_scale});
  }
  return view;
}

std::optional<Box> AgentCore::ClusterBox(const std::vector<TeamMemberState>& view) const {
  std::vector<Vec2> positions;
  std::vector<double> radii, reach;
  const double period_s = mission_->scenario.controller.period_s();
  for (const TeamMemberState& t : view) {
    positions.push_back(t.position);
    radii.push_back(t.radius_m);
    reach.push_back(t.max_speed_mps * period_s);
  }
  for (const std::vector<int>& cluster :
       FindContactClusters(positions, radii, reach, ContactClearance_m(mission_->scenario))) {
    if (cluster.front() != 0 || cluster.size() == 1) continue;  // not ours, or alone
    Box box{positions[0], positions[0]};
    for (int i : cluster) {
      box.lo = box.lo.cwiseMin(positions[i]);
      box.hi = box.hi.cwiseMax(positions[i]);
    }
    // Anyone who can join a member within a step must be heard too.
    return Grown(box, 2.0 * LargestRadius_m(mission_->scenario) +
                          2.0 * FilterOptionsFor(mission_->scenario).top_speed_mps * period_s);
  }
  return std::nullopt;
}

std::vector<NeighbourMotion> AgentCore::NeighbourMotions(
    double now_s, const std::vector<TeamMemberState>& view) const {
  // view[0] is this robot; view[1..] the peers of this mission in entries() order.
  std::vector<NeighbourMotion> neighbours;
  std::size_t k = 1;
  for (const auto& [id, peer] : peers_.entries()) {
    if (!robot_limits_.count(id)) continue;
    const TeamMemberState& member = view[k++];
    neighbours.push_back({peer.position, member.radius_m,
                          now_s - peer.heard_s + peer.motion.age_when_heard_s,
                          peer.motion.speed_mps, member.max_speed_mps});
  }
  return neighbours;
}

std::vector<NeighbourMotion> AgentCore::UnheardRobots(double now_s,
                                                      std::vector<RobotId>& ids) const {
  std::vector<NeighbourMotion> unheard;
  for (std::size_t i = 0; i < mission_->scenario.robots.size(); ++i) {
    const RobotSpec& robot = mission_->scenario.robots[i];
    if (robot.id == self_ || heard_this_mission_.count(robot.id) || silent_.count(robot.id))
      continue;
    const auto known = last_known_.find(robot.id);
    const LastKnown where =
        known != last_known_.end() ? known->second : LastKnown{robot.start, hold_.UnheardSince_s()};
    // It may be anywhere it could have driven to since: a disc that grows.
    const double max_speed_mps = mission_->scenario.MaxSpeedOf(i);
    const double reach_m = max_speed_mps * std::max(0.0, now_s - where.at_s);
    unheard.push_back(
        {where.position, mission_->scenario.RadiusOf(i) + reach_m, 0.0, 0.0, max_speed_mps});
    ids.push_back(robot.id);
  }
  return unheard;
}

std::vector<NeighbourMotion> AgentCore::SilentRobots(std::vector<RobotId>& ids) const {
  const SafetyOptions options = SafetyOptionsFor(mission_->scenario);
  std::vector<NeighbourMotion> silent;
  for (const auto& [id, peer] : silent_) {
    const auto limits = robot_limits_.find(id);
    if (limits == robot_limits_.end()) continue;  // not a robot of this mission
    // Its last commands may have sped it up until they ran out (from the
    // measurement on), then it brakes: a still disc that large covers
    // wherever it came to rest.
    const double max_speed_mps = limits->second.second;
    const double driven_s =
        std::max(peer.age_s, options.min_neighbour_age_s) + options.command_valid_s;
    const double end_speed_mps =
        std::min(max_speed_mps, peer.speed_mps + options.max_accel_mps2 * driven_s);
    const double coast_m =
        std::min(max_speed_mps * driven_s,
                 peer.speed_mps * driven_s + 0.5 * options.max_accel_mps2 * driven_s * driven_s) +
        end_speed_mps * end_speed_mps / (2.0 * options.max_accel_mps2);
    silent.push_back({peer.position, limits->second.first + coast_m, 0.0, 0.0, max_speed_mps});
    ids.push_back(id);
  }
  return silent;
}

void AgentCore::RecordHeard(double now_s, double peer_timeout_s) {
  for (const auto& [id, peer] : peers_.entries()) {
    if (robot_limits_.count(id)) heard_this_mission_.insert(id);
    last_known_[id] = {peer.position, peer.heard_s - peer.motion.age_when_heard_s};
    if (!bodies_) continue;
    if (now_s - peer.heard_s <= peer_timeout_s) {
      silent_.erase(id);
    } else if (Trusted(now_s, peer)) {
      // Deep inside the box it cannot have left unheard: it fell silent
      // there. (Near the rim it may simply have left the box.)
      silent_[id] = {peer.position, peer.motion.speed_mps, peer.motion.age_when_heard_s};
    }
  }
}

bool AgentCore::ForgetPeerWriter(RobotId id, const std::string& writer, double now_s) {
  // Gone before its states timed out: RecordHeard would not see it fall silent.
  const auto peer = peers_.entries().find(id);
  if (bodies_ && peer != peers_.entries().end() && peer->second.writer == writer &&
      Trusted(now_s, peer->second)) {
    silent_[id] = {peer->second.position, peer->second.motion.speed_mps,
                   peer->second.motion.age_when_heard_s};
  }
  return peers_.ForgetWriter(id, writer);
}

OwnMotion AgentCore::SelfMotion(double now_s, const TeamMemberState& self) const {
  OwnMotion motion{self.position,
                   radius_m_,
                   now_s - pose_heard_s_ + pose_age_when_heard_s_,
                   pose_speed_mps_,
                   max_speed_mps_,
                   {},
                   {}};
  for (std::size_t k = 0; k < mission_->problem.region.size(); ++k) {
    motion.walls.push_back(BodyHalfPlane(mission_->problem.region, k, radius_m_));
  }
  motion.recent_speeds = own_speeds_.Bounds(now_s, kRecentSpeedWindows_s);
  return motion;
}

void AgentCore::KeepClear(double now_s, const std::vector<TeamMemberState>& view,
                          StepOutput& out) const {
  std::vector<NeighbourMotion> neighbours = NeighbourMotions(now_s, view);
  const std::vector<NeighbourMotion> unheard = UnheardRobots(now_s, out.unheard);
  neighbours.insert(neighbours.end(), unheard.begin(), unheard.end());
  const std::vector<NeighbourMotion> silent = SilentRobots(out.unheard);
  neighbours.insert(neighbours.end(), silent.begin(), silent.end());
  const OwnMotion self = SelfMotion(now_s, view[0]);
  const SafetyOptions options = SafetyOptionsFor(mission_->scenario);
  const SafeVelocity safe = LimitApproach(self, out.velocity_mps, neighbours, options);
  // Alone and turned against its gradient by the bounds: a safe share of what
  // it wanted, as umbra simulate does. (In a cluster a robot may move against
  // its own gradient: the joint step pushes it.)
  const bool against =
      out.control.cluster.empty() && out.terms.gradient.dot(safe.velocity_mps) < 0.0;
  out.velocity_mps =
      against ? LargestSafeShare(self, out.velocity_mps, neighbours, options) : safe.velocity_mps;
  out.safety_limited = safe.limiting;
}

std::optional<StepOutput> AgentCore::Step(double now_s, double peer_timeout_s) {
  if (!mission_ || !pose_) return std::nullopt;
  RecordHeard(now_s, peer_timeout_s);
  peers_.ExpireOlderThan(now_s, peer_timeout_s);
  StepOutput out;
  out.position = *pose_;
  // A new mission with the same grid keeps the name: no change to announce.
  partitions_.MoveWriter(now_s, out.position);
  const PeersByTrust by_trust = SortByTrust(now_s);
  out.terms =
      EvaluateAgent(mission_->problem, out.position,
                    ComputeVoronoiCell(mission_->problem.region, out.position, by_trust.trusted));
  // As in umbra simulate: transit ends on arrival, or where it stalls.
  if (in_transit_ && ArrivedFromTransit(mission_->problem, out.terms)) in_transit_ = false;
  const AgentTerms terms_of_j = out.terms;
  if (in_transit_) ApplyTransit(mission_->problem, out.terms);
  std::vector<TeamMemberState> view = TeamView(out);
  view.front().step_metric = damping_.metric;
  // Bodies keep the clearance of contact_safety.h, as in umbra simulate.
  std::vector<AgentControl> controls = ComputeTeamControls(
      mission_->problem.region, view, mission_->scenario.controller, 0, keeping_);
  if (in_transit_ && controls.front().projection.kkt) {
    in_transit_ = false;
    out.terms = terms_of_j;
    view = TeamView(out);
    view.front().step_metric = damping_.metric;
    controls = ComputeTeamControls(mission_->problem.region, view, mission_->scenario.controller, 0,
                                   keeping_);
  }
  // As in umbra simulate: a direction that turned back damps the step (and
  // the step is taken with the new damping at once).
  const StepDamping damping =
      NextStepDamping(damping_, last_direction_, controls.front().projection.direction);
  last_direction_ = controls.front().projection.direction;
  const bool changed = (damping.metric - damping_.metric).norm() > 0.0;
  damping_ = damping;
  if (changed) {
    view.front().step_metric = damping.metric;
    controls = ComputeTeamControls(mission_->problem.region, view, mission_->scenario.controller, 0,
                                   keeping_);
  }
  out.control = controls.front();
  std::vector<RobotId> view_ids{self_};
  for (const auto& [id, peer] : peers_.entries()) {
    if (robot_limits_.count(id)) view_ids.push_back(id);
  }
  for (int j : out.control.contacts) out.contacts.push_back(view_ids[j]);
  out.command_valid_s = CommandValidity_s(mission_->scenario);

  // Heard once is enough: before the start, states come seldom and a lost
  // one may time a peer out.
  hold_.NoteHeard(1 + heard_this_mission_.size(), now_s);
  // The box stays wide open until the whole team has been heard: only a
  // sample proves that a peer's writer sends to this reader (discovery is
  // matched separately on each side), and an agent whose peers had not yet
  // matched it once moved as if alone.
  if (filter_ && hold_.team_heard()) {
    const FilterDecision decision =
        filter_->Update(now_s, out.position, out.terms.cell, ClusterBox(view), by_trust.untrusted);
    out.certified = decision.certified;
    if (decision.new_box) filter_change_ = decision.new_box;
  }
  out.released = hold_.Released(now_s);
  out.certified = out.certified && out.released;
  const bool moving = mode_ == RunMode::kRunning && out.certified;
  out.velocity_mps = moving ? out.control.velocity_mps : Vec2::Zero();
  if (!out.control.displacement_m) {
    // Where umbra simulate's step stops at an edge, so does this command.
    out.velocity_mps = VelocityStoppingAtEdges(
        mission_->problem.region, out.position, out.velocity_mps,
        mission_->scenario.controller.period_s(), out.control.projection.active_edges, radius_m_);
  }
  if (bodies_ && moving) KeepClear(now_s, view, out);
  own_speeds_.RecordCommand(now_s, out.velocity_mps.norm());  // the app sends every output
  return out;
}

double AgentCore::InformationAge_s(double now_s, const PeerEntry& peer) {
  return now_s - peer.heard_s + peer.motion.age_when_heard_s;
}

bool AgentCore::Trusted(double now_s, const PeerEntry& peer) const {
  return !filter_ || filter_->Trusts(now_s, peer.position, InformationAge_s(now_s, peer));
}

std::vector<RobotId> AgentCore::TrustedPeerIds(double now_s) const {
  std::vector<RobotId> ids;
  for (const auto& [id, peer] : peers_.entries()) {
    if (Trusted(now_s, peer)) ids.push_back(id);
  }
  return ids;
}

AgentCore::PeersByTrust AgentCore::SortByTrust(double now_s) const {
  PeersByTrust sorted;
  for (const auto& [id, peer] : peers_.entries()) {
    if (Trusted(now_s, peer)) {
      sorted.trusted.push_back(peer.position);
    } else {
      sorted.untrusted.push_back({peer.position, InformationAge_s(now_s, peer)});
    }
  }
  return sorted;
}

std::optional<Box> AgentCore::TakeFilterChange() {
  std::optional<Box> change;
  change.swap(filter_change_);
  return change;
}

bool AgentCore::OnPeerUnmatched(RobotId id, double now_s, double hold_wide_s) {
  const auto it = peers_.entries().find(id);
  const bool inside = it != peers_.entries().end() && filter_ && hold_.team_heard() &&
                      !Contains(filter_->box(), UnboundedBox()) &&
                      Contains(filter_->box(), it->second.position);
  if (!inside) {  // it left the box: the box's business, not a silent robot
    peers_.Remove(id);
    silent_.erase(id);
    return false;
  }
  filter_->Reopen(now_s, hold_wide_s);
  filter_change_ = filter_->box();
  return true;
}

std::vector<std::string> AgentCore::ReaderPartitions(
    const Box& box, const std::map<RobotId, std::vector<std::string>>& discovered) const {
  return partitions_.ReaderPartitions(box, discovered, [this](RobotId id) -> std::optional<Vec2> {
    const auto peer = peers_.entries().find(id);
    if (peer == peers_.entries().end()) return std::nullopt;
    return peer->second.position;
  });
}

}  // namespace umbra::agent
