// Owen's T function in double precision, built for the cell integrals: the
// normal-distribution values an edge needs anyway (exp, erf at the edge's
// distance and at its endpoints) are computed once and shared.
#pragma once

#include <cmath>

namespace umbra::internal {

inline constexpr double kInvTwoPi = 0.5 / M_PI;
inline constexpr double kInvSqrtTwoPi = 0.3989422804014326779;
inline constexpr double kInvSqrt2 = 0.7071067811865475244;

/// The standard normal at a point x ≥ 0, from one exp and one erf or erfc.
struct NormalValues {
  double x = 0.0;
  double exp_half_x2 = 1.0;  ///< e^{-x²/2}
  double central = 0.0;      ///< Φ(x) - 1/2
  double upper = 0.5;        ///< 1 - Φ(x), to full relative precision in the tail

  /// Precondition: x ≥ 0 and finite.
  static NormalValues At(double x);
  /// The same with e^{-x²/2} known: one erf or erfc.
  static NormalValues At(double x, double exp_half_x2);
  /// The same with erfc(x/√2) known too, for x ≥ kErfBelow; below, one erf.
  static NormalValues At(double x, double exp_half_x2, double erfc_x_over_sqrt2);
  /// Below this x, Φ(x) - 1/2 comes from erf and 1 - Φ(x) from it.
  static constexpr double kErfBelow = 0.5;
};

/// Owen's T(h, a) = (1/2π) ∫_0^a exp(-h²(1+x²)/2) / (1+x²) dx for any h and a,
/// by Patefield and Tandy's selection of six series and quadratures ("Fast and
/// accurate calculation of Owen's T function", J. Stat. Softw. 5(5), 2000).
/// Absolute error ≤ 1e-16. Unlike boost::math::owens_t it never goes through
/// long double, which made Boost's 20–220 ns per call here.
double OwensT(double h, double a);

/// The standard normal mass of the right triangle with legs h and s (h, s > 0),
/// atan(s/h)/2π - T(h, s/h), split as angle·atan(s/h)/2π + rest with angle 0 or
/// 1: where the series used contains the atan it cancels and angle is 0, so a
/// caller adding two triangles on one line can use one atan2 for both.
struct RightTriangleMass {
  int angle = 1;
  double rest = 0.0;
};
RightTriangleMass ComputeRightTriangleMass(const NormalValues& h, const NormalValues& s);

}  // namespace umbra::internal
