#include "bake/skin_fit.h"

#include <algorithm>
#include <numeric>

#include "bake/simplex_least_squares.h"

namespace handrig {
namespace {

void add_prior(VertexCandidates& c, int joint, double u) {
  const auto it = std::find(c.joints.begin(), c.joints.end(), joint);
  if (it == c.joints.end()) {
    c.joints.push_back(joint);
    c.prior.push_back(u);
  } else {
    c.prior[it - c.joints.begin()] += u;
  }
}

/// Minimiser with only the candidates in `keep` allowed (others 0); full-size result.
std::vector<double> solve_subset(std::span<const double> G, std::span<const double> h, const std::vector<int>& keep) {
  const std::size_t m = h.size(), p = keep.size();
  std::vector<double> g(p * p), r(p);
  for (std::size_t a = 0; a < p; ++a) {
    r[a] = h[keep[a]];
    for (std::size_t b = 0; b < p; ++b) g[a * p + b] = G[keep[a] * m + keep[b]];
  }
  const std::vector<double> w = simplex_least_squares(g, r);
  std::vector<double> out(m, 0.0);
  for (std::size_t a = 0; a < p; ++a) out[keep[a]] = w[a];
  return out;
}

}  // namespace

std::vector<VertexCandidates> candidate_joints(const RigDeformer& rig) {
  const Deformer& d = rig.deformer();
  const Skeleton& skeleton = rig.rig().skeleton;
  const std::vector<PointMotion>& motions = rig.motions().motions;
  std::vector<VertexCandidates> out(d.vertex_count());
  for (std::size_t v = 0; v < out.size(); ++v) {
    VertexCandidates& c = out[v];
    if (d.binding(static_cast<int>(v)) == VertexBinding::Outside) {
      add_prior(c, -1, 1);
      continue;
    }
    for (const NeighborWeight& n : d.row(static_cast<int>(v))) {
      const int k = n.id - d.cage_count();
      if (k < 0 || motions[k].role == PointMotion::Role::Still) {
        add_prior(c, -1, n.u);
        continue;
      }
      const PointMotion& m = motions[k];
      const double share = n.u / static_cast<double>(m.joints.size());
      for (const int j : m.joints) {
        if (m.role == PointMotion::Role::Line) {
          add_prior(c, j, share / 2);
          add_prior(c, skeleton.joint(j).parent, share / 2);
        } else {
          add_prior(c, j, share);
        }
      }
    }
    if (c.joints.empty()) add_prior(c, -1, 1);
    const double total = std::accumulate(c.prior.begin(), c.prior.end(), 0.0);
    for (double& p : c.prior) p = total > 0 ? p / total : 1.0 / static_cast<double>(c.prior.size());
  }
  return out;
}

SkinFit::SkinFit(std::span<const glm::dvec3> rest, std::vector<VertexCandidates> candidates, double size)
    : rest_(rest.begin(), rest.end()), candidates_(std::move(candidates)), size_(size) {
  offsets_.resize(candidates_.size() + 1, 0);
  for (std::size_t v = 0; v < candidates_.size(); ++v)
    offsets_[v + 1] = offsets_[v] + candidates_[v].joints.size() * candidates_[v].joints.size();
  gram_.assign(offsets_.back(), 0.0);
}

void SkinFit::add_pose(const std::vector<Rigid>& world, std::span<const glm::dvec3> target) {
  std::vector<glm::dvec3> d;
  for (std::size_t v = 0; v < rest_.size(); ++v) {
    const std::vector<int>& joints = candidates_[v].joints;
    const std::size_t m = joints.size();
    d.resize(m);
    for (std::size_t k = 0; k < m; ++k) d[k] = (joints[k] < 0 ? rest_[v] : world[joints[k]](rest_[v])) - target[v];
    double* g = gram_.data() + offsets_[v];
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b) g[a * m + b] += glm::dot(d[a], d[b]);
  }
  ++poses_;
}

BakedWeights SkinFit::solve(int influences) const {
  BakedWeights out;
  out.influences = influences;
  const std::size_t n = static_cast<std::size_t>(influences);
  out.joints.assign(rest_.size() * n, -1);
  out.weights.assign(rest_.size() * n, 0.0);
  const double floor = 1e-12 * size_ * size_ * std::max(poses_, 1);
  for (std::size_t v = 0; v < rest_.size(); ++v) {
    const VertexCandidates& c = candidates_[v];
    const std::size_t m = c.joints.size();
    std::vector<double> G(gram_.begin() + offsets_[v], gram_.begin() + offsets_[v + 1]);
    double trace = 0;
    for (std::size_t a = 0; a < m; ++a) trace += G[a * m + a];
    const double eps = 1e-6 * trace / static_cast<double>(m) + floor;
    std::vector<double> h(m);
    for (std::size_t a = 0; a < m; ++a) {
      G[a * m + a] += eps;
      h[a] = eps * c.prior[a];
    }
    std::vector<int> all(m);
    std::iota(all.begin(), all.end(), 0);
    std::vector<double> w = solve_subset(G, h, all);
    std::vector<int> used;
    for (std::size_t a = 0; a < m; ++a)
      if (w[a] > 0) used.push_back(static_cast<int>(a));
    if (used.size() > n) {
      std::sort(used.begin(), used.end(), [&](int a, int b) { return w[a] > w[b]; });
      used.resize(n);
      w = solve_subset(G, h, used);
    }
    std::size_t slot = 0;
    for (std::size_t a = 0; a < m && slot < n; ++a)
      if (w[a] > 0) {
        out.joints[v * n + slot] = c.joints[a];
        out.weights[v * n + slot] = w[a];
        ++slot;
      }
    double total = 0;
    for (std::size_t s = 0; s < n; ++s) total += out.weights[v * n + s];
    for (std::size_t s = 0; s < n; ++s) out.weights[v * n + s] /= total;
  }
  return out;
}

}  // namespace handrig
