#include "rig/digit_gap_layers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include <tbb/parallel_for.h>

#include "dffd/vertex_index.h"
#include "mesh/mesh_queries.h"
#include "rig/spacing_grid.h"

namespace handrig {
namespace {

/// A place a layer point may go: on skin of `digit`, whose bone is `joint`, with its gap.
struct Candidate {
  glm::dvec3 skin, normal;
  int digit, joint;
  double gap;
  int across;
};

}  // namespace

std::vector<int> vertex_digits(const Skeleton& skeleton, const BoneLayout& bones, const std::string& thumb_metacarpal) {
  const int n = static_cast<int>(skeleton.size());
  std::vector<int> of_joint(n, -1);
  for (int j = 0; j < n; ++j) {
    if (skeleton.depth(j) == 1) of_joint[j] = skeleton.joint(j).name == thumb_metacarpal ? j : skeleton.joint(j).parent;
    if (skeleton.depth(j) < 2) continue;
    int a = j;
    while (skeleton.depth(a) > 1) a = skeleton.joint(a).parent;
    of_joint[j] = a;
  }
  std::vector<int> digit(bones.owner.size(), -1);
  for (std::size_t v = 0; v < digit.size(); ++v)
    if (bones.owner[v] >= 0) digit[v] = of_joint[bones.owner[v]];
  return digit;
}

DigitGaps digit_gaps(std::span<const glm::dvec3> positions, const std::vector<int>& digit, double cap) {
  DigitGaps gaps{std::vector<double>(positions.size(), cap), std::vector<int>(positions.size(), -1)};
  // Each digit's skin in a dense grid of cubes a third of `cap` wide over the skin's box; a vertex
  // looks at the other digits' cubes shell by shell outwards and stops once no nearer one can be.
  std::vector<int> digits;
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (digit[v] >= 0) {
      lo = glm::min(lo, positions[v]), hi = glm::max(hi, positions[v]);
      if (std::find(digits.begin(), digits.end(), digit[v]) == digits.end()) digits.push_back(digit[v]);
    }
  if (digits.size() < 2 || !(cap > 0)) return gaps;
  std::sort(digits.begin(), digits.end());
  double cell = cap / 3;
  const auto cells_along = [&](double c, int a) { return static_cast<long>(std::floor((hi[a] - lo[a]) / c)) + 1; };
  while (cells_along(cell, 0) * cells_along(cell, 1) * cells_along(cell, 2) > (1L << 22)) cell *= 2;
  const long n[3] = {cells_along(cell, 0), cells_along(cell, 1), cells_along(cell, 2)};
  const long cells = n[0] * n[1] * n[2];
  const auto coordinates = [&](const glm::dvec3& p) {
    std::array<long, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<long>(std::floor((p[a] - lo[a]) / cell)), 0L, n[a] - 1);
    return c;
  };
  const auto slot = [&](std::size_t d, long cell_index) { return static_cast<long>(d) * cells + cell_index; };
  const auto rank = [&](int d) { return static_cast<std::size_t>(std::lower_bound(digits.begin(), digits.end(), d) - digits.begin()); };
  // Compressed lists: per (digit, cube) a range of vertices, in vertex order.
  std::vector<int> start(digits.size() * cells + 1, 0), entries;
  std::vector<long> slot_of(positions.size(), -1);
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (digit[v] >= 0) {
      const auto c = coordinates(positions[v]);
      slot_of[v] = slot(rank(digit[v]), (c[0] * n[1] + c[1]) * n[2] + c[2]);
      ++start[slot_of[v] + 1];
    }
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  entries.resize(start.back());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (slot_of[v] >= 0) entries[fill[slot_of[v]]++] = static_cast<int>(v);
  const long shells = static_cast<long>(std::ceil(cap / cell));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      if (digit[v] < 0) continue;
      const glm::dvec3& x = positions[v];
      const auto c = coordinates(x);
      double best = cap;
      int across = -1;
      for (long s = 0; s <= shells; ++s) {
        if (s > 0 && best <= static_cast<double>(s - 1) * cell) break;  // every cube of this shell is farther
        for (long dx = -s; dx <= s; ++dx)
          for (long dy = -s; dy <= s; ++dy)
            for (long dz = -s; dz <= s; ++dz) {
              if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != s) continue;
              const long i = c[0] + dx, j = c[1] + dy, k = c[2] + dz;
              if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) continue;
              const long index = (i * n[1] + j) * n[2] + k;
              for (std::size_t d = 0; d < digits.size(); ++d) {
                if (digits[d] == digit[v]) continue;
                for (int e = start[slot(d, index)]; e < start[slot(d, index) + 1]; ++e) {
                  const int u = entries[e];
                  const double dist = glm::distance(x, positions[u]);
                  if (dist < best || (dist == best && across >= 0 && u < across)) best = dist, across = u;
                }
              }
            }
      }
      gaps.gap[v] = best;
      gaps.across[v] = across;
    }
  });
  return gaps;
}

