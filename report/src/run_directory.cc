#include "umbra/report/run_directory.h"

#include <cstdio>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace umbra::report {
namespace {

std::ofstream OpenLog(const std::filesystem::path& file, const char* header) {
  std::ofstream out(file, std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out.precision(17);
  out << header << '\n';
  out.flush();
  return out;
}

}  // namespace

RunDirectory::RunDirectory(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code error;
  std::filesystem::create_directories(dir_, error);
  if (error || !std::filesystem::is_directory(dir_)) {
    throw std::runtime_error("cannot create output directory " + dir_.string() +
                             (error ? ": " + error.message() : ""));
  }
  if (::access(dir_.c_str(), W_OK) != 0) {
    throw std::runtime_error("output directory " + dir_.string() + " is not writable");
  }
  trajectory_ = OpenLog(dir_ / "trajectory.csv", "t,id,x,y");
  objective_ = OpenLog(dir_ / "objective.csv", "t,H,coverage,exposure");
}

void RunDirectory::AppendPose(double t_s, RobotId id, const Vec2& position) {
  trajectory_ << t_s << ',' << id.value() << ',' << position.x() << ',' << position.y() << '\n';
}

void RunDirectory::AppendObjective(double t_s, double h, double coverage, double exposure) {
  objective_ << t_s << ',' << h << ',' << coverage << ',' << exposure << '\n';
}

void RunDirectory::Flush() {
  trajectory_.flush();
  objective_.flush();
}

void RunDirectory::WriteFileAtomically(const std::string& name, const std::string& content) const {
  const std::filesystem::path target = dir_ / name;
  const std::filesystem::path temporary = dir_ / ("." + name + ".tmp");
  {
    std::ofstream out(temporary, std::ios::trunc | std::ios::binary);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) throw std::runtime_error("cannot replace " + target.string() + ": " + error.message());
}

void RunDirectory::WriteSummary(const nlohmann::json& summary) const {
  WriteFileAtomically("summary.json", summary.dump(2) + "\n");
}

}  // namespace umbra::report
