#include "umbra/core/cell_integrals.h"

#include <array>
#include <cmath>

#include <boost/math/quadrature/gauss.hpp>

#include "owens_t.h"

namespace umbra {
namespace {

using internal::kInvSqrtTwoPi;
using internal::kInvTwoPi;
// Whitened edge distances beyond which a term is below 1e-19 of the weight.
constexpr double kNegligibleDistance = 9.0;
// Edge lines closer than this to the mean carry a triangle of mass < 0.4·|h|.
constexpr double kDegenerateDistance = 1e-15;
// e^{-x} is below the smallest subnormal double beyond this.
constexpr double kUnderflowExponent = 746.0;
// Cells up to this many vertices are whitened on the stack.
constexpr std::size_t kStackVertices = 32;

using internal::NormalValues;

// Φ(b) - Φ(a) for a <= b, using the tail on the side where it is small so
// that far-out edges keep their relative accuracy.
double NormalInterval(double a, const NormalValues& at_a, double b, const NormalValues& at_b) {
  if (a >= 0.0) return at_a.upper - at_b.upper;
  if (b <= 0.0) return at_b.upper - at_a.upper;
  return at_a.central + at_b.central;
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
// with |foot| = h > 0, signed by s, as angle·atan(s/h)/2π + rest.
internal::RightTriangleMass SignedRightTriangleMass(const NormalValues& h, double s,
                                                    const NormalValues& abs_s) {
  if (s == 0.0) return {0, 0.0};
  if (h.x * h.x + s * s <= kSeriesRadiusSquared) {
    return {0, std::copysign(SmallRightTriangleMass(h.x, std::abs(s) / h.x), s)};
  }
  const internal::RightTriangleMass mass = internal::ComputeRightTriangleMass(h, abs_s);
  return {mass.angle, s > 0.0 ? mass.rest : -mass.rest};
}

// atan(sb/h) - atan(sa/h) for sa <= sb, h > 0, in one atan2.
double AngleBetween(double h, double sa, double sb) {
  return std::atan2(h * (sb - sa), h * h + sa * sb);
}

// 1 - e^{-u/2}: expm1 only where it matters, and exactly 1 beyond u = 75
// (e^{-37.5} is below half an ulp of 1).
double PolarNumerator(double u) {
  if (u > 75.0) return 1.0;
  return u >= 1.0 ? 1.0 - std::exp(-0.5 * u) : -std::expm1(-0.5 * u);
}

// (h/2π)∫_{sa}^{sb} (1 - e^{-(h²+s²)/2})/(h²+s²) ds by an N-point Gauss–Legendre
// rule: the triangle's mass in polar form, atan(sb/h)/2π - atan(sa/h)/2π -
// T(h, sb/h) + T(h, sa/h) as one integral of an entire function, so no T and
// no atan to cancel. The exps go first and the divisions after, in loops of
// their own, so the divisions pipeline (and vectorise) instead of queueing
// behind each call.
template <int N>
double GaussLegendreTriangleMass(double h, double sa, double sb) {
  using Rule = boost::math::quadrature::gauss<double, N>;
  const auto& nodes = Rule::abscissa();  // ≥ 0; the centre first when N is odd
  const auto& weights = Rule::weights();
  constexpr std::size_t kPairs = N / 2;
  constexpr std::size_t kCentreNodes = N % 2;
  const double centre = 0.5 * (sa + sb);
  const double half = 0.5 * (sb - sa);
  const double h2 = h * h;
  std::array<double, kPairs> u_left, u_right, numerator_left, numerator_right;
  for (std::size_t i = 0; i < kPairs; ++i) {
    const double offset = half * nodes[i + kCentreNodes];
    u_left[i] = h2 + (centre - offset) * (centre - offset);
    u_right[i] = h2 + (centre + offset) * (centre + offset);
  }
  for (std::size_t i = 0; i < kPairs; ++i) {
    numerator_left[i] = PolarNumerator(u_left[i]);
    numerator_right[i] = PolarNumerator(u_right[i]);
  }
  double sum = 0.0;
  if constexpr (kCentreNodes == 1) {
    const double u_centre = h2 + centre * centre;
    sum = weights[0] * PolarNumerator(u_centre) / u_centre;
  }
  for (std::size_t i = 0; i < kPairs; ++i) {
    sum += weights[i + kCentreNodes] *
           (numerator_left[i] / u_left[i] + numerator_right[i] / u_right[i]);
  }
  return sum * half * h * kInvTwoPi;
}

// Edge lengths (whitened) up to which the 7-, 10-, 12-, 14- and 20-point rules
// keep the triangle's mass within 1e-16 of Owen's T in long double, for any
// position along the line (5 000–20 000 random edges per length; the cell test
// checks whole triangles to 1e-15). Lines 5σ or more from the mean allow longer
// edges: the integrand only varies fast where e^{-(h²+s²)/2} is not negligible.
// Longer edges go to Owen's T, since the rules grow.
constexpr double kNearLineLengths[5] = {1.0, 2.0, 3.0, 4.5, 5.0};
constexpr double kFarLine = 5.0;
constexpr double kFarLineLengths[5] = {1.0, 3.0, 4.5, 6.0, 8.0};

// Signed mass of the triangle (0, a, b) whose edge line is h > 0 from the mean.
// exp_half_h2 = e^{-h²/2}.
double EdgeTriangleMass(double h_distance, double exp_half_h2, double sa, const NormalValues& at_a,
                        double sb, const NormalValues& at_b) {
  const double length = sb - sa;
  const double* limits = h_distance >= kFarLine ? kFarLineLengths : kNearLineLengths;
  if (length <= limits[0]) return GaussLegendreTriangleMass<7>(h_distance, sa, sb);
  if (length <= limits[1]) return GaussLegendreTriangleMass<10>(h_distance, sa, sb);
  if (length <= limits[2]) return GaussLegendreTriangleMass<12>(h_distance, sa, sb);
  if (length <= limits[3]) return GaussLegendreTriangleMass<14>(h_distance, sa, sb);
  if (length <= limits[4]) return GaussLegendreTriangleMass<20>(h_distance, sa, sb);
  const NormalValues h = NormalValues::At(h_distance, exp_half_h2);
  const internal::RightTriangleMass to_a = SignedRightTriangleMass(h, sa, at_a);
  const internal::RightTriangleMass to_b = SignedRightTriangleMass(h, sb, at_b);
  double angle = 0.0;
  if (to_a.angle && to_b.angle) {
    angle = AngleBetween(h.x, sa, sb);
  } else if (to_b.angle) {
    angle = std::atan(sb / h.x);
  } else if (to_a.angle) {
    angle = -std::atan(sa / h.x);
  }
  return angle * kInvTwoPi + (to_b.rest - to_a.rest);
}

// Moments of the standard bivariate normal over a counter-clockwise polygon.
struct StandardMoments {
  double m0 = 0.0;                               // ∫ φ
  Vec2 m1 = Vec2::Zero();                        // ∫ z φ
  Eigen::Matrix2d m2 = Eigen::Matrix2d::Zero();  // ∫ z zᵀ φ
};

// Mass: a signed fan of triangles from the origin, each split at the foot of
// the perpendicular into two right triangles (Owen's T).
// Moments: z φ = -∇φ and z_a z_b φ = δ_ab φ - ∂_b(z_a φ), so by the divergence
// theorem m1 = -∮ φ n ds and m2 = m0·I - ∮ φ z nᵀ ds, edge by edge in closed form.
StandardMoments IntegrateStandard(const Vec2* z, std::size_t n) {
  StandardMoments out;
  std::array<double, kStackVertices> heap_free;
  std::vector<double> overflow;
  double* exp_half_r2 = heap_free.data();
  if (n > kStackVertices) {
    overflow.resize(n);
    exp_half_r2 = overflow.data();
  }
  // Far vertices underflow to 0; glibc's underflow path is slow, so skip it.
  for (std::size_t k = 0; k < n; ++k) {
    const double half_r2 = 0.5 * z[k].squaredNorm();
    exp_half_r2[k] = half_r2 > kUnderflowExponent ? 0.0 : std::exp(-half_r2);
  }

  Eigen::Matrix2d boundary = Eigen::Matrix2d::Zero();  // ∮ φ z nᵀ ds
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = z[k];
    const Vec2& b = z[(k + 1) % n];
    const Vec2 t = (b - a).normalized();
    const Vec2 normal(t.y(), -t.x());  // outward
    const double h = normal.dot(a);    // > 0 when the origin is on the inner side
    const double abs_h = std::abs(h);
    const double sa = t.dot(a);
    const double sb = t.dot(b);
    if (abs_h > kNegligibleDistance) {
      // The edge and its triangle sit in the far tail; only the angle survives.
      out.m0 += std::copysign(AngleBetween(abs_h, sa, sb), h) * kInvTwoPi;
      continue;
    }
    // |a|² = h² + sa², so e^{-sa²/2} = e^{-|a|²/2} / e^{-h²/2} (e^{-h²/2} ≥ e^{-40.5}).
    const double exp_half_h2 = std::exp(-0.5 * h * h);
    const double exp_half_a2 = exp_half_r2[k];
    const double exp_half_b2 = exp_half_r2[(k + 1) % n];
    const NormalValues at_a = NormalValues::At(std::abs(sa), exp_half_a2 / exp_half_h2);
    const NormalValues at_b = NormalValues::At(std::abs(sb), exp_half_b2 / exp_half_h2);
    if (abs_h >= kDegenerateDistance) {
      out.m0 += std::copysign(EdgeTriangleMass(abs_h, exp_half_h2, sa, at_a, sb, at_b), h);
    }
    const double line_mass = exp_half_h2 * kInvSqrtTwoPi * NormalInterval(sa, at_a, sb, at_b);
    // (e^{-|a|²/2} - e^{-|b|²/2})/2π. Where the gap d = (|b|² - |a|²)/2 is small
    // the two cancel, so factor on the larger exponential with expm1(d): short
    // edges near the mean keep their digits, and a far endpoint cannot overflow
    // expm1 (0·inf = NaN). Beyond |d| = 1/2 the plain difference loses < 2 bits.
    const double gap = 0.5 * (b - a).dot(b + a);
    double exp_difference = exp_half_a2 - exp_half_b2;
    if (std::abs(gap) < 0.5) {
      exp_difference = gap >= 0.0 ? -exp_half_a2 * std::expm1(-gap) : exp_half_b2 * std::expm1(gap);
    }
    const double line_first = kInvTwoPi * exp_difference;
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

CellIntegrals IntegrateWithBox(const ConvexPolygon& cell, const Box& box, const WhitenedGaussian& g,
                               const Vec2& p) {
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
