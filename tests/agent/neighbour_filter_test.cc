#include "umbra/agent/neighbour_filter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "umbra/agent/agent_core.h"
#include "umbra/core/controller.h"
#include "umbra/core/voronoi.h"

namespace umbra::agent {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kLengthTolerance = 1e-9;

ConvexPolygon Square(double side) {
  return ConvexPolygon::FromVertices({{0, 0}, {side, 0}, {side, side}, {0, side}});
}

NeighbourFilterOptions Options() {
  NeighbourFilterOptions o;
  o.top_speed_mps = 1.0;
  o.period_s = 0.1;
  o.settle_s = 0.25;  // a margin of 1 m/s for 0.35 s
  return o;
}

// Hausdorff distance between the vertex sets, m (clippers may keep or drop
// a vertex within round-off of another, so sizes may differ).
double OneWay(const ConvexPolygon& a, const ConvexPolygon& b) {
  double worst = 0.0;
  for (const Vec2& v : a.vertices()) {
    double nearest = 1e9;
    for (const Vec2& w : b.vertices()) nearest = std::min(nearest, (v - w).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

double MaxMismatch(const ConvexPolygon& a, const ConvexPolygon& b) {
  if (a.empty() != b.empty()) return 1e9;
  return std::max(OneWay(a, b), OneWay(b, a));
}

// The cell of `site` among four robots 2 m away: the square of side 2 m.
ConvexPolygon RingCell(const Vec2& site) {
  const std::vector<Vec2> ring = {site + Vec2(2, 0), site + Vec2(0, 2), site - Vec2(2, 0),
                                  site - Vec2(0, 2)};
  return ComputeVoronoiCell(Square(40.0), site, ring);
}

TEST(NeighbourFilter, StartsWideOpenAndNarrowsToTheCell) {
  NeighbourFilter filter(Options());
  EXPECT_TRUE(Contains(filter.box(), UnboundedBox()));
  const Vec2 site(10.0, 10.0);
  const ConvexPolygon cell = RingCell(site);
  const FilterDecision first = filter.Update(0.0, site, cell);
  EXPECT_TRUE(first.certified);
  ASSERT_TRUE(first.new_box.has_value());
  // The cell is the square of side 2 m about the site: its corners' discs
  // through the site reach 1 + sqrt 2 m out. Plus two margins, padded.
  const double wanted_m = 1.0 + std::sqrt(2.0) + 0.7;
  EXPECT_NEAR(first.new_box->hi.x() - site.x(), wanted_m * 1.25 + 0.35, 1e-12);
  // Narrowing keeps what was heard: still certified, and no further change.
  const FilterDecision second = filter.Update(0.05, site, cell);
  EXPECT_TRUE(second.certified);
  EXPECT_FALSE(second.new_box.has_value());
  EXPECT_EQ(filter.changes(), 1);
}

// A peer left out of the cell (untrusted) but heard within settle_s may be
// inside the certificate box: no certificate then. Heard longer ago, it has
// been outside the heard box since, a margin away.
TEST(NeighbourFilter, APeerLeftOutButHeardJustNowSpoilsTheCertificate) {
  NeighbourFilter filter(Options());
  const Vec2 site(10.0, 10.0);
  const ConvexPolygon cell = RingCell(site);
  ASSERT_TRUE(filter.Update(0.0, site, cell).new_box.has_value());
  const Box certificate = CertificateBox(cell, site);
  // 0.25 m beyond the certificate box: at 1 m/s it may be 0.3 m from there.
  const Sighting near{Vec2(certificate.hi.x() + 0.25, 10.0), 0.2};
  EXPECT_FALSE(filter.Update(1.0, site, cell, std::nullopt, {&near, 1}).certified);
  const Sighting old{near.position_m, 0.3};
  EXPECT_TRUE(filter.Update(1.0, site, cell, std::nullopt, {&old, 1}).certified);
  const Sighting far{Vec2(certificate.hi.x() + 0.35, 10.0), 0.2};
  EXPECT_TRUE(filter.Update(1.0, site, cell, std::nullopt, {&far, 1}).certified);
}

TEST(NeighbourFilter, AReopenedBoxStaysWideForTheHoldThenNarrows) {
  NeighbourFilter filter(Options());
  const Vec2 site(10.0, 10.0);
  const ConvexPolygon cell = RingCell(site);
  ASSERT_TRUE(filter.Update(0.0, site, cell).new_box.has_value());
  const Box narrow = filter.box();
  filter.Reopen(1.0, 5.0);
  EXPECT_TRUE(Contains(filter.box(), UnboundedBox()));
  // While it settles, what was heard is the narrow box; it still certifies the cell.
  EXPECT_TRUE(Contains(narrow, filter.HeardBox(1.1)));
  for (double t = 1.1; t < 5.95; t += 0.1) {
    const FilterDecision d = filter.Update(t, site, cell);
    EXPECT_TRUE(d.certified) << "at " << t << " s";
    EXPECT_FALSE(d.new_box.has_value()) << "narrowed during the hold, at " << t << " s";
  }
  const FilterDecision after = filter.Update(6.05, site, cell);
  ASSERT_TRUE(after.new_box.has_value());
  EXPECT_NEAR(after.new_box->hi.x(), narrow.hi.x(), 1e-12);
}

// Robot 2 at (12, 10) with the robots `at` on a 100 m square, 1 m/s.
Scenario RobotTwoAmong(const std::map<int, Vec2>& at) {
  Scenario scenario;
  scenario.name = "robot-two";
  scenario.region = Square(100.0);
  scenario.interest.components.push_back({Vec2(50, 50), Eigen::Matrix2d::Identity() * 100.0, 1.0});
  scenario.avoid.components.push_back({Vec2(5, 5), Eigen::Matrix2d::Identity(), 0.1});
  scenario.robots.push_back({RobotId(2), Vec2(12, 10), {}, {}});
  for (const auto& [id, p] : at) scenario.robots.push_back({RobotId(id), p, {}, {}});
  scenario.hardware.max_speed_mps = 1.0;
  scenario.Validate();
  return scenario;
}

// Ten periods of robot 2 hearing the robots `at` still, from t and seq on;
// the filter box they left it with, if any.
std::optional<Box> HearStill(AgentCore& core, const std::map<int, Vec2>& at, double& t,
                             std::uint64_t& seq) {
  std::optional<Box> box;
  for (const std::uint64_t last = seq + 10; seq < last; ++seq, t += 0.1) {
    for (const auto& [id, p] : at) core.HearPeer({RobotId(id), "", p, seq, 1, false, {}}, t);
    core.SetPose(Vec2(12, 10), t);
    EXPECT_TRUE(core.Step(t, 1.0).has_value());
    if (auto change = core.TakeFilterChange()) box = change;
  }
  return box;
}

// Robot 2's agent after ten periods of hearing the robots `at` still.
struct SettledRobotTwo {
  explicit SettledRobotTwo(const std::map<int, Vec2>& at) {
    EXPECT_TRUE(core.SetMission(RobotTwoAmong(at), 1, 0.0));
    box = HearStill(core, at, t, seq);
  }
  AgentCore core{RobotId(2), /*neighbour_filter=*/true, /*startup_wait_s=*/0.0};
  double t = 0.0;
  std::uint64_t seq = 1;
  std::optional<Box> box;
};

TEST(AgentCoreUnmatch, APeerUnmatchedInsideTheBoxReopensItAndIsKept) {
  const std::map<int, Vec2> at = {
      {1, {10, 10}}, {3, {14, 10}}, {4, {12, 12}}, {5, {12, 8}}, {6, {80, 80}}};
  SettledRobotTwo robot(at);
  ASSERT_TRUE(robot.box.has_value());
  AgentCore& core = robot.core;
  const Box& box = *robot.box;
  const double t = robot.t;
  ASSERT_TRUE(Contains(box, at.at(1)));
  ASSERT_FALSE(Contains(box, at.at(6)));
  // Robot 1 (2 m away, inside the box) unmatched: a lost match, not a departure.
  EXPECT_TRUE(core.OnPeerUnmatched(RobotId(1), t, 5.0));
  EXPECT_TRUE(core.peers().Has(RobotId(1)));
  const std::optional<Box> reopened = core.TakeFilterChange();
  ASSERT_TRUE(reopened.has_value());
  EXPECT_TRUE(Contains(*reopened, UnboundedBox()));
  // Robot 6 (far outside the box) unmatched: it left the tiles around it.
  EXPECT_FALSE(core.OnPeerUnmatched(RobotId(6), t, 5.0));
  EXPECT_FALSE(core.peers().Has(RobotId(6)));
}

// A state that was already old on arrival (a slow link, a late retry) says
// less about where the peer is now than its local age alone: near the rim
// it may have left the box unheard, so it is not trusted.
TEST(AgentCoreTrust, CountsTheAgeAStateHadOnArrival) {
  const std::map<int, Vec2> at = {{1, {10, 10}}, {3, {14, 10}}, {4, {12, 12}}, {5, {12, 8}}};
  SettledRobotTwo robot(at);
  ASSERT_TRUE(robot.box.has_value());
  AgentCore& core = robot.core;
  const Box& box = *robot.box;
  const double t = robot.t;
  // Robot 3 heard 0.5 m inside the box's east rim: 1 m/s for a period does
  // not take it out, 1 m/s for the 0.8 s its state had travelled does.
  const Vec2 near_rim(box.hi.x() - 0.5, 10.0);
  const auto trusted = [&core](double now_s) {
    const std::vector<RobotId> ids = core.TrustedPeerIds(now_s);
    return std::find(ids.begin(), ids.end(), RobotId(3)) != ids.end();
  };
  PeerMotion fresh;
  ASSERT_EQ(core.HearPeer({RobotId(3), "", near_rim, robot.seq++, 1, false, fresh}, t),
            PeerRejection::kNone);
  EXPECT_TRUE(trusted(t));
  PeerMotion stale;
  stale.age_when_heard_s = 0.8;
  ASSERT_EQ(core.HearPeer({RobotId(3), "", near_rim, robot.seq++, 1, false, stale}, t),
            PeerRejection::kNone);
  EXPECT_FALSE(trusted(t));
}

TEST(NeighbourFilter, WidensWhenTheCellGrowsAndHoldsUntilTheWideBoxSettles) {
  NeighbourFilter filter(Options());
  const ConvexPolygon region = Square(40.0);
  const Vec2 site(10.0, 10.0);
  const std::vector<Vec2> ring = {{12, 10}, {10, 12}, {8, 10}, {10, 8}};
  ASSERT_TRUE(filter.Update(0.0, site, ComputeVoronoiCell(region, site, ring)).new_box);
  // The neighbour at (12, 10) is lost: the cell reaches out to x = 40.
  const std::vector<Vec2> three(ring.begin() + 1, ring.end());
  const ConvexPolygon grown = ComputeVoronoiCell(region, site, three);
  const FilterDecision lost = filter.Update(1.0, site, grown);
  EXPECT_FALSE(lost.certified);
  ASSERT_TRUE(lost.new_box.has_value());
  EXPECT_TRUE(Contains(*lost.new_box, CertificateBox(grown, site)));
  // Until settle_s has passed only the old box has been heard from.
  EXPECT_FALSE(filter.Update(1.2, site, grown).certified);
  const FilterDecision settled = filter.Update(1.26, site, grown);
  EXPECT_TRUE(settled.certified);
  EXPECT_FALSE(settled.new_box.has_value());
}

TEST(NeighbourFilter, FollowsAMovingRobotWithoutLosingTheCertificate) {
  NeighbourFilter filter(Options());
  const ConvexPolygon region = Square(40.0);
  std::vector<Vec2> ring = {{12, 10}, {10, 12}, {8, 10}, {10, 8}};
  Vec2 site(10.0, 10.0);
  int changes = 0;
  for (int step = 0; step < 200; ++step) {
    const ConvexPolygon cell = ComputeVoronoiCell(region, site, ring);
    const FilterDecision d = filter.Update(0.1 * step, site, cell);
    EXPECT_TRUE(d.certified) << "step " << step;
    changes += d.new_box.has_value();
    // The whole group drifts at 0.1 m per step (1 m/s at 10 Hz).
    site += Vec2(0.1, 0.05);
    for (Vec2& p : ring) p += Vec2(0.1, 0.05);
  }
  // Moved 20 m through boxes about 7 m wide: updated now and then, not every step.
  EXPECT_GT(changes, 3);
  EXPECT_LT(changes, 40);
}

TEST(NeighbourFilter, DistrustsStalePeersWithinReachOfTheRim) {
  NeighbourFilter filter(Options());
  const Vec2 site(10.0, 10.0);
  const ConvexPolygon cell = RingCell(site);
  const Box box = *filter.Update(0.0, site, cell).new_box;
  const Vec2 near_rim(box.hi.x() - 0.15, 10.0);
  EXPECT_TRUE(filter.Trusts(1.0, near_rim, 0.0));          // fresh: one period of reach (0.1 m)
  EXPECT_FALSE(filter.Trusts(1.0, near_rim, 0.1));         // missed one publication: could be out
  EXPECT_TRUE(filter.Trusts(1.0, Vec2(12.0, 10.0), 0.5));  // deep inside: a lost sample
  EXPECT_FALSE(filter.Trusts(1.0, Vec2(box.hi.x() + 1.0, 10.0), 0.0));  // outside
}

TEST(NeighbourFilter, ParametersRoundOutwardsToTheMicrometre) {
  const Box box{Vec2(-1.0000004, 2.0000001), Vec2(3.1234561, 4.0)};
  EXPECT_THAT(NeighbourFilter::Parameters(box),
              ElementsAre("-1.000001", "3.123457", "2.000000", "4.000000"));
  EXPECT_THAT(NeighbourFilter::Parameters(UnboundedBox()),
              ElementsAre("-1000000000.000000", "1000000000.000000", "-1000000000.000000",
                          "1000000000.000000"));
}

TEST(NeighbourFilter, OptionsNameTheBadValue) {
  NeighbourFilterOptions o = Options();
  o.top_speed_mps = -1.0;
  try {
    NeighbourFilter filter(o);
    FAIL() << "a negative speed was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("top_speed_mps"));
    EXPECT_THAT(e.what(), HasSubstr("-1"));
  }
  o = Options();
  o.shrink_ratio = 1.1;
  EXPECT_THROW(NeighbourFilter{o}, std::invalid_argument);
}

// A team of AgentCores run in lock step, each hearing only the states its
// filter lets through, with the filter applied one step late (as DDS would):
// whenever an agent calls its cell certified, the cell equals the one
// computed from every robot's published position.
Scenario TeamScenario(int side) {
  Scenario s;
  s.name = "grid";
  s.region = Square(4.0 * side);
  s.interest.components.push_back(
      {Vec2(1.0 * side, 1.5 * side), Eigen::Matrix2d::Identity() * side, 1.0});
  s.interest.components.push_back(
      {Vec2(3.0 * side, 2.5 * side), Eigen::Matrix2d::Identity() * side, 1.0});
  s.avoid.components.push_back({Vec2(2.0 * side, 2.0 * side), Eigen::Matrix2d::Identity(), 0.2});
  int id = 1;
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      s.robots.push_back({RobotId(id++),
                          Vec2(1.0 + 2.0 * i + 0.1 * (j % 3), 1.0 + 1.5 * j + 0.07 * (i % 4)),
                          {},
                          {}});
    }
  }
  s.controller.gain_per_s = 4.0;
  s.controller.rate_hz = 10.0;
  s.hardware.max_speed_mps = 1.0;
  s.Validate();
  return s;
}

TEST(NeighbourFilterTeam, CertifiedCellsEqualFullInformationCellsDuringARun) {
  const Scenario scenario = TeamScenario(7);
  const double dt_s = scenario.controller.period_s();
  std::vector<AgentCore> agents;
  std::vector<Vec2> published;
  std::vector<Box> boxes;  // as DDS has them: last step's
  for (const RobotSpec& r : scenario.robots) {
    agents.emplace_back(r.id, true);
    ASSERT_TRUE(agents.back().SetMission(scenario, 1, 0.0));
    agents.back().SetPose(r.start, 0.0);
    published.push_back(r.start);
    boxes.push_back(UnboundedBox());
  }
  int certified = 0;
  int heard = 0;
  for (int step = 1; step <= 150; ++step) {
    const double now_s = step * dt_s;
    const std::vector<ConvexPolygon> full = ComputeVoronoiCells(scenario.region, published);
    std::vector<Vec2> next = published;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      for (std::size_t j = 0; j < agents.size(); ++j) {
        if (j == i || !Contains(boxes[i], published[j])) continue;
        agents[i].HearPeer({scenario.robots[j].id,
                            "",
                            published[j],
                            static_cast<std::uint64_t>(step),
                            1,
                            false,
                            {}},
                           now_s);
        ++heard;
      }
      agents[i].SetPose(published[i], now_s);
      const std::optional<StepOutput> out = agents[i].Step(now_s, 10.0);
      ASSERT_TRUE(out.has_value());
      if (out->certified) {
        ++certified;
        EXPECT_LE(MaxMismatch(out->terms.cell, full[i]), kLengthTolerance)
            << "robot " << i << " step " << step;
      } else {
        EXPECT_EQ(out->velocity_mps, Vec2::Zero());
      }
      if (const std::optional<Box> change = agents[i].TakeFilterChange()) boxes[i] = *change;
      next[i] = published[i] + dt_s * out->velocity_mps;
    }
    published = next;
  }
  EXPECT_GT(certified, 49 * 140);
  // Each agent heard a neighbourhood, not the team: far fewer than 48 a step.
  EXPECT_LT(heard / (49.0 * 150.0), 30.0);
}

}  // namespace
}  // namespace umbra::agent

