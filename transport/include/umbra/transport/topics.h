// Umbra's DDS topics and the QoS each one uses, described without DDS types.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "umbra/core/robot_id.h"
#include "umbra/idl/messages.h"

namespace umbra::transport {

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };

/// The QoS of one topic. Writers and readers of a topic use the same values,
/// so every pair is compatible.
struct TopicQos {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int history_depth = 1;  ///< KEEP_LAST depth, per key (instance)
  /// AUTOMATIC liveliness with the participant's lease (see
  /// ParticipantOptions::liveliness_lease_s). Off: infinite lease.
  bool liveliness = false;
};

/// Topic name, QoS and key of a message type. Specialised below for every
/// type in messages.idl; the choices are explained in transport/README.md.
/// kWrittenByItsRobot: only robot `id` may write a sample of robot `id`;
/// with DDS Security, readers drop samples whose writer is another robot's
/// (security/identity.h, IdentityPartition).
template <class Msg>
struct TopicTraits;

/// The robot a sample belongs to, for keyed types; std::nullopt for unkeyed.
template <class Msg>
std::optional<RobotId> KeyOf(const Msg& sample) {
  if constexpr (TopicTraits<Msg>::kKeyed) {
    return RobotId(sample.id());
  } else {
    (void)sample;
    return std::nullopt;
  }
}

/// One mission per domain; late joiners must get it.
template <>
struct TopicTraits<msg::Mission> {
  static constexpr std::string_view kName = "umbra_mission";
  static constexpr bool kKeyed = false;
  static constexpr bool kWrittenByItsRobot = false;
  static constexpr TopicQos kQos{Reliability::kReliable, Durability::kTransientLocal, 1, false};
};

/// Latest state per robot, sent every control period: a lost sample is
/// superseded one period later, so best effort suffices, and it spares the
/// N² heartbeats and acknowledgements a reliable all-to-all topic costs (at 25
/// agents reliable states overloaded a 2-core host). Agents read it through a
/// neighbourhood content filter (with --tile-partitions, in the partitions of
/// the tiles around them). No
/// liveliness (N² assertions, as below): a dead agent is noticed by its
/// silence (peer and staleness timeouts).
template <>
struct TopicTraits<msg::AgentState> {
  static constexpr std::string_view kName = "umbra_agent_state";
  static constexpr bool kKeyed = true;
  static constexpr bool kWrittenByItsRobot = true;
  static constexpr TopicQos kQos{Reliability::kBestEffort, Durability::kVolatile, 1, false};
};

/// High-rate setpoints: a newer one supersedes a lost one. The bridge's
/// command watchdog notices a silent agent, so no liveliness: with it, every
/// agent's participant asserted liveliness to every other participant three
/// times a lease (N² messages: 30 000 a second for 100 agents).
template <>
struct TopicTraits<msg::VelocityCommand> {
  static constexpr std::string_view kName = "umbra_velocity_command";
  static constexpr bool kKeyed = true;
  static constexpr bool kWrittenByItsRobot = true;
  static constexpr TopicQos kQos{Reliability::kBestEffort, Durability::kVolatile, 1, false};
};

/// High-rate measurements: a newer one supersedes a lost one. The bridge
/// writes each robot's poses in the partition PosePartition(id), where only
/// that robot's agent listens (besides the default partition, for bridges
/// without partitions); the agent also filters on its own id.
template <>
struct TopicTraits<msg::Pose> {
  static constexpr std::string_view kName = "umbra_pose";
  static constexpr bool kKeyed = true;
  static constexpr bool kWrittenByItsRobot = false;
  static constexpr TopicQos kQos{Reliability::kBestEffort, Durability::kVolatile, 1, false};
};

/// Edge-triggered commands: each one delivered, none replayed to late joiners.
template <>
struct TopicTraits<msg::SupervisorCommand> {
  static constexpr std::string_view kName = "umbra_supervisor_command";
  static constexpr bool kKeyed = false;
  static constexpr bool kWrittenByItsRobot = false;
  static constexpr TopicQos kQos{Reliability::kReliable, Durability::kVolatile, 10, false};
};

/// Id claims stay visible to late joiners while their claimant lives.
template <>
struct TopicTraits<msg::IdClaim> {
  static constexpr std::string_view kName = "umbra_id_claim";
  static constexpr bool kKeyed = true;
  static constexpr bool kWrittenByItsRobot = true;
  static constexpr TopicQos kQos{Reliability::kReliable, Durability::kTransientLocal, 1, true};
};

/// The DDS partition of one robot's poses.
inline std::string PosePartition(RobotId id) { return "umbra_pose_" + id.ToString(); }

}  // namespace umbra::transport
