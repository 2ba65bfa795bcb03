// One agent's decision logic, free of DDS so it can be tested directly.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>

#include "umbra/agent/neighbour_filter.h"
#include "umbra/agent/partition_planner.h"
#include "umbra/agent/peer_table.h"
#include "umbra/agent/spatial_partitions.h"
#include "umbra/agent/startup_hold.h"
#include "umbra/core/contact_safety.h"
#include "umbra/core/control_law.h"
#include "umbra/core/own_speed_history.h"
#include "umbra/core/scenario.h"
#include "umbra/core/simulation.h"

namespace umbra::agent {

/// What one control step produces.
struct StepOutput {
  Vec2 position = Vec2::Zero();      ///< the pose used, m
  Vec2 velocity_mps = Vec2::Zero();  ///< the command to send
  AgentTerms terms;                  ///< cell, integrals, gradient
  AgentControl control;              ///< projection, KKT, scaled direction
  /// Every robot able to cut the cell has been heard (always true without a
  /// neighbour filter). An uncertified agent holds: it commands zero.
  bool certified = true;
  /// The start-up hold is over (the team was heard and the start time passed).
  bool released = false;
  /// How long the bridge may apply the command before stopping the robot, s
  /// (0: until its watchdog). Set for missions with bodies.
  double command_valid_s = 0.0;
  /// Ids of the robots whose bodies this one touches.
  std::vector<RobotId> contacts;
  /// Neighbours whose closing-speed bound cut the command (contact_safety.h).
  int safety_limited = 0;
  /// Robots of the mission not heard (never, or silent since) whose bodies
  /// the command keeps clear of where they could be.
  std::vector<RobotId> unheard;
};

enum class RunMode { kRunning, kPaused, kStopped };

class AgentCore {
 public:
  /// With `neighbour_filter`, the agent hears only the AgentStates inside
  /// filter_box() and certifies its cell from them (neighbour_filter.h).
  /// After a mission arrives the agent holds, hearing every state (its
  /// neighbour filter wide open), until it has heard every robot the mission
  /// lists and two more periods have passed, or for `startup_wait_s` at most
  /// (a dead robot must not keep the team waiting; negative: 10 s plus 0.3 s
  /// per robot), so that no agent moves on a partial view; and until two
  /// periods past the team's start time (StartupHold).
  explicit AgentCore(RobotId self, bool neighbour_filter = false, double startup_wait_s = 0.0)
      : self_(self), peers_(self), use_filter_(neighbour_filter), hold_(startup_wait_s) {}

  RobotId id() const { return self_; }

  /// Takes a mission. Returns false (and keeps the current one) when its
  /// version is not newer or it does not list this robot. A new mission
  /// restarts the controller from the current pose, clears the peers and
  /// opens the neighbour filter wide (now_s: monotonic time, s).
  bool SetMission(const Scenario& scenario, std::uint32_t version, double now_s);
  bool has_mission() const { return mission_.has_value(); }
  std::uint32_t mission_version() const { return mission_version_; }
  const Scenario* scenario() const { return mission_ ? &mission_->scenario : nullptr; }

  /// The robot's measured position, its measured speed and how old the
  /// measurement was on arrival (s).
  void SetPose(const Vec2& position, double now_s, double speed_mps = 0.0, double age_s = 0.0);
  std::optional<Vec2> pose() const { return pose_; }
  /// This robot's body radius in the current mission, m.
  double radius_m() const { return radius_m_; }
  double pose_heard_s() const { return pose_heard_s_; }

  /// A peer's state, judged against the current mission (PeerTable::Update).
  PeerRejection HearPeer(const PeerSample& sample, double now_s) {
    return peers_.Update(sample, mission_version_, now_s);
  }
  /// The writer of robot `id`'s states is gone at `now_s` (its agent left
  /// or its participant's lease ran out): forgets what it said
  /// (PeerTable::ForgetWriter), and returns whether it did. Its robot is
  /// still there: one last heard deep inside the box is kept clear of as a
  /// silent robot (SilentRobots) until it is heard again, as if it had timed
  /// out.
  bool ForgetPeerWriter(RobotId id, const std::string& writer, double now_s);
  const PeerTable& peers() const { return peers_; }
  void set_mode(RunMode mode) { mode_ = mode; }
  RunMode mode() const { return mode_; }

  /// One control step from the freshest pose and the peers heard within
  /// `peer_timeout_s`. nullopt without a mission or a pose. Paused or stopped
  /// agents command zero velocity but still report their cell.
  std::optional<StepOutput> Step(double now_s, double peer_timeout_s);

  /// A peer's writer was unmatched by partitions (discovery still has it, in
  /// partitions the reader does not list). That means it left the tiles
  /// around the box; if its last position is inside the box, discovery data
  /// was stale, so the filter listens to every tile for `hold_wide_s` and the
  /// peer is kept until its states time out. Returns whether it did;
  /// otherwise the peer is removed.
  bool OnPeerUnmatched(RobotId id, double now_s, double hold_wide_s);

