#include "umbra/transport/convert.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace umbra::transport {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

GaussianComponent Component(double x, double y, double sxx, double sxy, double syy, double w) {
  GaussianComponent c;
  c.mean = Vec2(x, y);
  c.covariance << sxx, sxy, sxy, syy;
  c.weight = w;
  return c;
}

// A valid mission with every field away from its default.
Scenario MakeScenario() {
  Scenario s;
  s.name = "two hills, one tower";
  s.region = ConvexPolygon::FromVertices({{0, 0}, {10, 0}, {12, 6}, {5, 10}, {-1, 5}});
  s.k1 = 1.5;
  s.k2 = 0.25;
  s.interest.floor = 0.01;
  s.interest.components = {Component(3, 3, 1.0, 0.2, 2.0, 4.0), Component(8, 5, 0.5, 0, 0.5, 1)};
  s.avoid.floor = 0.0;
  s.avoid.components = {Component(6, 7, 2.0, -0.5, 1.0, 3.0)};
  s.controller.gain_per_s = 2.0;
  s.controller.rate_hz = 25.0;
  s.controller.tolerance = 1e-3;
  s.controller.max_time_s = 120.0;
  s.controller.path_exposure_weight = 0.75;
  s.controller.transit_exposure_weight = 40.0;
  s.hardware.max_speed_mps = 0.75;
  s.hardware.max_accel_mps2 = 1.5;
  s.hardware.cmd_loss = 0.1;
  s.hardware.pose_loss = 0.05;
  s.hardware.cmd_timeout_s = 0.3;
  s.hardware.rate_hz = 50.0;
  s.hardware.model = DriveModel::kUnicycle;
  s.hardware.max_turn_rate_rps = 1.5;
  s.hardware.lookahead_m = 0.08;
  s.robot_radius_m = 0.2;
  s.robots = {RobotSpec{RobotId(1), Vec2(1, 1), std::nullopt, std::nullopt, -2.5},
              RobotSpec{RobotId(7), Vec2(9, 2), 0.3, 0.35, 1.25},
              RobotSpec{RobotId(3), Vec2(4, 8), std::nullopt, std::nullopt}};
  s.Validate();
  return s;
}

void ExpectMixturesEqual(const GaussianMixture& a, const GaussianMixture& b) {
  EXPECT_EQ(a.floor, b.floor);
  ASSERT_EQ(a.components.size(), b.components.size());
  for (std::size_t j = 0; j < a.components.size(); ++j) {
    EXPECT_EQ(a.components[j].mean, b.components[j].mean) << "component " << j;
    EXPECT_EQ(a.components[j].covariance, b.components[j].covariance) << "component " << j;
    EXPECT_EQ(a.components[j].weight, b.components[j].weight) << "component " << j;
  }
}

