// The runtime's waits that grow with the team. Each was sized on this
// project's 2-core machine (docs/benchmarks.md): discovery, matching and the
// first samples take longer the more participants there are.
#pragma once

#include <cstddef>

namespace umbra {

/// base_s + per_robot_s × (robots in the mission), s.
struct TeamScaledDuration {
  double base_s = 0.0;
  double per_robot_s = 0.0;
  constexpr double For(std::size_t robots) const {
    return base_s + per_robot_s * static_cast<double>(robots);
  }
};

/// The defaults of the runtime's team-sized waits. Each one can be set on
/// its program's command line instead.
struct TeamTiming {
  /// An agent holds after a new mission until it has heard every robot, or
  /// this long (umbra-agent --startup-wait): a dead robot must not keep the
  /// team waiting.
  static constexpr TeamScaledDuration kAgentStartupWait{10.0, 0.3};
  /// The supervisor starts the team once the expected agents and poses are
  /// heard, or after this long with what it has.
  static constexpr TeamScaledDuration kTeamStartDeadline{60.0, 0.5};
  /// Once the team is heard, it starts moving together this much later, so
  /// that the start time reaches every agent (--start-delay).
  static constexpr TeamScaledDuration kStartDelay{1.0, 0.02};
  /// An agent that holds a mission but hears no pose of its robot for this
  /// long leaves the domain and joins again as a new participant
  /// (umbra-agent --rejoin-after): Fast DDS 2.9.1 can leave one pair of
  /// secure participants discovered but deaf to each other, and a new
  /// participant shakes hands afresh. Well inside kTeamStartDeadline.
  static constexpr TeamScaledDuration kPoseSilenceRejoin{15.0, 0.5};
  /// ... and longer with DDS Security: a 25-agent secure start kept 7 of its
  /// agents 5-15 s without a first pose, and a needless rejoin adds a
  /// participant to the handshakes.
  static constexpr TeamScaledDuration kPoseSilenceRejoinSecure{30.0, 1.0};
  /// `umbra launch` restarts an agent not heard this long after its start
  /// (--restart-silent-after) ...
  static constexpr TeamScaledDuration kSilentRestart{20.0, 0.2};
  /// ... and longer with DDS Security, whose handshakes are N² at start.
  static constexpr TeamScaledDuration kSilentRestartSecure{60.0, 1.0};
  /// `umbra launch` leaves the domain and joins again when it has heard no
  /// pose and no state this long (the bridge sends poses at its pose rate) ...
  static constexpr TeamScaledDuration kMonitorDeafRejoin{15.0, 0.1};
  /// ... and longer with DDS Security, as kPoseSilenceRejoinSecure.
  static constexpr TeamScaledDuration kMonitorDeafRejoinSecure{30.0, 0.3};
};

}  // namespace umbra
