#include "umbra/app/flags.h"

#include <spdlog/spdlog.h>

namespace umbra::app {

CLI::Option* AddLogLevelFlag(CLI::App& command, std::string& level, const std::string& name,
                             const std::string& description) {
  return command.add_option(name, level, description)
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
}

void ApplyLogLevel(const std::string& level) { spdlog::set_level(spdlog::level::from_str(level)); }

}  // namespace umbra::app
