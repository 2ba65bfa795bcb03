// The box of AgentState samples an agent subscribes to: its Voronoi
// neighbourhood, so that its inbound traffic does not grow with the team.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "umbra/core/neighbourhood.h"
#include "umbra/transport/endpoint.h"

namespace umbra::agent {

struct NeighbourFilterOptions {
  /// The fastest robot of the team, m/s (> 0).
  double top_speed_mps = 1.0;
  /// The control period, at which every agent publishes its state, s (> 0).
  double period_s = 0.1;
  /// How long after a change the wider box has surely been heard from: every
  /// peer in it has published since (a few control periods), s. Likewise a
  /// robot inside the box is heard within this time: the certificate rests on it.
  double settle_s = 0.25;
  /// A new box is this much wider than needed, so it is not reset every step.
  double slack_fraction = 0.25;
  /// A box wider than this many times the padded need is narrowed. A first
  /// box comes from a cell computed before discovery has found every peer
  /// (too large); with 3 such boxes stayed, and a 100-robot agent heard 38
  /// peers a step instead of about 16.
  double shrink_ratio = 1.6;
  /// The box reaches at least this far from the robot on every side, m
  /// (robots with bodies: the range at which a neighbour can constrain it).
  double min_half_width_m = 0.0;
  void Validate() const;
  /// How far a peer heard `age_s` ago may be from where it was heard, by the
  /// next check, m.
  double Reach_m(double age_s) const;
  /// How far into the box a robot can get before it is heard, and one more
  /// period to the next check, m.
  double motion_margin_m() const { return Reach_m(settle_s); }
};

/// Where a peer was last heard, and how old that is, s.
struct Sighting {
  Vec2 position_m = Vec2::Zero();
  double age_s = 0.0;
};

/// What the agent should do after one step's cell.
struct FilterDecision {
  /// The cell is exact: every robot able to cut it is inside a box that has
  /// been listened to long enough.
  bool certified = false;
  /// A new box to subscribe to, if the current one does not fit.
  std::optional<Box> new_box;
};

/// Plans the content filter. Starts wide open (UnboundedBox). Not thread-safe.
class NeighbourFilter {
 public:
  /// The DDS SQL expression on AgentState; parameters from Parameters().
  static constexpr const char* kExpression = transport::kBoxFilterExpression;
  /// {lo.x, hi.x, lo.y, hi.y}, rounded outwards to the micrometre.
  static std::vector<std::string> Parameters(const Box& box);

  explicit NeighbourFilter(const NeighbourFilterOptions& options);

  /// Opens the box wide again at now_s (a new mission) while DDS still
  /// filters with `subscribed`: until the wide box settles, only `subscribed`
  /// has been heard from.
  void Restart(double now_s, const Box& subscribed);
  /// Opens the box wide at now_s and keeps it open for `hold_wide_s` (it is
  /// not narrowed before): for when the agent cannot trust what it matched.
  void Reopen(double now_s, double hold_wide_s);
  /// Given the cell computed at `site` from the peers heard so far, and a box
  /// that must be heard as well (the robot's contact cluster), if any.
  /// Precondition: Reset() or construction happened at or before now_s.
  /// `untrusted`: the peers heard but left out of the cell (Trusts is false).
  /// The cell is certified when the certificate box and a margin were heard
  /// from, and no peer heard within settle_s but left out can be in that box.
  FilterDecision Update(double now_s, const Vec2& site, const ConvexPolygon& cell,
                        const std::optional<Box>& also_cover = std::nullopt,
                        std::span<const Sighting> untrusted = {});

  /// Whether a peer last heard at `position`, `age_s` ago, is still where it
  /// was heard, as far as the filter can tell: a peer that could have left
  /// the heard box since (it is within reach of its rim) may have moved on
  /// unheard, so the agent leaves it out. Peers within reach of the rim are
  /// beyond the certificate square whenever the box fits, so this never
  /// changes a certified cell.
  bool Trusts(double now_s, const Vec2& position, double age_s) const;

  /// The box subscribed to now.
  const Box& box() const { return box_; }
  /// The part of it every peer has been heard from: box() once settled.
  Box HeardBox(double now_s) const;
  int changes() const { return changes_; }

 private:
  void SetBox(double now_s, const Box& box);

  NeighbourFilterOptions options_;
  Box box_ = UnboundedBox();
  Box previous_ = UnboundedBox();
  double changed_s_ = -1e300;
  double wide_until_s_ = -1e300;
  int changes_ = 0;
};

}  // namespace umbra::agent
