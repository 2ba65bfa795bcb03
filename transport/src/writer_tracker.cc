#include "writer_tracker.h"

namespace umbra::transport::internal {

void WriterTracker::OnMatched(const std::string& writer) { writers_[writer].alive = true; }

void WriterTracker::OnSample(const std::string& writer, std::optional<RobotId> id) {
  Entry& entry = writers_[writer];
  entry.alive = true;
  if (!id) return;
  auto [it, inserted] = owner_.try_emplace(*id, writer);
  if (!inserted && it->second != writer) {
    if (auto old = writers_.find(it->second); old != writers_.end()) old->second.ids.erase(*id);
    it->second = writer;
  }
  entry.ids.insert(*id);
}

std::optional<WriterLoss> WriterTracker::OnLivelinessLost(const std::string& writer) {
  auto it = writers_.find(writer);
  if (it == writers_.end() || !it->second.alive) return std::nullopt;
  it->second.alive = false;
  return MakeLoss(writer, it->second, LossReason::kLivelinessLost);
}

void WriterTracker::OnLivelinessRegained(const std::string& writer) {
  if (auto it = writers_.find(writer); it != writers_.end()) it->second.alive = true;
}

std::optional<WriterLoss> WriterTracker::OnUnmatched(const std::string& writer) {
  auto it = writers_.find(writer);
  if (it == writers_.end()) return std::nullopt;
  std::optional<WriterLoss> loss;
  if (it->second.alive) loss = MakeLoss(writer, it->second, LossReason::kUnmatched);
  for (const RobotId& id : it->second.ids) owner_.erase(id);
  writers_.erase(it);
  return loss;
}

std::set<RobotId> WriterTracker::IdsOf(const std::string& writer) const {
  auto it = writers_.find(writer);
  return it == writers_.end() ? std::set<RobotId>() : it->second.ids;
}

WriterLoss WriterTracker::MakeLoss(const std::string& writer, const Entry& entry,
                                   LossReason reason) const {
  WriterLoss loss;
  loss.writer_guid = writer;
  loss.ids.assign(entry.ids.begin(), entry.ids.end());
  loss.reason = reason;
  return loss;
}

}  // namespace umbra::transport::internal
