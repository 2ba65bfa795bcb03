#include "umbra/core/gaussian_mixture.h"

#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "umbra/core/check.h"

namespace umbra {
namespace {

// Whitened distance beyond which the standard normal's tail mass, and the
// moments it carries, fall below 1e-18 (Q(9) ≈ 1.1e-19).
constexpr double kCutoffSigmas = 9.0;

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

namespace {

// N(q; μ, Σ) of a whitened component, and Σ⁻¹(q - μ).
double ComponentDensity(const WhitenedGaussian& g, const Vec2& q, Vec2* precision_offset) {
  const Vec2 z = g.whiten * (q - g.mean);
  if (precision_offset) *precision_offset = g.whiten.transpose() * z;
  const double half_r2 = 0.5 * z.squaredNorm();
  // Beyond e^{-746} the density is 0 in double; glibc's underflow path is slow.
  if (half_r2 > 746.0) return 0.0;
  const double det_l = g.chol_lower(0, 0) * g.chol_lower(1, 1);
  return std::exp(-half_r2) / (2.0 * M_PI * det_l);
}

}  // namespace

double PreparedMixture::Value(const Vec2& q) const {
  double value = floor;
  for (const WhitenedGaussian& g : components) value += g.weight * ComponentDensity(g, q, nullptr);
  return value;
}

Vec2 PreparedMixture::Gradient(const Vec2& q) const {
  Vec2 gradient = Vec2::Zero();
  for (const WhitenedGaussian& g : components) {
    Vec2 precision_offset;
    const double density = ComponentDensity(g, q, &precision_offset);
    gradient -= g.weight * density * precision_offset;
  }
  return gradient;
}

}  // namespace umbra
