// What an agent knows of the others: their latest positions, as heard.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "umbra/core/geometry.h"
#include "umbra/core/robot_id.h"

namespace umbra::agent {

/// What a peer publishes for the joint projection and for keeping clear.
struct PeerMotion {
  Vec2 gradient = Vec2::Zero();  ///< its ∇_iH, gradient units
  double gradient_scale = 0.0;   ///< its 2(k1·A1 + k2·A2)
  double speed_mps = 0.0;        ///< measured with its pose
  /// How old its position was when its state arrived here, s (>= 0).
  double age_when_heard_s = 0.0;
};

/// One peer's latest state.
struct PeerEntry {
  Vec2 position = Vec2::Zero();  ///< m
  std::uint64_t seq = 0;
  std::uint32_t mission_version = 0;
  double heard_s = 0.0;  ///< local monotonic time of reception
  bool converged = false;
  PeerMotion motion;
  std::string writer;  ///< the DataWriter it came from
};

/// One AgentState as received.
struct PeerSample {
  RobotId id;
  /// The DataWriter's GUID (transport::SampleMeta::writer_guid). Sequence
  /// numbers are counted per writer: a restarted agent is a new writer, and a
  /// second writer claiming the id cannot block the first with a large seq.
  std::string writer;
  Vec2 position = Vec2::Zero();  ///< m
  std::uint64_t seq = 0;
  std::uint32_t mission_version = 0;
  bool converged = false;
  PeerMotion motion;
};

/// Why an update was refused.
enum class PeerRejection { kNone, kOwnId, kOutOfOrder, kOldMission, kNotFinite };

/// Peers keyed by id. Not thread-safe: the agent guards it.
class PeerTable {
 public:
  explicit PeerTable(RobotId self) : self_(self) {}

  /// Records a state heard at now_s (local monotonic, s). Refuses the agent's
  /// own id, non-finite positions, a mission version older than
  /// `current_mission`, and a seq not newer than the last one from the same
  /// writer.
  PeerRejection Update(const PeerSample& sample, std::uint32_t current_mission, double now_s);

  /// Forgets a peer.
  void Remove(RobotId id);
  /// Forgets what `writer` said as robot `id` (its writer was lost): its seq,
  /// and the peer's state when that came from it. Returns whether it did.
  bool ForgetWriter(RobotId id, const std::string& writer);
  /// Forgets peers not heard for longer than timeout_s. Returns their ids.
  std::vector<RobotId> ExpireOlderThan(double now_s, double timeout_s);

  std::size_t size() const { return peers_.size(); }
  bool Has(RobotId id) const { return peers_.count(id) != 0; }
  const std::map<RobotId, PeerEntry>& entries() const { return peers_; }

 private:
  RobotId self_;
  std::map<RobotId, PeerEntry> peers_;
  /// Last accepted seq per robot and writer; a robot's writers go with Remove.
  std::map<RobotId, std::map<std::string, std::uint64_t>> last_seq_;
};

}  // namespace umbra::agent
