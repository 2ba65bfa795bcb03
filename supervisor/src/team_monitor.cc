#include "umbra/supervisor/team_monitor.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <utility>

#include "umbra/transport/convert.h"

namespace umbra::supervisor {

TeamMonitor::TeamMonitor(const transport::ParticipantOptions& options, Access access)
    : options_(options), access_(access), dds_(Join()) {}

std::unique_ptr<TeamMonitor::Endpoints> TeamMonitor::Join() {
  auto dds = std::make_unique<Endpoints>(options_);
  if (access_ == Access::kReadWrite) {
    dds->mission_writer = dds->participant.CreateWriter<msg::Mission>();
    dds->command_writer = dds->participant.CreateWriter<msg::SupervisorCommand>();
  }
  // The callbacks reach this monitor's records, which outlive every reader.
  TeamMonitor* self = this;
  transport::ReaderCallbacks<msg::Pose> on_pose;
  on_pose.on_data = [self](const transport::PoseSample& p, const transport::SampleMeta&) {
    std::lock_guard lock(self->mutex_);
    self->pending_poses_.push_back({self->NowS(), p.id, p.position_m});
    self->latest_poses_[p.id] = p.position_m;
    self->last_heard_s_ = self->NowS();
  };
  dds->pose_reader = dds->participant.CreateReader<msg::Pose>(std::move(on_pose));
  transport::ReaderCallbacks<msg::AgentState> on_state;
  on_state.on_data = [self](const transport::AgentStateSample& s,
                            const transport::SampleMeta& meta) { self->OnState(s, meta); };
  on_state.on_writer_lost = [self](const transport::WriterLoss& loss) {
    std::lock_guard lock(self->mutex_);
    for (RobotId id : loss.ids) {
      const auto it = self->agents_.find(id);
      if (it != self->agents_.end() && it->second.writer_guid == loss.writer_guid)
        it->second.alive = false;
    }
  };
  dds->state_reader = dds->participant.CreateReader<msg::AgentState>(std::move(on_state));
  if (access_ == Access::kReadOnly) {
    transport::ReaderCallbacks<msg::Mission> on_mission;
    on_mission.on_data = [self](const transport::MissionSample& m, const transport::SampleMeta&) {
      std::lock_guard lock(self->mutex_);
      if (!self->latest_mission_ || m.version > self->latest_mission_->second)
        self->latest_mission_.emplace(m.scenario, m.version);
    };
    dds->mission_reader = dds->participant.CreateReader<msg::Mission>(std::move(on_mission));
  }
  return dds;
}

void TeamMonitor::OnState(const transport::AgentStateSample& s, const transport::SampleMeta& meta) {
  std::lock_guard lock(mutex_);
  AgentRecord& r = agents_[s.id];
  r.id = s.id;
  r.position = s.position_m;
  r.velocity_mps = s.commanded_velocity_mps;
  r.direction_m = s.direction_m;
  r.mass1 = s.mass1;
  r.mass2 = s.mass2;
  r.converged = s.converged;
  r.kkt = s.kkt;
  r.active_edges = s.active_edges;
  r.contacts.clear();
  for (RobotId id : s.contacts) r.contacts.push_back(id.value());
  r.mission_version = s.mission_version;
  r.seq = s.seq;
  r.heard_s = NowS();
  r.writer_guid = meta.writer_guid;
  r.alive = true;
  pending_states_.push_back(r);
  last_heard_s_ = r.heard_s;
}

void TeamMonitor::Rejoin() {
  std::unique_lock lock(endpoints_mutex_);
  // Join first: if that throws, the old endpoints stay.
  std::unique_ptr<Endpoints> old = std::exchange(dds_, Join());
  const std::string old_guid = old->participant.guid();
  old.reset();
  spdlog::warn("left the domain as {} and joined again as {}", old_guid, dds_->participant.guid());
  if (published_ && dds_->mission_writer) {
    const auto& [scenario, version, start_ns] = *published_;
    if (!dds_->mission_writer->Write(transport::ToMessage(scenario, version, start_ns)))
      throw std::runtime_error("could not publish the mission again after rejoining");
  }
}

std::string TeamMonitor::guid() const {
  std::shared_lock lock(endpoints_mutex_);
  return dds_->participant.guid();
}

std::optional<double> TeamMonitor::LastHeardS() const {
  std::lock_guard lock(mutex_);
  return last_heard_s_;
}

std::optional<std::pair<Scenario, std::uint32_t>> TeamMonitor::LatestMission() const {
  std::lock_guard lock(mutex_);
  return latest_mission_;
}

namespace {
void RequireWriter(const void* writer, const char* what) {
  if (writer == nullptr) throw std::logic_error(std::string("a read-only monitor cannot ") + what);
}
}  // namespace

void TeamMonitor::PublishMission(const Scenario& scenario, std::uint32_t version,
                                 std::int64_t start_ns) {
  std::unique_lock lock(endpoints_mutex_);  // published_ changes with it
  RequireWriter(dds_->mission_writer.get(), "publish a mission");
  if (!dds_->mission_writer->Write(transport::ToMessage(scenario, version, start_ns))) {
    throw std::runtime_error("could not publish the mission");
  }
  published_.emplace(scenario, version, start_ns);
}

bool TeamMonitor::WaitForCommandReaders(std::size_t count,
                                        std::chrono::milliseconds timeout) const {
  std::shared_lock lock(endpoints_mutex_);
  RequireWriter(dds_->command_writer.get(), "send commands");
  return dds_->command_writer->WaitForReaders(count, timeout);
}

std::size_t TeamMonitor::SendCommandFor(transport::CommandKind kind, std::int32_t target_id,
                                        std::chrono::milliseconds window,
                                        std::chrono::milliseconds period) {
  std::shared_lock lock(endpoints_mutex_);
  RequireWriter(dds_->command_writer.get(), "send commands");
  transport::Writer<msg::SupervisorCommand>& writer = *dds_->command_writer;
  const auto deadline = std::chrono::steady_clock::now() + window;
  std::size_t most = 0;
  do {
    most = std::max(most, writer.matched_readers());
    // Waits up to `period` for acknowledgments.
    SendCommandLocked(kind, target_id, period, 0.0, 0.0);
    most = std::max(most, writer.matched_readers());
    writer.WaitForReaders(most + 1, period);  // a newcomer: send again at once
  } while (std::chrono::steady_clock::now() < deadline);
  return most;
}

void TeamMonitor::SendLoss(double cmd_loss, double pose_loss, std::chrono::milliseconds timeout) {
  SendCommand(transport::CommandKind::kSetLoss, 0, timeout, cmd_loss, pose_loss);
}

void TeamMonitor::SendCommand(transport::CommandKind kind, std::int32_t target_id,
                              std::chrono::milliseconds timeout, double cmd_loss,
                              double pose_loss) {
  std::shared_lock lock(endpoints_mutex_);
  SendCommandLocked(kind, target_id, timeout, cmd_loss, pose_loss);
}

void TeamMonitor::SendCommandLocked(transport::CommandKind kind, std::int32_t target_id,
                                    std::chrono::milliseconds timeout, double cmd_loss,
                                    double pose_loss) {
  RequireWriter(dds_->command_writer.get(), "send commands");
  transport::SupervisorCommandSample command;
  command.kind = kind;
  if (target_id != 0) command.target = RobotId(target_id);
  command.cmd_loss = cmd_loss;
  command.pose_loss = pose_loss;
  command.seq = ++command_seq_;
  command.stamp_ns = transport::NowNs();
  dds_->command_writer->Write(transport::ToMessage(command));
  dds_->command_writer->WaitForAcknowledgments(timeout);
}

std::vector<PoseSample> TeamMonitor::DrainPoses() {
  std::lock_guard lock(mutex_);
  std::vector<PoseSample> out;
  out.swap(pending_poses_);
  return out;
}

std::vector<AgentRecord> TeamMonitor::DrainStates() {
  std::lock_guard lock(mutex_);
  std::vector<AgentRecord> out;
  out.swap(pending_states_);
  return out;
}

std::map<RobotId, Vec2> TeamMonitor::LatestPoses() const {
  std::lock_guard lock(mutex_);
  return latest_poses_;
}

std::map<RobotId, AgentRecord> TeamMonitor::Agents() const {
  std::lock_guard lock(mutex_);
  return agents_;
}

double TeamMonitor::NowS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

}  // namespace umbra::supervisor
