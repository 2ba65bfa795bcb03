// Which remote writer last published which robot, so that a writer's death
// can be reported as the robots it leaves behind. Pure bookkeeping, no DDS.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>

#include "umbra/core/robot_id.h"
#include "umbra/transport/endpoint.h"

namespace umbra::transport::internal {

/// Not thread-safe: the owning reader serialises calls.
class WriterTracker {
 public:
  /// A writer matched: it counts as alive, with no robots yet.
  void OnMatched(const std::string& writer);
  /// A writer sent a sample, for `id` when the topic is keyed. The id moves to
  /// this writer if another one had it (e.g. an agent restarted).
  void OnSample(const std::string& writer, std::optional<RobotId> id);
  /// The writer's lease expired. Returns the loss once; nullopt when the writer
  /// is unknown or already reported.
  std::optional<WriterLoss> OnLivelinessLost(const std::string& writer);
  /// The writer's liveliness came back without a sample: alive again, silently.
  void OnLivelinessRegained(const std::string& writer);
  /// The writer unmatched. Forgets it; returns the loss unless already reported.
  std::optional<WriterLoss> OnUnmatched(const std::string& writer);

  /// Robots currently attributed to `writer`, sorted.
  std::set<RobotId> IdsOf(const std::string& writer) const;
  std::size_t writer_count() const { return writers_.size(); }

 private:
  struct Entry {
    std::set<RobotId> ids;
    bool alive = true;
  };
  WriterLoss MakeLoss(const std::string& writer, const Entry& entry, LossReason reason) const;

  std::map<std::string, Entry> writers_;
  std::unordered_map<RobotId, std::string> owner_;
};

}  // namespace umbra::transport::internal
