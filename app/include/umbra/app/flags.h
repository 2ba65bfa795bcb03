// Command-line flags that Umbra's programs share (umbra, umbra-agent,
// umbra-sim, umbra-ros2-bridge). The libraries take plain option structs;
// only the programs and this target know CLI11.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#ifdef UMBRA_APP_WITH_DDS
#include "umbra/transport/dds_flags.h"
#endif

namespace umbra::app {

/// Registers `name` (default --log-level) on `command`, storing into `level`
/// and accepting spdlog's level names: trace, debug, info, warn, error, off.
CLI::Option* AddLogLevelFlag(
    CLI::App& command, std::string& level, const std::string& name = "--log-level",
    const std::string& description = "trace, debug, info, warn, error, off");

/// Sets spdlog's level. Precondition: `level` passed AddLogLevelFlag's check.
void ApplyLogLevel(const std::string& level);

#ifdef UMBRA_APP_WITH_DDS
/// Registers --domain, --transport, --profiles and --secure on `command`.
void AddDdsFlags(CLI::App& command, transport::DdsFlags& flags);
#endif

}  // namespace umbra::app
