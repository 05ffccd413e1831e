#include "dffd/row_kernel.h"

#include <cstring>

// GCC builds one copy per target and picks it at load time (an ifunc): portable binaries, AVX2
// where the CPU has it. Other compilers get the baseline.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define HANDRIG_SIMD_CLONES __attribute__((target_clones("arch=haswell", "default")))
#else
#define HANDRIG_SIMD_CLONES
#endif

// The helpers below return 32-byte vectors; they are always inlined, so no call ever passes one
// and the ABI note GCC gives for the baseline clone does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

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

constexpr double kSamples[4] = {1.0, 2.0, 3.0, 4.0};

template <class Lanes>
inline __attribute__((always_inline)) Lanes load(const void* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);  // entries are not 16-byte aligned
  return v;
}

template <class Lanes>
inline __attribute__((always_inline)) glm::dvec3 total(const Lanes& x, const Lanes& y, const Lanes& z) {
  return {(x[0] + x[1]) + (x[2] + x[3]), (y[0] + y[1]) + (y[2] + y[3]), (z[0] + z[1]) + (z[2] + z[3])};
}

// One vector multiply-add per component and entry, four lanes: the components of s.
template <class Real>
inline __attribute__((always_inline)) void block(const BlockRows<Real>& b, const FrameNodes<Real>& f,
                                                 const glm::dvec3* rest, glm::dvec3* out) {
  using Lanes = typename FourLanes<Real>::type;
  const std::uint32_t base = b.offsets[0];
  const RowCoefficient<Real>* plain = b.plain;
  const WeightedCoefficient<Real>* weighted = b.weighted;
  const WeightedRow* wrow = b.weighted_rows;
  for (int r = 0; r < b.rows; ++r) {
    const std::uint32_t n = b.offsets[r + 1] - b.offsets[r];
    switch (b.kind[r]) {
      case RowKind::Fixed:
        out[r] = rest[r];
        break;
      case RowKind::Single:
        out[r] = f.positions[b.entries[b.offsets[r] - base].id];
        break;
      case RowKind::Plain: {
        Lanes x{}, y{}, z{};
        for (std::uint32_t e = 0; e < n; ++e, ++plain) {
          const Lanes s = load<Lanes>(plain->s);
          const NodeMotion<Real>& m = f.motion[plain->node];
          x += load<Lanes>(m.row[0]) * s;
          y += load<Lanes>(m.row[1]) * s;
          z += load<Lanes>(m.row[2]) * s;
        }
        out[r] = rest[r] + total(x, y, z);
        break;
      }
      case RowKind::OneWeighted: {
        const double w = f.weights[wrow->node];
        double L[4];
        weight_basis(w, L);
        const Real l0 = Real(L[0]), l1 = Real(L[1]), l2 = Real(L[2]), l3 = Real(L[3]);
        Lanes x{}, y{}, z{};
        for (std::uint32_t e = 0; e < n; ++e, ++weighted) {
          const Lanes s = l0 * load<Lanes>(weighted->s[0]) + l1 * load<Lanes>(weighted->s[1]) +
                          l2 * load<Lanes>(weighted->s[2]) + l3 * load<Lanes>(weighted->s[3]);
          const NodeMotion<Real>& m = f.motion[weighted->node];
          x += load<Lanes>(m.row[0]) * s;
          y += load<Lanes>(m.row[1]) * s;
          z += load<Lanes>(m.row[2]) * s;
        }
        const double D = 1.0 + (w - 1.0) * wrow->u;
        out[r] = (rest[r] + ((w - 1.0) * wrow->u) * f.rest[wrow->node]) * (1.0 / D) + total(x, y, z) * (1.0 / (D * D * D));
        ++wrow;
        break;
      }
      case RowKind::Generic:
        break;
    }
  }
}

}  // namespace

void weight_basis(double w, double L[4]) {
  for (int s = 0; s < 4; ++s) {
    double l = 1;
    for (int t = 0; t < 4; ++t)
      if (t != s) l *= (w - kSamples[t]) / (kSamples[s] - kSamples[t]);
    L[s] = l;
  }
}

HANDRIG_SIMD_CLONES
void deform_block(const BlockRows<float>& b, const FrameNodes<float>& f, const glm::dvec3* rest, glm::dvec3* out) {
  block(b, f, rest, out);
}

HANDRIG_SIMD_CLONES
void deform_block(const BlockRows<double>& b, const FrameNodes<double>& f, const glm::dvec3* rest, glm::dvec3* out) {
  block(b, f, rest, out);
}

}  // namespace handrig
