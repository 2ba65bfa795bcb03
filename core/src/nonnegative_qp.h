// Internal: minimise ½νᵀQν - cᵀν over ν >= 0 (Q symmetric positive
// semi-definite), the dual of a small QP with inequality constraints.
#pragma once

#include <Eigen/Core>

namespace umbra::internal {

struct NonnegativeQpResult {
  Eigen::VectorXd nu;  ///< the minimiser, >= 0
  int iterations = 0;
  /// Largest c - Qν over the variables at zero once done (<= tolerance at an
  /// optimum); the dual's optimality gap.
  double worst_violation = 0.0;
  bool converged = false;
};

/// Lawson-Hanson's active-set method written for the normal-equations form:
/// a variable enters the free set when its c - Qν exceeds `tolerance`, the
/// free set is solved exactly (Q_FF z = c_F, with a relative ridge of 1e-13 so
/// that repeated constraints do not make it singular), and a step back to
/// the feasible segment drops the variables that reach zero. Finite for
/// exact arithmetic; `max_iterations` guards against cycling from round-off.
NonnegativeQpResult SolveNonnegativeQp(const Eigen::MatrixXd& q, const Eigen::VectorXd& c,
                                       double tolerance, int max_iterations);

}  // namespace umbra::internal
