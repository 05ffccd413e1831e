#include "rig/digit_gap_layers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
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

std::vector<GapLayerPoint> digit_gap_layers(const Mesh& mesh, std::span<const glm::dvec3> normals, const BoneLayout& bones,
                                            const std::vector<int>& digit, const DigitGaps& gaps,
                                            const GapLayerOptions& options, const MeshInsideTest* inside_test) {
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
  std::optional<MeshInsideTest> own;
  const MeshInsideTest& inside = inside_test ? *inside_test : own.emplace(mesh);
  std::unordered_map<int, SpacingGrid> taken;  // per digit
  const double cell = options.spacing * options.reach;
  std::vector<GapLayerPoint> out;
  // Whether a candidate may take a point apart from the spacing (its own digit's skin the nearest,
  // outside the skin) does not depend on the points taken: asked in parallel for a batch at a time
  // of those the points taken before the batch leave free, then the batch is walked in order.
  // The result is the one of a walk in order asking each candidate in turn.
  constexpr std::size_t kBatch = 256;
  const auto place = [&](const Candidate& c) { return c.skin + c.normal * (options.fraction * c.gap); };
  std::vector<char> fits(kBatch);
  for (std::size_t first = 0; first < order.size(); first += kBatch) {
    const std::size_t last = std::min(order.size(), first + kBatch);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(first, last, 8), [&](const tbb::blocked_range<std::size_t>& r) {
      std::vector<int> near;
      for (std::size_t i = r.begin(); i < r.end(); ++i) {
        const Candidate& c = candidates[order[i]];
        const glm::dvec3 p = place(c);
        fits[i - first] = 0;
        if (const auto grid = taken.find(c.digit); grid != taken.end() && grid->second.any_within(p, options.spacing * c.gap)) continue;
        // Its own digit's skin must be the nearest: a normal that leans over another digit is no use.
        near.clear();
        index.in_ball(p, c.gap * c.gap, near);
        double nearest = INFINITY;
        int nearest_digit = -1;
        for (const int k : near)
          if (const double d = glm::distance(p, skin_positions[k]); d < nearest) nearest = d, nearest_digit = digit[skin[k]];
        fits[i - first] = nearest_digit == c.digit && !inside.contains(p);
      }
    });
    for (std::size_t i = first; i < last; ++i) {
      const Candidate& c = candidates[order[i]];
      const glm::dvec3 p = place(c);
      SpacingGrid& grid = taken.try_emplace(c.digit, cell).first->second;
      if (!fits[i - first] || grid.any_within(p, options.spacing * c.gap)) continue;
      grid.add(p);
      out.push_back({p, c.joint, c.gap, c.across});
    }
  }
  return out;
}

}  // namespace handrig
