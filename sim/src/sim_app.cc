#include "umbra/sim/sim_app.h"

#include <spdlog/spdlog.h>

#include <thread>

#include "umbra/sim/bridge_state.h"
#include "umbra/transport/convert.h"
#include "umbra/transport/topics.h"

namespace umbra::sim {

SimApp::SimApp(const SimOptions& options) : options_(options), participant_(options.participant) {
  if (!options_.state_file.empty()) restored_ = LoadBridgeState(options_.state_file);
  transport::ReaderCallbacks<msg::Mission> on_mission;
  on_mission.on_data = [this](const transport::MissionSample& m, const transport::SampleMeta&) {
    OnMission(m);
  };
  on_mission.on_rejected = [](const std::string& why, const transport::SampleMeta&) {
    spdlog::warn("ignoring invalid mission: {}", why);
  };
  mission_reader_ = participant_.CreateReader<msg::Mission>(std::move(on_mission));
  transport::ReaderCallbacks<msg::VelocityCommand> on_command;
  on_command.on_data = [this](const transport::VelocityCommandSample& c,
                              const transport::SampleMeta&) { OnCommand(c); };
  on_command.on_rejected = [this](const std::string& why, const transport::SampleMeta&) {
    std::lock_guard lock(mutex_);
    ++commands_rejected_;
    if (NowS() - last_rejection_log_s_ < 5.0) return;  // rate-limited: a forger sends at any rate
    last_rejection_log_s_ = NowS();
    spdlog::warn("ignoring velocity command ({} so far): {}", commands_rejected_, why);
  };
  command_reader_ = participant_.CreateReader<msg::VelocityCommand>(std::move(on_command));
  transport::ReaderCallbacks<msg::SupervisorCommand> on_supervisor;
  on_supervisor.on_data = [this](const transport::SupervisorCommandSample& c,
                                 const transport::SampleMeta& meta) {
    OnSupervisor(c, meta.writer_guid);
  };
  supervisor_reader_ = participant_.CreateReader<msg::SupervisorCommand>(std::move(on_supervisor));
  spdlog::info("umbra-sim on domain {} as {}", participant_.domain_id(), participant_.guid());
}

double SimApp::NowS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void SimApp::OnMission(const transport::MissionSample& mission) {
  if (mission.version <= mission_version_) return;
  const Scenario& scenario = mission.scenario;
  std::lock_guard lock(mutex_);
  if (model_) {
    model_->ApplyMission(scenario);
  } else {
    model_.emplace(scenario, options_.seed);
    model_->RestorePoses(restored_.positions_m, restored_.headings_rad);
    if (restored_.separations) model_->RestoreSeparations(*restored_.separations);
  }
  mission_version_ = mission.version;
  spdlog::info("mission '{}' version {}: {} robots", scenario.name, mission_version_,
               scenario.robots.size());
  wake_.notify_all();
}

void SimApp::OnCommand(const transport::VelocityCommandSample& command) {
  std::lock_guard lock(mutex_);
  if (model_) model_->OfferCommand(command.id, command.velocity_mps, NowS(), command.valid_for_s);
}

void SimApp::OnSupervisor(const transport::SupervisorCommandSample& command,
                          const std::string& writer_guid) {
  if (command.kind == transport::CommandKind::kShutdown && !command.target) {
    // umbra launch quotes this line when it reports why the bridge exited.
    spdlog::info("shutdown requested by writer {}", writer_guid);
    Stop();
  } else if (command.kind == transport::CommandKind::kSetLoss) {
    std::lock_guard lock(mutex_);
    if (model_) model_->SetLoss(command.cmd_loss, command.pose_loss);
    spdlog::info("loss set to cmd {} pose {}", command.cmd_loss, command.pose_loss);
  }
}

void SimApp::EnsurePoseWriters() {
  std::vector<RobotId> missing;
  std::uint32_t version = 0;
  {
    std::lock_guard lock(mutex_);
    if (pose_writers_version_ == mission_version_) return;  // robots change only with the mission
    version = mission_version_;
    for (const SimRobot& robot : model_->robots()) {
      if (pose_writers_.count(robot.id) == 0) missing.push_back(robot.id);
    }
  }
  std::map<RobotId, std::unique_ptr<transport::Writer<msg::Pose>>> made;
  for (RobotId id : missing)
    made[id] = participant_.CreateWriter<msg::Pose>({transport::PosePartition(id)});
  std::lock_guard lock(mutex_);
  pose_writers_.merge(made);
  pose_writers_version_ = version;
}

void SimApp::PublishPoses(double now_s) {
  (void)now_s;
  const std::int64_t stamp = transport::NowNs();
  ++pose_seq_;
  for (const SimRobot& robot : model_->robots()) {
    if (model_->DropPose()) continue;
    const msg::Pose pose = transport::ToMessage(
        transport::PoseSample{robot.id, robot.position, robot.velocity, pose_seq_, stamp});
    if (auto it = pose_writers_.find(robot.id); it != pose_writers_.end()) it->second->Write(pose);
  }
}

void SimApp::SaveState() const {
  BridgeState state;
  state.separations = model_->separations();
  for (const SimRobot& r : model_->robots()) {
    state.positions_m[r.id] = r.position;
    if (model_->scenario().hardware.model == DriveModel::kUnicycle)
      state.headings_rad[r.id] = r.heading_rad;
  }
  SaveBridgeState(options_.state_file, state);
}

void SimApp::Run() {
  {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return stop_ || model_.has_value(); });
  }
  auto next = std::chrono::steady_clock::now();
  double last_s = NowS();
  double next_pose_s = last_s;
  double next_save_s = last_s;
  // Positions reach the state file this often, s.
  constexpr double kSavePeriod_s = 0.2;
  while (!stop_) {
    double period_s = 0.01;
    EnsurePoseWriters();
    {
      std::lock_guard lock(mutex_);
      period_s = 1.0 / model_->scenario().hardware.rate_hz;
      const double now_s = NowS();
      model_->Step(now_s, now_s - last_s);
      ReportOverlaps(model_->DrainOverlaps(), options_.events_file);
      last_s = now_s;
      if (now_s >= next_save_s) {
        SaveState();
        next_save_s = now_s + kSavePeriod_s;
      }
      if (now_s >= next_pose_s) {
        PublishPoses(now_s);
        next_pose_s = std::max(next_pose_s + 1.0 / model_->scenario().hardware.pose_rate_hz, now_s);
      }
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(period_s));
    std::unique_lock lock(mutex_);
    wake_.wait_until(lock, next, [this] { return stop_.load(); });
  }
  std::lock_guard lock(mutex_);
  if (!model_) return;
  const HardwareCounters& c = model_->counters();
  SaveState();
  spdlog::info(
      "umbra-sim done: {} commands accepted, {} dropped, {} poses dropped, {} watchdog stops; "
      "min separation {:.6f} m, {} overlaps",
      c.commands_accepted, c.commands_dropped, c.poses_dropped, c.watchdog_stops,
      model_->separations().min_separation_m, model_->separations().overlaps);
}

void SimApp::Stop() {
  stop_ = true;
  wake_.notify_all();
}

}  // namespace umbra::sim
