#include "umbra/transport/convert.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "umbra/core/check.h"

namespace umbra::transport {
namespace {

// Decode and ToMessage convert the kinds by value.
static_assert(static_cast<int>(CommandKind::kStart) == msg::COMMAND_START &&
              static_cast<int>(CommandKind::kPause) == msg::COMMAND_PAUSE &&
              static_cast<int>(CommandKind::kResume) == msg::COMMAND_RESUME &&
              static_cast<int>(CommandKind::kStop) == msg::COMMAND_STOP &&
              static_cast<int>(CommandKind::kShutdown) == msg::COMMAND_SHUTDOWN &&
              static_cast<int>(CommandKind::kSetLoss) == msg::COMMAND_SET_LOSS);

// Generous caps on a mission's lists, so an absurd sample is refused before
// any quadratic check runs on it.
constexpr std::size_t kMaxRegionVertices = 4096;
constexpr std::size_t kMaxComponents = 4096;
constexpr std::size_t kMaxRobots = 4096;
constexpr std::size_t kMaxClaimantLength = 255;
// A robot alone has at most two active edges (controller.h); a robot pressed
// into a corner by neighbours may report a few more (joint_projection.h).
constexpr std::size_t kMaxActiveEdges = 8;
// Bodies touching one body: more than this cannot fit around it.
constexpr std::size_t kMaxContacts = 64;
// The largest body radius accepted from the wire, m.
constexpr double kMaxRadius_m = 1e3;

// One number of ControllerOptions or HardwareOptions and its field in the
// message: the copies both ways run over these tables.
template <class Options, class Params>
struct ParamField {
  double Options::*option;
  double (*get)(const Params&);
  void (*set)(Params&, double);
};
#define UMBRA_PARAM(Options, Params, name)                    \
  ParamField<Options, Params> {                               \
    &Options::name, [](const Params& p) { return p.name(); }, \
        [](Params& p, double value) { p.name(value); }        \
  }
constexpr ParamField<ControllerOptions, msg::ControllerParams> kControllerFields[] = {
    UMBRA_PARAM(ControllerOptions, msg::ControllerParams, gain_per_s),
    UMBRA_PARAM(ControllerOptions, msg::ControllerParams, rate_hz),
    UMBRA_PARAM(ControllerOptions, msg::ControllerParams, tolerance),
    UMBRA_PARAM(ControllerOptions, msg::ControllerParams, max_time_s),
    UMBRA_PARAM(ControllerOptions, msg::ControllerParams, path_exposure_weight),
    UMBRA_PARAM(ControllerOptions, msg::ControllerParams, transit_exposure_weight),
};
// The drive model is not a number: ToMessage and FromMessage copy it.
constexpr ParamField<HardwareOptions, msg::HardwareParams> kHardwareFields[] = {
    UMBRA_PARAM(HardwareOptions, msg::HardwareParams, max_speed_mps),
    UMBRA_PARAM(HardwareOptions, msg::HardwareParams, max_accel_mps2),
    UMBRA_PARAM(HardwareOptions, msg::HardwareParams, cmd_loss),
    UMBRA_PARAM(HardwareOptions, msg::HardwareParams, pose_loss),
    UMBRA_PARAM(HardwareOptions, msg::HardwareParams, cmd_timeout_s),
    UMBRA_PARAM(HardwareOptions, msg::HardwareParams, rate_hz),
    UMBRA_PARAM(HardwareOptions, msg::HardwareParams, pose_rate_hz),
    UMBRA_PARAM(HardwareOptions, msg::HardwareParams, max_turn_rate_rps),
    UMBRA_PARAM(HardwareOptions, msg::HardwareParams, lookahead_m),
};
#undef UMBRA_PARAM

// Collects the first problem of a sample; `ok()` is false once one is found.
class Check {
 public:
  Check(const char* type, std::string* why) : type_(type), why_(why) {}

