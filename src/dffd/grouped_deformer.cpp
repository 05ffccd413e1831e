#include "dffd/grouped_deformer.h"
#include "dffd/float_lanes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dffd/bezier.h"
#include "dffd/error.h"
#include "dffd/finite.h"

// The frame's loop is compiled twice, for AVX2 + FMA and for baseline x86-64, and picked at the
// first call by what the CPU supports, as row_kernel.cpp's.
#if defined(__GNUC__) && defined(__x86_64__)
#define HANDRIG_AVX2 1
#endif
#pragma GCC diagnostic ignored "-Wpsabi"

namespace handrig {

/// Row k: ((R - I)[k][0..2], t*[k]), so that component k of a term's motion is the dot product of
/// row[k] with (S, A).
struct alignas(64) GroupFrame {
  float row[3][4];
};

namespace {

using float_lanes::Eight;
using float_lanes::Four;
using float_lanes::halves;
using float_lanes::load;
using float_lanes::pair;
using float_lanes::total;

// The arrays one chunk of rows reads.
struct ChunkView {
  std::size_t begin, end;  // vertices
  const std::uint32_t* offsets;
  const grouped::Kind* kind;
  const float* terms;  // grouped::Term as four floats
  const std::uint16_t* group;
  const glm::dvec3* rest;
  const std::uint32_t* single_node;  // from the chunk's first Single row
  const glm::dvec3* node_rest;
  const glm::dvec3* node_posed;  // the nodes' positions in the pose, or null
  const int* group_of_node;
  const grouped::WeightedRow* weighted;  // from the chunk's first weighted row
  const GroupFrame* frames;
  const GroupMotion* motions;
  const double* node_weights;
};

using grouped::Kind;

inline __attribute__((always_inline)) void chunk(const ChunkView& c, glm::dvec3* out) {
  const std::uint32_t* single = c.single_node;
  const grouped::WeightedRow* weighted = c.weighted;
  for (std::size_t v = c.begin; v < c.end; ++v) {
    const std::uint32_t begin = c.offsets[v], n = c.offsets[v + 1] - begin;
    const float* t = c.terms + 4 * std::size_t(begin);
    const std::uint16_t* g = c.group + begin;
    switch (c.kind[v]) {
      case Kind::Fixed:
        out[v] = c.rest[v];
        break;
      case Kind::Single: {  // on its node: where the pose puts it, else its group's motion of it
        const std::uint32_t node = *single++;
        const GroupMotion& m = c.motions[c.group_of_node[node]];
        out[v] = c.node_posed ? c.node_posed[node] : m.rotation * c.node_rest[node] + m.translation;
        break;
      }
      case Kind::Grouped: {
        Eight x8{}, y8{}, z8{};
        std::uint32_t e = 0;
        for (; e + 1 < n; e += 2) {
          const Eight T = pair(load(t + 4 * e), load(t + 4 * e + 4));
          const GroupFrame &a = c.frames[g[e]], &b = c.frames[g[e + 1]];
          x8 += pair(load(a.row[0]), load(b.row[0])) * T;
          y8 += pair(load(a.row[1]), load(b.row[1])) * T;
          z8 += pair(load(a.row[2]), load(b.row[2])) * T;
        }
        Four x = halves(x8), y = halves(y8), z = halves(z8);
        if (e < n) {
          const Four T = load(t + 4 * e);
          const GroupFrame& a = c.frames[g[e]];
          x += load(a.row[0]) * T;
          y += load(a.row[1]) * T;
          z += load(a.row[2]) * T;
        }
        out[v] = c.rest[v] + total(x, y, z);
        break;
      }
      case Kind::Weighted: {
        const grouped::WeightedRow& w = *weighted++;
        // The row is a cubic in the weighted neighbour's coordinate l: Lagrange at l = 0, 1/3, 2/3, 1.
        const double weight = c.node_weights[w.node], wu = weight * w.u, D = w.others + wu, l = wu / D;
        const double a = l, b = l - 1.0 / 3, d = l - 2.0 / 3, e1 = l - 1.0;
        const double cm[4] = {-4.5 * b * d * e1, 13.5 * a * d * e1, -13.5 * a * b * e1, 4.5 * a * b * d};
        const Four k0 = Four{} + float(cm[0]), k1 = Four{} + float(cm[1]), k2 = Four{} + float(cm[2]),
                   k3 = Four{} + float(cm[3]);
        Four x{}, y{}, z{};
        for (std::uint32_t e = 0; e < n; e += 4) {  // four terms a group
          const float* q = t + 4 * e;
          const Four T = k0 * load(q) + k1 * load(q + 4) + k2 * load(q + 8) + k3 * load(q + 12);
          const GroupFrame& a = c.frames[g[e]];
          x += load(a.row[0]) * T;
          y += load(a.row[1]) * T;
          z += load(a.row[2]) * T;
        }
        const glm::dvec3 X = c.rest[v] + (((weight - 1.0) * w.u) / D) * (c.node_rest[w.node] - c.rest[v]);
        out[v] = X + total(x, y, z);
        break;
      }
      case Kind::Generic:  // the Deformer's
        break;
    }
  }
}

#ifdef HANDRIG_AVX2
bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}
__attribute__((target("avx2,fma"))) void chunk_avx2(const ChunkView& c, glm::dvec3* out) { chunk(c, out); }
#endif

void run_chunk(const ChunkView& c, glm::dvec3* out) {
#ifdef HANDRIG_AVX2
  if (has_avx2()) return chunk_avx2(c, out);
#endif
  chunk(c, out);
}

// The coefficients alpha, beta of a row (entries `row`, vertex at rest `x`): with k < 0, for its
// coordinates normalised; else for the weighted neighbour k's normalised coordinate at `lambda`
// (w u_k / (others + w u_k)), the others' (1 - lambda) u_i / others, as a weight w gives them.
void row_coefficients(std::span<const NeighborWeight> row, const glm::dvec3& x, std::span<const glm::dvec3> nodes,
                      int degree, int k, double lambda, std::vector<double>& v, std::vector<glm::dvec3>& p,
                      std::vector<double>& alpha, std::vector<glm::dvec3>& beta) {
  const std::size_t n = row.size();
  v.resize(n), p.resize(n), alpha.resize(n), beta.resize(n);
  double sum = 0;
  for (std::size_t e = 0; e < n; ++e) {
    p[e] = nodes[row[e].id] - x;
    if (static_cast<int>(e) != k) sum += row[e].u;
  }
  for (std::size_t e = 0; e < n; ++e)
    v[e] = static_cast<int>(e) == k ? lambda : (k < 0 ? 1.0 : 1.0 - lambda) * row[e].u / sum;
  if (degree == 1) {
    alpha = v;
    std::fill(beta.begin(), beta.end(), glm::dvec3{});
  } else {
    cubic_coefficients(v, p, alpha, beta);
  }
}

}  // namespace