TEST(Convert, MissionRoundTripKeepsEveryField) {
  const Scenario in = MakeScenario();
  const msg::Mission mission = ToMessage(in, 42);
  EXPECT_EQ(mission.version(), 42u);
  const Scenario out = FromMessage(mission);

  EXPECT_EQ(out.name, in.name);
  ASSERT_EQ(out.region.size(), in.region.size());
  for (std::size_t k = 0; k < in.region.size(); ++k) {
    EXPECT_EQ(out.region.vertex(k), in.region.vertex(k)) << "vertex " << k;
  }
  EXPECT_EQ(out.k1, in.k1);
  EXPECT_EQ(out.k2, in.k2);
  ExpectMixturesEqual(out.interest, in.interest);
  ExpectMixturesEqual(out.avoid, in.avoid);
  EXPECT_EQ(out.controller.gain_per_s, in.controller.gain_per_s);
  EXPECT_EQ(out.controller.rate_hz, in.controller.rate_hz);
  EXPECT_EQ(out.controller.tolerance, in.controller.tolerance);
  EXPECT_EQ(out.controller.max_time_s, in.controller.max_time_s);
  EXPECT_EQ(out.controller.path_exposure_weight, in.controller.path_exposure_weight);
  EXPECT_EQ(out.controller.transit_exposure_weight, in.controller.transit_exposure_weight);
  EXPECT_EQ(out.hardware.max_speed_mps, in.hardware.max_speed_mps);
  EXPECT_EQ(out.hardware.max_accel_mps2, in.hardware.max_accel_mps2);
  EXPECT_EQ(out.hardware.cmd_loss, in.hardware.cmd_loss);
  EXPECT_EQ(out.hardware.pose_loss, in.hardware.pose_loss);
  EXPECT_EQ(out.hardware.cmd_timeout_s, in.hardware.cmd_timeout_s);
  EXPECT_EQ(out.hardware.rate_hz, in.hardware.rate_hz);
  EXPECT_EQ(out.hardware.model, DriveModel::kUnicycle);
  EXPECT_EQ(out.hardware.max_turn_rate_rps, in.hardware.max_turn_rate_rps);
  EXPECT_EQ(out.hardware.lookahead_m, in.hardware.lookahead_m);
  ASSERT_EQ(out.robots.size(), in.robots.size());
  for (std::size_t i = 0; i < in.robots.size(); ++i) {
    EXPECT_EQ(out.robots[i].id, in.robots[i].id) << "robot " << i;
    EXPECT_EQ(out.robots[i].start, in.robots[i].start) << "robot " << i;
    EXPECT_EQ(out.robots[i].max_speed_mps, in.robots[i].max_speed_mps) << "robot " << i;
    EXPECT_EQ(out.RadiusOf(i), in.RadiusOf(i)) << "robot " << i;
    EXPECT_EQ(out.BodyRadiusOf(i), in.BodyRadiusOf(i)) << "robot " << i;
    EXPECT_EQ(out.robots[i].heading_rad, in.robots[i].heading_rad) << "robot " << i;
  }
}

TEST(Convert, MissionCarriesTheBodyRadiusNotTheUnicycleFootprint) {
  const msg::Mission mission = ToMessage(MakeScenario(), 1);
  EXPECT_EQ(mission.robots()[1].radius_m(), 0.35);
  EXPECT_EQ(mission.hardware().drive_model(), 1);
}

TEST(Convert, RefusesAnUnknownDriveModelOrAUnicycleWithoutLookahead) {
  msg::Mission mission = ToMessage(MakeScenario(), 1);
  mission.hardware().drive_model(2);
  EXPECT_THAT([&] { FromMessage(mission); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("drive_model")));
  mission = ToMessage(MakeScenario(), 1);
  mission.hardware().lookahead_m(0.0);
  EXPECT_THAT([&] { FromMessage(mission); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("lookahead_m")));
  mission = ToMessage(MakeScenario(), 1);
  mission.robots()[0].heading_rad(kNaN);
  EXPECT_THAT([&] { FromMessage(mission); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("heading_rad")));
}

TEST(Convert, RobotWithoutOwnSpeedIsSentAsZero) {
  const msg::Mission mission = ToMessage(MakeScenario(), 1);
  EXPECT_EQ(mission.robots()[0].max_speed_mps(), 0.0);
  EXPECT_EQ(mission.robots()[1].max_speed_mps(), 0.3);
}

TEST(Convert, MissionFromTheWireKeepsTheRegionCounterClockwise) {
  msg::Mission mission = ToMessage(MakeScenario(), 1);
  std::reverse(mission.region().begin(), mission.region().end());
  const Scenario out = FromMessage(mission);
  EXPECT_GT(out.region.Area(), 0.0);
  EXPECT_NEAR(out.region.Area(), MakeScenario().region.Area(), 1e-12);
}

// One way to break a valid mission, and what the error must mention.
struct MissionDefect {
  std::string name;
  std::function<void(msg::Mission&)> mutate;
  std::string expected;
};

class MissionRejection : public ::testing::TestWithParam<MissionDefect> {};