  void PositiveId(std::int32_t id) {
    if (ok_ && id <= 0) Fail("id", std::to_string(id), "must be positive");
  }
  void Finite(const char* field, double value) {
    if (ok_ && !std::isfinite(value)) Fail(field, FormatValue(value), "is not finite");
  }
  void Bounded(const char* field, double value, double limit) {
    Finite(field, value);
    if (ok_ && std::abs(value) > limit) {
      Fail(field, FormatValue(value), "exceeds " + FormatValue(limit) + " in magnitude");
    }
  }
  void NonNegative(const char* field, double value) {
    Finite(field, value);
    if (ok_ && value < 0.0) Fail(field, FormatValue(value), "is negative");
  }
  void Stamp(std::int64_t stamp_ns) {
    if (ok_ && stamp_ns < 0) Fail("stamp_ns", std::to_string(stamp_ns), "is negative");
  }
  /// `value()` and `problem()` make the message's strings, only on failure:
  /// every received sample passes here.
  template <typename Value, typename Problem>
  void Require(bool condition, const char* field, Value value, Problem problem) {
    if (ok_ && !condition) Fail(field, value(), problem());
  }
  bool ok() const { return ok_; }

 private:
  void Fail(const char* field, const std::string& value, const std::string& problem) {
    ok_ = false;
    if (why_ != nullptr) *why_ = std::string(type_) + "." + field + " = " + value + " " + problem;
  }

  const char* type_;
  std::string* why_;
  bool ok_ = true;
};

msg::GaussianMixture ToMessage(const GaussianMixture& mixture) {
  msg::GaussianMixture out;
  out.floor(mixture.floor);
  for (const GaussianComponent& c : mixture.components) {
    msg::GaussianComponent m;
    m.mean_x(c.mean.x());
    m.mean_y(c.mean.y());
    m.cov_xx(c.covariance(0, 0));
    m.cov_xy(c.covariance(0, 1));
    m.cov_yy(c.covariance(1, 1));
    m.weight(c.weight);
    out.components().push_back(m);
  }
  return out;
}

GaussianMixture FromMessage(const msg::GaussianMixture& mixture, const char* field) {
  if (mixture.components().size() > kMaxComponents) {
    throw std::invalid_argument(
        std::string("mission: ") + field + ": " + std::to_string(mixture.components().size()) +
        " components exceed the limit of " + std::to_string(kMaxComponents));
  }
  GaussianMixture out;
  out.floor = mixture.floor();
  for (const msg::GaussianComponent& m : mixture.components()) {
    GaussianComponent c;
    c.mean = Vec2(m.mean_x(), m.mean_y());
    c.covariance << m.cov_xx(), m.cov_xy(), m.cov_xy(), m.cov_yy();
    c.weight = m.weight();
    out.components.push_back(c);
  }
  try {
    out.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("mission: ") + field + ": " + e.what());
  }
  return out;
}

// Runs `validate`, prefixing its message with "mission: ".
template <class F>
void Prefixed(F&& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("mission: ") + e.what());
  }
}

}  // namespace

msg::Mission ToMessage(const Scenario& scenario, std::uint32_t version, std::int64_t start_ns) {
  msg::Mission out;
  out.version(version);
  out.name(scenario.name);
  for (const Vec2& v : scenario.region.vertices()) {
    msg::Point2 p;
    p.x(v.x());
    p.y(v.y());
    out.region().push_back(p);
  }
  out.k1(scenario.k1);
  out.k2(scenario.k2);
  out.interest(ToMessage(scenario.interest));
  out.avoid(ToMessage(scenario.avoid));
  for (const auto& f : kControllerFields) f.set(out.controller(), scenario.controller.*f.option);
  for (const auto& f : kHardwareFields) f.set(out.hardware(), scenario.hardware.*f.option);
  out.hardware().drive_model(scenario.hardware.model == DriveModel::kUnicycle ? 1 : 0);
  for (const RobotSpec& robot : scenario.robots) {
    msg::RobotEntry r;
    r.id(robot.id.value());
    r.start_x(robot.start.x());
    r.start_y(robot.start.y());
    r.max_speed_mps(robot.max_speed_mps.value_or(0.0));
    r.radius_m(scenario.BodyRadiusOf(out.robots().size()));
    r.heading_rad(robot.heading_rad);
    out.robots().push_back(r);
  }
  out.start_ns(start_ns);
  return out;
}

