// Where DDS messages and core types meet: conversions both ways, each
// message's validation with them.
//
// Everything here is a pure function: no DDS entity, no global state.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "umbra/core/scenario.h"
#include "umbra/idl/messages.h"
#include "umbra/transport/samples.h"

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

/// The readers of incoming samples: each validates a message from the wire
/// and returns its value, or std::nullopt with the reason in *why (when why
/// is not null). They reject non-positive ids, NaN or infinite numbers,
/// |coordinates| > 1e6 m and |velocities| > 1e3 m/s; a SupervisorCommand
/// with a negative target or an unknown kind; an IdClaim with an empty
/// claimant; a Mission that FromMessage refuses or with a negative start_ns.
std::optional<AgentStateSample> Decode(const msg::AgentState& state, std::string* why);
std::optional<PoseSample> Decode(const msg::Pose& pose, std::string* why);
std::optional<VelocityCommandSample> Decode(const msg::VelocityCommand& command, std::string* why);
std::optional<SupervisorCommandSample> Decode(const msg::SupervisorCommand& command,
                                              std::string* why);
std::optional<IdClaimSample> Decode(const msg::IdClaim& claim, std::string* why);
std::optional<MissionSample> Decode(const msg::Mission& mission, std::string* why);

/// Whether Decode(message) succeeds.
template <class Msg>
bool IsValid(const Msg& message, std::string* why = nullptr) {
  return Decode(message, why).has_value();
}

/// The builders of outgoing samples. Exact integrals of a vanishing density
/// can round to -1e-18: AgentState sends negative masses (and a negative
/// gradient scale) as 0, so that its readers accept it.
msg::AgentState ToMessage(const AgentStateSample& state);
msg::Pose ToMessage(const PoseSample& pose);
msg::VelocityCommand ToMessage(const VelocityCommandSample& command);
msg::SupervisorCommand ToMessage(const SupervisorCommandSample& command);
msg::IdClaim ToMessage(const IdClaimSample& claim);

/// The wall clock, ns since the Unix epoch: the value of every `stamp_ns`.
std::int64_t NowNs();

}  // namespace umbra::transport