std::vector<GapLayerPoint> digit_gap_layers(const Mesh& mesh, std::span<const glm::dvec3> normals, const BoneLayout& bones,
                                            const std::vector<int>& digit, const DigitGaps& gaps,
                                            const GapLayerOptions& options) {
  const auto& x = mesh.positions;
  // Skin that faces its gap across air; where the nearest other digit lies along the skin (the webs)
  // there is no gap to fill.
  std::vector<bool> faces(x.size());
  for (std::size_t v = 0; v < x.size(); ++v)
    faces[v] = digit[v] >= 0 && gaps.across[v] >= 0 && gaps.gap[v] < options.reach && gaps.gap[v] > options.min_gap &&
               glm::dot(normals[v], glm::normalize(x[gaps.across[v]] - x[v])) > options.facing;
  std::vector<Candidate> candidates;
  for (std::size_t v = 0; v < x.size(); ++v)
    if (faces[v]) candidates.push_back({x[v], normals[v], digit[v], bones.owner[v], gaps.gap[v], gaps.across[v]});
  for (const auto& t : mesh.triangles) {
    if (!faces[t[0]] || !faces[t[1]] || !faces[t[2]] || digit[t[0]] != digit[t[1]] || digit[t[0]] != digit[t[2]]) continue;
    const double gap = (gaps.gap[t[0]] + gaps.gap[t[1]] + gaps.gap[t[2]]) / 3;
    if (gap >= options.reach || gap <= options.min_gap) continue;
    const glm::dvec3 n = glm::normalize(glm::cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]));
    candidates.push_back({(x[t[0]] + x[t[1]] + x[t[2]]) * (1.0 / 3.0), n, digit[t[0]], bones.owner[t[0]], gap, gaps.across[t[0]]});
  }
  // Narrowest first, so the tight places get the dense points and the wider ones fill in around.
  std::vector<int> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return candidates[a].gap < candidates[b].gap; });

  std::vector<int> skin;  // digit skin vertices; the index's numbers refer to this list
  std::vector<glm::dvec3> skin_positions;
  for (std::size_t v = 0; v < x.size(); ++v)
    if (digit[v] >= 0) skin.push_back(static_cast<int>(v)), skin_positions.push_back(x[v]);
  const VertexIndex index(skin_positions);
  const MeshInsideTest inside(mesh);
  std::unordered_map<int, SpacingGrid> taken;  // per digit
  const double cell = options.spacing * options.reach;
  std::vector<GapLayerPoint> out;
  std::vector<int> near;
  for (const int i : order) {
    const Candidate& c = candidates[i];
    const glm::dvec3 p = c.skin + c.normal * (options.fraction * c.gap);
    const double r = options.spacing * c.gap;
    SpacingGrid& grid = taken.try_emplace(c.digit, cell).first->second;
    if (grid.any_within(p, r)) continue;
    // Its own digit's skin must be the nearest: a normal that leans over another digit is no use.
    near.clear();
    index.in_ball(p, c.gap * c.gap, near);
    double nearest = INFINITY;
    int nearest_digit = -1;
    for (const int k : near)
      if (const double d = glm::distance(p, skin_positions[k]); d < nearest) nearest = d, nearest_digit = digit[skin[k]];
    if (nearest_digit != c.digit || inside.contains(p)) continue;
    grid.add(p);
    out.push_back({p, c.joint, c.gap, c.across});
  }
  return out;
}

}  // namespace handrig
