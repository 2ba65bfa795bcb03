#include "umbra/supervisor/team_monitor.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "umbra/transport/convert.h"

namespace umbra::supervisor {

TeamMonitor::TeamMonitor(const transport::ParticipantOptions& options, Access access)
    : participant_(options) {
  if (access == Access::kReadWrite) {
    mission_writer_ = participant_.CreateWriter<msg::Mission>();
    command_writer_ = participant_.CreateWriter<msg::SupervisorCommand>();
  }
  transport::ReaderCallbacks<msg::Pose> on_pose;
  on_pose.on_data = [this](const transport::PoseSample& p, const transport::SampleMeta&) {
    std::lock_guard lock(mutex_);
    pending_poses_.push_back({NowS(), p.id, p.position_m});
    latest_poses_[p.id] = p.position_m;
  };
  pose_reader_ = participant_.CreateReader<msg::Pose>(std::move(on_pose));
  transport::ReaderCallbacks<msg::AgentState> on_state;
  on_state.on_data = [this](const transport::AgentStateSample& s,
                            const transport::SampleMeta& meta) {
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
  };
  on_state.on_writer_lost = [this](const transport::WriterLoss& loss) {
    std::lock_guard lock(mutex_);
    for (RobotId id : loss.ids) {
      const auto it = agents_.find(id);
      if (it != agents_.end() && it->second.writer_guid == loss.writer_guid)
        it->second.alive = false;
    }
  };
  state_reader_ = participant_.CreateReader<msg::AgentState>(std::move(on_state));
  if (access == Access::kReadOnly) {
    transport::ReaderCallbacks<msg::Mission> on_mission;
    on_mission.on_data = [this](const transport::MissionSample& m, const transport::SampleMeta&) {
      std::lock_guard lock(mutex_);
      if (!latest_mission_ || m.version > latest_mission_->second)
        latest_mission_.emplace(m.scenario, m.version);
    };
    mission_reader_ = participant_.CreateReader<msg::Mission>(std::move(on_mission));
  }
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
  RequireWriter(mission_writer_.get(), "publish a mission");
  if (!mission_writer_->Write(transport::ToMessage(scenario, version, start_ns))) {
    throw std::runtime_error("could not publish the mission");
  }
}

bool TeamMonitor::WaitForCommandReaders(std::size_t count,
                                        std::chrono::milliseconds timeout) const {
  RequireWriter(command_writer_.get(), "send commands");
  return command_writer_->WaitForReaders(count, timeout);
}

std::size_t TeamMonitor::SendCommandFor(transport::CommandKind kind, std::int32_t target_id,
                                        std::chrono::milliseconds window,
                                        std::chrono::milliseconds period) {
  RequireWriter(command_writer_.get(), "send commands");
  const auto deadline = std::chrono::steady_clock::now() + window;
  std::size_t most = 0;
  do {
    most = std::max(most, command_writer_->matched_readers());
    SendCommand(kind, target_id, period);  // waits up to `period` for acknowledgments
    most = std::max(most, command_writer_->matched_readers());
    command_writer_->WaitForReaders(most + 1, period);  // a newcomer: send again at once
  } while (std::chrono::steady_clock::now() < deadline);
  return most;
}

void TeamMonitor::SendLoss(double cmd_loss, double pose_loss, std::chrono::milliseconds timeout) {
  SendCommand(transport::CommandKind::kSetLoss, 0, timeout, cmd_loss, pose_loss);
}

void TeamMonitor::SendCommand(transport::CommandKind kind, std::int32_t target_id,
                              std::chrono::milliseconds timeout, double cmd_loss,
                              double pose_loss) {
  RequireWriter(command_writer_.get(), "send commands");
  transport::SupervisorCommandSample command;
  command.kind = kind;
  if (target_id != 0) command.target = RobotId(target_id);
  command.cmd_loss = cmd_loss;
  command.pose_loss = pose_loss;
  command.seq = ++command_seq_;
  command.stamp_ns = transport::NowNs();
  command_writer_->Write(transport::ToMessage(command));
  command_writer_->WaitForAcknowledgments(timeout);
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
