#include "umbra/agent/neighbour_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "umbra/core/check.h"
#include "umbra/core/voronoi.h"

namespace umbra::agent {
namespace {

std::string Micrometres(double value_m, bool round_up) {
  const double um = round_up ? std::ceil(value_m * 1e6) : std::floor(value_m * 1e6);
  char text[48];
  std::snprintf(text, sizeof text, "%.6f", um * 1e-6);
  return text;
}

double HalfWidth(const Box& box) {
  return 0.5 * std::max(box.hi.x() - box.lo.x(), box.hi.y() - box.lo.y());
}

}  // namespace

void NeighbourFilterOptions::Validate() const {
  const auto fail = [](const std::string& what, double value) {
    throw std::invalid_argument("NeighbourFilterOptions: " + what + ", got " + FormatValue(value));
  };
  if (!(top_speed_mps > 0.0) || !std::isfinite(top_speed_mps))
    fail("top_speed_mps must be > 0", top_speed_mps);
  if (!(period_s > 0.0) || !std::isfinite(period_s)) fail("period_s must be > 0", period_s);
  if (!(settle_s >= 0.0) || !std::isfinite(settle_s)) fail("settle_s must be >= 0", settle_s);
  if (!(slack_fraction >= 0.0) || !std::isfinite(slack_fraction))
    fail("slack_fraction must be >= 0", slack_fraction);
  if (!(shrink_ratio > 1.0 + slack_fraction))
    fail("shrink_ratio must exceed 1 + slack_fraction", shrink_ratio);
  if (!(min_half_width_m >= 0.0) || !std::isfinite(min_half_width_m))
    fail("min_half_width_m must be >= 0", min_half_width_m);
}

double NeighbourFilterOptions::Reach_m(double age_s) const {
  return top_speed_mps * (std::max(0.0, age_s) + period_s);
}

std::vector<std::string> NeighbourFilter::Parameters(const Box& box) {
  return {Micrometres(box.lo.x(), false), Micrometres(box.hi.x(), true),
          Micrometres(box.lo.y(), false), Micrometres(box.hi.y(), true)};
}

NeighbourFilter::NeighbourFilter(const NeighbourFilterOptions& options) : options_(options) {
  options_.Validate();
}

void NeighbourFilter::Restart(double now_s, const Box& subscribed) {
  previous_ = subscribed;
  SetBox(now_s, UnboundedBox());
}

void NeighbourFilter::Reopen(double now_s, double hold_wide_s) {
  previous_ = HeardBox(now_s);
  SetBox(now_s, UnboundedBox());
  wide_until_s_ = now_s + hold_wide_s;
}

Box NeighbourFilter::HeardBox(double now_s) const {
  return now_s - changed_s_ >= options_.settle_s ? box_ : Intersection(box_, previous_);
}

void NeighbourFilter::SetBox(double now_s, const Box& box) {
  box_ = box;
  changed_s_ = now_s;
  ++changes_;
}

bool NeighbourFilter::Trusts(double now_s, const Vec2& position, double age_s) const {
  const Box heard = HeardBox(now_s);
  const double reach_m = options_.Reach_m(age_s);
  const Vec2 inside_lo = position - heard.lo;
  const Vec2 inside_hi = heard.hi - position;
  return std::min(inside_lo.minCoeff(), inside_hi.minCoeff()) > reach_m;
}

FilterDecision NeighbourFilter::Update(double now_s, const Vec2& site, const ConvexPolygon& cell,
                                       const std::optional<Box>& also_cover,
                                       std::span<const Sighting> untrusted) {
  FilterDecision decision;
  Box needed = Hull(CertificateBox(cell, site), SquareAround(site, options_.min_half_width_m));
  if (also_cover) needed = Hull(needed, *also_cover);
  const Box heard = HeardBox(now_s);
  const double margin_m = options_.motion_margin_m();
  // A robot heard more than settle_s ago has been outside the heard box since,
  // so it is at least the margin away from `needed`. One heard since and left
  // out may be in it.
  const auto may_cut = [&](const Sighting& s) {
    return s.age_s <= options_.settle_s &&
           Overlap(SquareAround(s.position_m, options_.Reach_m(s.age_s)), needed);
  };
  decision.certified = Contains(heard, Grown(needed, margin_m)) &&
                       std::none_of(untrusted.begin(), untrusted.end(), may_cut);
  // Twice the margin: a peer near the rim, left out, is then a margin away.
  const Box wanted = Grown(needed, 2.0 * margin_m);
  const Box padded = Grown(wanted, options_.slack_fraction * HalfWidth(wanted) + margin_m);
  const bool too_small = !Contains(box_, wanted);
  const bool too_large = decision.certified && now_s >= wide_until_s_ &&
                         HalfWidth(box_) > options_.shrink_ratio * HalfWidth(padded);
  if (too_small || too_large) {
    previous_ = heard;  // what is known while the new box settles
    SetBox(now_s, padded);
    decision.new_box = box_;
  }
  return decision;
}

}  // namespace umbra::agent
