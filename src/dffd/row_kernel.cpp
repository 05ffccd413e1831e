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

template <class Real>
inline __attribute__((always_inline)) void plain_rows(int rows, const std::uint32_t* offsets,
                                                      const std::uint8_t* kind, std::uint8_t plain, const RowCoefficient<Real>* coef,
                                                      const NodeMotion* motion, const glm::dvec3* rest,
                                                      glm::dvec3* out) {
  const std::uint32_t base = offsets[0];
  for (int r = 0; r < rows; ++r) {
    if (kind[r] != plain) continue;
    double acc[4] = {0, 0, 0, 0};
    for (std::uint32_t e = offsets[r] - base, end = offsets[r + 1] - base; e < end; ++e) {
      const RowCoefficient<Real>& c = coef[e];
      const NodeMotion& m = motion[c.node];
      const double s[4] = {c.beta[0], c.beta[1], c.beta[2], c.alpha};
      for (int k = 0; k < 4; ++k)
        acc[k] += m.column[0][k] * s[0] + m.column[1][k] * s[1] + m.column[2][k] * s[2] + m.column[3][k] * s[3];
    }
    out[r] = rest[r] + glm::dvec3(acc[0], acc[1], acc[2]);
  }
}

}  // namespace

NodeMotion node_motion(const glm::dvec3& rest, const glm::dvec3& deformed, const glm::dmat3& jacobian) {
  NodeMotion m{};
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) m.column[c][k] = jacobian[c][k] - (c == k ? 1.0 : 0.0);
  const glm::dvec3 d = deformed - rest;
  for (int k = 0; k < 3; ++k) m.column[3][k] = d[k];
  return m;
}

HANDRIG_SIMD_CLONES
void deform_plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind, std::uint8_t plain,
                       const RowCoefficient<float>* coef, const NodeMotion* motion, const glm::dvec3* rest,
                       glm::dvec3* out) {
  plain_rows(rows, offsets, kind, plain, coef, motion, rest, out);
}

HANDRIG_SIMD_CLONES
void deform_plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind, std::uint8_t plain,
                       const RowCoefficient<double>* coef, const NodeMotion* motion, const glm::dvec3* rest,
                       glm::dvec3* out) {
  plain_rows(rows, offsets, kind, plain, coef, motion, rest, out);
}

}  // namespace handrig
