#include "umbra/sim/sim_app.h"

#include <spdlog/spdlog.h>

#include <thread>

#include "umbra/transport/convert.h"

namespace umbra::sim {

SimApp::SimApp(const SimOptions& options) : options_(options), participant_(options.participant) {
  pose_writer_ = participant_.CreateWriter<msg::Pose>();
  transport::ReaderCallbacks<msg::Mission> on_mission;
  on_mission.on_data = [this](const msg::Mission& m, const transport::SampleMeta&) { OnMission(m); };
  on_mission.on_rejected = [](const std::string& why, const transport::SampleMeta&) {
    spdlog::warn("ignoring invalid mission: {}", why);
  };
  mission_reader_ = participant_.CreateReader<msg::Mission>(std::move(on_mission));
  transport::ReaderCallbacks<msg::VelocityCommand> on_command;
  on_command.on_data = [this](const msg::VelocityCommand& c, const transport::SampleMeta&) {
    OnCommand(c);
  };
  command_reader_ = participant_.CreateReader<msg::VelocityCommand>(std::move(on_command));
  transport::ReaderCallbacks<msg::SupervisorCommand> on_supervisor;
  on_supervisor.on_data = [this](const msg::SupervisorCommand& c, const transport::SampleMeta&) {
    OnSupervisor(c);
  };
  supervisor_reader_ = participant_.CreateReader<msg::SupervisorCommand>(std::move(on_supervisor));
  spdlog::info("umbra-sim on domain {} as {}", participant_.domain_id(), participant_.guid());
}

SimApp::~SimApp() { Stop(); }

double SimApp::NowS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void SimApp::OnMission(const msg::Mission& mission) {
  if (mission.version() <= mission_version_) return;
  Scenario scenario = transport::FromMessage(mission);  // validated by the reader
  std::lock_guard lock(mutex_);
  if (model_) {
    model_->ApplyMission(scenario);
  } else {
    model_.emplace(scenario, options_.seed);
  }
  mission_version_ = mission.version();
  spdlog::info("mission '{}' version {}: {} robots", scenario.name, mission_version_,
               scenario.robots.size());
  wake_.notify_all();
}

void SimApp::OnCommand(const msg::VelocityCommand& command) {
  std::lock_guard lock(mutex_);
  if (model_) model_->OfferCommand(RobotId(command.id()), Vec2(command.vx(), command.vy()), NowS());
}

void SimApp::OnSupervisor(const msg::SupervisorCommand& command) {
  if (command.kind() == msg::COMMAND_SHUTDOWN && command.target_id() == 0) {
    spdlog::info("shutdown requested by the supervisor");
    Stop();
  }
}

void SimApp::PublishPoses(double now_s) {
  (void)now_s;
  const std::int64_t stamp = transport::NowNs();
  ++pose_seq_;
  for (const SimRobot& robot : model_->robots()) {
    if (model_->DropPose()) continue;
    msg::Pose pose;
    pose.id(robot.id.value());
    pose.x(robot.position.x());
    pose.y(robot.position.y());
    pose.seq(pose_seq_);
    pose.stamp_ns(stamp);
    pose_writer_->Write(pose);
  }
}

void SimApp::Run() {
  {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return stop_ || model_.has_value(); });
  }
  auto next = std::chrono::steady_clock::now();
  double last_s = NowS();
  double next_pose_s = last_s;
  while (!stop_) {
    double period_s = 0.01;
    {
      std::lock_guard lock(mutex_);
      period_s = 1.0 / model_->scenario().hardware.rate_hz;
      const double now_s = NowS();
      model_->Step(now_s, now_s - last_s);
      last_s = now_s;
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
  spdlog::info("umbra-sim done: {} commands accepted, {} dropped, {} poses dropped, {} watchdog stops",
               c.commands_accepted, c.commands_dropped, c.poses_dropped, c.watchdog_stops);
}

void SimApp::Stop() {
  stop_ = true;
  wake_.notify_all();
}

}  // namespace umbra::sim
