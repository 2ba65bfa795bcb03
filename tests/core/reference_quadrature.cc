#include "reference_quadrature.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace umbra::reference {
namespace {

using Vec4 = Eigen::Vector4d;  // (mass, first moment x, first moment y, second moment)

// Gauss–Kronrod 7/15 nodes and weights on [-1, 1] (QUADPACK's qk15).
constexpr std::array<double, 8> kKronrodNodes = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrodWeights = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
// Weights of the embedded 7-point Gauss rule at nodes 1, 3, 5 and 7 above.
constexpr std::array<double, 4> kGaussWeights = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// Bisections allowed below one interval (the peaks are resolved by graded cuts, not depth).
constexpr int kMaxDepth = 50;
// An interval whose error estimate is within this multiple of ∫|f| over it is at round-off.
constexpr double kRoundoffRelative = 50.0 * std::numeric_limits<double>::epsilon();
// Inner (radial) integrals are computed this much tighter than the outer tolerance, so that
// their noise does not drive the outer subdivision.
constexpr double kInnerTighter = 1e-2;
// Peaks narrower than this fraction of an interval are graded as if this wide.
constexpr double kNarrowestPeak = 1e-12;

// QUADPACK's qk15 error estimate per component: |K - G| sharpened by the
// (200|K - G| / ∫|f - mean|)^1.5 rule, which tracks the true K15 error.
double EstimateError(double kronrod, double gauss, double deviation) {
  const double raw = std::abs(kronrod - gauss);
  if (deviation == 0.0 || raw == 0.0) return raw;
  return deviation * std::min(1.0, std::pow(200.0 * raw / deviation, 1.5));
}

template <typename F>
Vec4 AdaptiveGaussKronrod(const F& f, double a, double b, const Vec4& tolerance, int depth = 0) {
  const double centre = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  std::array<Vec4, 15> values;  // at centre - dx_j and centre + dx_j (2j, 2j+1), centre last
  values[14] = f(centre);
  Vec4 kronrod = kKronrodWeights[7] * values[14];
  Vec4 gauss = kGaussWeights[3] * values[14];
  for (int j = 0; j < 7; ++j) {
    const double dx = half * kKronrodNodes[j];
    values[2 * j] = f(centre - dx);
    values[2 * j + 1] = f(centre + dx);
    const Vec4 pair = values[2 * j] + values[2 * j + 1];
    kronrod += kKronrodWeights[j] * pair;
    if (j % 2 == 1) gauss += kGaussWeights[j / 2] * pair;
  }
  const Vec4 mean = 0.5 * kronrod;  // the mean of f over the interval
  Vec4 deviation = Vec4::Zero();    // ∫|f - mean| and ∫|f|, unscaled
  Vec4 absolute = Vec4::Zero();
  for (int i = 0; i < 15; ++i) {
    const double w = kKronrodWeights[i / 2];
    deviation += w * (values[i] - mean).cwiseAbs();
    absolute += w * values[i].cwiseAbs();
  }
  bool accepted = true;
  for (int k = 0; k < 4; ++k) {
    const double error = half * EstimateError(kronrod[k], gauss[k], deviation[k]);
    if (error > tolerance[k] && error > kRoundoffRelative * half * absolute[k]) accepted = false;
  }
  if (accepted || depth >= kMaxDepth) return half * kronrod;
  return AdaptiveGaussKronrod(f, a, centre, 0.5 * tolerance, depth + 1) +
         AdaptiveGaussKronrod(f, centre, b, 0.5 * tolerance, depth + 1);
}

// ∫_a^b f, first cut at `peak` and at peak ± width·2^k, so that a peak of about
// `width` at `peak` is seen by the first rule of some piece however narrow it is.
template <typename F>
Vec4 IntegrateAroundPeak(const F& f, double a, double b, double peak, double width,
                         const Vec4& tolerance) {
  width = std::max(width, kNarrowestPeak * (b - a));
  peak = std::clamp(peak, a, b);
  std::vector<double> cuts = {a, b, peak};
  for (double d = width; peak - d > a; d *= 2.0) cuts.push_back(peak - d);
  for (double d = width; peak + d < b; d *= 2.0) cuts.push_back(peak + d);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  const Vec4 piece_tolerance = tolerance / static_cast<double>(cuts.size() - 1);
  Vec4 sum = Vec4::Zero();
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    sum += AdaptiveGaussKronrod(f, cuts[k], cuts[k + 1], piece_tolerance);
  }
  return sum;
}