TEST_P(MissionRejection, ThrowsInvalidArgumentNamingTheField) {
  msg::Mission mission = ToMessage(MakeScenario(), 3);
  GetParam().mutate(mission);
  try {
    FromMessage(mission);
    FAIL() << "FromMessage accepted a mission with " << GetParam().name;
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), StartsWith("mission: "));
    EXPECT_THAT(e.what(), HasSubstr(GetParam().expected));
  }
  std::string why;
  EXPECT_FALSE(IsValid(mission, &why));
  EXPECT_THAT(why, HasSubstr(GetParam().expected));
}

msg::Point2 Point(double x, double y) {
  msg::Point2 p;
  p.x(x);
  p.y(y);
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Convert, MissionRejection,
    ::testing::Values(
        MissionDefect{
            "NonConvexRegion",
            [](msg::Mission& m) {
              m.region() = {Point(0, 0), Point(10, 0), Point(5, 2), Point(10, 10), Point(0, 10)};
            },
            "region"},
        MissionDefect{"TwoVertexRegion",
                      [](msg::Mission& m) {
                        m.region() = {Point(0, 0), Point(1, 0)};
                      },
                      "region"},
        MissionDefect{"NaNVertex", [](msg::Mission& m) { m.region()[2].x(kNaN); }, "region"},
        MissionDefect{"NaNWeight",
                      [](msg::Mission& m) { m.interest().components()[1].weight(kNaN); },
                      "interest: component 1: weight"},
        MissionDefect{"NegativeAvoidFloor", [](msg::Mission& m) { m.avoid().floor(-1.0); },
                      "avoid: floor"},
        MissionDefect{"IndefiniteCovariance",
                      [](msg::Mission& m) { m.avoid().components()[0].cov_xy(5.0); },
                      "avoid: component 0: cov"},
        MissionDefect{"InfiniteMean",
                      [](msg::Mission& m) { m.interest().components()[0].mean_x(kInf); },
                      "interest: component 0: mean"},
        MissionDefect{"ZeroK1", [](msg::Mission& m) { m.k1(0.0); }, "k1"},
        MissionDefect{"NaNK2", [](msg::Mission& m) { m.k2(kNaN); }, "k2"},
        MissionDefect{"ZeroControlRate", [](msg::Mission& m) { m.controller().rate_hz(0.0); },
                      "controller.rate_hz"},
        MissionDefect{"NaNGain", [](msg::Mission& m) { m.controller().gain_per_s(kNaN); },
                      "controller.gain"},
        MissionDefect{"NegativePathExposureWeight",
                      [](msg::Mission& m) { m.controller().path_exposure_weight(-1.0); },
                      "controller.path_exposure_weight must be >= 0, got -1"},
        MissionDefect{"CertainCommandLoss", [](msg::Mission& m) { m.hardware().cmd_loss(1.0); },
                      "hardware.cmd_loss"},
        MissionDefect{"NegativeHardwareSpeed",
                      [](msg::Mission& m) { m.hardware().max_speed_mps(-0.5); },
                      "hardware.max_speed_mps"},
        MissionDefect{"NegativeRobotSpeed",
                      [](msg::Mission& m) { m.robots()[2].max_speed_mps(-1.0); },
                      "robots[2].max_speed_mps"},
        MissionDefect{"NaNRobotSpeed", [](msg::Mission& m) { m.robots()[0].max_speed_mps(kNaN); },
                      "robots[0].max_speed_mps"},
        MissionDefect{"NegativeRadius", [](msg::Mission& m) { m.robots()[1].radius_m(-0.2); },
                      "robots[1].radius_m (id 7) must be finite and >= 0, got -0.2"},
        MissionDefect{"OverlappingBodies", [](msg::Mission& m) { m.robots()[0].radius_m(5.0); },
                      "robots[0].start"},
        MissionDefect{"ZeroRobotId", [](msg::Mission& m) { m.robots()[1].id(0); }, "robots[1]"},
        MissionDefect{"DuplicateRobotId", [](msg::Mission& m) { m.robots()[2].id(1); }, "robots"},
        MissionDefect{"StartOutsideRegion", [](msg::Mission& m) { m.robots()[0].start_x(50.0); },
                      "robots[0]"},
        MissionDefect{"NoRobots", [](msg::Mission& m) { m.robots().clear(); }, "robots"},
        MissionDefect{"TooManyVertices",
                      [](msg::Mission& m) { m.region().resize(5000, Point(0, 0)); },
                      "region: 5000 vertices"}),
    [](const ::testing::TestParamInfo<MissionDefect>& info) { return info.param.name; });

