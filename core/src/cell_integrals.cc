#include "umbra/core/cell_integrals.h"

#include <array>
#include <boost/math/special_functions/owens_t.hpp>
#include <cmath>

namespace umbra {
namespace {

constexpr double kInvTwoPi = 0.5 / M_PI;
constexpr double kInvSqrtTwoPi = 0.3989422804014326779;
constexpr double kInvSqrt2 = 0.7071067811865475244;
// Whitened edge distances beyond which a term is below 1e-19 of the weight.
constexpr double kNegligibleDistance = 9.0;
// Edge lines closer than this to the mean carry a triangle of mass < 0.4·|h|.
constexpr double kDegenerateDistance = 1e-15;
// Cells up to this many vertices are whitened on the stack.
constexpr std::size_t kStackVertices = 32;

// Q(x) = 1 - Φ(x), the standard normal upper tail.
double UpperTail(double x) { return 0.5 * std::erfc(x * kInvSqrt2); }

// Φ(b) - Φ(a) for a <= b, using the tail on the side where it is small so
// that far-out edges keep their relative accuracy.
double NormalInterval(double a, double b) {
  if (a >= 0.0) return UpperTail(a) - UpperTail(b);
  if (b <= 0.0) return UpperTail(-b) - UpperTail(-a);
  return 0.5 * (std::erf(b * kInvSqrt2) - std::erf(a * kInvSqrt2));
}

// Vertices closer than this (whitened) to the mean use the series below.
constexpr double kSeriesRadiusSquared = 1.0;

// (1/2π)∫_0^a (1 - e^{-h²(1+x²)/2})/(1+x²) dx for r² = h²(1+a²) <= 1, by
// expanding 1 - e^{-u} and integrating (1+x²)^j with its recurrence, scaled
// by (1+a²)^j so nothing overflows for thin triangles (a ≫ 1):
//   Σ_k (-1)^{k+1} (r²/2)^k / k! · J̃_{k-1} / (1+a²),  J̃_0 = a,
//   J̃_j = (a + 2j·J̃_{j-1}/(1+a²)) / (2j+1).
// The closed form atan(a)/2π - T(h, a) loses every digit to cancellation when
// the triangle is small against σ; the series keeps full precision.
double SmallRightTriangleMass(double h, double a) {
  const double one_plus_a2 = 1.0 + a * a;
  const double half_r2 = 0.5 * h * h * one_plus_a2;
  double j_scaled = a;
  double coefficient = half_r2;  // (-1)^{k+1} (r²/2)^k / k!
  double sum = coefficient * j_scaled;
  for (int k = 2; k < 40; ++k) {
    j_scaled = (a + 2.0 * (k - 1) * j_scaled / one_plus_a2) / (2.0 * k - 1.0);
    coefficient *= -half_r2 / k;
    const double term = coefficient * j_scaled;
    sum += term;
    if (std::abs(term) <= 1e-17 * std::abs(sum)) break;
  }
  return sum / one_plus_a2 * kInvTwoPi;
}

// Mass of the standard normal over the right triangle (0, foot, foot + s·t)
// with |foot| = h > 0, signed by s: atan(s/h)/2π - sign(s)·T(h, |s|/h).
double RightTriangleMass(double h, double s) {
  if (h * h + s * s <= kSeriesRadiusSquared) {
    return std::copysign(SmallRightTriangleMass(h, std::abs(s) / h), s);
  }
  const double angle_term = std::atan(s / h) * kInvTwoPi;
  if (h > kNegligibleDistance || s == 0.0) return angle_term;
  const double owen = boost::math::owens_t(h, std::abs(s) / h);
  return s > 0.0 ? angle_term - owen : angle_term + owen;
}

// Moments of the standard bivariate normal over a counter-clockwise polygon.
struct StandardMoments {
  double m0 = 0.0;                                 // ∫ φ
  Vec2 m1 = Vec2::Zero();                          // ∫ z φ
  Eigen::Matrix2d m2 = Eigen::Matrix2d::Zero();    // ∫ z zᵀ φ
};

// Mass: a signed fan of triangles from the origin, each split at the foot of
// the perpendicular into two right triangles (Owen's T).
// Moments: z φ = -∇φ and z_a z_b φ = δ_ab φ - ∂_b(z_a φ), so by the divergence
// theorem m1 = -∮ φ n ds and m2 = m0·I - ∮ φ z nᵀ ds, edge by edge in closed form.
StandardMoments IntegrateStandard(const Vec2* z, std::size_t n) {
  StandardMoments out;
  std::array<double, kStackVertices> heap_free{};
  std::vector<double> overflow;
  double* exp_half_r2 = heap_free.data();
  if (n > kStackVertices) {
    overflow.resize(n);
    exp_half_r2 = overflow.data();
  }
  for (std::size_t k = 0; k < n; ++k) exp_half_r2[k] = std::exp(-0.5 * z[k].squaredNorm());

  Eigen::Matrix2d boundary = Eigen::Matrix2d::Zero();  // ∮ φ z nᵀ ds
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = z[k];
    const Vec2& b = z[(k + 1) % n];
    const Vec2 t = (b - a).normalized();
    const Vec2 normal(t.y(), -t.x());  // outward
    const double h = normal.dot(a);    // > 0 when the origin is on the inner side
    const double abs_h = std::abs(h);
    if (abs_h > kNegligibleDistance) {
      // The edge and its triangle sit in the far tail; only the angle survives.
      out.m0 += std::copysign(std::atan(t.dot(b) / abs_h) - std::atan(t.dot(a) / abs_h), h) *
                kInvTwoPi;
      continue;
    }
    const double sa = t.dot(a);
    const double sb = t.dot(b);
    if (abs_h >= kDegenerateDistance) {
      out.m0 += std::copysign(RightTriangleMass(abs_h, sb) - RightTriangleMass(abs_h, sa), h);
    }
    const double line_mass = std::exp(-0.5 * h * h) * kInvSqrtTwoPi * NormalInterval(sa, sb);
    // (e^{-|a|²/2} - e^{-|b|²/2})/2π, factored on the larger exponential with
    // expm1 of the gap d = (|b|² - |a|²)/2: short edges near the mean keep
    // their digits, and a far endpoint cannot overflow expm1 (0·inf = NaN).
    const double gap = 0.5 * (b - a).dot(b + a);
    const double line_first =
        kInvTwoPi * (gap >= 0.0 ? -exp_half_r2[k] * std::expm1(-gap)
                                : exp_half_r2[(k + 1) % n] * std::expm1(gap));
    out.m1 -= line_mass * normal;
    boundary += (h * line_mass * normal + line_first * t) * normal.transpose();
  }
  out.m2 = out.m0 * Eigen::Matrix2d::Identity() - 0.5 * (boundary + boundary.transpose());
  return out;
}

bool BeyondCutoff(const Box& box, const WhitenedGaussian& g) {
  const Vec2 gap = (box.lo - g.mean).cwiseMax(g.mean - box.hi).cwiseMax(0.0);
  return gap.squaredNorm() > g.cutoff_radius_m * g.cutoff_radius_m;
}

CellIntegrals IntegrateWithBox(const ConvexPolygon& cell, const Box& box,
                               const WhitenedGaussian& g, const Vec2& p) {
  CellIntegrals out;
  if (cell.empty() || BeyondCutoff(box, g)) return out;
  const std::size_t n = cell.size();
  std::array<Vec2, kStackVertices> stack_ring;
  std::vector<Vec2> heap_ring;
  Vec2* z = stack_ring.data();
  if (n > kStackVertices) {
    heap_ring.resize(n);
    z = heap_ring.data();
  }
  for (std::size_t k = 0; k < n; ++k) z[k] = g.whiten * (cell.vertex(k) - g.mean);
  const StandardMoments s = IntegrateStandard(z, n);
  const Vec2 offset = g.mean - p;
  const Vec2 l_m1 = g.chol_lower * s.m1;
  out.mass = g.weight * s.m0;
  out.first_moment = g.weight * (g.mean * s.m0 + l_m1);
  out.second_moment = g.weight * (offset.squaredNorm() * s.m0 + 2.0 * offset.dot(l_m1) +
                                  (g.metric.cwiseProduct(s.m2)).sum());
  return out;
}

}  // namespace