// Rows frozen one after another: each row's kind and term count, then what its kind keeps.
struct GroupedDeformer::Rows {
  std::vector<Kind> kinds;
  std::vector<std::uint32_t> sizes;
  std::vector<Term> terms;
  std::vector<std::uint16_t> group;
  std::vector<WeightedRow> weighted;
  std::vector<std::uint32_t> single;
  std::vector<int> generic;
  // Scratch.
  std::vector<double> v, alpha;
  std::vector<glm::dvec3> p, beta, S;
  std::vector<double> A;
  std::vector<int> slot, present;  // group -> place among the row's groups
};

GroupedDeformer::GroupedDeformer(const Deformer& deformer, std::span<const int> group_of_control, int group_count) {
  const std::size_t n = deformer.vertex_count();
  rest_.resize(n);
  for (std::size_t x = 0; x < n; ++x) rest_[x] = deformer.rest_vertex(static_cast<int>(x));
  rest_low_ = rest_.empty() ? glm::dvec3{} : rest_[0], rest_high_ = rest_low_;
  for (const glm::dvec3& q : rest_) rest_low_ = glm::min(rest_low_, q), rest_high_ = glm::max(rest_high_, q);
  set_nodes(deformer, group_of_control, group_count);
  freeze_all(deformer);
}

