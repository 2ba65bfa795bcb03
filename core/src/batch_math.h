// exp and erfc over short arrays, through glibc's vector maths library
// (libmvec). The cell integrals' Gauss–Legendre rules spend most of their time
// in exp; libmvec takes 0.9 ns an exp with AVX2 and 1.5 ns with SSE2 here,
// against 3.7 ns for std::exp.
#pragma once

#include <cstddef>
#include <span>

namespace umbra::internal {

/// The smallest argument BatchExp takes: e^{-708} ≈ 3e-308 is still normal.
inline constexpr double kBatchExpMin = -708.0;
/// The largest argument BatchErfc takes: erfc(27) ≈ 5e-319, a subnormal.
inline constexpr double kBatchErfcMax = 27.0;

/// out[i] = e^{x[i]} for i < count; x and out may be the same array.
/// Precondition: every x[i] in [kBatchExpMin, 0]. Error ≤ 4 ulp (libmvec's
/// bound; 2 ulp measured), against 1 ulp for std::exp.
void BatchExp(const double* x, double* out, std::size_t count);

/// out[i] = erfc(x[i]) for i < count; x and out may be the same array.
/// Precondition: every x[i] in [0, kBatchErfcMax]. Relative error 2.7e-16
/// measured where the value is normal (glibc's scalar erfc: 6.7e-16).
void BatchErfc(const double* x, double* out, std::size_t count);

/// One implementation of the two batches.
struct BatchMathPath {
  const char* name;  ///< "libmvec AVX2", "libmvec SSE2" or "std" (scalar loops)
  void (*exp)(const double* x, double* out, std::size_t count);
  void (*erfc)(const double* x, double* out, std::size_t count);
};

/// Every implementation this build and CPU can run, the one BatchExp and
/// BatchErfc use first; the tests check each.
std::span<const BatchMathPath> BatchMathPaths();

}  // namespace umbra::internal
