#include "nonnegative_qp.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <vector>

namespace umbra::internal {
namespace {

// Solves Q_FF z = c_F for the free set F, with a small relative ridge.
Eigen::VectorXd SolveFree(const Eigen::MatrixXd& q, const Eigen::VectorXd& c,
                          const std::vector<int>& free) {
  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd qff(n, n);
  Eigen::VectorXd cf(n);
  double trace = 0.0;
  for (Eigen::Index a = 0; a < n; ++a) {
    cf(a) = c(free[a]);
    for (Eigen::Index b = 0; b < n; ++b) qff(a, b) = q(free[a], free[b]);
    trace += qff(a, a);
  }
  Eigen::MatrixXd ridged = qff;
  ridged.diagonal().array() += 1e-13 * trace / static_cast<double>(n);
  const Eigen::LDLT<Eigen::MatrixXd> factor = ridged.ldlt();
  Eigen::VectorXd z = factor.solve(cf);
  // Refinement towards the unridged system's solution, where it has one.
  for (int pass = 0; pass < 3; ++pass) z += factor.solve(cf - qff * z);
  return z;
}

}  // namespace

NonnegativeQpResult SolveNonnegativeQp(const Eigen::MatrixXd& q, const Eigen::VectorXd& c,
                                       double tolerance, int max_iterations) {
  const Eigen::Index n = c.size();
  NonnegativeQpResult out;
  out.nu = Eigen::VectorXd::Zero(n);
  std::vector<bool> is_free(n, false);
  int last_entered = -1;
  while (out.iterations < max_iterations) {
    const Eigen::VectorXd w = c - q * out.nu;
    int enter = -1;
    double best = tolerance;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!is_free[k] && k != last_entered && w(k) > best) {
        best = w(k);
        enter = static_cast<int>(k);
      }
    }
    if (enter < 0) break;
    is_free[enter] = true;
    last_entered = enter;
    while (out.iterations++ < max_iterations) {
      std::vector<int> free;
      for (Eigen::Index k = 0; k < n; ++k) {
        if (is_free[k]) free.push_back(static_cast<int>(k));
      }
      if (free.empty()) break;
      const Eigen::VectorXd z = SolveFree(q, c, free);
      double alpha = 1.0;
      for (std::size_t a = 0; a < free.size(); ++a) {
        const double current = out.nu(free[a]);
        if (z(a) <= 0.0) alpha = std::min(alpha, current / (current - z(a)));
      }
      for (std::size_t a = 0; a < free.size(); ++a) {
        out.nu(free[a]) += alpha * (z(a) - out.nu(free[a]));
      }
      if (alpha >= 1.0) break;
      // A step back to the boundary: the variables it zeroes leave the free set.
      for (int k : free) {
        if (out.nu(k) <= 1e-300) {
          out.nu(k) = 0.0;
          is_free[k] = false;
        }
      }
    }
    // The one that entered may leave at once on round-off; it may enter
    // again only after another has.
    if (!is_free[enter]) continue;
    last_entered = -1;
  }
  const Eigen::VectorXd w = c - q * out.nu;
  out.worst_violation = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (out.nu(k) <= 0.0) out.worst_violation = std::max(out.worst_violation, w(k));
  }
  out.converged = out.worst_violation <= tolerance && out.iterations < max_iterations;
  return out;
}

}  // namespace umbra::internal