Scenario FromMessage(const msg::Mission& mission) {
  Scenario s;
  s.name = mission.name();
  if (mission.region().size() > kMaxRegionVertices) {
    throw std::invalid_argument("mission: region: " + std::to_string(mission.region().size()) +
                                " vertices exceed the limit of " +
                                std::to_string(kMaxRegionVertices));
  }
  std::vector<Vec2> vertices;
  vertices.reserve(mission.region().size());
  for (const msg::Point2& p : mission.region()) vertices.emplace_back(p.x(), p.y());
  Prefixed([&] {
    try {
      s.region = ConvexPolygon::FromVertices(std::move(vertices));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("region: ") + e.what());
    }
  });
  s.k1 = mission.k1();
  s.k2 = mission.k2();
  s.interest = FromMessage(mission.interest(), "interest");
  s.avoid = FromMessage(mission.avoid(), "avoid");

  const msg::ControllerParams& c = mission.controller();
  for (const auto& f : kControllerFields) s.controller.*f.option = f.get(c);
  Prefixed([&] { s.controller.Validate(); });
  const msg::HardwareParams& h = mission.hardware();
  for (const auto& f : kHardwareFields) s.hardware.*f.option = f.get(h);
  if (h.drive_model() > 1) {
    throw std::invalid_argument(
        "mission: hardware.drive_model must be 0 (single integrator) or 1 (unicycle), got " +
        std::to_string(h.drive_model()));
  }
  s.hardware.model = h.drive_model() == 1 ? DriveModel::kUnicycle : DriveModel::kSingleIntegrator;
  Prefixed([&] { s.hardware.Validate(); });

  if (mission.robots().size() > kMaxRobots) {
    throw std::invalid_argument("mission: robots: " + std::to_string(mission.robots().size()) +
                                " robots exceed the limit of " + std::to_string(kMaxRobots));
  }
  for (std::size_t i = 0; i < mission.robots().size(); ++i) {
    const msg::RobotEntry& r = mission.robots()[i];
    RobotSpec robot;
    robot.id = RobotId(r.id());
    robot.start = Vec2(r.start_x(), r.start_y());
    const double speed = r.max_speed_mps();
    if (speed != 0.0) {
      if (!std::isfinite(speed) || speed < 0.0) {
        throw std::invalid_argument(
            "mission: robots[" + std::to_string(i) + "].max_speed_mps (id " + robot.id.ToString() +
            ") must be finite and > 0 (or 0 for " + "the hardware's), got " + FormatValue(speed));
      }
      robot.max_speed_mps = speed;
    }
    if (!std::isfinite(r.radius_m()) || r.radius_m() < 0.0) {
      throw std::invalid_argument("mission: robots[" + std::to_string(i) + "].radius_m (id " +
                                  robot.id.ToString() + ") must be finite and >= 0, got " +
                                  FormatValue(r.radius_m()));
    }
    if (r.radius_m() > 0.0) robot.radius_m = r.radius_m();
    robot.heading_rad = r.heading_rad();
    s.robots.push_back(robot);
  }
  Prefixed([&] { s.Validate(); });
  return s;
}

std::optional<AgentStateSample> Decode(const msg::AgentState& state, std::string* why) {
  Check check("AgentState", why);
  check.PositiveId(state.id());
  check.Bounded("x", state.x(), kMaxAbsCoordinate_m);
  check.Bounded("y", state.y(), kMaxAbsCoordinate_m);
  check.Bounded("vx", state.vx(), kMaxAbsVelocity_mps);
  check.Bounded("vy", state.vy(), kMaxAbsVelocity_mps);
  check.NonNegative("mass1", state.mass1());
  check.NonNegative("mass2", state.mass2());
  check.NonNegative("direction_m", state.direction_m());
  check.Require(
      state.active_edges().size() <= kMaxActiveEdges, "active_edges",
      [&] { return "[" + std::to_string(state.active_edges().size()) + " edges]"; },
      [] { return "has more than " + std::to_string(kMaxActiveEdges) + " edges"; });
  for (const std::int32_t edge : state.active_edges()) {
    check.Require(
        edge >= 0, "active_edges", [&] { return std::to_string(edge); },
        [] { return "is a negative edge index"; });
  }
  check.Stamp(state.stamp_ns());
  check.NonNegative("radius_m", state.radius_m());
  check.Require(
      state.radius_m() <= kMaxRadius_m, "radius_m", [&] { return FormatValue(state.radius_m()); },
      [] { return "exceeds " + FormatValue(kMaxRadius_m) + " m"; });
  check.Finite("gradient_x", state.gradient_x());
  check.Finite("gradient_y", state.gradient_y());
  check.NonNegative("gradient_scale", state.gradient_scale());
  check.Bounded("pose_vx", state.pose_vx(), kMaxAbsVelocity_mps);
  check.Bounded("pose_vy", state.pose_vy(), kMaxAbsVelocity_mps);
  check.Require(
      state.pose_stamp_ns() >= 0, "pose_stamp_ns",
      [&] { return std::to_string(state.pose_stamp_ns()); }, [] { return "is negative"; });
  check.Require(
      state.contacts().size() <= kMaxContacts, "contacts",
      [&] { return "[" + std::to_string(state.contacts().size()) + " ids]"; },
      [] { return "has more than " + std::to_string(kMaxContacts) + " ids"; });
  for (const std::int32_t id : state.contacts()) {
    check.Require(
        id > 0, "contacts", [&] { return std::to_string(id); },
        [] { return "is not a positive robot id"; });
  }
  if (!check.ok()) return std::nullopt;
  AgentStateSample out;
  out.id = RobotId(state.id());
  out.mission_version = state.mission_version();
  out.position_m = Vec2(state.x(), state.y());
  out.commanded_velocity_mps = Vec2(state.vx(), state.vy());
  out.mass1 = state.mass1();
  out.mass2 = state.mass2();
  out.direction_m = state.direction_m();
  out.active_edges.assign(state.active_edges().begin(), state.active_edges().end());
  out.converged = state.converged();
  out.kkt = state.kkt();
  out.seq = state.seq();
  out.stamp_ns = state.stamp_ns();
  out.radius_m = state.radius_m();
  out.gradient = Vec2(state.gradient_x(), state.gradient_y());
  out.gradient_scale = state.gradient_scale();
  out.pose_velocity_mps = Vec2(state.pose_vx(), state.pose_vy());
  out.pose_stamp_ns = state.pose_stamp_ns();
  out.contacts.reserve(state.contacts().size());
  for (const std::int32_t id : state.contacts()) out.contacts.emplace_back(id);
  return out;
}

