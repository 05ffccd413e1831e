#include "rig/autorig_repair.h"

#include <algorithm>
#include <optional>

#include <tbb/parallel_for.h>

#include "dffd/error.h"
#include "rig/spacing_grid.h"

namespace handrig {
namespace {

int parent_of(const Skeleton& s, int j) { return j < 0 ? -2 : s.joint(j).parent; }

bool palm_metacarpal(const Skeleton& s, int j, const std::string& thumb) {
  return j >= 0 && s.depth(j) == 1 && s.joint(j).name != thumb;
}

/// Per control point, the joints that move it (empty: none).
std::vector<std::vector<int>> point_joints(const PointMotions& motions) {
  std::vector<std::vector<int>> out;
  out.reserve(motions.motions.size());
  for (const PointMotion& m : motions.motions) out.push_back(m.role == PointMotion::Role::Still ? std::vector<int>{} : m.joints);
  return out;
}

}  // namespace

bool link_allowed(const Skeleton& skeleton, int owner, std::span<const int> joints, const std::string& thumb_metacarpal) {
  const auto one = [&](int j) {
    return j == owner || parent_of(skeleton, owner) == j || parent_of(skeleton, j) == owner ||
           (palm_metacarpal(skeleton, owner, thumb_metacarpal) && palm_metacarpal(skeleton, j, thumb_metacarpal));
  };
  if (joints.empty()) return one(-1);
  return std::any_of(joints.begin(), joints.end(), one);
}

std::vector<char> beyond_the_webs(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const BoneLayout& bones) {
  std::vector<char> out(rest.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rest.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      const int o = bones.owner[v];
      if (o < 0 || skeleton.depth(o) < 2) continue;
      if (skeleton.depth(o) >= 3) {
        out[v] = 1;
        continue;
      }
      const glm::dvec3 c = skeleton.joint(o).center, d = bones.tips[o] - c;
      out[v] = glm::dot(rest[v] - c, d) > 0.5 * glm::dot(d, d);
    }
  });
  return out;
}

std::vector<CrossingLink> crossing_links(const Rig& rig, const PointMotions& motions, const Deformer& deformer,
                                         std::span<const int> owner, std::span<const char> checked) {
  const std::vector<std::vector<int>> joints = point_joints(motions);
  const int cage = deformer.cage_count();
  const int vertices = static_cast<int>(deformer.vertex_count());
  const auto bad = [&](int v, int node) {
    static const std::vector<int> none;
    const std::vector<int>& j = node < cage ? none : joints[node - cage];
    return !link_allowed(rig.skeleton, owner[v], j);
  };
  std::vector<char> flagged(vertices, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, vertices, 4096), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v < r.end(); ++v) {
      if (deformer.binding(v) != VertexBinding::Free || (!checked.empty() && !checked[v])) continue;
      for (const NeighborWeight& n : deformer.row(v))
        if (n.u > 0 && bad(v, n.id)) {
          flagged[v] = 1;
          break;
        }
    }
  });
  std::vector<CrossingLink> links;
  for (int v = 0; v < vertices; ++v)
    if (flagged[v])
      for (const NeighborWeight& n : deformer.row(v))
        if (n.u > 0 && bad(v, n.id)) links.push_back({v, n.id});
  return links;
}

