#include "owens_t.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace umbra::internal {
namespace {

// Patefield and Tandy's method table: the (h, a) grid, the method code of
// each cell (their `select`, less one) and the series order of each code.
constexpr std::array<double, 14> kHRange = {0.02, 0.06, 0.09, 0.125, 0.26, 0.4, 0.6,
                                            1.6,  1.7,  2.33, 2.4,   3.36, 3.4, 4.8};
constexpr std::array<double, 7> kARange = {0.025, 0.09, 0.15, 0.36, 0.5, 0.9, 0.99999};
constexpr unsigned char kSelect[8][15] = {{0, 0, 1, 12, 12, 12, 12, 12, 12, 12, 12, 15, 15, 15, 8},
                                          {0, 1, 1, 2, 2, 4, 4, 13, 13, 14, 14, 15, 15, 15, 8},
                                          {1, 1, 2, 2, 2, 4, 4, 14, 14, 14, 14, 15, 15, 15, 9},
                                          {1, 1, 2, 4, 4, 4, 4, 6, 6, 15, 15, 15, 15, 15, 9},
                                          {1, 2, 2, 4, 4, 5, 5, 7, 7, 16, 16, 16, 11, 11, 10},
                                          {1, 2, 4, 4, 4, 5, 5, 7, 7, 16, 16, 16, 11, 11, 11},
                                          {1, 2, 3, 3, 5, 5, 7, 7, 16, 16, 16, 16, 16, 11, 11},
                                          {1, 2, 3, 3, 5, 5, 17, 17, 17, 17, 16, 16, 16, 11, 11}};
constexpr unsigned char kOrder[18] = {2,  3,  4,  5, 7, 10, 12, 18, 10,
                                      20, 30, 20, 4, 7, 8,  20, 13, 0};

// The first i with x <= upper_bounds[i], or N: counted without branches.
template <std::size_t N>
int IntervalIndex(const std::array<double, N>& upper_bounds, double x) {
  int index = 0;
  for (double bound : upper_bounds) index += x > bound;
  return index;
}

int MethodCode(double h, double a) {
  return kSelect[IntervalIndex(kARange, a)][IntervalIndex(kHRange, h)];
}

// 1/(2k+1) and 1/k, so the series below multiply instead of divide.
constexpr std::array<double, 64> MakeInverseOdd() {
  std::array<double, 64> table{};
  for (int k = 0; k < 64; ++k) table[k] = 1.0 / (2 * k + 1);
  return table;
}
constexpr std::array<double, 64> MakeInverse() {
  std::array<double, 64> table{};
  for (int k = 1; k < 64; ++k) table[k] = 1.0 / k;
  return table;
}
constexpr std::array<double, 64> kInverseOdd = MakeInverseOdd();
constexpr std::array<double, 64> kInverse = MakeInverse();

// The cell integrals need T to an absolute 1e-16 (T ≤ 1/4); the series T1,
// T2 and T4 stop once a term falls below this, before Patefield and Tandy's
// order where the tail is already negligible. Their terms alternate and, up
// to that order, shrink, so the first term left out bounds the error.
constexpr double kNegligibleTerm = 1e-18;

// T1 without its leading atan(a)/2π.
double T1Series(const NormalValues& h, double a, int order) {
  const double hs = -0.5 * h.x * h.x;
  const double as = a * a;
  double aj = a * kInvTwoPi;
  double dj = std::expm1(hs);
  double gj = hs * h.exp_half_x2;
  double sum = dj * aj;
  for (int j = 2; j <= order; ++j) {
    aj *= as;
    dj = gj - dj;
    gj *= hs * kInverse[j];
    const double term = dj * aj * kInverseOdd[j - 1];
    sum += term;
    if (std::abs(term) < kNegligibleTerm) break;
  }
  return sum;
}

double T2(const NormalValues& h, double a, int order, const NormalValues& ah) {
  const double as = -a * a;
  const double y = 1.0 / (h.x * h.x);
  const double scale = h.exp_half_x2 * kInvSqrtTwoPi;
  const double negligible = kNegligibleTerm / scale;
  double vi = a * ah.exp_half_x2 * kInvSqrtTwoPi;
  double z = ah.central / h.x;
  double sum = z;
  double previous = std::abs(z);
  for (int ii = 1; ii < 2 * order + 1; ii += 2) {
    z = y * (vi - ii * z);
    vi *= as;
    sum += z;
    // Two small terms in a row: one alone may be a cancellation.
    if (std::max(previous, std::abs(z)) < negligible) break;
    previous = std::abs(z);
  }
  return sum * scale;
}

double T3(const NormalValues& h, double a, const NormalValues& ah) {
  static constexpr double kC2[21] = {
      0.99999999999999987510,     -0.99999999999988796462,     0.99999999998290743652,
      -0.99999999896282500134,    0.99999996660459362918,      -0.99999933986272476760,
      0.99999125611136965852,     -0.99991777624463387686,     0.99942835555870132569,
      -0.99697311720723000295,    0.98751448037275303682,      -0.95915857980572882813,
      0.89246305511006708555,     -0.76893425990463999675,     0.58893528468484693250,
      -0.38380345160440256652,    0.20317601701045299653,      -0.82813631607004984866E-01,
      0.24167984735759576523E-01, -0.44676566663971825242E-02, 0.39141169402373836468E-03};
  const double as = a * a;
  const double y = 1.0 / (h.x * h.x);
  double vi = a * ah.exp_half_x2 * kInvSqrtTwoPi;
  double zi = ah.central / h.x;
  double sum = zi * kC2[0];
  for (int i = 1, ii = 1; i <= 20; ++i, ii += 2) {
    zi = y * (ii * zi - vi);
    vi *= as;
    sum += zi * kC2[i];
  }
  return sum * h.exp_half_x2 * kInvSqrtTwoPi;
}

double T4(const NormalValues& h, double a, int order, const NormalValues& ah) {
  const double hs = h.x * h.x;
  const double as = -a * a;
  double ai = a * h.exp_half_x2 * ah.exp_half_x2 * kInvTwoPi;
  double yi = 1.0;
  double sum = ai;
  double previous = std::abs(ai);
  for (int k = 1; k <= order; ++k) {
    yi = (1.0 - hs * yi) * kInverseOdd[k];
    ai *= as;
    const double term = ai * yi;
    sum += term;
    // Two small terms in a row: one alone may be a cancellation (yi = 0 at h = 1).
    if (std::max(previous, std::abs(term)) < kNegligibleTerm) break;
    previous = std::abs(term);
  }
  return sum;
}

// 13-point Gauss–Legendre on [0, a] in x²: squared nodes and weights / 2π.
double T5(double h, double a) {
  static constexpr double kNodesSquared[13] = {
      0.35082039676451715489E-02, 0.31279042338030753740E-01, 0.85266826283219451090E-01,
      0.16245071730812277011,     0.25851196049125434828,     0.36807553840697533536,
      0.48501092905604697475,     0.60277514152618576821,     0.71477884217753226516,
      0.81475510988760098605,     0.89711029755948965867,     0.95723808085944261843,
      0.99178832974629703586};
  static constexpr double kWeights[13] = {
      0.18831438115323502887E-01, 0.18567086243977649478E-01, 0.18042093461223385584E-01,
      0.17263829606398753364E-01, 0.16243219975989856730E-01, 0.14994592034116704829E-01,
      0.13535474469662088392E-01, 0.11886351605820165233E-01, 0.10070377242777431897E-01,
      0.81130545742299586629E-02, 0.60419009528470238773E-02, 0.38862217010742057883E-02,
      0.16793031084546090448E-02};
  const double as = a * a;
  const double hs = -0.5 * h * h;
  double sum = 0.0;
  for (int i = 0; i < 13; ++i) {
    const double r = 1.0 + as * kNodesSquared[i];
    sum += kWeights[i] * std::exp(hs * r) / r;
  }
  return sum * a;
}

// a close to 1.
double T6(const NormalValues& h, double a) {
  const double y = 1.0 - a;
  const double r = std::atan2(y, 1.0 + a);
  double value = 0.5 * h.upper * (1.0 - h.upper);
  if (r != 0.0) value -= r * std::exp(-0.5 * y * h.x * h.x / r) * kInvTwoPi;
  return value;
}

// T(h, a) for h > 0, 0 < a <= 1, as atan_weight·atan(a)/2π + value: the
// series T1 leaves its atan out (weight 1), so a caller can cancel it.
struct TSplit {
  int atan_weight = 0;
  double value = 0.0;
};

TSplit TUnitSplit(const NormalValues& h, double a, const NormalValues& ah) {
  if (a == 1.0) return {0, 0.5 * (0.5 + h.central) * h.upper};
  const int code = MethodCode(h.x, a);
  const int order = kOrder[code];
  if (code <= 7) return {1, T1Series(h, a, order)};
  if (code <= 10) return {0, T2(h, a, order, ah)};
  if (code == 11) return {0, T3(h, a, ah)};
  if (code <= 15) return {0, T4(h, a, order, ah)};
  if (code == 16) return {0, T5(h.x, a)};
  return {0, T6(h, a)};
}

// T(h, a) - T(ah, 1/a) for h > 0, a > 1 (Owen's eq. 2.3).
double ReflectionTerm(const NormalValues& h, const NormalValues& ah) {
  if (h.x <= 0.67) return 0.25 - h.central * ah.central;
  return 0.5 * (h.upper + ah.upper) - h.upper * ah.upper;
}

}  // namespace

