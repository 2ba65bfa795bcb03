#include "umbra/supervisor/child_process.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace umbra::supervisor {
namespace {

int DecodeStatus(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv,
                           const std::filesystem::path& log_file, const std::string& netns,
                           int nice_increment)
    : log_file_(log_file) {
  if (nice_increment < 0 || nice_increment > 19) {
    throw std::invalid_argument("ChildProcess: nice_increment must be in [0, 19], got " +
                                std::to_string(nice_increment));
  }
  // Everything the child needs is prepared before fork: only async-signal-safe
  // calls may run between fork and exec in a multithreaded parent.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log = log_file.string();
  int netns_fd = -1;
  if (!netns.empty()) {
    const std::string path = "/run/netns/" + netns;
    netns_fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (netns_fd < 0) {
      throw std::runtime_error("network namespace '" + netns + "': cannot open " + path + ": " +
                               std::strerror(errno) + " (create it with `ip netns add`)");
    }
  }
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) {
    const int error = errno;
    if (netns_fd >= 0) close(netns_fd);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(error));
  }
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(126);  // the parent died before prctl took effect
    if (netns_fd >= 0 && setns(netns_fd, CLONE_NEWNET) != 0) _exit(125);
    // Best effort: a priority is a hint, and a child that keeps the launcher's still runs.
    if (nice_increment > 0) {
      [[maybe_unused]] const int niceness = nice(nice_increment);
    }
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
    // Signals blocked by the parent's signal thread must not stay blocked.
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  if (netns_fd >= 0) close(netns_fd);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !Poll()) {
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
}

std::optional<int> ChildProcess::Poll() {
  if (status_) return status_;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == pid_)
    status_ = DecodeStatus(status);
  else if (r < 0)
    status_ = -1;  // not our child any more
  return status_;
}

void ChildProcess::Signal(int signal) {
  if (!Poll()) kill(pid_, signal);
}

std::optional<int> ChildProcess::WaitFor(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!Poll()) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // waitpid has no timeout
  }
  return status_;
}

int ChildProcess::Terminate(std::chrono::milliseconds grace) {
  Signal(SIGTERM);
  if (const auto status = WaitFor(grace)) return *status;
  Signal(SIGKILL);
  return WaitFor(std::chrono::seconds(5)).value_or(-1);
}

namespace {

// Waits for every child within one `timeout` shared by all of them.
void WaitForAll(const std::vector<ChildProcess*>& children, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (ChildProcess* child : children) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    child->WaitFor(std::max(left, std::chrono::milliseconds(0)));
  }
}

void SignalAll(const std::vector<ChildProcess*>& children, int signal) {
  for (ChildProcess* child : children) child->Signal(signal);
}

}  // namespace

void StopTogether(const std::vector<ChildProcess*>& children, std::chrono::milliseconds grace,
                  std::chrono::milliseconds term_grace) {
  SignalAll(children, SIGCONT);
  WaitForAll(children, grace);
  SignalAll(children, SIGTERM);  // Signal skips those that have ended
  WaitForAll(children, term_grace);
  SignalAll(children, SIGKILL);
  WaitForAll(children, std::chrono::seconds(5));
}

std::filesystem::path ExecutableDir() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path() : self.parent_path();
}

std::filesystem::path FindProgram(const std::string& name, const char* env_var,
                                  const std::vector<std::filesystem::path>& also_in) {
  if (const char* override_path = std::getenv(env_var); override_path && *override_path) {
    if (std::filesystem::exists(override_path)) return override_path;
    throw std::runtime_error(std::string(env_var) + "=" + override_path + " does not exist");
  }
  const std::filesystem::path sibling = ExecutableDir() / name;
  if (std::filesystem::exists(sibling)) return sibling;
  std::string tried = sibling.string();
  for (const std::filesystem::path& dir : also_in) {
    if (std::filesystem::exists(dir / name)) return dir / name;
    tried += ", " + (dir / name).string();
  }
  throw std::runtime_error("cannot find " + name + ": tried " + tried + " (set " + env_var + ")");
}

}  // namespace umbra::supervisor