RepairResult repair_crossing_links(Rig& rig, std::span<const glm::dvec3> rest, const BoneLayout& bones, double step,
                                   int max_rounds, int threads) {
  if (!(step > 0)) throw InputError("repair_crossing_links: the step must be positive");
  DffdOptions options = rig.dffd;
  options.threads = threads;
  // Only the vertices beyond the webs are frozen, with the mesh's extreme vertices so that the cage
  // (the box of the mesh and the points) is the one of the whole skin, and without the vertices
  // bound to constraint points: their rows are what a freeze of the whole skin gives them.
  const std::vector<char> beyond = beyond_the_webs(rest, rig.skeleton, bones);
  std::vector<char> bound(rest.size(), 0);
  for (const RigPoint& p : rig.points)
    if (p.vertex && *p.vertex >= 0 && static_cast<std::size_t>(*p.vertex) < rest.size()) bound[*p.vertex] = 1;
  std::vector<int> full_of;  // subset vertex -> vertex
  std::vector<char> extreme(rest.size(), 0);
  for (int a = 0; a < 3; ++a) {
    const auto [lo, hi] = std::minmax_element(rest.begin(), rest.end(), [&](const glm::dvec3& p, const glm::dvec3& q) { return p[a] < q[a]; });
    extreme[lo - rest.begin()] = extreme[hi - rest.begin()] = 1;
  }
  std::vector<glm::dvec3> sub_rest;
  std::vector<int> owner;
  std::vector<char> checked;
  for (std::size_t v = 0; v < rest.size(); ++v)
    if ((beyond[v] && !bound[v]) || extreme[v]) {
      full_of.push_back(static_cast<int>(v));
      sub_rest.push_back(rest[v]);
      owner.push_back(bones.owner[v]);
      checked.push_back(beyond[v] && !bound[v]);
    }
  const auto nodes_of = [&] {
    std::vector<ControlPoint> controls = rig.control_points();
    for (ControlPoint& c : controls)
      if (c.vertex) c.vertex.reset(), c.kind = PointKind::Standard;
    return controls;
  };
  std::optional<Deformer> deformer;
  deformer.emplace(sub_rest, nodes_of(), options);
  RepairResult result;
  const int cage = deformer->cage_count();
  const auto wrinkle_of = [&](int j) -> Wrinkle* {
    const auto w = std::find_if(rig.wrinkles.begin(), rig.wrinkles.end(), [&](const Wrinkle& w) { return w.joint == rig.skeleton.joint(j).name; });
    return w == rig.wrinkles.end() ? nullptr : &*w;
  };
  for (int round = 0; round < max_rounds; ++round) {
    const PointMotions motions = assign_point_motions(rig);
    const std::vector<CrossingLink> links = crossing_links(rig, motions, *deformer, owner, checked);
    if (round == 0) result.links_before = links.size();
    result.links_after = links.size();
    if (links.empty()) break;
    result.rounds = round + 1;
    SpacingGrid added(step);
    int next_id = 0;
    for (const RigPoint& p : rig.points) next_id = std::max(next_id, p.id + 1);
    std::vector<RepairedLink> this_round;
    std::vector<RigPoint> points;
    for (const CrossingLink& link : links) {
      const glm::dvec3 x = sub_rest[link.vertex];
      const glm::dvec3 d = deformer->nodes()[link.node] - x;
      const double far = glm::length(d);
      if (!(far > 0)) continue;
      const double s = std::min(0.5 * far, step);
      const glm::dvec3 q = x + d * (s / far);
      const int o = owner[link.vertex];
      if (o >= 0 && !wrinkle_of(o)) continue;  // a joint without a wrinkle (none moves its points)
      if (added.any_within(q, 0.5 * s)) continue;
      added.add(q);
      const int id = next_id++;
      points.push_back({id, PointKind::Standard, q, 1.0, {}, {}, {}});
      this_round.push_back({id, o >= 0 ? rig.skeleton.joint(o).name : "", full_of[link.vertex],
                            link.node < cage ? -1 : rig.points[link.node - cage].id});
    }
    for (std::size_t k = 0; k < points.size(); ++k) {
      rig.points.push_back(points[k]);
      if (const int o = bones.owner[this_round[k].vertex]; o >= 0) wrinkle_of(o)->influenced_points.push_back(points[k].id);
      result.added.push_back(this_round[k]);
    }
    // One freeze a round: as fast as thousands of local edits on a small mesh, much faster on a big one.
    deformer.reset();
    deformer.emplace(sub_rest, nodes_of(), options);
    if (round + 1 == max_rounds) result.links_after = crossing_links(rig, assign_point_motions(rig), *deformer, owner, checked).size();
  }
  return result;
}

}  // namespace handrig