void GroupedDeformer::set_nodes(const Deformer& deformer, std::span<const int> group_of_control, int group_count) {
  const std::size_t controls = deformer.control_count();
  if (group_of_control.size() != controls)
    throw std::invalid_argument("GroupedDeformer: expected " + std::to_string(controls) + " groups, got " +
                                std::to_string(group_of_control.size()));
  if (group_count < 0 || group_count >= 65535) throw std::invalid_argument("GroupedDeformer: 0 to 65534 groups");
  for (const int g : group_of_control)
    if (g < 0 || g >= group_count) throw std::invalid_argument("GroupedDeformer: group " + std::to_string(g) + " out of range");
  group_count_ = group_count;
  control_count_ = controls;
  cage_count_ = deformer.cage_count();
  const auto nodes = deformer.nodes();
  node_rest_.assign(nodes.begin(), nodes.end());
  group_of_node_.assign(nodes.size(), group_count);
  weighted_.resize(nodes.size());
  first_of_group_.assign(group_count, -1);
  for (std::size_t k = 0; k < control_count_; ++k) {
    const int g = group_of_control[k];
    group_of_node_[cage_count_ + k] = g;
    if (first_of_group_[g] < 0) first_of_group_[g] = static_cast<int>(k);
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) weighted_[i] = deformer.weighted_node(static_cast<int>(i));
  origin_ = deformer.origin();
  glm::dvec3 lo = rest_low_, hi = rest_high_;
  for (const glm::dvec3& q : node_rest_) lo = glm::min(lo, q), hi = glm::max(hi, q);
  size_ = glm::distance(lo, hi);
}

void GroupedDeformer::freeze_row(const Deformer& deformer, int vx, Rows& r) const {
  const std::size_t x = static_cast<std::size_t>(vx);
  const std::vector<NeighborWeight> row = deformer.row(vx);
  std::uint32_t size = 0;
  int nweighted = 0, k = -1;
  for (std::size_t e = 0; e < row.size(); ++e)
    if (weighted_[row[e].id]) ++nweighted, k = static_cast<int>(e);
  Kind kind;
  if (deformer.binding(vx) == VertexBinding::Outside || row.empty()) {
    kind = Kind::Fixed;
  } else if (row.size() == 1) {
    kind = Kind::Single;
    r.single.push_back(static_cast<std::uint32_t>(row[0].id));
  } else if (nweighted > 1) {
    kind = Kind::Generic;
    r.generic.push_back(vx);
  } else {
    const int sets = nweighted == 1 ? 4 : 1;
    kind = nweighted == 1 ? Kind::Weighted : Kind::Grouped;
    r.slot.resize(group_count_ + 1, -1);
    r.present.clear();
    for (const NeighborWeight& e : row) {
      const int g = group_of_node_[e.id];
      if (r.slot[g] < 0) r.slot[g] = static_cast<int>(r.present.size()), r.present.push_back(g);
    }
    r.S.assign(r.present.size() * sets, glm::dvec3{});
    r.A.assign(r.present.size() * sets, 0.0);
    for (int j = 0; j < sets; ++j) {
      // Weighted: the row at the weighted neighbour's coordinate j / 3.
      row_coefficients(row, rest_[x], node_rest_, deformer.options().degree, sets == 1 ? -1 : k, j / 3.0, r.v, r.p, r.alpha,
                       r.beta);
      for (std::size_t e = 0; e < row.size(); ++e) {
        const int s = r.slot[group_of_node_[row[e].id]];
        r.S[s * sets + j] += r.alpha[e] * (node_rest_[row[e].id] - origin_) + r.beta[e];
        r.A[s * sets + j] += r.alpha[e];
      }
    }
    for (std::size_t s = 0; s < r.present.size(); ++s)
      for (int m = 0; m < sets; ++m) {
        const glm::dvec3& q = r.S[s * sets + m];
        r.terms.push_back({{float(q.x), float(q.y), float(q.z)}, float(r.A[s * sets + m])});
        r.group.push_back(static_cast<std::uint16_t>(r.present[s]));
      }
    size = static_cast<std::uint32_t>(r.present.size() * sets);
    if (sets == 4) {
      WeightedRow wr{};
      for (std::size_t e = 0; e < row.size(); ++e)
        if (static_cast<int>(e) != k) wr.others += row[e].u;
      wr.u = row[k].u;
      wr.node = static_cast<std::uint32_t>(row[k].id);
      r.weighted.push_back(wr);
    }
    for (const int g : r.present) r.slot[g] = -1;
  }
  r.kinds.push_back(kind);
  r.sizes.push_back(size);
}