msg::AgentState ValidState() {
  msg::AgentState s;
  s.id(4);
  s.mission_version(2);
  s.x(1.0);
  s.y(-2.0);
  s.vx(0.1);
  s.vy(-0.1);
  s.mass1(3.0);
  s.mass2(0.5);
  s.direction_m(0.01);
  s.active_edges({0, 3});
  s.seq(99);
  s.stamp_ns(NowNs());
  return s;
}

TEST(Convert, AcceptsAValidAgentStateAndLeavesWhyAlone) {
  std::string why = "untouched";
  EXPECT_TRUE(IsValid(ValidState(), &why));
  EXPECT_EQ(why, "untouched");
  EXPECT_TRUE(IsValid(ValidState(), nullptr));
}

TEST(Convert, AcceptsCoordinatesOnTheLimit) {
  msg::AgentState s = ValidState();
  s.x(kMaxAbsCoordinate_m);
  s.y(-kMaxAbsCoordinate_m);
  EXPECT_TRUE(IsValid(s, nullptr));
}

struct StateDefect {
  std::string name;
  std::function<void(msg::AgentState&)> mutate;
  std::string expected;
};

class AgentStateRejection : public ::testing::TestWithParam<StateDefect> {};

TEST_P(AgentStateRejection, ExplainsTheField) {
  msg::AgentState s = ValidState();
  GetParam().mutate(s);
  std::string why;
  EXPECT_FALSE(IsValid(s, &why));
  EXPECT_THAT(why, HasSubstr(GetParam().expected));
  EXPECT_FALSE(IsValid(s, nullptr));
}

INSTANTIATE_TEST_SUITE_P(
    Convert, AgentStateRejection,
    ::testing::Values(
        StateDefect{"ZeroId", [](msg::AgentState& s) { s.id(0); }, "AgentState.id = 0"},
        StateDefect{"NegativeId", [](msg::AgentState& s) { s.id(-3); }, "AgentState.id = -3"},
        StateDefect{"NaNX", [](msg::AgentState& s) { s.x(kNaN); }, "AgentState.x = nan"},
        StateDefect{"InfiniteY", [](msg::AgentState& s) { s.y(-kInf); }, "AgentState.y = -inf"},
        StateDefect{"HugeX", [](msg::AgentState& s) { s.x(2e6); }, "AgentState.x = 2e+06 exceeds"},
        StateDefect{"HugeVelocity", [](msg::AgentState& s) { s.vx(1e4); }, "AgentState.vx"},
        StateDefect{"NaNVelocity", [](msg::AgentState& s) { s.vy(kNaN); }, "AgentState.vy"},
        StateDefect{"NegativeMass", [](msg::AgentState& s) { s.mass1(-1.0); }, "mass1"},
        StateDefect{"NaNMass", [](msg::AgentState& s) { s.mass2(kNaN); }, "mass2"},
        StateDefect{"NegativeDirection", [](msg::AgentState& s) { s.direction_m(-1.0); },
                    "direction_m"},
        StateDefect{"NegativeEdge", [](msg::AgentState& s) { s.active_edges({-1}); },
                    "active_edges"},
        StateDefect{"NineEdges",
                    [](msg::AgentState& s) {
                      s.active_edges({0, 1, 2, 3, 4, 5, 6, 7, 8});
                    },
                    "active_edges"},
        StateDefect{"NegativeRadius", [](msg::AgentState& s) { s.radius_m(-0.1); },
                    "AgentState.radius_m = -0.1"},
        StateDefect{"NaNGradient", [](msg::AgentState& s) { s.gradient_y(kNaN); }, "gradient_y"},
        StateDefect{"NegativeScale", [](msg::AgentState& s) { s.gradient_scale(-1.0); },
                    "gradient_scale"},
        StateDefect{"HugePoseVelocity", [](msg::AgentState& s) { s.pose_vx(2e3); }, "pose_vx"},
        StateDefect{"NegativePoseStamp", [](msg::AgentState& s) { s.pose_stamp_ns(-1); },
                    "pose_stamp_ns"},
        StateDefect{"ZeroContact",
                    [](msg::AgentState& s) {
                      s.contacts({2, 0});
                    },
                    "contacts"},
        StateDefect{"NegativeStamp", [](msg::AgentState& s) { s.stamp_ns(-5); }, "stamp_ns"}),
    [](const ::testing::TestParamInfo<StateDefect>& info) { return info.param.name; });