std::optional<PoseSample> Decode(const msg::Pose& pose, std::string* why) {
  Check check("Pose", why);
  check.PositiveId(pose.id());
  check.Bounded("x", pose.x(), kMaxAbsCoordinate_m);
  check.Bounded("y", pose.y(), kMaxAbsCoordinate_m);
  check.Bounded("vx", pose.vx(), kMaxAbsVelocity_mps);
  check.Bounded("vy", pose.vy(), kMaxAbsVelocity_mps);
  check.Stamp(pose.stamp_ns());
  if (!check.ok()) return std::nullopt;
  return PoseSample{RobotId(pose.id()), Vec2(pose.x(), pose.y()), Vec2(pose.vx(), pose.vy()),
                    pose.seq(), pose.stamp_ns()};
}

std::optional<VelocityCommandSample> Decode(const msg::VelocityCommand& command, std::string* why) {
  Check check("VelocityCommand", why);
  check.PositiveId(command.id());
  check.Bounded("vx", command.vx(), kMaxAbsVelocity_mps);
  check.Bounded("vy", command.vy(), kMaxAbsVelocity_mps);
  check.NonNegative("valid_for_s", command.valid_for_s());
  check.Stamp(command.stamp_ns());
  if (!check.ok()) return std::nullopt;
  return VelocityCommandSample{RobotId(command.id()), Vec2(command.vx(), command.vy()),
                               command.seq(), command.stamp_ns(), command.valid_for_s()};
}

std::optional<SupervisorCommandSample> Decode(const msg::SupervisorCommand& command,
                                              std::string* why) {
  Check check("SupervisorCommand", why);
  const auto kind = static_cast<std::uint32_t>(command.kind());
  check.Require(
      kind <= static_cast<std::uint32_t>(msg::COMMAND_SET_LOSS), "kind",
      [&] { return std::to_string(kind); }, [] { return "is not a CommandKind"; });
  for (const auto& [name, p] :
       {std::pair{"cmd_loss", command.cmd_loss()}, {"pose_loss", command.pose_loss()}}) {
    const double probability = p;  // clang 14 cannot capture a structured binding
    check.Require(
        probability >= 0.0 && probability < 1.0, name, [&] { return FormatValue(probability); },
        [] { return "is not a probability in [0, 1)"; });
  }
  check.Require(
      command.target_id() >= 0, "target_id", [&] { return std::to_string(command.target_id()); },
      [] { return "is negative (0 means every agent)"; });
  check.Stamp(command.stamp_ns());
  if (!check.ok()) return std::nullopt;
  SupervisorCommandSample out;
  out.kind = static_cast<CommandKind>(kind);  // the two enums list the kinds in one order
  if (command.target_id() != 0) out.target = RobotId(command.target_id());
  out.cmd_loss = command.cmd_loss();
  out.pose_loss = command.pose_loss();
  out.seq = command.seq();
  out.stamp_ns = command.stamp_ns();
  return out;
}

