#include "umbra/core/fault_schedule.h"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "umbra/core/check.h"
#include "umbra/core/scenario.h"

namespace umbra {
namespace {

// Thrown inside FindFaultProblem only, which returns it.
[[noreturn]] void Reject(std::size_t i, const std::string& problem) {
  throw FaultProblem{i, problem};
}

void CheckProbability(std::size_t i, const char* field, double p) {
  if (!(p >= 0.0 && p < 1.0)) {
    Reject(i, std::string(field) + " must be a probability in [0, 1), got " + FormatValue(p));
  }
}

void CheckSchedule(const std::vector<Fault>& faults, const std::vector<RobotSpec>& robots);

}  // namespace

const char* ToString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kKill:
      return "kill";
    case FaultKind::kRestart:
      return "restart";
    case FaultKind::kPause:
      return "pause";
    case FaultKind::kLoss:
      return "loss";
    case FaultKind::kKillSim:
      return "kill_sim";
    case FaultKind::kRestartSim:
      return "restart_sim";
  }
  return "?";
}

std::string Fault::Describe() const {
  std::ostringstream out;
  out << ToString(kind);
  switch (kind) {
    case FaultKind::kKill:
    case FaultKind::kRestart:
      out << " robot " << robot.value();
      break;
    case FaultKind::kPause:
      out << " robot " << robot.value() << " for " << for_s << " s";
      break;
    case FaultKind::kLoss:
      out << " cmd " << cmd_loss << " pose " << pose_loss;
      break;
    default:
      break;
  }
  return out.str();
}

std::string FaultProblem::Describe() const {
  return "faults[" + std::to_string(index) + "]: " + message;
}

std::optional<FaultProblem> FindFaultProblem(const std::vector<Fault>& faults,
                                             const std::vector<RobotSpec>& robots) {
  try {
    CheckSchedule(faults, robots);
    return std::nullopt;
  } catch (const FaultProblem& problem) {
    return problem;
  }
}

void ValidateFaults(const std::vector<Fault>& faults, const std::vector<RobotSpec>& robots) {
  if (auto problem = FindFaultProblem(faults, robots))
    throw std::invalid_argument(problem->Describe());
}

namespace {

void CheckSchedule(const std::vector<Fault>& faults, const std::vector<RobotSpec>& robots) {
  std::map<RobotId, bool> running;
  for (const RobotSpec& r : robots) running[r.id] = true;
  bool sim_up = true;
  double previous_s = 0.0;
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const Fault& f = faults[i];
    if (!std::isfinite(f.at_s) || f.at_s < 0.0)
      Reject(i, "at_s must be >= 0, got " + FormatValue(f.at_s));
    if (f.at_s < previous_s) {
      Reject(i, "at_s " + FormatValue(f.at_s) + " comes before the previous fault's " +
                    FormatValue(previous_s) + " (list faults in time order)");
    }
    previous_s = f.at_s;
    const bool about_robot =
        f.kind == FaultKind::kKill || f.kind == FaultKind::kRestart || f.kind == FaultKind::kPause;
    if (about_robot && !running.contains(f.robot)) {
      Reject(i, std::string(ToString(f.kind)) + " names robot " + f.robot.ToString() +
                    ", which is not in the mission");
    }
    switch (f.kind) {
      case FaultKind::kKill:
      case FaultKind::kPause:
        if (!running[f.robot]) Reject(i, "robot " + f.robot.ToString() + " is not running then");
        if (f.kind == FaultKind::kKill) running[f.robot] = false;
        if (f.kind == FaultKind::kPause && !(std::isfinite(f.for_s) && f.for_s > 0.0)) {
          Reject(i, "pause needs for_s > 0, got " + FormatValue(f.for_s));
        }
        break;
      case FaultKind::kRestart:
        if (running[f.robot]) Reject(i, "robot " + f.robot.ToString() + " was not killed before");
        running[f.robot] = true;
        break;
      case FaultKind::kLoss:
        CheckProbability(i, "loss.cmd", f.cmd_loss);
        CheckProbability(i, "loss.pose", f.pose_loss);
        break;
      case FaultKind::kKillSim:
        if (!sim_up) Reject(i, "the bridge is already down");
        sim_up = false;
        break;
      case FaultKind::kRestartSim:
        if (sim_up) Reject(i, "the bridge was not killed before");
        sim_up = true;
        break;
    }
  }
}

}  // namespace

}  // namespace umbra
