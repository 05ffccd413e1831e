#include "dffd/row_kernel.h"
#include "dffd/float_lanes.h"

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

NodeFrame node_frame(const glm::dvec3& rest, const glm::dvec3& deformed, const glm::dmat3& jacobian,
                     const glm::dvec3& origin) {
  NodeFrame m{};
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 3; ++c) m.row[k][c] = float(jacobian[c][k] - (c == k ? 1.0 : 0.0));  // glm: [column][row]
    m.row[k][3] = float(deformed[k] - rest[k]);
    m.rest[k] = float(rest[k] - origin[k]);
  }
  return m;
}

namespace {

using float_lanes::Eight;
using float_lanes::Four;
using float_lanes::halves;
using float_lanes::load;
using float_lanes::pair;
using float_lanes::total;

// What a row's loop needs: its entries' scale (v_i = scale u_i, and w times that at entry k), 1 - Q,
// C and the point X (relative to the origin, lane 3 = 2 so that lane 3 of the coefficient vector
// comes out as alpha).
struct RowSetup {
  float scale, w, one_minus_q;
  std::uint32_t k;
  Four c, x;
};

// The sum over a row's entries of M_i (beta_i, alpha_i), M_i the node's frame rows, lane by lane.
inline __attribute__((always_inline)) glm::dvec3 row_sum(const RowSetup& s, const std::uint32_t* nodes, const float* u,
                                                         std::uint32_t n, const NodeFrame* frames) {
  Eight x8{}, y8{}, z8{};
  const Eight c8 = pair(s.c, s.c), X8 = pair(s.x, s.x);
  std::uint32_t e = 0;
  for (; e + 1 < n; e += 2) {
    float a0 = s.scale * u[e], a1 = s.scale * u[e + 1];
    if (e == s.k) a0 *= s.w;
    if (e + 1 == s.k) a1 *= s.w;
    const float h0 = 0.5f * a0, h1 = 0.5f * a1;  // beta = h (g d - c), alpha = 2 h g
    const float g0 = h0 * (s.one_minus_q + a0), g1 = h1 * (s.one_minus_q + a1);
    const NodeFrame &m0 = frames[nodes[e]], &m1 = frames[nodes[e + 1]];
    const Eight d = X8 - pair(load(m0.rest), load(m1.rest));
    const Eight G = {g0, g0, g0, g0, g1, g1, g1, g1}, H = {h0, h0, h0, h0, h1, h1, h1, h1};
    const Eight coefficient = G * d - H * c8;
    x8 += pair(load(m0.row[0]), load(m1.row[0])) * coefficient;
    y8 += pair(load(m0.row[1]), load(m1.row[1])) * coefficient;
    z8 += pair(load(m0.row[2]), load(m1.row[2])) * coefficient;
  }
  Four x = halves(x8), y = halves(y8), z = halves(z8);
  if (e < n) {
    float a = s.scale * u[e];
    if (e == s.k) a *= s.w;
    const float h = 0.5f * a, g = h * (s.one_minus_q + a);
    const NodeFrame& m = frames[nodes[e]];
    const Four coefficient = g * (s.x - load(m.rest)) - h * s.c;
    x += load(m.row[0]) * coefficient;
    y += load(m.row[1]) * coefficient;
    z += load(m.row[2]) * coefficient;
  }
  return total(x, y, z);
}

inline __attribute__((always_inline)) Four relative(const glm::dvec3& p, const glm::dvec3& origin) {
  return Four{float(p.x - origin.x), float(p.y - origin.y), float(p.z - origin.z), 2.0f};
}

inline __attribute__((always_inline)) void block(const BlockRows& b, const FrameNodes& f, const glm::dvec3* rest,
                                                 glm::dvec3* out) {
  const std::uint32_t base = b.offsets[0];
  const RowShape* shape = b.shapes;
  const std::uint32_t* weighted_at = b.weighted_at;
  for (int r = 0; r < b.rows; ++r) {
    const std::uint32_t begin = b.offsets[r] - base, n = b.offsets[r + 1] - b.offsets[r];
    switch (b.kind[r]) {
      case RowKind::Fixed:
        out[r] = rest[r];
        break;
      case RowKind::Single:
        out[r] = f.positions[b.nodes[begin]];
        break;
      case RowKind::Plain: {
        const RowSetup s{1.0f, 1.0f, 1.0f - shape->q, n, Four{shape->c[0], shape->c[1], shape->c[2], 0.0f},
                         relative(rest[r], f.origin)};
        out[r] = rest[r] + row_sum(s, b.nodes + begin, b.u + begin, n, f.node);
        ++shape;
        break;
      }
      case RowKind::OneWeighted: {
        const std::uint32_t k = *weighted_at++;
        const std::uint32_t node = b.nodes[begin + k];
        const double w = f.weights[node], t = w - 1.0, uk = b.u[begin + k];
        const double D = 1.0 + t * uk, sk = (w * w - 1.0) * uk * uk, q = shape->q + sk;
        const glm::dvec3 toward = f.rest[node] - rest[r];
        const glm::dvec3 X = rest[r] + (t * uk / D) * toward;
        const glm::dvec3 C = (glm::dvec3(shape->c[0], shape->c[1], shape->c[2]) + (sk - q * t * uk / D) * toward) / (D * D);
        const RowSetup s{float(1.0 / D), float(w), float(1.0 - q / (D * D)), k, Four{float(C.x), float(C.y), float(C.z), 0.0f},
                         relative(X, f.origin)};
        out[r] = X + row_sum(s, b.nodes + begin, b.u + begin, n, f.node);
        ++shape;
        break;
      }
      case RowKind::Generic:
        break;
    }
  }
}

#ifdef HANDRIG_AVX2
bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}
__attribute__((target("avx2,fma"))) void block_avx2(const BlockRows& b, const FrameNodes& f, const glm::dvec3* rest,
                                                    glm::dvec3* out) {
  block(b, f, rest, out);
}
#endif

}  // namespace

void deform_block(const BlockRows& b, const FrameNodes& f, const glm::dvec3* rest, glm::dvec3* out) {
#ifdef HANDRIG_AVX2
  if (has_avx2()) return block_avx2(b, f, rest, out);
#endif
  block(b, f, rest, out);
}

}  // namespace handrig