  /// The box the AgentState filter should use, once after each change
  /// (nullopt when unchanged or without a neighbour filter).
  std::optional<Box> TakeFilterChange();
  /// The AgentState writer's partitions, once after each change (PartitionPlanner).
  std::optional<std::vector<std::string>> TakeWriterPartitions() {
    return partitions_.TakeWriterPartitions();
  }
  /// The partitions a reader of the AgentStates in `box` subscribes to
  /// (PartitionPlanner::ReaderPartitions, with the peers' last positions).
  /// Precondition: has_mission().
  std::vector<std::string> ReaderPartitions(
      const Box& box, const std::map<RobotId, std::vector<std::string>>& discovered = {}) const;
  /// The team starts moving at monotonic time start_s (from Mission.start_ns);
  /// until then the agent holds. Call after SetMission.
  void SetStartTime(double start_s) { hold_.SetStartTime(start_s); }
  /// Whether the team's start time is still to come at now_s: no robot
  /// moves before it, so the agent's state need not go out every period.
  bool BeforeStart(double now_s) const { return mission_ && hold_.BeforeStart(now_s); }
  /// When, since the mission arrived, a state of every robot it lists had
  /// been heard (not just waited for); monotonic time, s.
  std::optional<double> team_heard_at_s() const { return hold_.team_heard_at_s(); }
  /// Whether a state of robot `id` has been heard since the mission arrived
  /// (as of the last Step).
  bool HeardThisMission(RobotId id) const { return heard_this_mission_.count(id) > 0; }
  /// The peers a step at now_s builds its cell from: heard, not timed out,
  /// and trusted by the neighbour filter.
  std::vector<RobotId> TrustedPeerIds(double now_s) const;

 private:
  /// How old the position of `peer` is at now_s: its age on arrival plus
  /// the time since, s.
  static double InformationAge_s(double now_s, const PeerEntry& peer);
  /// Whether the neighbour filter still trusts `peer` at now_s.
  bool Trusted(double now_s, const PeerEntry& peer) const;
  /// The peers heard, by whether the neighbour filter still trusts them.
  struct PeersByTrust {
    std::vector<Vec2> trusted;        ///< positions, for the cell
    std::vector<Sighting> untrusted;  ///< as last heard, for the filter
  };
  PeersByTrust SortByTrust(double now_s) const;
  /// This robot (first) and every peer heard, for the joint projection.
  std::vector<TeamMemberState> TeamView(const StepOutput& out) const;
  /// The command after the closing-speed bounds of every peer with a body:
  /// the closest velocity that obeys them all (contact_safety.h).
  void KeepClear(double now_s, const std::vector<TeamMemberState>& view, StepOutput& out) const;
  /// The peers in `view` as this robot's neighbours (ages now).
  std::vector<NeighbourMotion> NeighbourMotions(double now_s,
                                                const std::vector<TeamMemberState>& view) const;
  /// The robots of the mission not heard since it arrived, where they were
  /// last known: the position last heard in an earlier mission, else their
  /// start, with an age that keeps growing and any speed up to their limit.
  /// A robot whose agent is dead or unmatched still has a body.
  std::vector<NeighbourMotion> UnheardRobots(double now_s, std::vector<RobotId>& ids) const;
  /// The robots heard in this or an earlier mission and then lost (timed
  /// out) where the neighbour filter still trusts them, that is, not near the
  /// rim of its box, which they could have left: their agent died or no
  /// longer reaches this one. The bridge stops a robot whose commands expire,
  /// so each is held where it could have come to a stop. (Silence cannot
  /// tell a dead agent from one whose states are lost; a robot that is heard
  /// again leaves this list.)
  std::vector<NeighbourMotion> SilentRobots(std::vector<RobotId>& ids) const;
  /// Notes every peer heard (for UnheardRobots) and, with bodies, every peer
  /// about to time out at now_s (for SilentRobots).
  void RecordHeard(double now_s, double peer_timeout_s);
  OwnMotion SelfMotion(double now_s, const TeamMemberState& self) const;
  /// The box the robots that share this robot's contact cluster (and any
  /// that can join it within a step) are in, or nullopt when it is alone.
  std::optional<Box> ClusterBox(const std::vector<TeamMemberState>& view) const;

  RobotId self_;
  PeerTable peers_;
  /// The mission and its prepared integrals: one value, so they change together.
  struct Mission {
    Scenario scenario;
    CoverageProblem problem;
  };
  std::optional<Mission> mission_;
  std::uint32_t mission_version_ = 0;
  double max_speed_mps_ = 0.0;
  double radius_m_ = 0.0;
  bool bodies_ = false;     ///< some robot of the mission has a radius
  ContactKeeping keeping_;  ///< ContactKeepingFor the mission
  std::map<RobotId, std::pair<double, double>> robot_limits_;  ///< id -> radius, speed limit
  struct LastKnown {
    Vec2 position;
    double at_s;  ///< when it was there (monotonic), s
  };
  std::map<RobotId, LastKnown> last_known_;  ///< every robot ever heard, over missions
  std::set<RobotId> heard_this_mission_;     ///< robots of the mission, not this one
  struct SilentPeer {
    Vec2 position;     ///< where it was last measured, m
    double speed_mps;  ///< its speed then
    double age_s;      ///< how old that measurement was when heard, s
  };
  std::map<RobotId, SilentPeer> silent_;  ///< heard, then timed out (SilentRobots)
  std::optional<Vec2> pose_;
  double pose_heard_s_ = 0.0;
  double pose_speed_mps_ = 0.0;
  OwnSpeedHistory own_speeds_;          ///< its poses' speeds and its commands (SelfMotion)
  StepDamping damping_;                 ///< NextStepDamping
  Vec2 last_direction_ = Vec2::Zero();  ///< the last step's d_i
  bool in_transit_ = false;  ///< transit_exposure_weight applies (Simulation::in_transit)
  double pose_age_when_heard_s_ = 0.0;
  RunMode mode_ = RunMode::kRunning;
  bool use_filter_ = false;
  StartupHold hold_;
  std::optional<NeighbourFilter> filter_;
  std::optional<Box> filter_change_;
  PartitionPlanner partitions_;
};

/// The neighbour filter's options for a mission: its fastest robot and
/// control period; a new box counts as heard after 2 periods plus 50 ms for
/// discovery to carry it to the writers; with bodies, at least the safety
/// range (contact_safety.h) around the robot.
NeighbourFilterOptions FilterOptionsFor(const Scenario& scenario);

}  // namespace umbra::agent
