// Where DDS messages and core types meet: conversions both ways, each
// message's validation with them.
//
// Everything here is a pure function: no DDS entity, no global state.
#pragma once

#include <cstdint>
#include <string>

#include "umbra/core/scenario.h"
#include "umbra/idl/messages.h"

namespace umbra::transport {

/// The largest |coordinate| accepted from the wire, metres.
inline constexpr double kMaxAbsCoordinate_m = 1e6;
/// The largest |velocity component| accepted from the wire, m/s.
inline constexpr double kMaxAbsVelocity_mps = 1e3;

/// The mission message for `scenario`, tagged with `version`. A robot without
/// its own speed limit gets max_speed_mps = 0 ("use the hardware's").
msg::Mission ToMessage(const Scenario& scenario, std::uint32_t version, std::int64_t start_ns = 0);

/// The scenario a mission describes, fully validated: the region with
/// ConvexPolygon::FromVertices, the mixtures, controller and hardware options
/// with their Validate(), then Scenario::Validate(). A mission from the wire is
/// untrusted. Throws std::invalid_argument whose message starts with
/// "mission: " and names the field and value.
Scenario FromMessage(const msg::Mission& mission);

/// Checks of incoming samples. Each returns true when the sample may be used;
/// otherwise false, with the reason in *why (when why is not null). They reject
/// non-positive ids, NaN or infinite numbers, |coordinates| > 1e6 m and
/// |velocities| > 1e3 m/s.
bool IsValid(const msg::AgentState& state, std::string* why);
bool IsValid(const msg::Pose& pose, std::string* why);
bool IsValid(const msg::VelocityCommand& command, std::string* why);
/// Also rejects a negative target id and an unknown kind.
bool IsValid(const msg::SupervisorCommand& command, std::string* why);
/// Also rejects an empty claimant.
bool IsValid(const msg::IdClaim& claim, std::string* why);
/// True when FromMessage(mission) succeeds; *why is its message otherwise.
bool IsValid(const msg::Mission& mission, std::string* why);

/// The wall clock, ns since the Unix epoch: the value of every `stamp_ns`.
std::int64_t NowNs();

}  // namespace umbra::transport
