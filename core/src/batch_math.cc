#include "batch_math.h"

#include <cmath>
#include <vector>

#if defined(UMBRA_HAVE_LIBMVEC) && defined(__x86_64__)
#include <immintrin.h>

// libmvec's vector variants, named by the x86-64 vector function ABI:
// b = SSE (2 doubles), d = AVX2 (4 doubles).
extern "C" __m128d _ZGVbN2v_exp(__m128d);
extern "C" __m256d _ZGVdN4v_exp(__m256d);
extern "C" __m128d _ZGVbN2v_erfc(__m128d);
extern "C" __m256d _ZGVdN4v_erfc(__m256d);
#define UMBRA_BATCH_MVEC 1
#endif

namespace umbra::internal {
namespace {

#ifdef UMBRA_BATCH_MVEC
// The tail goes through one padded vector, so every element gets the same
// rounding as the rest.
template <__m256d (*F)(__m256d)>
__attribute__((target("avx2"))) void ApplyAvx2(const double* x, double* out, std::size_t count) {
  std::size_t i = 0;
  for (; i + 4 <= count; i += 4) _mm256_storeu_pd(out + i, F(_mm256_loadu_pd(x + i)));
  if (i == count) return;
  alignas(32) double tail[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t k = i; k < count; ++k) tail[k - i] = x[k];
  _mm256_store_pd(tail, F(_mm256_load_pd(tail)));
  for (std::size_t k = i; k < count; ++k) out[k] = tail[k - i];
}

template <__m128d (*F)(__m128d)>
void ApplySse2(const double* x, double* out, std::size_t count) {
  std::size_t i = 0;
  for (; i + 2 <= count; i += 2) _mm_storeu_pd(out + i, F(_mm_loadu_pd(x + i)));
  if (i < count) out[i] = _mm_cvtsd_f64(F(_mm_set_pd(0.0, x[i])));
}
#endif

void ExpScalar(const double* x, double* out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = std::exp(x[i]);
}

void ErfcScalar(const double* x, double* out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = std::erfc(x[i]);
}

std::vector<BatchMathPath> DetectPaths() {
  std::vector<BatchMathPath> paths;
#ifdef UMBRA_BATCH_MVEC
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) {
    paths.push_back({"libmvec AVX2", ApplyAvx2<_ZGVdN4v_exp>, ApplyAvx2<_ZGVdN4v_erfc>});
  }
  paths.push_back({"libmvec SSE2", ApplySse2<_ZGVbN2v_exp>, ApplySse2<_ZGVbN2v_erfc>});
#endif
  paths.push_back({"std", ExpScalar, ErfcScalar});
  return paths;
}

const BatchMathPath& Chosen() {
  static const BatchMathPath chosen = BatchMathPaths().front();
  return chosen;
}

}  // namespace

std::span<const BatchMathPath> BatchMathPaths() {
  static const std::vector<BatchMathPath> paths = DetectPaths();
  return paths;
}

void BatchExp(const double* x, double* out, std::size_t count) { Chosen().exp(x, out, count); }

void BatchErfc(const double* x, double* out, std::size_t count) { Chosen().erfc(x, out, count); }

}  // namespace umbra::internal
