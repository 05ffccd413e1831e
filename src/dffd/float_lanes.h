#pragma once
// Four and eight float lanes (GCC and Clang vector extension) and the few operations the deform
// kernels (row_kernel.cpp, grouped_deformer.cpp) build their sums from. Header-only and inlined
// into each kernel, so that each kernel's target (AVX2 + FMA or baseline x86-64) compiles them.
#include <glm/glm.hpp>

// Every use is inlined into its kernel: the vector types cross no call boundary.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace handrig::float_lanes {

typedef float Four __attribute__((vector_size(16)));
typedef float Eight __attribute__((vector_size(32)));

/// Four floats from 16-byte aligned `p`.
inline __attribute__((always_inline)) Four load(const float* p) { return *reinterpret_cast<const Four*>(p); }

/// `a` in lanes 0-3, `b` in 4-7.
inline __attribute__((always_inline)) Eight pair(const Four& a, const Four& b) {
  return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
}

/// Lanes 0-3 plus lanes 4-7.
inline __attribute__((always_inline)) Four halves(const Eight& v) {
  return __builtin_shufflevector(v, v, 0, 1, 2, 3) + __builtin_shufflevector(v, v, 4, 5, 6, 7);
}

/// The sums of each of `x`, `y`, `z`'s four lanes, in double.
inline __attribute__((always_inline)) glm::dvec3 total(const Four& x, const Four& y, const Four& z) {
  return {(double(x[0]) + double(x[1])) + (double(x[2]) + double(x[3])),
          (double(y[0]) + double(y[1])) + (double(y[2]) + double(y[3])),
          (double(z[0]) + double(z[1])) + (double(z[2]) + double(z[3]))};
}

}  // namespace handrig::float_lanes
