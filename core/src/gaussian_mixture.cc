#include "umbra/core/gaussian_mixture.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace umbra {
namespace {

// Whitened distance beyond which the standard normal's tail mass, and the
// moments it carries, fall below 1e-18 (Q(9) ≈ 1.1e-19).
constexpr double kCutoffSigmas = 9.0;

}  // namespace

void GaussianComponent::Validate() const {
  if (!mean.allFinite()) throw std::invalid_argument("mean must be finite");
  if (!std::isfinite(weight) || weight <= 0.0) {
    throw std::invalid_argument("weight must be finite and > 0, got " + std::to_string(weight));
  }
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
  if (!std::isfinite(floor) || floor < 0.0) {
    throw std::invalid_argument("floor must be finite and >= 0, got " + std::to_string(floor));
  }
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
    value += c.weight * std::exp(-0.5 * quad) / (2.0 * M_PI * std::sqrt(c.covariance.determinant()));
  }
  return value;
}

PreparedMixture PreparedMixture::From(const GaussianMixture& mixture) {
  PreparedMixture prepared;
  prepared.floor = mixture.floor;
  for (const GaussianComponent& c : mixture.components) {
    WhitenedGaussian w;
    w.mean = c.mean;
    const Eigen::Matrix2d sym = 0.5 * (c.covariance + c.covariance.transpose());
    w.chol_lower = sym.llt().matrixL();
    w.whiten = w.chol_lower.inverse();
    w.metric = w.chol_lower.transpose() * w.chol_lower;
    w.weight = c.weight;
    const double sigma_max = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(sym)
                                           .eigenvalues()
                                           .maxCoeff());
    w.cutoff_radius_m = kCutoffSigmas * sigma_max;
    prepared.components.push_back(w);
  }
  return prepared;
}

}  // namespace umbra