void GroupedDeformer::freeze_all(const Deformer& deformer) {
  const std::size_t n = rest_.size();
  // What a freeze before this one kept goes first.
  offsets_ = {}, terms_ = {}, group_ = {}, weighted_rows_ = {}, single_node_ = {}, chunk_start_ = {}, generic_ = {};
  kind_.resize(n);
  // Rows per chunk, built in parallel, then concatenated.
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<Rows> parts(chunks);
  deformer.run_in_arena([&] {
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t ch) {
      for (std::size_t x = ch * kChunk; x < std::min(n, (ch + 1) * kChunk); ++x) freeze_row(deformer, static_cast<int>(x), parts[ch]);
    });
  });
  offsets_.reserve(n + 1);
  offsets_.push_back(0);
  chunk_start_.resize(chunks);
  std::size_t terms = 0, weighted = 0, single = 0, generic = 0;
  for (const Rows& part : parts) terms += part.terms.size(), weighted += part.weighted.size(), single += part.single.size(),
                                 generic += part.generic.size();
  terms_.reserve(terms), group_.reserve(terms), weighted_rows_.reserve(weighted), single_node_.reserve(single),
      generic_.reserve(generic);
  for (std::size_t ch = 0; ch < chunks; ++ch) {
    Rows& part = parts[ch];
    chunk_start_[ch] = {static_cast<std::uint32_t>(weighted_rows_.size()), static_cast<std::uint32_t>(single_node_.size())};
    std::copy(part.kinds.begin(), part.kinds.end(), kind_.begin() + ch * kChunk);
    for (const std::uint32_t s : part.sizes) offsets_.push_back(offsets_.back() + s);
    terms_.insert(terms_.end(), part.terms.begin(), part.terms.end());
    group_.insert(group_.end(), part.group.begin(), part.group.end());
    weighted_rows_.insert(weighted_rows_.end(), part.weighted.begin(), part.weighted.end());
    single_node_.insert(single_node_.end(), part.single.begin(), part.single.end());
    generic_.insert(generic_.end(), part.generic.begin(), part.generic.end());
    part = Rows{};
  }
  count_rows();
}

void GroupedDeformer::count_rows() {
  counts_ = {};
  for (std::size_t v = 0; v < kind_.size(); ++v) {
    const Kind k = kind_[v];
    if (k == Kind::Weighted) counts_.weighted_terms += offsets_[v + 1] - offsets_[v];
    counts_.grouped += k == Kind::Grouped || k == Kind::Single;
    counts_.weighted += k == Kind::Weighted;
    counts_.generic += k == Kind::Generic;
    counts_.fixed += k == Kind::Fixed;
  }
  counts_.terms = terms_.size();
}