// The point of the polygon where the Gaussian peaks: the mean if inside (or on
// the boundary), else the boundary point of least Mahalanobis distance.
Vec2 PeakPoint(const std::vector<Vec2>& v, const Vec2& mean, const Eigen::Matrix2d& precision) {
  const std::size_t n = v.size();
  bool inside = true;
  for (std::size_t k = 0; k < n; ++k) {
    if (Cross(v[(k + 1) % n] - v[k], mean - v[k]) < 0.0) inside = false;
  }
  if (inside) return mean;
  Vec2 best = v[0];
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = v[k] - mean;
    const Vec2 e = v[(k + 1) % n] - v[k];
    const double t = std::clamp(-a.dot(precision * e) / e.dot(precision * e), 0.0, 1.0);
    const Vec2 d = a + t * e;
    const double distance = d.dot(precision * d);
    if (distance < best_distance) {
      best_distance = distance;
      best = mean + d;
    }
  }
  return best;
}

// Φ(b) - Φ(a), a <= b, from the tail on the small side.
double StandardNormalInterval(double a, double b) {
  const double r = 1.0 / std::sqrt(2.0);
  if (a >= 0.0) return 0.5 * (std::erfc(a * r) - std::erfc(b * r));
  if (b <= 0.0) return 0.5 * (std::erfc(-b * r) - std::erfc(-a * r));
  return 1.0 - 0.5 * (std::erfc(-a * r) + std::erfc(b * r));
}

double StandardNormalPdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); }

// Standardised limits below this use the power series, where the closed forms
// would cancel (σ much larger than the interval).
constexpr double kSeriesLimit = 0.5;

// ∫_a^b z^k φ(z) dz, k = 0, 1, 2, by integrating z^k e^{-z²/2} = Σ_j (-z²/2)^j z^k / j!
// term by term. Precondition: |a|, |b| <= kSeriesLimit.
std::array<double, 3> StandardMomentsBySeries(double a, double b) {
  std::array<double, 3> sum = {0.0, 0.0, 0.0};
  double coefficient = 1.0 / std::sqrt(2.0 * M_PI);  // (-1/2)^j / j! / √(2π)
  for (int j = 0; j < 30; ++j) {
    for (int k = 0; k < 3; ++k) {
      const int power = 2 * j + k + 1;
      sum[k] += coefficient * (std::pow(b, power) - std::pow(a, power)) / power;
    }
    coefficient *= -0.5 / (j + 1);
  }
  return sum;
}

// ∫ (x - μ)^k N(x; μ, σ²) dx over [lo, hi] for k = 0, 1, 2.
std::array<double, 3> CentralMoments1d(double lo, double hi, double mu, double sigma) {
  const double a = (lo - mu) / sigma;
  const double b = (hi - mu) / sigma;
  if (std::max(std::abs(a), std::abs(b)) <= kSeriesLimit) {
    const std::array<double, 3> z = StandardMomentsBySeries(a, b);
    return {z[0], sigma * z[1], sigma * sigma * z[2]};
  }
  const double i0 = StandardNormalInterval(a, b);
  const double pa = StandardNormalPdf(a);
  const double pb = StandardNormalPdf(b);
  return {i0, sigma * (pa - pb), sigma * sigma * (i0 + a * pa - b * pb)};
}

}  // namespace