msg::Pose MakePose(std::int32_t id, double x, double y) {
  msg::Pose p;
  p.id(id);
  p.x(x);
  p.y(y);
  p.stamp_ns(1);
  return p;
}

TEST(Convert, PoseValidation) {
  std::string why;
  EXPECT_TRUE(IsValid(MakePose(1, 3.0, 4.0), &why));
  EXPECT_FALSE(IsValid(MakePose(0, 3.0, 4.0), &why));
  EXPECT_THAT(why, HasSubstr("Pose.id = 0 must be positive"));
  EXPECT_FALSE(IsValid(MakePose(2, kNaN, 4.0), &why));
  EXPECT_THAT(why, HasSubstr("Pose.x = nan is not finite"));
  EXPECT_FALSE(IsValid(MakePose(2, 0.0, kInf), &why));
  EXPECT_THAT(why, HasSubstr("Pose.y = inf"));
  EXPECT_FALSE(IsValid(MakePose(2, -1.5e6, 0.0), &why));
  EXPECT_THAT(why, HasSubstr("Pose.x = -1500000 exceeds 1e+06"));
}

msg::VelocityCommand MakeCommand(std::int32_t id, double vx, double vy) {
  msg::VelocityCommand c;
  c.id(id);
  c.vx(vx);
  c.vy(vy);
  return c;
}

TEST(Convert, VelocityCommandValidation) {
  std::string why;
  EXPECT_TRUE(IsValid(MakeCommand(5, 0.5, -0.5), &why));
  EXPECT_FALSE(IsValid(MakeCommand(-1, 0.5, -0.5), &why));
  EXPECT_THAT(why, HasSubstr("VelocityCommand.id = -1"));
  EXPECT_FALSE(IsValid(MakeCommand(5, kNaN, 0.0), &why));
  EXPECT_THAT(why, HasSubstr("VelocityCommand.vx = nan"));
  EXPECT_FALSE(IsValid(MakeCommand(5, 0.0, -1e9), &why));
  EXPECT_THAT(why, HasSubstr("VelocityCommand.vy = -1e+09 exceeds"));
}

TEST(Convert, SupervisorCommandValidation) {
  msg::SupervisorCommand c;
  c.kind(msg::COMMAND_SHUTDOWN);
  c.target_id(0);
  std::string why;
  EXPECT_TRUE(IsValid(c, &why));
  c.kind(static_cast<msg::CommandKind>(7));
  EXPECT_FALSE(IsValid(c, &why));
  EXPECT_THAT(why, HasSubstr("SupervisorCommand.kind = 7 is not a CommandKind"));
  c.kind(msg::COMMAND_PAUSE);
  c.target_id(-2);
  EXPECT_FALSE(IsValid(c, &why));
  EXPECT_THAT(why, HasSubstr("target_id = -2"));
}

