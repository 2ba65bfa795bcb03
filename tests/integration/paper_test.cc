// Carpin's Fig. 3 analogues (scenarios/paper-fig3{a,b,c}.yaml): the behaviours
// Sec. VI describes, in numbers, on the single-process reference (core
// Simulation) and on `umbra launch` (real processes on private DDS domains,
// loopback and shared memory only).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "runtime_support.h"
#include "umbra/core/simulation.h"
#include "umbra/report/replay_html.h"

namespace umbra::testing {
namespace {

using namespace std::chrono_literals;

// Fig. 3(a)/(b). The groups follow the paper's text (and the scenario's
// comments): robots 1 and 5 approach the top-right φ1 peak beside a φ2 peak,
// 7 and 9 the bottom-left one; 2, 3 and 10 are deployed clear of φ2.
const std::vector<int> kExposedRobots{1, 5, 7, 9};
const std::vector<int> kClearRobots{2, 3, 10};
// With the larger k2 an exposed robot ends at least this much farther from
// the nearest φ2 peak, m (about 0.6-0.7 m in the shipped scenarios).
constexpr double kMinExtraCover_m = 0.3;
// A clear robot's final positions in (a) and (b) differ by at most this, m
// (about 0.06 m at most in the shipped scenarios).
constexpr double kMaxClearShift_m = 0.1;
// An exposed robot's cell in (a) holds at least this share of one φ2 peak's
// weight; a clear robot's cell holds less than kNoShare of it.
constexpr double kExposedShare = 0.1;
constexpr double kNoShare = 1e-6;
// A clear robot ends at least this far from every φ2 mean, m (about 9 σ2).
constexpr double kClearDistance_m = 3.0;
// The φ1 peak an exposed robot approaches has a φ2 mean within this, m.
constexpr double kBesidePeak_m = 1.5;

// Fig. 3(c). A point is on an edge's line within this share of diameter(E).
constexpr double kOnEdgeShare = 1e-6;
// Robot 1 slides along the edge for at least this before the vertex, m.
constexpr double kMinSlide_m = 0.5;
// Robot 2's gradient is orthogonal to its edge: |tangential| / |∇H| below this.
constexpr double kOrthogonal = 1e-2;
// Launch and simulate at the same optimum: matched robots within this share of diameter(E).
constexpr double kAgreementShare = 1e-3;

std::filesystem::path ScenarioFile(char figure) {
  return SourceDir() / "scenarios" / (std::string("paper-fig3") + figure + ".yaml");
}

// One finished run, from either runner.
struct Outcome {
  std::string mode;
  std::vector<RobotId> ids;                    ///< scenario order
  std::vector<Vec2> finals;                    ///< same order
  std::map<RobotId, std::vector<Vec2>> paths;  ///< every recorded pose, in time order
  double h_initial = 0.0, h_final = 0.0;
  double steps = 0.0, time_s = 0.0;

