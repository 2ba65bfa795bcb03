// Process exit codes shared by every verb of `umbra`, and the one place an
// exception becomes a message and an exit code.
#pragma once

#include <exception>
#include <iostream>
#include <string>

namespace umbra::report {

enum ExitCode : int {
  kConverged = 0,     ///< the run converged (or the verb succeeded)
  kNotConverged = 1,  ///< no convergence within the time budget, or interrupted
  kBadInput = 2,      ///< bad flags, scenario, files or environment
  kSingular =
      3,  ///< point robots met on one point (simulate, launch, supervise; give them a radius)
};

/// Runs `body` (which returns an exit code) and stores its code in *exit_code;
/// an exception instead prints "umbra VERB: error: WHAT" on stderr and stores
/// kBadInput: bad input never crashes a verb.
template <typename Body>
void RunVerb(const std::string& verb, int* exit_code, Body&& body) {
  try {
    *exit_code = body();
  } catch (const std::exception& e) {
    std::cerr << "umbra " << verb << ": error: " << e.what() << '\n';
    *exit_code = kBadInput;
  }
}

}  // namespace umbra::report