TEST(Convert, IdClaimValidation) {
  msg::IdClaim claim;
  claim.id(3);
  claim.claimant("01.0f.aa");
  std::string why;
  EXPECT_TRUE(IsValid(claim, &why));
  claim.claimant("");
  EXPECT_FALSE(IsValid(claim, &why));
  EXPECT_THAT(why, HasSubstr("IdClaim.claimant"));
  claim.claimant("x");
  claim.id(0);
  EXPECT_FALSE(IsValid(claim, &why));
  EXPECT_THAT(why, HasSubstr("IdClaim.id = 0"));
}

TEST(Convert, NowIsAfter2020AndMonotoneEnough) {
  const std::int64_t a = NowNs();
  const std::int64_t b = NowNs();
  EXPECT_GT(a, 1'577'836'800'000'000'000);  // 2020-01-01T00:00:00Z
  EXPECT_GE(b, a);
}

// The builders and readers are inverses on valid values.
TEST(Convert, AgentStateRoundTripsThroughTheMessage) {
  AgentStateSample sent;
  sent.id = RobotId(7);
  sent.mission_version = 3;
  sent.position_m = Vec2(1.5, -2.25);
  sent.commanded_velocity_mps = Vec2(0.125, -0.5);
  sent.mass1 = 2.5;
  sent.mass2 = 0.75;
  sent.direction_m = 0.02;
  sent.active_edges = {1, 4};
  sent.converged = true;
  sent.kkt = true;
  sent.seq = 41;
  sent.stamp_ns = 1'700'000'000'000'000'000;
  sent.radius_m = 0.2;
  sent.gradient = Vec2(-3.0, 4.0);
  sent.gradient_scale = 6.5;
  sent.pose_velocity_mps = Vec2(0.1, 0.2);
  sent.pose_stamp_ns = 1'699'999'999'950'000'000;
  sent.contacts = {RobotId(2), RobotId(9)};
  std::string why;
  const std::optional<AgentStateSample> got = Decode(ToMessage(sent), &why);
  ASSERT_TRUE(got) << why;
  EXPECT_EQ(got->id, sent.id);
  EXPECT_EQ(got->mission_version, 3u);
  EXPECT_EQ(got->position_m, sent.position_m);
  EXPECT_EQ(got->commanded_velocity_mps, sent.commanded_velocity_mps);
  EXPECT_EQ(got->mass1, 2.5);
  EXPECT_EQ(got->mass2, 0.75);
  EXPECT_EQ(got->direction_m, 0.02);
  EXPECT_EQ(got->active_edges, sent.active_edges);
  EXPECT_TRUE(got->converged && got->kkt);
  EXPECT_EQ(got->seq, 41u);
  EXPECT_EQ(got->stamp_ns, sent.stamp_ns);
  EXPECT_EQ(got->radius_m, 0.2);
  EXPECT_EQ(got->gradient, sent.gradient);
  EXPECT_EQ(got->gradient_scale, 6.5);
  EXPECT_EQ(got->pose_velocity_mps, sent.pose_velocity_mps);
  EXPECT_EQ(got->pose_stamp_ns, sent.pose_stamp_ns);
  EXPECT_EQ(got->contacts, sent.contacts);
}

// Exact integrals of a vanishing density can round below zero; the reader
// refuses negative masses, so the builder sends them as 0.
TEST(Convert, AgentStateBuilderSendsRoundOffNegativesAsZero) {
  AgentStateSample sent;
  sent.id = RobotId(1);
  sent.mass1 = -1e-18;
  sent.mass2 = -2e-19;
  sent.gradient_scale = -1e-18;
  sent.pose_stamp_ns = -5;
  const std::optional<AgentStateSample> got = Decode(ToMessage(sent), nullptr);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->mass1, 0.0);
  EXPECT_EQ(got->mass2, 0.0);
  EXPECT_EQ(got->gradient_scale, 0.0);
  EXPECT_EQ(got->pose_stamp_ns, 0);
}

