#include "umbra/ros2/ros2_bridge_app.h"

#include <spdlog/spdlog.h>

#include <optional>
#include <vector>

#include "ros_side.h"
#include "umbra/transport/convert.h"
#include "umbra/transport/topics.h"

namespace umbra::ros2 {

struct Ros2BridgeApp::Robot {
  Ros2RobotLink link;
  double max_speed_mps = 0.0;
  double radius_m = 0.0;  ///< Scenario::RadiusOf
  std::unique_ptr<internal::RobotEndpoints> endpoints;
  std::unique_ptr<transport::Writer<msg::Pose>> pose_writer;
  std::optional<MissionPose> pose;
  double pose_received_s = -1e300;
  bool pose_unpublished = false;
  std::optional<std::pair<Vec2, double>>
      previous_position;         ///< for PoseStamped's velocity: where, when (s)
  Vec2 setpoint = Vec2::Zero();  ///< the last accepted command, m/s
  Vec2 applied = Vec2::Zero();   ///< after the acceleration and speed limits, m/s
  double last_command_s = -1e300;
  double command_expires_s = 1e300;
  HoldReason hold = HoldReason::kNoPose;
  HoldLog hold_log;
  double next_pose_s = 0.0;
};

Ros2BridgeApp::Ros2BridgeApp(const Ros2BridgeOptions& options)
    : options_(options), participant_(options.participant) {
  if (!options_.state_file.empty()) {
    const sim::BridgeState restored = sim::LoadBridgeState(options_.state_file);
    if (restored.separations) separations_.Restore(*restored.separations);
  }
  internal::RosSideOptions ros;
  ros.domain_id = options_.links.domain_id.value_or(participant_.domain_id());
  ros.profile =
      options_.ros_profile.empty() ? participant_.options().profile : options_.ros_profile;
  ros.profiles_file = participant_.options().profiles_file;
  ros_ = std::make_unique<internal::RosParticipant>(ros);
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
  command_reader_ = participant_.CreateReader<msg::VelocityCommand>(std::move(on_command));
  transport::ReaderCallbacks<msg::SupervisorCommand> on_supervisor;
  on_supervisor.on_data = [this](const transport::SupervisorCommandSample& c,
                                 const transport::SampleMeta& meta) {
    OnSupervisor(c, meta.writer_guid);
  };
  supervisor_reader_ = participant_.CreateReader<msg::SupervisorCommand>(std::move(on_supervisor));
  spdlog::info("umbra-ros2-bridge: Umbra on domain {} as {}, ROS 2 on domain {} with profile '{}'",
               participant_.domain_id(), participant_.guid(), ros.domain_id, ros.profile);
}

Ros2BridgeApp::~Ros2BridgeApp() {
  Stop();
  supervisor_reader_.reset();
  command_reader_.reset();
  mission_reader_.reset();
  std::map<RobotId, std::unique_ptr<Robot>> robots;
  {
    std::lock_guard lock(mutex_);
    robots.swap(robots_);
  }
  robots.clear();  // endpoints before their participant
  ros_.reset();
}

double Ros2BridgeApp::NowS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void Ros2BridgeApp::OnMission(const transport::MissionSample& mission) {
  if (mission.version <= mission_version_) return;
  std::lock_guard lock(mutex_);
  spdlog::info("mission '{}' version {}: {} robots, {} drive", mission.scenario.name,
               mission.version, mission.scenario.robots.size(),
               umbra::ToString(mission.scenario.hardware.model));
  scenario_ = mission.scenario;
  mission_version_ = mission.version;
  wake_.notify_all();
}

void Ros2BridgeApp::OnCommand(const transport::VelocityCommandSample& command) {
  const double now_s = NowS();
  std::lock_guard lock(mutex_);
  const auto it = robots_.find(command.id);
  if (it == robots_.end()) {
    ++counters_.commands_unknown;
    return;
  }
  Robot& robot = *it->second;
  robot.setpoint = command.velocity_mps;
  robot.last_command_s = now_s;
  robot.command_expires_s = command.valid_for_s > 0.0 ? now_s + command.valid_for_s : 1e300;
  ++counters_.commands_accepted;
}

void Ros2BridgeApp::OnSupervisor(const transport::SupervisorCommandSample& command,
                                 const std::string& writer_guid) {
  if (command.kind == transport::CommandKind::kShutdown && !command.target) {
    spdlog::info("shutdown requested by writer {}", writer_guid);
    Stop();
  } else if (command.kind == transport::CommandKind::kSetLoss) {
    spdlog::warn("ignoring a loss setting (cmd {} pose {}): real robots get no simulated loss",
                 command.cmd_loss, command.pose_loss);
  }
}

void Ros2BridgeApp::OnPose(RobotId id, const MeasuredPose& measured) {
  const double now_s = NowS();
  std::lock_guard lock(mutex_);
  const auto it = robots_.find(id);
  if (it == robots_.end() || !scenario_) return;
  Robot& robot = *it->second;
  const HardwareOptions& hw = scenario_->hardware;
  MissionPose pose = ToMission(measured, robot.link.frame, hw.model, hw.lookahead_m);
  if (!pose.velocity_mps && robot.previous_position && now_s > robot.previous_position->second) {
    pose.velocity_mps = (pose.position_m - robot.previous_position->first) /
                        (now_s - robot.previous_position->second);
  }
  robot.previous_position = std::pair{pose.position_m, now_s};
  robot.pose = pose;
  robot.pose_received_s = now_s;
  robot.pose_unpublished = true;
  ++counters_.poses_received;
}

void Ros2BridgeApp::SyncRobots() {
  std::vector<std::pair<RobotId, std::size_t>> missing;
  std::vector<std::unique_ptr<Robot>> removed;
  std::optional<Scenario> scenario;
  std::uint32_t version = 0;
  {
    std::lock_guard lock(mutex_);
    if (synced_version_ == mission_version_ || !scenario_) return;
    scenario = scenario_;
    version = mission_version_;
    for (auto it = robots_.begin(); it != robots_.end();) {
      const auto& specs = scenario->robots;
      if (std::none_of(specs.begin(), specs.end(),
                       [&](const RobotSpec& s) { return s.id == it->first; })) {
        it->second->endpoints->Write({});
        removed.push_back(std::move(it->second));
        it = robots_.erase(it);
      } else {
        ++it;
      }
    }
    for (std::size_t i = 0; i < scenario->robots.size(); ++i) {
      const RobotId id = scenario->robots[i].id;
      if (robots_.contains(id)) {
        robots_[id]->max_speed_mps = scenario->MaxSpeedOf(i);
        robots_[id]->radius_m = scenario->RadiusOf(i);
      } else {
        missing.emplace_back(id, i);
      }
    }
  }
  removed.clear();
  std::map<RobotId, std::unique_ptr<Robot>> made;
  for (const auto& [id, index] : missing) {
    auto robot = std::make_unique<Robot>();
    robot->link = options_.links.LinkOf(id);
    robot->max_speed_mps = scenario->MaxSpeedOf(index);
    robot->radius_m = scenario->RadiusOf(index);
    robot->pose_writer = participant_.CreateWriter<msg::Pose>({transport::PosePartition(id)});
    robot->endpoints = std::make_unique<internal::RobotEndpoints>(
        *ros_, robot->link, options_.links.pose_qos,
        [this, id = id](const MeasuredPose& m) { OnPose(id, m); });
    spdlog::info("robot {}: pose from {} ({}), commands to {} ({})", id.value(),
                 robot->link.PoseTopicDds(), umbra::ToString(robot->link.pose_source),
                 robot->link.CommandTopicDds(), umbra::ToString(robot->link.command_sink));
    made[id] = std::move(robot);
  }
  std::lock_guard lock(mutex_);
  robots_.merge(made);
  synced_version_ = version;
}

void Ros2BridgeApp::DriveRobots(double now_s) {
  const HardwareOptions& hw = scenario_->hardware;
  const double dt_s = 1.0 / hw.rate_hz;
  const double margin_m = 1e-3 * scenario_->region.Diameter();
  for (auto& [id, robot_ptr] : robots_) {
    Robot& robot = *robot_ptr;
    HoldReason hold = HoldReason::kNone;
    if (!robot.pose)
      hold = HoldReason::kNoPose;
    else if (now_s - robot.pose_received_s > options_.links.pose_timeout_s)
      hold = HoldReason::kStalePose;
    else if (!scenario_->region.Contains(robot.pose->position_m, margin_m))
      hold = HoldReason::kOutsideRegion;
    else if (now_s - robot.last_command_s > hw.cmd_timeout_s || now_s > robot.command_expires_s) {
      hold = HoldReason::kNoCommand;
    }
    std::optional<HoldLog::Line> line;
    if (hold != robot.hold) {
      if (robot.hold == HoldReason::kNone) ++counters_.holds;
      line = robot.hold_log.OnChange(robot.hold, hold, now_s);
      robot.hold = hold;
    } else {
      line = robot.hold_log.OnSteady(hold, now_s);
    }
    if (line && line->news)
      spdlog::warn("{}", FormatHoldLine(id, *line));
    else if (line)
      spdlog::info("{}", FormatHoldLine(id, *line));
    if (hold == HoldReason::kNoCommand) robot.setpoint = Vec2::Zero();
    Vec2 target = hold == HoldReason::kNone ? robot.setpoint : Vec2::Zero();
    if (target.norm() > robot.max_speed_mps) target *= robot.max_speed_mps / target.norm();
    Vec2 dv = target - robot.applied;
    const double max_dv = hw.max_accel_mps2 * dt_s;
    if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
    // Held robots stop at once: a real robot's own controller brakes.
    robot.applied = hold == HoldReason::kNone ? Vec2(robot.applied + dv) : Vec2::Zero();
    if (!robot.pose) {
      robot.endpoints->Write({});
      continue;
    }
    const BodyTwist twist = ToBodyTwist(robot.applied, robot.pose->heading_rad, hw);
    robot.endpoints->Write(twist);
  }
}

void Ros2BridgeApp::PublishPoses(double now_s) {
  const std::int64_t stamp = transport::NowNs();
  for (auto& [id, robot] : robots_) {
    if (!robot->pose || !robot->pose_unpublished || now_s < robot->next_pose_s) continue;
    const Vec2 velocity = robot->pose->velocity_mps.value_or(Vec2::Zero());
    const msg::Pose pose = transport::ToMessage(
        transport::PoseSample{id, robot->pose->position_m, velocity, ++pose_seq_, stamp});
    robot->pose_writer->Write(pose);
    robot->pose_unpublished = false;
    robot->next_pose_s =
        std::max(robot->next_pose_s + 1.0 / scenario_->hardware.pose_rate_hz, now_s);
  }
}

void Ros2BridgeApp::CheckSeparations(double now_s) {
  std::vector<sim::BodyAt> bodies;
  for (const auto& [id, robot] : robots_) {
    if (robot->pose) bodies.push_back({id, robot->pose->position_m, robot->radius_m});
  }
  separations_.Check(now_s, bodies, 1e-9 * scenario_->region.Diameter());
  sim::ReportOverlaps(separations_.Drain(), options_.events_file);
}

void Ros2BridgeApp::SaveState() const {
  sim::BridgeState state;
  state.separations = separations_.record();
  for (const auto& [id, robot] : robots_) {
    if (robot->pose) state.positions_m[id] = robot->pose->position_m;
  }
  sim::SaveBridgeState(options_.state_file, state);
}

void Ros2BridgeApp::Run() {
  {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return stop_ || scenario_.has_value(); });
  }
  auto next = std::chrono::steady_clock::now();
  double next_save_s = NowS();
  constexpr double kSavePeriod_s = 0.2;
  while (!stop_) {
    SyncRobots();
    double period_s = 0.01;
    {
      std::lock_guard lock(mutex_);
      period_s = 1.0 / scenario_->hardware.rate_hz;
      const double now_s = NowS();
      DriveRobots(now_s);
      PublishPoses(now_s);
      CheckSeparations(now_s);
      if (now_s >= next_save_s) {
        SaveState();
        next_save_s = now_s + kSavePeriod_s;
      }
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(period_s));
    std::unique_lock lock(mutex_);
    wake_.wait_until(lock, next, [this] { return stop_.load(); });
  }
  StopRobots();
  std::lock_guard lock(mutex_);
  if (scenario_) SaveState();
  spdlog::info(
      "umbra-ros2-bridge done: {} commands accepted, {} unknown, {} poses received, {} holds; "
      "min separation {:.6f} m, {} overlaps",
      counters_.commands_accepted, counters_.commands_unknown, counters_.poses_received,
      counters_.holds, separations_.record().min_separation_m, separations_.record().overlaps);
}

void Ros2BridgeApp::StopRobots() {
  std::vector<internal::RobotEndpoints*> endpoints;
  {
    std::lock_guard lock(mutex_);
    for (auto& [id, robot] : robots_) {
      robot->applied = robot->setpoint = Vec2::Zero();
      robot->endpoints->Write({});
      endpoints.push_back(robot->endpoints.get());
    }
  }
  int acknowledged = 0;
  for (internal::RobotEndpoints* e : endpoints)
    acknowledged += e->WaitForAcknowledgments(1.0) ? 1 : 0;
  spdlog::info("zero Twist sent to {} robots, acknowledged by {}", endpoints.size(), acknowledged);
}

void Ros2BridgeApp::Stop() {
  stop_ = true;
  wake_.notify_all();
}

}  // namespace umbra::ros2
