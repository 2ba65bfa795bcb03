#include "umbra/report/run_directory.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace umbra::report {
namespace {

std::filesystem::path CreateWritable(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error("cannot create output directory " + dir.string() +
                             (error ? ": " + error.message() : ""));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw std::runtime_error("output directory " + dir.string() + " is not writable");
  }
  return dir;
}

}  // namespace

CsvLog::CsvLog(const std::filesystem::path& file, const std::string& header)
    : out_(file, std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + file.string());
  out_.precision(17);
  pending_.precision(17);
  out_ << header << '\n';
  out_.flush();
}

CsvLog::~CsvLog() {
  out_ << pending_.str();
  out_.flush();
}

void CsvLog::Flush() {
  const std::string rows = pending_.str();
  if (rows.empty()) return;
  pending_.str({});
  out_ << rows;
  out_.flush();
  if (!observer_) return;
  std::istringstream lines(rows);
  for (std::string line; std::getline(lines, line);) observer_(line);
}

RunDirectory::RunDirectory(std::filesystem::path dir)
    : dir_(CreateWritable(dir)),
      trajectory_(dir_ / "trajectory.csv", "t,id,x,y"),
      objective_(dir_ / "objective.csv", "t,H,coverage,exposure,exposure_rate,J") {}

void RunDirectory::AppendState(double t_s, const AgentStateRow& s) {
  if (!states_) {
    states_ = std::make_unique<CsvLog>(dir_ / "states.csv",
                                       "t,id,x,y,vx,vy,mass1,mass2,direction_m,converged,kkt,seq");
  }
  states_->row() << t_s << ',' << s.id.value() << ',' << s.position.x() << ',' << s.position.y()
                 << ',' << s.velocity_mps.x() << ',' << s.velocity_mps.y() << ',' << s.mass1 << ','
                 << s.mass2 << ',' << s.direction_m << ',' << s.converged << ',' << s.kkt << ','
                 << s.seq << '\n';
}

void RunDirectory::AppendPose(double t_s, RobotId id, const Vec2& position) {
  trajectory_.row() << t_s << ',' << id.value() << ',' << position.x() << ',' << position.y()
                    << '\n';
}

void RunDirectory::AppendObjective(double t_s, double h, double coverage, double exposure,
                                   double exposure_rate, double j) {
  objective_.row() << t_s << ',' << h << ',' << coverage << ',' << exposure << ',' << exposure_rate
                   << ',' << j << '\n';
}

void RunDirectory::Flush() {
  trajectory_.Flush();
  objective_.Flush();
  if (states_) states_->Flush();
}

void RunDirectory::WriteFileAtomically(const std::string& name, const std::string& content) const {
  const std::filesystem::path target = dir_ / name;
  const std::filesystem::path temporary =
      target.parent_path() / ("." + target.filename().string() + ".tmp");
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

void RunDirectory::RecordMission(std::uint32_t version, double t_s, const std::string& yaml) {
  const std::string file = "v" + std::to_string(version) + ".yaml";
  CreateWritable(dir_ / "missions");
  WriteFileAtomically("missions/" + file, yaml);
  if (!missions_)
    missions_ = std::make_unique<CsvLog>(dir_ / "missions" / "missions.csv", "t,version,file");
  missions_->row() << t_s << ',' << version << ",missions/" << file << '\n';
  missions_->Flush();
}

void RunDirectory::WriteSummary(const RunSummary& summary) const {
  WriteFileAtomically("summary.json", summary.ToJson().dump(2) + "\n");
}

}  // namespace umbra::report