TEST(Convert, PoseCommandAndClaimRoundTrip) {
  const PoseSample pose{RobotId(3), Vec2(1.25, -2.5), Vec2(0.5, 0.25), 17, 123456789};
  const auto got_pose = Decode(ToMessage(pose), nullptr);
  ASSERT_TRUE(got_pose);
  EXPECT_EQ(got_pose->id, pose.id);
  EXPECT_EQ(got_pose->position_m, pose.position_m);
  EXPECT_EQ(got_pose->velocity_mps, pose.velocity_mps);
  EXPECT_EQ(got_pose->seq, 17u);
  EXPECT_EQ(got_pose->stamp_ns, 123456789);

  const VelocityCommandSample command{RobotId(5), Vec2(-0.3, 0.4), 8, 99, 0.15};
  const auto got_command = Decode(ToMessage(command), nullptr);
  ASSERT_TRUE(got_command);
  EXPECT_EQ(got_command->id, command.id);
  EXPECT_EQ(got_command->velocity_mps, command.velocity_mps);
  EXPECT_EQ(got_command->seq, 8u);
  EXPECT_EQ(got_command->stamp_ns, 99);
  EXPECT_EQ(got_command->valid_for_s, 0.15);

  const IdClaimSample claim{RobotId(12), "01.0f.aa|0.0.1.c1", 42};
  const auto got_claim = Decode(ToMessage(claim), nullptr);
  ASSERT_TRUE(got_claim);
  EXPECT_EQ(got_claim->id, claim.id);
  EXPECT_EQ(got_claim->claimant, claim.claimant);
  EXPECT_EQ(got_claim->stamp_ns, 42);
}

// Target 0 on the wire means every agent; a robot id means that robot only.
TEST(Convert, SupervisorCommandTargetsTheTeamOrOneRobot) {
  SupervisorCommandSample team;
  team.kind = CommandKind::kSetLoss;
  team.cmd_loss = 0.25;
  team.pose_loss = 0.1;
  team.seq = 4;
  EXPECT_EQ(ToMessage(team).target_id(), 0);
  EXPECT_EQ(ToMessage(team).kind(), msg::COMMAND_SET_LOSS);
  const auto got_team = Decode(ToMessage(team), nullptr);
  ASSERT_TRUE(got_team);
  EXPECT_FALSE(got_team->target);
  EXPECT_EQ(got_team->kind, CommandKind::kSetLoss);
  EXPECT_EQ(got_team->cmd_loss, 0.25);
  EXPECT_EQ(got_team->pose_loss, 0.1);
  EXPECT_TRUE(got_team->Addresses(RobotId(3)));

  SupervisorCommandSample one;
  one.kind = CommandKind::kPause;
  one.target = RobotId(3);
  const auto got_one = Decode(ToMessage(one), nullptr);
  ASSERT_TRUE(got_one);
  EXPECT_EQ(got_one->target, RobotId(3));
  EXPECT_EQ(got_one->kind, CommandKind::kPause);
  EXPECT_TRUE(got_one->Addresses(RobotId(3)));
  EXPECT_FALSE(got_one->Addresses(RobotId(4)));
}

// The reader hands over the scenario it validated, with version and start.
TEST(Convert, MissionDecodesToItsScenarioVersionAndStart) {
  msg::Mission mission = ToMessage(MakeScenario(), 6, 1'000);
  const auto got = Decode(mission, nullptr);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->version, 6u);
  EXPECT_EQ(got->start_ns, 1'000);
  EXPECT_EQ(got->scenario.robots.size(), 3u);
  mission.start_ns(-1);
  std::string why;
  EXPECT_FALSE(Decode(mission, &why));
  EXPECT_THAT(why, HasSubstr("start_ns must be >= 0, got -1"));
}

}  // namespace
}  // namespace umbra::transport