namespace umbra::agent {
namespace {

// Whether the bisector of `site` and `other` cuts `cell`: some vertex is
// nearer `other` (the cell is convex, so checking vertices is enough).
bool CutsCell(const ConvexPolygon& cell, const Vec2& site, const Vec2& other) {
  for (const Vec2& v : cell.vertices()) {
    if ((v - other).norm() < (v - site).norm() - kLengthTolerance) return true;
  }
  return false;
}

// The filter's promise under the network's faults: a lock-step team whose
// states are each lost with probability 0.2 or arrive 1–3 periods late (the
// box applied is the one the reader had when the state was sent), while every
// sixth robot ignores its controller and crosses the region at top speed.
// Whenever an agent certifies its cell, every robot whose true position's
// bisector cuts that cell is one the agent trusts (heard, not timed out, not
// near its box's rim).
TEST(NeighbourFilterTeam, CertifiedCellsMissNoRobotUnderLossDelayAndFullSpeedCrossings) {
  const Scenario scenario = TeamScenario(6);
  const double dt_s = scenario.controller.period_s();
  const double top_speed_mps = scenario.hardware.max_speed_mps;
  const std::size_t n = scenario.robots.size();
  std::vector<AgentCore> agents;
  std::vector<std::vector<Vec2>> published;  // published[step][robot], true positions
  std::vector<std::vector<Box>> boxes;       // boxes[step][robot], as DDS had them
  published.push_back({});
  boxes.push_back({});
  for (const RobotSpec& r : scenario.robots) {
    agents.emplace_back(r.id, true, -1.0);  // the agents' start-up hold: until the team is heard
    ASSERT_TRUE(agents.back().SetMission(scenario, 1, 0.0));
    agents.back().SetPose(r.start, 0.0);
    published.back().push_back(r.start);
    boxes.back().push_back(UnboundedBox());
  }
  std::mt19937_64 rng(2026);
  std::bernoulli_distribution lost(0.2);
  std::uniform_int_distribution<int> delay_periods(1, 3);
  // arrivals[step] = (reader, writer, sent step)
  std::map<int, std::vector<std::tuple<std::size_t, std::size_t, int>>> arrivals;
  const Vec2 centre = scenario.region.Centroid();
  int certified = 0;
  int checked_pairs = 0;
  int crossers_in_cells = 0;
  constexpr int kSteps = 200;
  for (int step = 1; step <= kSteps; ++step) {
    const double now_s = step * dt_s;
    // Last step's states leave now, each with its own fate.
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < n; ++i) {
        if (i == j || !Contains(boxes[step - 1][i], published[step - 1][j]) || lost(rng)) continue;
        arrivals[step - 1 + delay_periods(rng)].emplace_back(i, j, step - 1);
      }
    }
    for (const auto& [i, j, sent] : arrivals[step]) {
      PeerMotion motion;
      motion.age_when_heard_s = (step - sent) * dt_s;
      agents[i].HearPeer({scenario.robots[j].id, "", published[sent][j],
                          static_cast<std::uint64_t>(sent + 1), 1, false, motion},
                         now_s);
    }
    arrivals.erase(step);
    const std::vector<Vec2>& now = published[step - 1];
    std::vector<Vec2> next = now;
    std::vector<Box> next_boxes = boxes[step - 1];
    for (std::size_t i = 0; i < n; ++i) {
      agents[i].SetPose(now[i], now_s);
      const std::optional<StepOutput> out = agents[i].Step(now_s, 10.0);
      ASSERT_TRUE(out.has_value());
      if (out->certified) {
        ++certified;
        const std::vector<RobotId> trusted = agents[i].TrustedPeerIds(now_s);
        for (std::size_t j = 0; j < n; ++j) {
          if (j == i || !CutsCell(out->terms.cell, now[i], now[j])) continue;
          ++checked_pairs;
          if (j % 6 == 0) ++crossers_in_cells;
          EXPECT_NE(std::find(trusted.begin(), trusted.end(), scenario.robots[j].id), trusted.end())
              << "robot " << j << " at " << now[j].transpose() << " cuts robot " << i
              << "'s certified cell at step " << step << " and is not trusted";
        }
      }
      if (const std::optional<Box> change = agents[i].TakeFilterChange()) next_boxes[i] = *change;
      const Vec2 velocity =
          i % 6 == 0 ? Vec2(top_speed_mps * (centre - scenario.robots[i].start).normalized())
                     : out->velocity_mps;
      next[i] = StepInside(scenario.region, now[i], velocity, dt_s, {}, 0.0);
    }
    published.push_back(next);
    boxes.push_back(next_boxes);
  }
  RecordProperty("certified_steps", certified);
  RecordProperty("checked_pairs", checked_pairs);
  EXPECT_GT(certified, static_cast<int>(n) * kSteps / 2) << "the property was hardly exercised";
  EXPECT_GT(crossers_in_cells, 100) << "the crossing robots rarely met a certified cell";
}

}  // namespace
}  // namespace umbra::agent
