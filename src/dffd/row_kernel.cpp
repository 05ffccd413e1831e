#include "dffd/row_kernel.h"

// GCC builds one copy per target and picks it at load time (an ifunc): portable binaries, AVX2
// where the CPU has it. Other compilers get the baseline.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define HANDRIG_SIMD_CLONES __attribute__((target_clones("arch=haswell", "default")))
#else
#define HANDRIG_SIMD_CLONES
#endif

namespace handrig {
namespace {

// Four lanes per component, one per entry of s: the compiler maps each to one vector multiply-add.
template <class Real>
inline __attribute__((always_inline)) void plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind,
                                                      std::uint8_t plain, const RowCoefficient<Real>* coef,
                                                      const NodeMotion<Real>* motion, const glm::dvec3* rest,
                                                      glm::dvec3* out) {
  const std::uint32_t base = offsets[0];
  for (int r = 0; r < rows; ++r) {
    if (kind[r] != plain) continue;
    Real x[4] = {0, 0, 0, 0}, y[4] = {0, 0, 0, 0}, z[4] = {0, 0, 0, 0};
    for (std::uint32_t e = offsets[r] - base, end = offsets[r + 1] - base; e < end; ++e) {
      const RowCoefficient<Real>& c = coef[e];
      const NodeMotion<Real>& m = motion[c.node];
      const Real* s = c.s;
      for (int j = 0; j < 4; ++j) {
        x[j] += m.row[0][j] * s[j];
        y[j] += m.row[1][j] * s[j];
        z[j] += m.row[2][j] * s[j];
      }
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