NormalValues NormalValues::At(double x) { return At(x, std::exp(-0.5 * x * x)); }

NormalValues NormalValues::At(double x, double exp_half_x2) {
  return At(x, exp_half_x2, x < kErfBelow ? 0.0 : std::erfc(x * kInvSqrt2));
}

NormalValues NormalValues::At(double x, double exp_half_x2, double erfc_x_over_sqrt2) {
  NormalValues v;
  v.x = x;
  v.exp_half_x2 = exp_half_x2;
  // Each from the other where the other is at least 0.19: no digits lost.
  if (x < kErfBelow) {
    v.central = 0.5 * std::erf(x * kInvSqrt2);
    v.upper = 0.5 - v.central;
  } else {
    v.upper = 0.5 * erfc_x_over_sqrt2;
    v.central = 0.5 - v.upper;
  }
  return v;
}

double OwensT(double h, double a) {
  h = std::abs(h);
  const double abs_a = std::abs(a);
  double value;
  if (abs_a == 0.0) {
    return 0.0;
  } else if (h == 0.0) {
    value = std::atan(abs_a) * kInvTwoPi;
  } else if (std::isinf(abs_a)) {
    value = 0.25 * std::erfc(h * kInvSqrt2);
  } else {
    const NormalValues hv = NormalValues::At(h);
    const NormalValues ahv = NormalValues::At(abs_a * h);
    const bool unit = abs_a <= 1.0;
    const double a_unit = unit ? abs_a : 1.0 / abs_a;
    const TSplit t = unit ? TUnitSplit(hv, a_unit, ahv) : TUnitSplit(ahv, a_unit, hv);
    const double t_unit = t.atan_weight * std::atan(a_unit) * kInvTwoPi + t.value;
    value = unit ? t_unit : ReflectionTerm(hv, ahv) - t_unit;
  }
  return a < 0.0 ? -value : value;
}

RightTriangleMass ComputeRightTriangleMass(const NormalValues& h, const NormalValues& s) {
  const double a = s.x / h.x;
  if (a <= 1.0) {
    // atan(a)/2π - T(h, a).
    const TSplit t = TUnitSplit(h, a, s);
    return {1 - t.atan_weight, -t.value};
  }
  // atan(a)/2π - T(h, a) = atan(a)/2π - ReflectionTerm + T(s, 1/a), and
  // atan(a) + atan(1/a) = π/2 where T(s, 1/a) leaves its atan out.
  const TSplit t = TUnitSplit(s, 1.0 / a, h);
  const double rest = t.value - ReflectionTerm(h, s);
  if (t.atan_weight == 1) return {0, 0.25 + rest};
  return {1, rest};
}

}  // namespace umbra::internal
