// An independent check that a configuration of robots with bodies is a KKT
// point of the joint problem: maximise H subject to every body inside E and
// no two overlapping. Written from the problem, not from the controller: it
// collects the constraints within `touching_m` (edges and pairs alike: a
// body the step left 1e-7 m short of its edge presses it as surely as one on
// it, and the residual is judged at a tolerance in metres), and asks whether each
// contact cluster's gradients are a nonnegative combination of the
// constraints' normals (by trying every active subset), robot by robot to
// `tolerance_m` in the controller's normalised units (|residual_i| / s_i,
// with s_i at least 1e-5 of the largest in its cluster: a robot whose cell
// holds almost no density is still wedged in a chain of pushes, and what
// they leave unbalanced on it is weighed in the cluster's units, not
// divided by its own vanishing s_i).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

#include "umbra/core/objective.h"
#include "umbra/core/scenario.h"
#include "umbra/core/simulation.h"

namespace umbra::test {

struct JointKkt {
  bool kkt = true;
  double worst_residual_m = 0.0;  ///< largest |g_i - (Aᵀμ)_i| / s_i, m
  int constraints = 0;            ///< active constraints found
};

/// The finest units a robot is judged in, relative to its cluster's largest s.
inline constexpr double kLeastScaleInCluster = 1e-5;

inline JointKkt CheckJointKkt(const Scenario& scenario, const std::vector<Vec2>& x,
                              double touching_m, double tolerance_m) {
  const CoverageProblem problem = MakeProblem(scenario);
  const Evaluation e = Evaluate(problem, x);
  const std::size_t n = x.size();
  // The active constraints, written as a_k·x <= b: an edge of robot i, or a
  // pair (i, j). Robots joined by pairs form components, checked apart.
  struct Row {
    int i, j;  // j < 0: an edge of i
    Vec2 normal;
  };
  std::vector<Row> rows;
  std::vector<int> component(n);
  for (std::size_t i = 0; i < n; ++i) component[i] = static_cast<int>(i);
  const auto root = [&component](int i) {
    while (component[i] != i) i = component[i];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < scenario.region.size(); ++k) {
      const Vec2 a = scenario.region.vertex(k),
                 b = scenario.region.vertex((k + 1) % scenario.region.size());
      const Vec2 out = Vec2((b - a).y(), -(b - a).x()).normalized();
      if (out.dot(a) - scenario.RadiusOf(i) - out.dot(x[i]) <= touching_m)
        rows.push_back({static_cast<int>(i), -1, out});
    }
    for (std::size_t j = i + 1; j < n; ++j) {
      const double radii = scenario.RadiusOf(i) + scenario.RadiusOf(j);
      if (radii <= 0.0 || (x[j] - x[i]).norm() - radii > touching_m) continue;
      // |x_i - x_j| >= R: the gradient of R - |x_i - x_j| is u on i, -u on j.
      rows.push_back({static_cast<int>(i), static_cast<int>(j), (x[j] - x[i]).normalized()});
      component[root(static_cast<int>(i))] = root(static_cast<int>(j));
    }
  }
  JointKkt out;
  out.constraints = static_cast<int>(rows.size());
  for (std::size_t c = 0; c < n; ++c) {
    if (root(static_cast<int>(c)) != static_cast<int>(c)) continue;
    std::vector<int> robots, used_rows;
    for (std::size_t i = 0; i < n; ++i) {
      if (root(static_cast<int>(i)) == static_cast<int>(c)) robots.push_back(static_cast<int>(i));
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (root(rows[r].i) == static_cast<int>(c)) used_rows.push_back(static_cast<int>(r));
    }
    const auto slot = [&robots](int i) {
      return static_cast<int>(std::find(robots.begin(), robots.end(), i) - robots.begin());
    };
    const int m = static_cast<int>(robots.size()), k = static_cast<int>(used_rows.size());
    Eigen::VectorXd g(2 * m);
    std::vector<double> scale(m);
    for (int a = 0; a < m; ++a) {
      const AgentTerms& t = e.agents[robots[a]];
      g.segment<2>(2 * a) = t.gradient;
      scale[a] = GradientScale(problem.k1, t.interest.mass, problem.k2, t.avoid.mass);
    }
    const double floor = kLeastScaleInCluster * *std::max_element(scale.begin(), scale.end());
    for (double& s : scale) s = std::max({s, floor, 1e-300});
    if (k > 24) {  // 2^k active sets: too many to try
      out.kkt = false;
      out.worst_residual_m = 1e300;
      return out;
    }
    Eigen::VectorXd weighted_g = g;
    for (int b = 0; b < m; ++b) weighted_g.segment<2>(2 * b) /= scale[b];
    double best = 1e300;
    for (long mask = 0; mask < (1L << k); ++mask) {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * m, __builtin_popcountl(mask));
      int column = 0;
      for (int r = 0; r < k; ++r) {
        if (!(mask & (1L << r))) continue;
        const Row& row = rows[used_rows[r]];
        a.block<2, 1>(2 * slot(row.i), column) = row.normal;
        if (row.j >= 0) a.block<2, 1>(2 * slot(row.j), column) = -row.normal;
        ++column;
      }
      // Each robot's equations in its own units (÷ s_i), as its tolerance is.
      // (No columns: nothing to scale, and Eigen would offset a null pointer.)
      if (column > 0) {
        for (int b = 0; b < m; ++b) a.middleRows<2>(2 * b) /= scale[b];
      }
      Eigen::VectorXd residual = weighted_g;
      if (column > 0) {
        const Eigen::VectorXd mu = a.colPivHouseholderQr().solve(weighted_g);
        if (mu.minCoeff() < 0.0) continue;
        residual -= a * mu;
      }
      double worst = 0.0;
      for (int b = 0; b < m; ++b) worst = std::max(worst, residual.segment<2>(2 * b).norm());
      best = std::min(best, worst);
    }
    out.worst_residual_m = std::max(out.worst_residual_m, best);
  }
  out.kkt = out.worst_residual_m <= tolerance_m;
  return out;
}

}  // namespace umbra::test
