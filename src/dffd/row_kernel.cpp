#include "dffd/row_kernel.h"

#include <cstring>

// GCC builds one copy per target and picks it at load time (an ifunc): portable binaries, AVX2
// where the CPU has it. Other compilers get the baseline.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define HANDRIG_SIMD_CLONES __attribute__((target_clones("arch=haswell", "default")))
#else
#define HANDRIG_SIMD_CLONES
#endif

namespace handrig {
namespace {

// Four lanes of Real (GCC and Clang vector extension; a dependent vector_size is not allowed).
template <class Real>
struct FourLanes;
template <>
struct FourLanes<float> {
  typedef float type __attribute__((vector_size(16)));
};
template <>
struct FourLanes<double> {
  typedef double type __attribute__((vector_size(32)));
};

// Four lanes per component, one per entry of s = (beta, alpha): one vector multiply-add each.
template <class Real>
inline __attribute__((always_inline)) void plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind,
                                                      std::uint8_t plain, const RowCoefficient<Real>* coef,
                                                      const NodeMotion<Real>* motion, const glm::dvec3* rest,
                                                      glm::dvec3* out) {
  using Lanes = typename FourLanes<Real>::type;
  const std::uint32_t base = offsets[0];
  for (int r = 0; r < rows; ++r) {
    if (kind[r] != plain) continue;
    Lanes x{}, y{}, z{};
    for (std::uint32_t e = offsets[r] - base, end = offsets[r + 1] - base; e < end; ++e) {
      const RowCoefficient<Real>& c = coef[e];
      Lanes s, mx, my, mz;
      std::memcpy(&s, c.s, sizeof s);  // c.s is not 16-byte aligned
      const NodeMotion<Real>& m = motion[c.node];
      std::memcpy(&mx, m.row[0], sizeof mx);
      std::memcpy(&my, m.row[1], sizeof my);
      std::memcpy(&mz, m.row[2], sizeof mz);
      x += mx * s;
      y += my * s;
      z += mz * s;
    }
    out[r] = rest[r] + glm::dvec3((x[0] + x[1]) + (x[2] + x[3]), (y[0] + y[1]) + (y[2] + y[3]),
                                  (z[0] + z[1]) + (z[2] + z[3]));
  }
}

}  // namespace

HANDRIG_SIMD_CLONES
void deform_plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind, std::uint8_t plain,
                       const RowCoefficient<float>* coef, const NodeMotion<float>* motion, const glm::dvec3* rest,
                       glm::dvec3* out) {
  plain_rows(rows, offsets, kind, plain, coef, motion, rest, out);
}

HANDRIG_SIMD_CLONES
void deform_plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind, std::uint8_t plain,
                       const RowCoefficient<double>* coef, const NodeMotion<double>* motion, const glm::dvec3* rest,
                       glm::dvec3* out) {
  plain_rows(rows, offsets, kind, plain, coef, motion, rest, out);
}

}  // namespace handrig
