#include "dffd/row_kernel.h"

#include <cstring>
#include <type_traits>

// Each kernel is compiled twice, for AVX2 + FMA and for baseline x86-64, and the first call picks
// one by what the CPU supports. (GCC's target_clones("arch=haswell") tests for that very CPU
// model, so it took the baseline on later ones.) Other compilers and CPUs get the baseline.
#if defined(__GNUC__) && defined(__x86_64__)
#define HANDRIG_AVX2 1
#endif

// The helpers below return 32-byte vectors; they are always inlined, so no call ever passes one
// and the ABI note GCC gives for the baseline clone does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace handrig {
namespace {

// Four lanes of Real (GCC and Clang vector extension; a dependent vector_size is not allowed), and
// the same type at the alignment of one Real, to load from entries that are not 16-byte aligned.
template <class Real>
struct FourLanes;
template <>
struct FourLanes<float> {
  typedef float type __attribute__((vector_size(16)));
  typedef float unaligned __attribute__((vector_size(16), aligned(4)));
};
template <>
struct FourLanes<double> {
  typedef double type __attribute__((vector_size(32)));
  typedef double unaligned __attribute__((vector_size(32), aligned(8)));
};

// Eight float lanes: two entries at once, halving the multiply-add chains of a row.
typedef float EightFloats __attribute__((vector_size(32)));

template <class Real>
inline __attribute__((always_inline)) typename FourLanes<Real>::type load(const Real* p) {
  return *reinterpret_cast<const typename FourLanes<Real>::unaligned*>(p);
}

inline __attribute__((always_inline)) EightFloats load_pair(const float* a, const float* b) {
  return __builtin_shufflevector(load(a), load(b), 0, 1, 2, 3, 4, 5, 6, 7);
}

inline __attribute__((always_inline)) FourLanes<float>::type halves(const EightFloats& v) {
  return __builtin_shufflevector(v, v, 0, 1, 2, 3) + __builtin_shufflevector(v, v, 4, 5, 6, 7);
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
        std::uint32_t e = 0;
        if constexpr (std::is_same_v<Real, float>) {
          EightFloats x8{}, y8{}, z8{};
          for (; e + 1 < n; e += 2, plain += 2) {
            const EightFloats s = load_pair(plain[0].s, plain[1].s);
            const NodeMotion<float>&m0 = f.motion[plain[0].node], &m1 = f.motion[plain[1].node];
            x8 += load_pair(m0.row[0], m1.row[0]) * s;
            y8 += load_pair(m0.row[1], m1.row[1]) * s;
            z8 += load_pair(m0.row[2], m1.row[2]) * s;
          }
          x = halves(x8), y = halves(y8), z = halves(z8);
        }
        for (; e < n; ++e, ++plain) {
          const Lanes s = load(plain->s);
          const NodeMotion<Real>& m = f.motion[plain->node];
          x += load(m.row[0]) * s;
          y += load(m.row[1]) * s;
          z += load(m.row[2]) * s;
        }
        out[r] = rest[r] + total(x, y, z);
        break;
      }
      case RowKind::OneWeighted: {
        const double t = f.weights[wrow->node] - 1.0;
        const Real tr = Real(t);
        Lanes x{}, y{}, z{};
        for (std::uint32_t e = 0; e < n; ++e, ++weighted) {
          const Lanes s = load(weighted->s[0]) + tr * load(weighted->s[1]);
          const NodeMotion<Real>& m = f.motion[weighted->node];
          x += load(m.row[0]) * s;
          y += load(m.row[1]) * s;
          z += load(m.row[2]) * s;
        }
        glm::dvec3 sum = total(x, y, z);
        const NodeMotion<Real>& mk = f.motion[wrow->node];
        for (int k = 0; k < 3; ++k)
          for (int j = 0; j < 4; ++j) sum[k] += double(mk.row[k][j]) * (t * t * (wrow->s[0][j] + t * wrow->s[1][j]));
        const double D = 1.0 + t * wrow->u;
        out[r] = (rest[r] + (t * wrow->u) * f.rest[wrow->node]) * (1.0 / D) + sum * (1.0 / (D * D * D));
        ++wrow;
        break;
      }
      case RowKind::Generic:
        break;
    }
  }
}

}  // namespace

namespace {

#ifdef HANDRIG_AVX2
bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}
template <class Real>
__attribute__((target("avx2,fma"))) void block_avx2(const BlockRows<Real>& b, const FrameNodes<Real>& f,
                                                    const glm::dvec3* rest, glm::dvec3* out) {
  block(b, f, rest, out);
}
#endif

template <class Real>
void dispatch(const BlockRows<Real>& b, const FrameNodes<Real>& f, const glm::dvec3* rest, glm::dvec3* out) {
#ifdef HANDRIG_AVX2
  if (has_avx2()) return block_avx2(b, f, rest, out);
#endif
  block(b, f, rest, out);
}

}  // namespace

void deform_block(const BlockRows<float>& b, const FrameNodes<float>& f, const glm::dvec3* rest, glm::dvec3* out) {
  dispatch(b, f, rest, out);
}

void deform_block(const BlockRows<double>& b, const FrameNodes<double>& f, const glm::dvec3* rest, glm::dvec3* out) {
  dispatch(b, f, rest, out);
}

}  // namespace handrig