bool GroupedDeformer::update(const Deformer& deformer, std::span<const int> group_of_control, int group_count,
                             std::span<const int> node_of_old, std::span<const int> vertices) {
  const std::size_t n = rest_.size();
  if (deformer.vertex_count() != n) throw std::invalid_argument("GroupedDeformer::update: another mesh");
  if (node_of_old.size() != node_rest_.size())
    throw std::invalid_argument("GroupedDeformer::update: expected " + std::to_string(node_rest_.size()) + " old nodes, got " +
                                std::to_string(node_of_old.size()));
  const int nodes = static_cast<int>(deformer.nodes().size());
  for (const int j : node_of_old)
    if (j < -1 || j >= nodes) throw std::invalid_argument("GroupedDeformer::update: node " + std::to_string(j) + " out of range");
  for (std::size_t k = 0; k < vertices.size(); ++k)
    if (vertices[k] < 0 || static_cast<std::size_t>(vertices[k]) >= n || (k && vertices[k] <= vertices[k - 1]))
      throw std::invalid_argument("GroupedDeformer::update: vertices must be sorted, unique and in the mesh");
  const std::vector<int> old_group_of_node = group_of_node_;
  const int old_group_count = group_count_;
  set_nodes(deformer, group_of_control, group_count);

  // Old group -> new group, from the nodes both have; it must be one to one.
  std::vector<int> group_map(old_group_count + 1, -1), back(group_count + 1, -1);
  bool renumbered = true, nodes_same = static_cast<int>(node_of_old.size()) == nodes;
  for (std::size_t i = 0; i < node_of_old.size(); ++i) {
    const int j = node_of_old[i];
    nodes_same = nodes_same && j == static_cast<int>(i);
    if (j < 0) continue;
    const int a = old_group_of_node[i], b = group_of_node_[j];
    if (group_map[a] < 0 && back[b] < 0) {
      group_map[a] = b, back[b] = a;
    } else if (group_map[a] != b || back[b] != a) {
      renumbered = false;
    }
  }
  if (!renumbered) {
    freeze_all(deformer);
    return true;
  }
  bool groups_same = true;
  for (std::size_t a = 0; a < group_map.size(); ++a) groups_same = groups_same && (group_map[a] < 0 || group_map[a] == static_cast<int>(a));
  if (vertices.empty() && nodes_same && groups_same) return false;

  // The changed rows, frozen in parallel in blocks.
  const std::size_t blocks = (vertices.size() + kChunk - 1) / kChunk;
  std::vector<Rows> fresh(blocks);
  deformer.run_in_arena([&] {
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
      for (std::size_t k = b * kChunk; k < std::min(vertices.size(), (b + 1) * kChunk); ++k) freeze_row(deformer, vertices[k], fresh[b]);
    });
  });

  // The rows merged in vertex order: the changed ones from `fresh`, the others renumbered.
  std::vector<std::uint32_t> offsets;
  offsets.reserve(n + 1);
  offsets.push_back(0);
  std::vector<Term> terms;
  std::vector<std::uint16_t> group;
  std::vector<WeightedRow> weighted;
  std::vector<std::uint32_t> single;
  std::vector<int> generic;
  std::vector<ChunkStart> chunk_start;
  chunk_start.reserve(chunk_start_.size());
  std::size_t total = terms_.size();
  for (const Rows& r : fresh) total += r.terms.size();
  for (const int v : vertices) total -= offsets_[v + 1] - offsets_[v];
  terms.reserve(total), group.reserve(total);
  weighted.reserve(weighted_rows_.size() + vertices.size()), single.reserve(single_node_.size() + vertices.size());
  generic.reserve(generic_.size() + vertices.size());
  std::size_t next = 0, ow = 0, os = 0;  // cursors: into `vertices`, the old weighted rows, the old Single rows
  std::size_t fb = 0, fk = 0, ft = 0, fw = 0, fs = 0;  // into `fresh`: block, row, term, weighted row, Single row
  bool stale = false;  // a kept row names a removed node or group
  const auto node_now = [&](std::uint32_t old) {
    const int j = node_of_old[old];
    stale = stale || j < 0;
    return static_cast<std::uint32_t>(std::max(j, 0));
  };
  for (std::size_t v = 0; v < n; ++v) {
    if (v % kChunk == 0) chunk_start.push_back({static_cast<std::uint32_t>(weighted.size()), static_cast<std::uint32_t>(single.size())});
    const Kind old = kind_[v];
    if (next < vertices.size() && static_cast<std::size_t>(vertices[next]) == v) {
      ++next;
      ow += old == Kind::Weighted, os += old == Kind::Single;
      if (fk == fresh[fb].kinds.size()) ++fb, fk = ft = fw = fs = 0;
      const Rows& r = fresh[fb];
      const Kind kind = r.kinds[fk];
      const std::uint32_t size = r.sizes[fk++];
      terms.insert(terms.end(), r.terms.begin() + ft, r.terms.begin() + ft + size);
      group.insert(group.end(), r.group.begin() + ft, r.group.begin() + ft + size);
      ft += size;
      if (kind == Kind::Weighted) weighted.push_back(r.weighted[fw++]);
      if (kind == Kind::Single) single.push_back(r.single[fs++]);
      if (kind == Kind::Generic) generic.push_back(static_cast<int>(v));
      kind_[v] = kind;
    } else {
      const std::uint32_t begin = offsets_[v], end = offsets_[v + 1];
      terms.insert(terms.end(), terms_.begin() + begin, terms_.begin() + end);
      for (std::uint32_t e = begin; e < end; ++e) {
        const int g = group_map[group_[e]];
        stale = stale || g < 0;
        group.push_back(static_cast<std::uint16_t>(std::max(g, 0)));
      }
      if (old == Kind::Weighted) {
        WeightedRow w = weighted_rows_[ow++];
        w.node = node_now(w.node);
        stale = stale || !weighted_[w.node];
        weighted.push_back(w);
      }
      if (old == Kind::Single) single.push_back(node_now(single_node_[os++]));
      if (old == Kind::Generic) generic.push_back(static_cast<int>(v));
    }
    offsets.push_back(static_cast<std::uint32_t>(terms.size()));
  }
  if (stale) {  // the edits changed rows they did not list
    freeze_all(deformer);
    return true;
  }
  offsets_ = std::move(offsets), terms_ = std::move(terms), group_ = std::move(group), weighted_rows_ = std::move(weighted),
  single_node_ = std::move(single), generic_ = std::move(generic), chunk_start_ = std::move(chunk_start);
  count_rows();
  return false;
}

