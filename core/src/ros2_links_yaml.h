// Internal: reading `hardware.ros2` (ros2_links.h) with the scenario's Reader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <vector>

#include "umbra/core/ros2_links.h"
#include "umbra/core/scenario.h"
#include "yaml_reader.h"

namespace umbra::internal {

// `node` is hardware.ros2. Every robot listed must be one of `robots`, once;
// namespaces must be distinct. Fails through `r` naming the field.
Ros2Links ReadRos2Links(const Reader& r, const YAML::Node& node,
                        const std::vector<RobotSpec>& robots);

}  // namespace umbra::internal
