// Process exit codes shared by every verb of `umbra`.
#pragma once

namespace umbra::report {

enum ExitCode : int {
  kConverged = 0,     ///< the run converged (or the verb succeeded)
  kNotConverged = 1,  ///< no convergence within the time budget, or interrupted
  kBadInput = 2,      ///< bad flags, scenario, files or environment
  kSingular = 3,      ///< point robots met on one point (`umbra simulate`; give them a radius)
};

}  // namespace umbra::report