std::size_t GroupedDeformer::bytes() const {
  return rest_.capacity() * sizeof(glm::dvec3) + offsets_.capacity() * sizeof(std::uint32_t) + kind_.capacity() * sizeof(Kind) +
         terms_.capacity() * sizeof(Term) + group_.capacity() * sizeof(std::uint16_t) +
         weighted_rows_.capacity() * sizeof(WeightedRow) + single_node_.capacity() * sizeof(std::uint32_t) +
         chunk_start_.capacity() * sizeof(ChunkStart) + generic_.capacity() * sizeof(int);
}

void GroupedDeformer::deform_chunk(std::size_t ch, const GroupFrame* frames, const GroupMotion* motions,
                                   const double* node_weights, const glm::dvec3* node_posed, glm::dvec3* out) const {
  static_assert(sizeof(Term) == 4 * sizeof(float));
  const ChunkView c{ch * kChunk,
                    std::min(rest_.size(), (ch + 1) * kChunk),
                    offsets_.data(),
                    kind_.data(),
                    reinterpret_cast<const float*>(terms_.data()),
                    group_.data(),
                    rest_.data(),
                    single_node_.data() + chunk_start_[ch].single,
                    node_rest_.data(),
                    node_posed,
                    group_of_node_.data(),
                    weighted_rows_.data() + chunk_start_[ch].weighted,
                    frames,
                    motions,
                    node_weights};
  run_chunk(c, out);
}

ControlPose GroupedDeformer::control_pose(const Deformer& deformer, std::span<const GroupMotion> motions,
                                          std::span<const double> weights) const {
  ControlPose pose;
  pose.positions.resize(control_count_);
  pose.jacobians.resize(control_count_);
  pose.weights.assign(weights.begin(), weights.end());
  for (std::size_t k = 0; k < control_count_; ++k) {
    const GroupMotion& m = motions[group_of_node_[cage_count_ + k]];
    pose.positions[k] = m.rotation * deformer.controls()[k].rest + m.translation;
    pose.jacobians[k] = m.rotation;
  }
  return pose;
}

void GroupedDeformer::deform(const Deformer& deformer, std::span<const GroupMotion> motions, std::span<const double> weights,
                             std::span<glm::dvec3> out) const {
  deform(deformer, motions, weights, nullptr, out);
}