Moments IntegrateByQuadrature(const std::vector<Vec2>& v, const Vec2& mean,
                              const Eigen::Matrix2d& covariance, double weight, const Vec2& p,
                              double tolerance) {
  const Eigen::Matrix2d precision = covariance.inverse();
  const double normaliser = weight / (2.0 * M_PI * std::sqrt(covariance.determinant()));
  // Points are passed as offsets δ from the apex, so that a tiny σ is not
  // blurred by rounding apex + δ to the grid of a far-from-origin polygon.
  Vec2 apex = Vec2::Zero();
  Vec2 apex_from_mean = Vec2::Zero();
  Vec2 apex_from_p = Vec2::Zero();
  auto integrand = [&](const Vec2& delta) {
    const Vec2 d = apex_from_mean + delta;
    const double value = normaliser * std::exp(-0.5 * d.dot(precision * d));
    const Vec2 q = apex + delta;
    return Vec4(value, q.x() * value, q.y() * value, (apex_from_p + delta).squaredNorm() * value);
  };

  double scale = 0.0;
  for (const Vec2& a : v) {
    scale = std::max({scale, a.norm(), (a - p).norm()});
    for (const Vec2& b : v) scale = std::max(scale, (a - b).norm());
  }
  const std::size_t n = v.size();
  const Vec4 total_tolerance =
      tolerance * weight * Vec4(1.0, scale, scale, scale * scale) / static_cast<double>(n);

  apex = PeakPoint(v, mean, precision);
  apex_from_mean = apex - mean;
  apex_from_p = apex - p;
  Vec4 sum = Vec4::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = v[k];
    const Vec2 e = v[(k + 1) % n] - a;
    const double jacobian = Cross(a - apex, e);  // twice the signed triangle area
    if (jacobian == 0.0) continue;
    // Along each ray the density falls from s = 0 (the apex is where it peaks
    // over the convex polygon) on the scale of one Mahalanobis unit.
    auto radial = [&](double t) {
      const Vec2 ray = a - apex + t * e;
      auto along = [&](double s) -> Vec4 { return (s * jacobian) * integrand(s * ray); };
      const double unit = 1.0 / std::sqrt(ray.dot(precision * ray));
      return IntegrateAroundPeak(along, 0.0, 1.0, 0.0, unit, kInnerTighter * total_tolerance);
    };
    // Across the rays the mass peaks near the Mahalanobis foot of the apex on the far edge.
    const double edge_metric = e.dot(precision * e);
    const double foot = -(a - apex).dot(precision * e) / edge_metric;
    const Vec2 foot_ray = a - apex + std::clamp(foot, 0.0, 1.0) * e;
    const double width = std::sqrt(foot_ray.dot(precision * foot_ray) / edge_metric);
    sum += IntegrateAroundPeak(radial, 0.0, 1.0, foot, width, total_tolerance);
  }
  return {sum[0], Vec2(sum[1], sum[2]), sum[3]};
}

std::vector<Vec2> RotatedRectangleCase::Vertices() const {
  const Eigen::Rotation2Dd r(angle_rad);
  return {centre + r * lo_local, centre + r * Vec2(hi_local.x(), lo_local.y()),
          centre + r * hi_local, centre + r * Vec2(lo_local.x(), hi_local.y())};
}

Vec2 RotatedRectangleCase::Mean() const {
  return centre + Eigen::Rotation2Dd(angle_rad) * mean_local;
}

Eigen::Matrix2d RotatedRectangleCase::Covariance() const {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(angle_rad).toRotationMatrix();
  return r * Eigen::Vector2d(sigma_x * sigma_x, sigma_y * sigma_y).asDiagonal() * r.transpose();
}

Moments IntegrateRectangleExactly(const RotatedRectangleCase& c) {
  const auto mx = CentralMoments1d(c.lo_local.x(), c.hi_local.x(), c.mean_local.x(), c.sigma_x);
  const auto my = CentralMoments1d(c.lo_local.y(), c.hi_local.y(), c.mean_local.y(), c.sigma_y);
  const Eigen::Rotation2Dd r(c.angle_rad);
  const Vec2 p_local = r.inverse() * (c.p - c.centre);
  const Vec2 offset = c.mean_local - p_local;  // mean relative to p, local frame
  const double mass = mx[0] * my[0];
  // ∫ q_local N = mean_local·mass + (∫(x-μx) N, ∫(y-μy) N).
  const Vec2 first_local = c.mean_local * mass + Vec2(mx[1] * my[0], mx[0] * my[1]);
  const double second_x = mx[2] + 2.0 * offset.x() * mx[1] + offset.x() * offset.x() * mx[0];
  const double second_y = my[2] + 2.0 * offset.y() * my[1] + offset.y() * offset.y() * my[0];
  Moments out;
  out.mass = c.weight * mass;
  out.first_moment = c.weight * (c.centre * mass + r * first_local);
  out.second_moment = c.weight * (second_x * my[0] + mx[0] * second_y);
  return out;
}

}  // namespace umbra::reference
