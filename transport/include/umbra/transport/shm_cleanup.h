// Removal of the shared-memory files that Fast DDS leaves behind when a
// process is killed (SIGKILL skips its clean-up, and /dev/shm fills up).
#pragma once

#include <filesystem>

namespace umbra::transport {

struct ShmCleanReport {
  int segments_removed = 0;
  int segments_in_use = 0;
  int ports_removed = 0;
  int ports_in_use = 0;
};

/// Removes Fast DDS segments (`fastrtps_<16 hex>`) and ports
/// (`fastrtps_port<N>`, with their `sem.*_mutex`) whose lock file (`_el` or
/// `_sl`) no live process holds: their owners are dead. Files in use are
/// never touched. Call it when no DDS process is starting on this host (the
/// launcher does, before it starts its children). Errors are ignored.
ShmCleanReport CleanZombieShmFiles(const std::filesystem::path& dir = "/dev/shm");

}  // namespace umbra::transport