  std::size_t IndexOf(int id) const {
    const auto it = std::find(ids.begin(), ids.end(), RobotId(id));
    if (it == ids.end()) throw std::out_of_range("no robot " + std::to_string(id));
    return static_cast<std::size_t>(it - ids.begin());
  }
  const Vec2& Final(int id) const { return finals[IndexOf(id)]; }
};

Outcome Simulate(const Scenario& scenario) {
  Simulation sim(scenario);
  Outcome run;
  run.mode = "simulate";
  const auto record = [&] {
    for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
      run.paths[scenario.robots[i].id].push_back(sim.positions()[i]);
    }
  };
  run.h_initial = sim.evaluation().H;
  record();
  while (sim.time_s() < scenario.controller.max_time_s && sim.Step()) record();
  EXPECT_TRUE(sim.converged()) << scenario.name << " did not converge in simulate";
  for (const RobotSpec& r : scenario.robots) run.ids.push_back(r.id);
  run.finals = sim.positions();
  run.h_final = sim.evaluation().H;
  run.steps = sim.steps();
  run.time_s = sim.time_s();
  return run;
}

// `umbra launch` on its own domain; reads summary.json, trajectory.csv and states.csv.
Outcome Launch(char figure, int domain, const std::filesystem::path& dir) {
  const std::string out = (dir / "run").string();
  supervisor::ChildProcess launch(
      {(BinDir() / "umbra").string(), "launch", ScenarioFile(figure).string(), "--out", out,
       "--domain", std::to_string(domain), "--transport", "local", "--profiles", ProfilesFile(),
       "--quiet"},
      dir / "launch.log");
  const std::optional<int> status = launch.WaitFor(480s);
  EXPECT_TRUE(status.has_value()) << "umbra launch did not finish; see " << dir / "launch.log";
  EXPECT_EQ(status.value_or(-1), 0) << "see " << dir / "launch.log";
  Outcome run;
  run.mode = "launch";
  nlohmann::json summary;
  std::ifstream(dir / "run/summary.json") >> summary;
  EXPECT_EQ(summary.value("mode", ""), "launch");
  EXPECT_TRUE(summary.value("converged", false)) << summary.dump();
  for (const auto& agent : summary.at("agents")) {
    EXPECT_TRUE(agent.value("kkt", false)) << agent.dump();
    run.ids.emplace_back(agent.at("id").get<int>());
    run.finals.emplace_back(agent.at("final").at(0).get<double>(),
                            agent.at("final").at(1).get<double>());
  }
  run.h_initial = summary.value("H_initial", 0.0);
  run.h_final = summary.value("H_final", 0.0);
  run.steps = summary.value("steps", 0.0);
  run.time_s = summary.value("time_s", 0.0);
  std::vector<report::PoseRow> poses = report::ReadReplayInput(dir / "run").poses;
  std::stable_sort(poses.begin(), poses.end(),
                   [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  for (const report::PoseRow& p : poses) run.paths[p.id].push_back(p.position);
  // The last state every agent published (states.csv) says it converged at a KKT point.
  std::ifstream states(dir / "run/states.csv");
  std::string line;
  std::getline(states, line);
  EXPECT_EQ(line, "t,id,x,y,vx,vy,mass1,mass2,direction_m,converged,kkt,seq");
  std::map<int, std::pair<int, int>> last;  // id -> (converged, kkt)
  while (std::getline(states, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() == 12) last[std::stoi(cells[1])] = {std::stoi(cells[9]), std::stoi(cells[10])};
  }
  for (RobotId id : run.ids) {
    const auto state = last.find(id.value());
    EXPECT_TRUE(state != last.end() && state->second == std::make_pair(1, 1))
        << "robot " << id.value() << "'s last state is not converged at a KKT point";
  }
  return run;
}

// The controller's view of each robot at a run's final configuration.
std::vector<AgentControl> FinalControls(const Scenario& scenario, const Outcome& run) {
  const CoverageProblem problem = MakeProblem(scenario);
  const Evaluation e = Evaluate(problem, run.finals);
  std::vector<AgentControl> controls;
  for (std::size_t i = 0; i < run.finals.size(); ++i) {
    controls.push_back(ComputeAgentControl(problem, e.agents[i], run.finals[i], scenario.controller,
                                           scenario.MaxSpeedOf(i)));
  }
  return controls;
}

double NearestDistance(const Vec2& x, const GaussianMixture& mixture) {
  double best = INFINITY;
  for (const GaussianComponent& c : mixture.components) best = std::min(best, (x - c.mean).norm());
  return best;
}

std::size_t NearestComponent(const Vec2& x, const GaussianMixture& mixture) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < mixture.components.size(); ++k) {
    if ((x - mixture.components[k].mean).norm() < (x - mixture.components[best].mean).norm())
      best = k;
  }
  return best;
}

// Says (RecordProperty) whether a launched run ended where simulate did.
void RecordCase(const std::string& key, const Scenario& scenario, const Outcome& launched,
                const Outcome& simulated) {
  const double bound = kAgreementShare * scenario.region.Diameter();
  double labelled = 0.0;
  for (std::size_t i = 0; i < launched.finals.size(); ++i) {
    labelled =
        std::max(labelled, (launched.finals[i] - simulated.Final(launched.ids[i].value())).norm());
  }
  const double matched = MatchedDistance(launched.finals, simulated.finals);
  ::testing::Test::RecordProperty(
      key, matched <= bound ? (labelled <= bound ? "same KKT point as simulate"
                                                 : "same KKT point as simulate, relabelled")
                            : "another KKT point than simulate");
}

// Fig. 3(a) against (b): exposed robots take more cover, clear robots barely move.
void ExpectMoreCoverWithLargerK2(const Scenario& sa, const Scenario& sb, const Outcome& a,
                                 const Outcome& b) {
  ASSERT_EQ(sa.avoid.components.size(), sb.avoid.components.size());
  ASSERT_GT(sb.k2, sa.k2);
  ASSERT_EQ(sa.k1, sb.k1);
  const CoverageProblem problem = MakeProblem(sa);
  const Evaluation cells = Evaluate(problem, a.finals);
  const double peak_weight = sa.avoid.components.front().weight;
  for (int id : kExposedRobots) {
    SCOPED_TRACE("exposed robot " + std::to_string(id) + " (" + a.mode + ")");
    EXPECT_GE(cells.agents[a.IndexOf(id)].avoid.mass, kExposedShare * peak_weight)
        << "its cell sees no φ2 peak";
    const std::size_t peak = NearestComponent(a.Final(id), sa.interest);
    EXPECT_EQ(NearestComponent(b.Final(id), sb.interest), peak)
        << "it approached another φ1 peak in (b)";
    EXPECT_LE(NearestDistance(sa.interest.components[peak].mean, sa.avoid), kBesidePeak_m);
    const double da = NearestDistance(a.Final(id), sa.avoid),
                 db = NearestDistance(b.Final(id), sb.avoid);
    ::testing::Test::RecordProperty(a.mode + "_robot" + std::to_string(id) + "_phi2_distance_a_b",
                                    std::to_string(da) + " " + std::to_string(db));
    EXPECT_GE(db - da, kMinExtraCover_m)
        << "distance to φ2: " << da << " m in (a), " << db << " m in (b)";
  }
  for (int id : kClearRobots) {
    SCOPED_TRACE("clear robot " + std::to_string(id) + " (" + a.mode + ")");
    EXPECT_LT(cells.agents[a.IndexOf(id)].avoid.mass, kNoShare * peak_weight);
    EXPECT_GE(NearestDistance(a.Final(id), sa.avoid), kClearDistance_m);
    const double shift = (b.Final(id) - a.Final(id)).norm();
    ::testing::Test::RecordProperty(a.mode + "_robot" + std::to_string(id) + "_shift_m",
                                    std::to_string(shift));
    EXPECT_LE(shift, kMaxClearShift_m);
  }
}

bool IsAdjacentPair(const std::vector<int>& edges, std::size_t vertex_count) {
  if (edges.size() != 2) return false;
  const auto m = static_cast<int>(vertex_count);
  return (edges[0] + 1) % m == edges[1] || (edges[1] + 1) % m == edges[0];
}

// The vertex shared by two adjacent edges.
Vec2 SharedVertex(const ConvexPolygon& region, const std::vector<int>& edges) {
  const auto m = static_cast<int>(region.size());
  return region.vertex((edges[0] + 1) % m == edges[1] ? edges[1] : edges[0]);
}

// Fig. 3(c): robot 1 slides along an edge to a vertex and stops there; robot 2
// stops on an edge where its gradient is orthogonal to it.
void ExpectSlideToVertexAndStopOnEdge(const Scenario& sc, const Outcome& c) {
  const std::vector<AgentControl> controls = FinalControls(sc, c);
  const double diameter = sc.region.Diameter();
  const double on_edge_m = kOnEdgeShare * diameter;
  {
    SCOPED_TRACE("robot 1 (" + c.mode + ")");
    const Projection& p = controls[c.IndexOf(1)].projection;
    ASSERT_TRUE(IsAdjacentPair(p.active_edges, sc.region.size()))
        << ::testing::PrintToString(p.active_edges);
    EXPECT_TRUE(p.dropped_edges.empty());
    ASSERT_EQ(p.multipliers.size(), 2u);
    EXPECT_LE(p.multipliers[0], 0.0);
    EXPECT_LE(p.multipliers[1], 0.0);
    EXPECT_TRUE(p.kkt);
    const Vec2 vertex = SharedVertex(sc.region, p.active_edges);
    EXPECT_LE((c.Final(1) - vertex).norm(), on_edge_m);
    ::testing::Test::RecordProperty(c.mode + "_robot1_active_edges",
                                    ::testing::PrintToString(p.active_edges));
    ::testing::Test::RecordProperty(c.mode + "_robot1_multipliers",
                                    ::testing::PrintToString(p.multipliers));
    // The path: from its first sample on one of the vertex's edges to its
    // arrival at the vertex, every sample lies on that edge's line.
    const std::vector<Vec2>& path = c.paths.at(RobotId(1));
    ASSERT_GT(sc.region.EdgeHalfPlane(p.active_edges[0]).Slack(path.front()), on_edge_m)
        << "starts on an edge";
    ASSERT_GT(sc.region.EdgeHalfPlane(p.active_edges[1]).Slack(path.front()), on_edge_m)
        << "starts on an edge";
    std::size_t entry = path.size();
    int edge = -1;
    for (std::size_t k = 0; k < path.size() && edge < 0; ++k) {
      for (int e : p.active_edges) {
        if (std::abs(sc.region.EdgeHalfPlane(e).Slack(path[k])) <= on_edge_m) edge = e, entry = k;
      }
    }
    ASSERT_GE(edge, 0) << "robot 1 never reached the vertex's edges";
    std::size_t arrival = entry;
    while (arrival < path.size() && (path[arrival] - vertex).norm() > on_edge_m) ++arrival;
    ASSERT_LT(arrival, path.size()) << "robot 1 never reached the vertex";
    for (std::size_t k = entry; k <= arrival; ++k) {
      ASSERT_LE(std::abs(sc.region.EdgeHalfPlane(edge).Slack(path[k])), on_edge_m)
          << "left edge " << edge << " at sample " << k;
    }
    const double slide_m = (path[entry] - vertex).norm();
    ::testing::Test::RecordProperty(
        c.mode + "_robot1_slide",
        "edge " + std::to_string(edge) + ", " + std::to_string(slide_m) + " m");
    EXPECT_GE(slide_m, kMinSlide_m)
        << "robot 1 reached edge " << edge << " only " << slide_m << " m from the vertex";
  }
  {
    SCOPED_TRACE("robot 2 (" + c.mode + ")");
    const AgentControl& control = controls[c.IndexOf(2)];
    const Projection& p = control.projection;
    ASSERT_EQ(p.active_edges.size(), 1u) << ::testing::PrintToString(p.active_edges);
    ASSERT_EQ(p.multipliers.size(), 1u);
    EXPECT_LE(p.multipliers[0], 0.0);
    EXPECT_TRUE(p.kkt);
    EXPECT_LE(control.normalized_direction_m, sc.controller.tolerance * diameter) << "d is not 0";
    const CoverageProblem problem = MakeProblem(sc);
    const Vec2 gradient = Evaluate(problem, c.finals).agents[c.IndexOf(2)].gradient;
    const Vec2 normal = sc.region.EdgeHalfPlane(p.active_edges[0]).normal;
    const double tangential = std::abs(Cross(normal, gradient));
    EXPECT_LE(tangential, kOrthogonal * gradient.norm()) << "gradient " << gradient.transpose();
    ::testing::Test::RecordProperty(c.mode + "_robot2_active_edges",
                                    ::testing::PrintToString(p.active_edges));
    ::testing::Test::RecordProperty(c.mode + "_robot2_multipliers",
                                    ::testing::PrintToString(p.multipliers));
  }
}

void RecordRun(const std::string& key, const Outcome& run) {
  ::testing::Test::RecordProperty(key, run.mode + ": H " + std::to_string(run.h_initial) + " -> " +
                                           std::to_string(run.h_final) + ", steps " +
                                           std::to_string(static_cast<long>(run.steps)) + ", " +
                                           std::to_string(run.time_s) + " s");
}

TEST(PaperFig3, SimulatedRobotsBesideObserversTakeMoreCoverWithLargerK2) {
  const Scenario sa = LoadScenario(ScenarioFile('a')), sb = LoadScenario(ScenarioFile('b'));
  const Outcome a = Simulate(sa), b = Simulate(sb);
  RecordRun("fig3a", a);
  RecordRun("fig3b", b);
  EXPECT_GT(a.h_final, a.h_initial);
  EXPECT_GT(b.h_final, b.h_initial);
  ExpectMoreCoverWithLargerK2(sa, sb, a, b);
}

TEST(PaperFig3, SimulatedRobotSlidesToAVertexAndTheOtherStopsOnAnEdge) {
  const Scenario sc = LoadScenario(ScenarioFile('c'));
  ASSERT_EQ(sc.robots.size(), 2u);
  const Outcome c = Simulate(sc);
  RecordRun("fig3c", c);
  ExpectSlideToVertexAndStopOnEdge(sc, c);
}

TEST(PaperFig3, LaunchedRobotsBesideObserversTakeMoreCoverWithLargerK2) {
  const Scenario sa = LoadScenario(ScenarioFile('a')), sb = LoadScenario(ScenarioFile('b'));
  const std::filesystem::path dir = TestDir("paper-ab");
  const Outcome a = Launch('a', 93, dir / "a");
  const Outcome b = Launch('b', 94, dir / "b");
  ASSERT_EQ(a.ids.size(), sa.robots.size());
  ASSERT_EQ(b.ids.size(), sb.robots.size());
  RecordRun("fig3a", a);
  RecordRun("fig3b", b);
  RecordCase("fig3a_case", sa, a, Simulate(sa));
  RecordCase("fig3b_case", sb, b, Simulate(sb));
  ExpectMoreCoverWithLargerK2(sa, sb, a, b);
}

TEST(PaperFig3, LaunchedRobotSlidesToAVertexAndTheOtherStopsOnAnEdge) {
  const Scenario sc = LoadScenario(ScenarioFile('c'));
  const std::filesystem::path dir = TestDir("paper-c");
  const Outcome c = Launch('c', 95, dir / "c");
  ASSERT_EQ(c.ids.size(), sc.robots.size());
  RecordRun("fig3c", c);
  RecordCase("fig3c_case", sc, c, Simulate(sc));
  ExpectSlideToVertexAndStopOnEdge(sc, c);
}

}  // namespace
}  // namespace umbra::testing
