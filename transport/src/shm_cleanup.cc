#include "umbra/transport/shm_cleanup.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <regex>
#include <system_error>
#include <vector>

namespace umbra::transport {
namespace {

// Fast DDS holds an flock on a segment's or port's lock file while its owner
// lives; if we can take it, nobody holds it (the same test `fastdds shm clean` uses).
bool IsLocked(const std::filesystem::path& lock_file) {
  const int fd = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return true;  // cannot tell: leave it alone
  const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);  // closing drops our lock
  return locked;
}

void Remove(const std::filesystem::path& file) {
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
}

}  // namespace

ShmCleanReport CleanZombieShmFiles(const std::filesystem::path& dir) {
  static const std::regex kSegmentLock("^fastrtps_[0-9a-f]{16}_(el|sl)$");
  static const std::regex kPortLock("^fastrtps_port[0-9]{1,5}_(el|sl)$");
  ShmCleanReport report;
  std::error_code error;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error))
    files.push_back(entry.path());
  for (const std::filesystem::path& file : files) {
    const std::string name = file.filename().string();
    const bool segment = std::regex_match(name, kSegmentLock);
    const bool port = !segment && std::regex_match(name, kPortLock);
    if (!segment && !port) continue;
    const std::string base = name.substr(0, name.size() - 3);
    if (IsLocked(file)) {
      ++(segment ? report.segments_in_use : report.ports_in_use);
      continue;
    }
    Remove(dir / base);
    Remove(file);
    if (port) Remove(dir / ("sem." + base + "_mutex"));
    ++(segment ? report.segments_removed : report.ports_removed);
  }
  return report;
}

}  // namespace umbra::transport
