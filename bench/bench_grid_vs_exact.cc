// Exact cell integrals against grid summation, for the masses A_φ(V_i) and
// centroids CM_φ(V_i) of 10 robots' cells in a 10 m square with 10 Gaussians.
//
// Grid: pixel centres of an R×R grid over the region; each pixel goes to the
// nearest robot and adds φ(q)·area and q·φ(q)·area to its cell. Exact:
// ComputeVoronoiCells + IntegrateMixture. Errors are measured against the
// tests' independent adaptive quadrature (reference_quadrature.h).
// Counters on the grid runs: time_ratio = time(grid)/time(exact),
// mass_error_ratio and centroid_error_ratio = error(grid)/error(exact), with
// error(exact) floored at 1e-16 (its own round-off level).
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>

#include "bench_support.h"
#include "reference_quadrature.h"
#include "umbra/core/cell_integrals.h"
#include "umbra/core/voronoi.h"

namespace umbra::bench {
namespace {

constexpr double kSide = 10.0;
constexpr int kRobots = 10;
constexpr int kGaussians = 10;
constexpr double kErrorFloor = 1e-16;

struct CellMoments {
  std::vector<double> mass;
  std::vector<Vec2> centroid;
};

struct Scene {
  ConvexPolygon region = Square(kSide);
  GaussianMixture mixture;
  PreparedMixture prepared;
  std::vector<Vec2> robots;
  CellMoments reference;  // by adaptive quadrature
};

CellMoments ComputeExact(const Scene& s) {
  CellMoments out;
  const std::vector<ConvexPolygon> cells = ComputeVoronoiCells(s.region, s.robots);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const CellIntegrals c = IntegrateMixture(cells[i], s.prepared, s.robots[i]);
    out.mass.push_back(c.mass);
    out.centroid.push_back(c.first_moment / c.mass);
  }
  return out;
}

// A component with its precision matrix and normaliser, for fast pixel sums.
struct PixelGaussian {
  Vec2 mean;
  Eigen::Matrix2d precision;
  double normaliser;
};

CellMoments ComputeOnGrid(const Scene& s, int resolution) {
  std::vector<PixelGaussian> gaussians;
  for (const GaussianComponent& c : s.mixture.components) {
    gaussians.push_back({c.mean, c.covariance.inverse(),
                         c.weight / (2.0 * M_PI * std::sqrt(c.covariance.determinant()))});
  }
  const double pixel = kSide / resolution;
  std::vector<double> mass(s.robots.size(), 0.0);
  std::vector<Vec2> first(s.robots.size(), Vec2::Zero());
  for (int row = 0; row < resolution; ++row) {
    for (int col = 0; col < resolution; ++col) {
      const Vec2 q((col + 0.5) * pixel, (row + 0.5) * pixel);
      std::size_t owner = 0;
      for (std::size_t i = 1; i < s.robots.size(); ++i) {
        if ((q - s.robots[i]).squaredNorm() < (q - s.robots[owner]).squaredNorm()) owner = i;
      }
      double phi = s.mixture.floor;
      for (const PixelGaussian& g : gaussians) {
        const Vec2 d = q - g.mean;
        phi += g.normaliser * std::exp(-0.5 * d.dot(g.precision * d));
      }
      mass[owner] += phi * pixel * pixel;
      first[owner] += q * (phi * pixel * pixel);
    }
  }
  CellMoments out{mass, {}};
  for (std::size_t i = 0; i < mass.size(); ++i) out.centroid.push_back(first[i] / mass[i]);
  return out;
}

const Scene& GetScene() {
  static const Scene scene = [] {
    Scene s;
    Rng rng(2024);
    s.mixture = RandomMixture(rng, kGaussians, kSide);
    s.prepared = PreparedMixture::From(s.mixture);
    s.robots = RandomPoints(rng, kRobots, kSide);
    const std::vector<ConvexPolygon> cells = ComputeVoronoiCells(s.region, s.robots);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double mass = 0.0;
      Vec2 first = Vec2::Zero();
      for (const GaussianComponent& c : s.mixture.components) {
        const reference::Moments m = reference::IntegrateByQuadrature(
            cells[i].vertices(), c.mean, c.covariance, c.weight, s.robots[i], 1e-16);
        mass += m.mass;
        first += m.first_moment;
      }
      s.reference.mass.push_back(mass);
      s.reference.centroid.push_back(first / mass);
    }
    return s;
  }();
  return scene;
}

struct Errors {
  double mass = 0.0;      // max |A - A_ref|
  double centroid = 0.0;  // max |CM - CM_ref|, metres
};

Errors MeasureErrors(const CellMoments& got, const CellMoments& want) {
  Errors e;
  for (std::size_t i = 0; i < got.mass.size(); ++i) {
    e.mass = std::max(e.mass, std::abs(got.mass[i] - want.mass[i]));
    e.centroid = std::max(e.centroid, (got.centroid[i] - want.centroid[i]).norm());
  }
  return e;
}

// Seconds per exact evaluation, averaged over at least 0.2 s.
double ExactSeconds() {
  static const double seconds = [] {
    const Scene& s = GetScene();
    int reps = 0;
    const auto start = std::chrono::steady_clock::now();
    std::chrono::duration<double> elapsed{0.0};
    do {
      benchmark::DoNotOptimize(ComputeExact(s));
      ++reps;
      elapsed = std::chrono::steady_clock::now() - start;
    } while (elapsed.count() < 0.2);
    return elapsed.count() / reps;
  }();
  return seconds;
}

void BM_Exact(benchmark::State& state) {
  const Scene& s = GetScene();
  for (auto _ : state) benchmark::DoNotOptimize(ComputeExact(s));
  const Errors e = MeasureErrors(ComputeExact(s), s.reference);
  state.counters["mass_error"] = e.mass;
  state.counters["centroid_error_m"] = e.centroid;
}
BENCHMARK(BM_Exact)->Unit(benchmark::kMicrosecond);

void BM_Grid(benchmark::State& state) {
  const Scene& s = GetScene();
  const int resolution = static_cast<int>(state.range(0));
  const double exact_s = ExactSeconds();
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) benchmark::DoNotOptimize(ComputeOnGrid(s, resolution));
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  const Errors grid = MeasureErrors(ComputeOnGrid(s, resolution), s.reference);
  const Errors exact = MeasureErrors(ComputeExact(s), s.reference);
  state.counters["mass_error"] = grid.mass;
  state.counters["centroid_error_m"] = grid.centroid;
  state.counters["time_ratio"] = elapsed.count() / state.iterations() / exact_s;
  state.counters["mass_error_ratio"] = grid.mass / std::max(exact.mass, kErrorFloor);
  state.counters["centroid_error_ratio"] = grid.centroid / std::max(exact.centroid, kErrorFloor);
}
BENCHMARK(BM_Grid)->ArgName("R")->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace umbra::bench

BENCHMARK_MAIN();
