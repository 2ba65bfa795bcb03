#include "umbra/core/gaussian_mixture.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "batch_math.h"
#include "scratch.h"
#include "umbra/core/check.h"

namespace umbra {
namespace {

// Whitened distance beyond which the standard normal's tail mass, and the
// moments it carries, fall below 1e-18 (Q(9) ≈ 1.1e-19).
constexpr double kCutoffSigmas = 9.0;
// Mixtures up to this many components are evaluated on the stack.
constexpr std::size_t kStackComponents = 64;

}  // namespace

void GaussianComponent::Validate() const {
  if (!mean.allFinite()) throw std::invalid_argument("mean must be finite");
  RequireFinitePositive("weight", weight);
  if (!covariance.allFinite()) throw std::invalid_argument("cov must be finite");
  const double asym = std::abs(covariance(0, 1) - covariance(1, 0));
  if (asym > 1e-12 * covariance.cwiseAbs().maxCoeff()) {
    std::ostringstream out;
    out << "cov must be symmetric, got off-diagonals " << covariance(0, 1) << " and "
        << covariance(1, 0);
    throw std::invalid_argument(out.str());
  }
  const double det = covariance.determinant();
  if (covariance(0, 0) <= 0.0 || det <= 0.0) {
    std::ostringstream out;
    out << "cov must be positive definite, got [[" << covariance(0, 0) << ", " << covariance(0, 1)
        << "], [" << covariance(1, 0) << ", " << covariance(1, 1) << "]]";
    throw std::invalid_argument(out.str());
  }
}

void GaussianMixture::Validate() const {
  RequireFiniteNonNegative("floor", floor);
  for (std::size_t j = 0; j < components.size(); ++j) {
    try {
      components[j].Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("component " + std::to_string(j) + ": " + e.what());
    }
  }
}

double GaussianMixture::Evaluate(const Vec2& q) const {
  double value = floor;
  for (const GaussianComponent& c : components) {
    const Vec2 d = q - c.mean;
    const double quad = d.dot(c.covariance.inverse() * d);
    value +=
        c.weight * std::exp(-0.5 * quad) / (2.0 * M_PI * std::sqrt(c.covariance.determinant()));
  }
  return value;
}

PreparedMixture PreparedMixture::From(const GaussianMixture& mixture) {
  PreparedMixture prepared;
  prepared.floor = mixture.floor;
  for (const GaussianComponent& c : mixture.components) {
    WhitenedGaussian w;
    w.mean = c.mean;
    // Closed-form 2x2 Cholesky factor and largest eigenvalue.
    const double sxx = c.covariance(0, 0);
    const double sxy = 0.5 * (c.covariance(0, 1) + c.covariance(1, 0));
    const double syy = c.covariance(1, 1);
    const double l00 = std::sqrt(sxx);
    const double l10 = sxy / l00;
    const double l11 = std::sqrt(syy - l10 * l10);
    w.chol_lower << l00, 0.0, l10, l11;
    w.whiten << 1.0 / l00, 0.0, -l10 / (l00 * l11), 1.0 / l11;
    w.metric = w.chol_lower.transpose() * w.chol_lower;
    w.weight = c.weight;
    const double half_gap = 0.5 * (sxx - syy);
    const double eigen_max = 0.5 * (sxx + syy) + std::sqrt(half_gap * half_gap + sxy * sxy);
    w.cutoff_radius_m = kCutoffSigmas * std::sqrt(eigen_max);
    prepared.components.push_back(w);
  }
  return prepared;
}

double PreparedMixture::Value(const Vec2& q) const { return At(q).value; }

Vec2 PreparedMixture::Gradient(const Vec2& q) const { return At(q).gradient; }

PreparedMixture::ValueAndGradient PreparedMixture::At(const Vec2& q) const {
  // Every component's exp in one BatchExp. Beyond e^{-708} a density counts
  // as 0 (BatchExp's range; it is below 1e-307 of the component's peak).
  const std::size_t m = components.size();
  internal::Scratch<Vec2, kStackComponents> whitened(m);
  internal::Scratch<double, kStackComponents> exps(m);
  for (std::size_t j = 0; j < m; ++j) {
    const WhitenedGaussian& g = components[j];
    whitened[j] = g.whiten * (q - g.mean);
    exps[j] = std::max(-0.5 * whitened[j].squaredNorm(), internal::kBatchExpMin);
  }
  internal::BatchExp(exps.data(), exps.data(), m);
  ValueAndGradient out;
  out.value = floor;
  for (std::size_t j = 0; j < m; ++j) {
    const WhitenedGaussian& g = components[j];
    if (0.5 * whitened[j].squaredNorm() > -internal::kBatchExpMin) continue;
    const double det_l = g.chol_lower(0, 0) * g.chol_lower(1, 1);
    const double weighted = g.weight * exps[j] / (2.0 * M_PI * det_l);
    out.value += weighted;
    out.gradient -= weighted * (g.whiten.transpose() * whitened[j]);
  }
  return out;
}

}  // namespace umbra
