// Child processes that never outlive the supervisor.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace umbra::supervisor {

/// A process started by the launcher. It gets SIGKILL when the launcher dies
/// (PR_SET_PDEATHSIG), so it cannot be orphaned even if the launcher crashes;
/// its stdout and stderr go to `log_file`.
class ChildProcess {
 public:
  /// fork + exec of argv[0] (a path). With `netns` (a name made by `ip netns
  /// add`), the child runs in that network namespace: another "host". The
  /// child runs `nice_increment` (0..19) nicer than the launcher (nice(2)).
  /// Throws std::invalid_argument for a nice_increment out of range, and
  /// std::runtime_error when the fork fails or the namespace does not exist;
  /// an exec failure shows as exit code 127, a failed setns as 125.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log_file,
               const std::string& netns = "", int nice_increment = 0);
  ~ChildProcess();  ///< Kills (SIGKILL) and reaps a child still running.
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::filesystem::path& log_file() const { return log_file_; }
  /// Reaps without blocking. Returns the exit status once the child has ended
  /// (exit code, or 128 + signal).
  std::optional<int> Poll();
  bool running() { return !Poll().has_value(); }
  /// Sends a signal if the child is still running.
  void Signal(int signal);
  /// SIGTERM, then SIGKILL if it has not ended after `grace`. Returns its status.
  int Terminate(std::chrono::milliseconds grace);
  /// Waits up to `timeout` for the child to end by itself.
  std::optional<int> WaitFor(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::filesystem::path log_file_;
};

/// Stops `children` together: SIGCONT (a stopped child cannot exit), up to
/// `grace` for all of them to end by themselves, then SIGTERM to all still
/// running, up to `term_grace`, then SIGKILL, and reaps them. Each stage's
/// wait is shared by all, so N children take one grace period, not N.
/// Precondition: no null pointers.
void StopTogether(const std::vector<ChildProcess*>& children, std::chrono::milliseconds grace,
                  std::chrono::milliseconds term_grace);

/// The directory holding the running executable (from /proc/self/exe).
std::filesystem::path ExecutableDir();

/// Finds a program: env `env_var` if set, else `name` next to this
/// executable, else in `also_in`. Throws std::runtime_error listing what was tried.
std::filesystem::path FindProgram(const std::string& name, const char* env_var,
                                  const std::vector<std::filesystem::path>& also_in = {});

}  // namespace umbra::supervisor
