// umbra::internal::BatchExp and BatchErfc, every implementation this CPU runs,
// against std::exp and std::erfc in long double.
#include "batch_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace umbra::internal {
namespace {

constexpr double kUlp = std::numeric_limits<double>::epsilon();
constexpr double kSentinel = -12345.0;

// Relative error, or absolute where the true value is subnormal.
double Error(double got, long double truth) {
  if (truth < static_cast<long double>(std::numeric_limits<double>::min())) {
    return static_cast<double>(std::abs(got - truth));
  }
  return static_cast<double>(std::abs((got - truth) / truth));
}

std::vector<double> Arguments(double lo, double hi, std::size_t count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(lo, hi);
  std::vector<double> x(count);
  for (double& v : x) v = uniform(rng);
  return x;
}

TEST(BatchMath, X86GlibcBuildsUseLibmvec) {
#if defined(__x86_64__) && defined(__GLIBC__)
  EXPECT_GE(BatchMathPaths().size(), 2u) << "first path: " << BatchMathPaths().front().name;
  EXPECT_STRNE(BatchMathPaths().front().name, "std");
#endif
  EXPECT_STREQ(BatchMathPaths().back().name, "std");
}

using Batch = void (*)(const double* x, double* out, std::size_t count);

// One path's batch over random arguments in [lo, hi], the first ones pinned,
// for each count: within 4 ulp of `truth` in long double, nothing written
// past the count.
void ExpectWithin4Ulp(const char* path, const char* what, Batch batch,
                      long double (*truth)(long double), double lo, double hi,
                      const std::vector<double>& pinned) {
  for (std::size_t count : {0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u, 9u, 20u, 37u, 4000u}) {
    std::vector<double> x = Arguments(lo, hi, count, 7 + count);
    for (std::size_t i = 0; i < pinned.size() && i < count; ++i) x[i] = pinned[i];
    std::vector<double> out(count + 1, kSentinel);
    batch(x.data(), out.data(), count);
    for (std::size_t i = 0; i < count; ++i) {
      ASSERT_LE(Error(out[i], truth(x[i])), 4 * kUlp)
          << path << " " << what << "(" << x[i] << ") = " << out[i] << " (count " << count << ")";
    }
    EXPECT_EQ(out[count], kSentinel) << path << " " << what << " wrote past " << count;
  }
}

long double ExpL(long double x) { return std::exp(x); }
long double ErfcL(long double x) { return std::erfc(x); }

TEST(BatchMath, ExpIsWithin4UlpOverItsWholeRangeAndEveryTail) {
  for (const BatchMathPath& path : BatchMathPaths())
    ExpectWithin4Ulp(path.name, "exp", path.exp, ExpL, kBatchExpMin, 0.0,
                     {kBatchExpMin, 0.0, -1e-300, -0.5});
}

TEST(BatchMath, ErfcKeepsItsRelativePrecisionIntoTheTail) {
  for (const BatchMathPath& path : BatchMathPaths())
    ExpectWithin4Ulp(path.name, "erfc", path.erfc, ErfcL, 0.0, kBatchErfcMax,
                     {0.0, kBatchErfcMax, 0.35});
}

TEST(BatchMath, InPlaceGivesTheSameValues) {
  for (const BatchMathPath& path : BatchMathPaths()) {
    const std::vector<double> x = Arguments(-40.0, 0.0, 23, 3);
    std::vector<double> apart(x.size()), in_place = x;
    path.exp(x.data(), apart.data(), x.size());
    path.exp(in_place.data(), in_place.data(), in_place.size());
    EXPECT_EQ(apart, in_place) << path.name;
  }
}

}  // namespace
}  // namespace umbra::internal
