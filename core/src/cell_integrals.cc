#include "umbra/core/cell_integrals.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <boost/math/quadrature/gauss.hpp>

#include "batch_math.h"
#include "owens_t.h"
#include "scratch.h"

namespace umbra {
namespace {

using internal::kInvSqrtTwoPi;
using internal::kInvTwoPi;
// Whitened edge distances beyond which a term is below 1e-19 of the weight.
constexpr double kNegligibleDistance = 9.0;
// Edge lines closer than this to the mean carry a triangle of mass < 0.4·|h|.
constexpr double kDegenerateDistance = 1e-15;
// Cells up to this many vertices are whitened on the stack.
constexpr std::size_t kStackVertices = 32;

using internal::NormalValues;
using internal::Scratch;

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

// A Gauss–Legendre rule on [-1, 1], node by node.
struct GaussLegendreRule {
  std::size_t size = 0;
  const double* nodes = nullptr;
  const double* weights = nullptr;
};

// Boost stores the nodes ≥ 0 only (the centre first when N is odd).
template <int N>
GaussLegendreRule FullRule() {
  struct Table {
    std::array<double, N> nodes{};
    std::array<double, N> weights{};
  };
  static const Table table = [] {
    using Rule = boost::math::quadrature::gauss<double, N>;
    Table t;
    std::size_t k = 0;
    for (std::size_t i = N % 2; i < Rule::abscissa().size(); ++i) {
      for (const double sign : {-1.0, 1.0}) {
        t.nodes[k] = sign * Rule::abscissa()[i];
        t.weights[k++] = Rule::weights()[i];
      }
    }
    if constexpr (N % 2 == 1) t.weights[k] = Rule::weights()[0];  // node 0
    return t;
  }();
  return {N, table.nodes.data(), table.weights.data()};
}

// The 7-, 10-, 12-, 14- and 20-point rules, and the whitened edge lengths up
// to which each keeps the triangle's mass within 1e-16 of Owen's T in long
// double, for any position along the line (5 000–20 000 random edges per
// length; the cell test checks whole triangles to 1e-15). Lines 5σ or more
// from the mean allow longer edges: the integrand only varies fast where
// e^{-(h²+s²)/2} is not negligible. Longer edges go to Owen's T, since the
// rules grow.
constexpr std::size_t kRuleCount = 5;
const std::array<GaussLegendreRule, kRuleCount>& Rules() {
  static const std::array<GaussLegendreRule, kRuleCount> rules = {
      FullRule<7>(), FullRule<10>(), FullRule<12>(), FullRule<14>(), FullRule<20>()};
  return rules;
}
constexpr std::size_t kMaxRuleSize = 20;
constexpr double kNearLineLengths[kRuleCount] = {1.0, 2.0, 3.0, 4.5, 5.0};
constexpr double kFarLine = 5.0;
constexpr double kFarLineLengths[kRuleCount] = {1.0, 3.0, 4.5, 6.0, 8.0};

// The rule for an edge of whitened length `length` on a line h_distance > 0
// from the mean, or nullptr for Owen's T.
const GaussLegendreRule* RuleFor(const std::array<GaussLegendreRule, kRuleCount>& rules,
                                 double h_distance, double length) {
  const double* limits = h_distance >= kFarLine ? kFarLineLengths : kNearLineLengths;
  for (std::size_t r = 0; r < kRuleCount; ++r) {
    if (length <= limits[r]) return &rules[r];
  }
  return nullptr;
}

// Signed mass of the triangle (0, a, b) whose edge line is h > 0 from the mean,
// by two Owen's T (for edges too long for the rules).
double OwensTriangleMass(const NormalValues& h, double sa, const NormalValues& at_a, double sb,
                         const NormalValues& at_b) {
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

// One edge of the whitened polygon, from vertex a to vertex b.
struct EdgeFrame {
  Vec2 t;       // unit direction
  Vec2 normal;  // outward unit normal
  double h;     // signed distance of the line from the mean, > 0 when inside
  double sa;    // position of a along t, from the foot of the perpendicular
  double sb;
  const GaussLegendreRule* rule = nullptr;  // for the triangle's mass, if any
  std::size_t first_node = 0;               // of the rule, in the polygon's node list
};

// The triangles' masses, (h/2π)∫_{sa}^{sb} (1 - e^{-(h²+s²)/2})/(h²+s²) ds per
// edge with a rule: the triangle in polar form, atan(sb/h)/2π - atan(sa/h)/2π -
// T(h, sb/h) + T(h, sa/h) as one integral of an entire function, so no T and no
// atan to cancel. The nodes of every edge go to one BatchExp; 1 - e^{-u/2}
// takes expm1 below u = 1, where the difference would lose digits.
void RuleMasses(EdgeFrame* edges, std::size_t n, std::size_t node_count, double* masses) {
  Scratch<double, kStackVertices * kMaxRuleSize> u(node_count), e(node_count);
  for (std::size_t k = 0; k < n; ++k) {
    const EdgeFrame& edge = edges[k];
    if (edge.rule == nullptr) continue;
    const double centre = 0.5 * (edge.sa + edge.sb);
    const double half = 0.5 * (edge.sb - edge.sa);
    for (std::size_t i = 0; i < edge.rule->size; ++i) {
      const double s = centre + half * edge.rule->nodes[i];
      u[edge.first_node + i] = edge.h * edge.h + s * s;
    }
  }
  for (std::size_t i = 0; i < node_count; ++i) {
    e[i] = std::max(-0.5 * u[i], internal::kBatchExpMin);
  }
  internal::BatchExp(e.data(), e.data(), node_count);
  for (std::size_t i = 0; i < node_count; ++i) {
    e[i] = (u[i] < 1.0 ? -std::expm1(-0.5 * u[i]) : 1.0 - e[i]) / u[i];
  }
  for (std::size_t k = 0; k < n; ++k) {
    const EdgeFrame& edge = edges[k];
    if (edge.rule == nullptr) continue;
    double sum = 0.0;
    for (std::size_t i = 0; i < edge.rule->size; ++i) {
      sum += edge.rule->weights[i] * e[edge.first_node + i];
    }
    masses[k] =
        std::copysign(sum * 0.5 * (edge.sb - edge.sa) * std::abs(edge.h) * kInvTwoPi, edge.h);
  }
}

// Moments of the standard bivariate normal over a counter-clockwise polygon.
struct StandardMoments {
  double m0 = 0.0;                               // ∫ φ
  Vec2 m1 = Vec2::Zero();                        // ∫ z φ
  Eigen::Matrix2d m2 = Eigen::Matrix2d::Zero();  // ∫ z zᵀ φ
};

// The exps and erfcs of a polygon, each family in one batch.
struct PolygonValues {
  explicit PolygonValues(std::size_t n) : exps(2 * n), erfcs(2 * n) {}
  Scratch<double, 2 * kStackVertices> exps;   // e^{-|z_k|²/2}, then e^{-h_k²/2}
  Scratch<double, 2 * kStackVertices> erfcs;  // erfc(|sa|/√2), erfc(|sb|/√2) per edge
};

// Frames of every edge, the polygon's exps and erfcs, and the rules' nodes.
// What PrepareEdges found: the rules' node count, and whether any edge line
// is within the cut-off.
struct PreparedEdges {
  std::size_t node_count = 0;
  bool any_near = false;
};

PreparedEdges PrepareEdges(const Vec2* z, std::size_t n, EdgeFrame* edges, PolygonValues& values) {
  const std::array<GaussLegendreRule, kRuleCount>& rules = Rules();
  std::size_t node_count = 0;
  bool any_near = false;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = z[k];
    const Vec2& b = z[k + 1 == n ? 0 : k + 1];
    EdgeFrame& edge = edges[k];
    edge.t = (b - a).normalized();
    edge.normal = Vec2(edge.t.y(), -edge.t.x());
    edge.h = edge.normal.dot(a);
    edge.sa = edge.t.dot(a);
    edge.sb = edge.t.dot(b);
    const double abs_h = std::abs(edge.h);
    const bool near = abs_h <= kNegligibleDistance;
    any_near = any_near || near;
    if (near && abs_h >= kDegenerateDistance) edge.rule = RuleFor(rules, abs_h, edge.sb - edge.sa);
    if (edge.rule != nullptr) {
      edge.first_node = node_count;
      node_count += edge.rule->size;
    }
    values.exps[k] = std::max(-0.5 * a.squaredNorm(), internal::kBatchExpMin);
    values.exps[n + k] = std::max(-0.5 * edge.h * edge.h, internal::kBatchExpMin);
    const double x_a = near ? std::abs(edge.sa) * internal::kInvSqrt2 : 0.0;
    const double x_b = near ? std::abs(edge.sb) * internal::kInvSqrt2 : 0.0;
    values.erfcs[2 * k] = std::min(x_a, internal::kBatchErfcMax);
    values.erfcs[2 * k + 1] = std::min(x_b, internal::kBatchErfcMax);
  }
  // Far edges need only their angle: a cell in the far tail needs no exp.
  if (!any_near) return {};
  internal::BatchExp(values.exps.data(), values.exps.data(), 2 * n);
  internal::BatchErfc(values.erfcs.data(), values.erfcs.data(), 2 * n);
  // Far vertices underflow to 0.
  for (std::size_t k = 0; k < n; ++k) {
    if (0.5 * z[k].squaredNorm() > -internal::kBatchExpMin) values.exps[k] = 0.0;
  }
  return {node_count, true};
}

// Mass: a signed fan of triangles from the origin, one per edge.
// Moments: z φ = -∇φ and z_a z_b φ = δ_ab φ - ∂_b(z_a φ), so by the divergence
// theorem m1 = -∮ φ n ds and m2 = m0·I - ∮ φ z nᵀ ds, edge by edge in closed form.
StandardMoments IntegrateStandard(const Vec2* z, std::size_t n) {
  StandardMoments out;
  Scratch<EdgeFrame, kStackVertices> edges(n);
  Scratch<double, kStackVertices> rule_masses(n);
  PolygonValues values(n);
  const PreparedEdges prepared = PrepareEdges(z, n, edges.data(), values);
  if (!prepared.any_near) {
    // Every edge line is beyond the cut-off: the cell holds the whole normal
    // (the mean inside every edge) or none of it, to 1e-19.
    bool inside = true;
    for (std::size_t k = 0; k < n; ++k) inside = inside && edges[k].h > 0.0;
    out.m0 = inside ? 1.0 : 0.0;
    out.m2 = out.m0 * Eigen::Matrix2d::Identity();
    return out;
  }
  RuleMasses(edges.data(), n, prepared.node_count, rule_masses.data());

  Eigen::Matrix2d boundary = Eigen::Matrix2d::Zero();  // ∮ φ z nᵀ ds
  for (std::size_t k = 0; k < n; ++k) {
    const EdgeFrame& edge = edges[k];
    const double h = edge.h;
    const double abs_h = std::abs(h);
    const double sa = edge.sa;
    const double sb = edge.sb;
    if (abs_h > kNegligibleDistance) {
      // The edge and its triangle sit in the far tail; only the angle survives.
      out.m0 += std::copysign(AngleBetween(abs_h, sa, sb), h) * kInvTwoPi;
      continue;
    }
    // |a|² = h² + sa², so e^{-sa²/2} = e^{-|a|²/2} / e^{-h²/2} (e^{-h²/2} ≥ e^{-40.5}).
    const double exp_half_h2 = values.exps[n + k];
    const double exp_half_a2 = values.exps[k];
    const double exp_half_b2 = values.exps[k + 1 == n ? 0 : k + 1];
    const NormalValues at_a =
        NormalValues::At(std::abs(sa), exp_half_a2 / exp_half_h2, values.erfcs[2 * k]);
    const NormalValues at_b =
        NormalValues::At(std::abs(sb), exp_half_b2 / exp_half_h2, values.erfcs[2 * k + 1]);
    if (edge.rule != nullptr) {
      out.m0 += rule_masses[k];
    } else if (abs_h >= kDegenerateDistance) {
      const NormalValues at_h = NormalValues::At(abs_h, exp_half_h2);
      out.m0 += std::copysign(OwensTriangleMass(at_h, sa, at_a, sb, at_b), h);
    }
    const double line_mass = exp_half_h2 * kInvSqrtTwoPi * NormalInterval(sa, at_a, sb, at_b);
    // (e^{-|a|²/2} - e^{-|b|²/2})/2π. Where the gap d = (|b|² - |a|²)/2 is small
    // the two cancel, so factor on the larger exponential with expm1(d): short
    // edges near the mean keep their digits, and a far endpoint cannot overflow
    // expm1 (0·inf = NaN). Beyond |d| = 1/2 the plain difference loses < 2 bits.
    const Vec2& a = z[k];
    const Vec2& b = z[k + 1 == n ? 0 : k + 1];
    const double gap = 0.5 * (b - a).dot(b + a);
    double exp_difference = exp_half_a2 - exp_half_b2;
    if (std::abs(gap) < 0.5) {
      exp_difference = gap >= 0.0 ? -exp_half_a2 * std::expm1(-gap) : exp_half_b2 * std::expm1(gap);
    }
    const double line_first = kInvTwoPi * exp_difference;
    out.m1 -= line_mass * edge.normal;
    boundary += (h * line_mass * edge.normal + line_first * edge.t) * edge.normal.transpose();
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