void GroupedDeformer::deform(const Deformer& deformer, std::span<const GroupMotion> motions, std::span<const double> weights,
                             const ControlPose* pose, std::span<glm::dvec3> out) const {
  if (deformer.vertex_count() != rest_.size() || deformer.control_count() != control_count_)
    throw std::invalid_argument("GroupedDeformer::deform: not the Deformer it was frozen from");
  if (motions.size() != static_cast<std::size_t>(group_count_))
    throw InputError("expected " + std::to_string(group_count_) + " group motions, got " + std::to_string(motions.size()));
  if (!weights.empty() && weights.size() != control_count_)
    throw InputError("expected " + std::to_string(control_count_) + " weights, got " + std::to_string(weights.size()));
  if (out.size() != rest_.size())
    throw InputError("output has " + std::to_string(out.size()) + " vertices, the mesh " + std::to_string(rest_.size()));
  std::vector<GroupMotion> all(motions.begin(), motions.end());
  all.push_back({});  // the cage
  std::vector<double> node_weights(node_rest_.size(), 1.0);
  bool general = false;  // a weight the rows did not expect: every row takes the Deformer's path
  for (std::size_t k = 0; k < control_count_; ++k) {
    const double w = weights.empty() ? deformer.controls()[k].weight : weights[k];
    if (!(std::isfinite(w) && w > 0)) throw InputError("weight of control point " + std::to_string(k) + " must be a finite number > 0");
    node_weights[cage_count_ + k] = w;
    general = general || (w != 1.0 && !weighted_[cage_count_ + k]);
  }
  std::vector<GroupFrame> frames(all.size());
  for (std::size_t b = 0; b < all.size(); ++b) {
    const glm::dmat3& R = all[b].rotation;
    if (!is_finite(all[b].translation)) throw InputError("group " + std::to_string(b) + "'s motion is not finite");
    const glm::dvec3 t = R * origin_ - origin_ + all[b].translation;
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) frames[b].row[r][col] = float(R[col][r] - (col == r ? 1.0 : 0.0));  // glm: [column][row]
      frames[b].row[r][3] = float(t[r]);
    }
  }
  if (general) return deformer.deform(pose ? *pose : control_pose(deformer, motions, weights), out);
  std::vector<glm::dvec3> node_posed;
  if (pose) {
    node_posed = node_rest_;
    for (std::size_t k = 0; k < control_count_; ++k) node_posed[cage_count_ + k] = pose->positions[k];
  }
  const std::size_t chunks = chunk_start_.size();
  deformer.run_in_arena([&] {
    tbb::parallel_for(std::size_t(0), chunks,
                      [&](std::size_t ch) { deform_chunk(ch, frames.data(), all.data(), node_weights.data(), pose ? node_posed.data() : nullptr, out.data()); });
  });
  if (!generic_.empty()) deformer.deform_vertices(pose ? *pose : control_pose(deformer, motions, weights), generic_, out);
}

std::optional<std::vector<GroupMotion>> GroupedDeformer::motions_of(const Deformer& deformer, const ControlPose& pose) const {
  if (pose.positions.size() != control_count_ || pose.jacobians.size() != control_count_) return std::nullopt;
  std::vector<GroupMotion> motions(group_count_);
  const auto& controls = deformer.controls();
  for (int g = 0; g < group_count_; ++g) {
    const int k = first_of_group_[g];
    if (k < 0) continue;
    if (!pose.jacobians[k]) return std::nullopt;
    motions[g].rotation = *pose.jacobians[k];
    motions[g].translation = pose.positions[k] - motions[g].rotation * controls[k].rest;
  }
  const double tolerance = 1e-9 * size_;
  for (std::size_t k = 0; k < control_count_; ++k) {
    const GroupMotion& m = motions[group_of_node_[cage_count_ + k]];
    if (!pose.jacobians[k] || !(*pose.jacobians[k] == m.rotation)) return std::nullopt;
    if (!(glm::distance(pose.positions[k], m.rotation * controls[k].rest + m.translation) <= tolerance)) return std::nullopt;
  }
  return motions;
}

bool GroupedDeformer::deform(const Deformer& deformer, const ControlPose& pose, std::span<glm::dvec3> out) const {
  const auto motions = motions_of(deformer, pose);
  if (!motions) {
    deformer.deform(pose, out);
    return false;
  }
  deform(deformer, *motions, pose.weights, &pose, out);
  return true;
}

}  // namespace handrig