std::optional<IdClaimSample> Decode(const msg::IdClaim& claim, std::string* why) {
  Check check("IdClaim", why);
  check.PositiveId(claim.id());
  check.Require(
      !claim.claimant().empty(), "claimant", [] { return "''"; }, [] { return "is empty"; });
  check.Require(
      claim.claimant().size() <= kMaxClaimantLength, "claimant",
      [&] { return "[" + std::to_string(claim.claimant().size()) + " characters]"; },
      [] { return "is longer than " + std::to_string(kMaxClaimantLength); });
  check.Stamp(claim.stamp_ns());
  if (!check.ok()) return std::nullopt;
  return IdClaimSample{RobotId(claim.id()), claim.claimant(), claim.stamp_ns()};
}

std::optional<MissionSample> Decode(const msg::Mission& mission, std::string* why) {
  if (mission.start_ns() < 0) {
    if (why != nullptr)
      *why = "mission start_ns must be >= 0, got " + std::to_string(mission.start_ns());
    return std::nullopt;
  }
  try {
    return MissionSample{FromMessage(mission), mission.version(), mission.start_ns()};
  } catch (const std::invalid_argument& e) {
    if (why != nullptr) *why = e.what();
    return std::nullopt;
  }
}

msg::AgentState ToMessage(const AgentStateSample& state) {
  msg::AgentState out;
  out.id(state.id.value());
  out.mission_version(state.mission_version);
  out.x(state.position_m.x());
  out.y(state.position_m.y());
  out.vx(state.commanded_velocity_mps.x());
  out.vy(state.commanded_velocity_mps.y());
  out.mass1(std::max(0.0, state.mass1));
  out.mass2(std::max(0.0, state.mass2));
  out.direction_m(state.direction_m);
  out.active_edges(std::vector<std::int32_t>(state.active_edges.begin(), state.active_edges.end()));
  out.converged(state.converged);
  out.kkt(state.kkt);
  out.seq(state.seq);
  out.stamp_ns(state.stamp_ns);
  out.radius_m(state.radius_m);
  out.gradient_x(state.gradient.x());
  out.gradient_y(state.gradient.y());
  out.gradient_scale(std::max(0.0, state.gradient_scale));
  out.pose_vx(state.pose_velocity_mps.x());
  out.pose_vy(state.pose_velocity_mps.y());
  out.pose_stamp_ns(std::max<std::int64_t>(0, state.pose_stamp_ns));
  std::vector<std::int32_t> contacts;
  contacts.reserve(state.contacts.size());
  for (RobotId id : state.contacts) contacts.push_back(id.value());
  out.contacts(std::move(contacts));
  return out;
}

msg::Pose ToMessage(const PoseSample& pose) {
  msg::Pose out;
  out.id(pose.id.value());
  out.x(pose.position_m.x());
  out.y(pose.position_m.y());
  out.vx(pose.velocity_mps.x());
  out.vy(pose.velocity_mps.y());
  out.seq(pose.seq);
  out.stamp_ns(pose.stamp_ns);
  return out;
}

msg::VelocityCommand ToMessage(const VelocityCommandSample& command) {
  msg::VelocityCommand out;
  out.id(command.id.value());
  out.vx(command.velocity_mps.x());
  out.vy(command.velocity_mps.y());
  out.seq(command.seq);
  out.stamp_ns(command.stamp_ns);
  out.valid_for_s(command.valid_for_s);
  return out;
}

msg::SupervisorCommand ToMessage(const SupervisorCommandSample& command) {
  msg::SupervisorCommand out;
  out.kind(static_cast<msg::CommandKind>(command.kind));
  out.target_id(command.target ? command.target->value() : 0);
  out.cmd_loss(command.cmd_loss);
  out.pose_loss(command.pose_loss);
  out.seq(command.seq);
  out.stamp_ns(command.stamp_ns);
  return out;
}

msg::IdClaim ToMessage(const IdClaimSample& claim) {
  msg::IdClaim out;
  out.id(claim.id.value());
  out.claimant(claim.claimant);
  out.stamp_ns(claim.stamp_ns);
  return out;
}

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace umbra::transport