CellIntegrals& CellIntegrals::operator+=(const CellIntegrals& other) {
  mass += other.mass;
  first_moment += other.first_moment;
  second_moment += other.second_moment;
  return *this;
}

std::optional<Vec2> CellIntegrals::Centroid() const {
  if (!(mass > 0.0)) return std::nullopt;
  return first_moment / mass;
}

CellIntegrals IntegrateGaussian(const ConvexPolygon& cell, const WhitenedGaussian& gaussian,
                                const Vec2& p) {
  if (cell.empty()) return {};
  return IntegrateWithBox(cell, cell.BoundingBox(), gaussian, p);
}

CellIntegrals IntegrateMixture(const ConvexPolygon& cell, const PreparedMixture& mixture,
                               const Vec2& p) {
  CellIntegrals total;
  if (cell.empty()) return total;
  if (mixture.floor > 0.0) {
    const UniformMoments u = ComputeUniformMoments(cell, p);
    total.mass = mixture.floor * u.area_m2;
    total.first_moment = mixture.floor * u.first_moment;
    total.second_moment = mixture.floor * u.second_moment;
  }
  const Box box = cell.BoundingBox();
  for (const WhitenedGaussian& g : mixture.components) total += IntegrateWithBox(cell, box, g, p);
  return total;
}

}  // namespace umbra
