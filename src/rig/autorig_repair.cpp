#include "rig/autorig_repair.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>
#include <unordered_set>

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

namespace {

/// The repair pass's working state: the subset of the skin it freezes, the rig, the deformer.
class Repair {
 public:
  Repair(Rig& rig, std::span<const glm::dvec3> rest, const BoneLayout& bones, double step, int threads)
      : rig_(rig), bones_(bones), step_(step) {
    options_ = rig.dffd;
    options_.threads = threads;
    // The free vertices are frozen (those bound to constraint points have the rows a freeze of
    // the whole skin gives them), with the mesh's extreme vertices so that the cage (the box of the
    // mesh and the points) is the one of the whole skin. Links are cut for the vertices beyond the
    // webs; every free vertex guards against the points added.
    const std::vector<char> beyond = beyond_the_webs(rest, rig.skeleton, bones);
    std::vector<char> bound(rest.size(), 0);
    for (const RigPoint& p : rig.points)
      if (p.vertex && *p.vertex >= 0 && static_cast<std::size_t>(*p.vertex) < rest.size()) bound[*p.vertex] = 1;
    std::vector<char> extreme(rest.size(), 0);
    for (int a = 0; a < 3; ++a) {
      const auto [lo, hi] = std::minmax_element(rest.begin(), rest.end(), [&](const glm::dvec3& p, const glm::dvec3& q) { return p[a] < q[a]; });
      extreme[lo - rest.begin()] = extreme[hi - rest.begin()] = 1;
    }
    for (std::size_t v = 0; v < rest.size(); ++v)
      if (!bound[v] || extreme[v]) {
        full_of_.push_back(static_cast<int>(v));
        sub_rest_.push_back(rest[v]);
        owner_.push_back(bones.owner[v]);
        checked_.push_back(beyond[v] && !bound[v]);
        guarded_.push_back(!bound[v]);
      }
    shrink_.assign(sub_rest_.size(), 0);
    freeze();
  }

  RepairResult run(int max_rounds);

 private:
  void freeze() {
    std::vector<ControlPoint> controls = rig_.control_points();
    for (ControlPoint& c : controls)
      if (c.vertex) c.vertex.reset(), c.kind = PointKind::Standard;
    deformer_.reset();
    deformer_.emplace(sub_rest_, std::move(controls), options_);
    motions_ = assign_point_motions(rig_);
    joints_ = point_joints(motions_);
  }
  Wrinkle* wrinkle_of(int j) {
    const auto w = std::find_if(rig_.wrinkles.begin(), rig_.wrinkles.end(), [&](const Wrinkle& w) { return w.joint == rig_.skeleton.joint(j).name; });
    return w == rig_.wrinkles.end() ? nullptr : &*w;
  }
  std::vector<int> add_candidates(const std::vector<CrossingLink>& links);
  std::vector<int> harmful(const std::vector<int>& ids) const;
  void remove(const std::vector<int>& ids);

  Rig& rig_;
  const BoneLayout& bones_;
  double step_;
  DffdOptions options_;
  std::vector<int> full_of_;  ///< subset vertex -> vertex
  std::vector<glm::dvec3> sub_rest_;
  std::vector<int> owner_;
  std::vector<char> checked_, guarded_;
  std::vector<int> shrink_;  ///< per subset vertex: how often a point added for it was taken back
  std::optional<Deformer> deformer_;
  PointMotions motions_;
  std::vector<std::vector<int>> joints_;  ///< per control point, the joints that move it (point_joints)
  std::vector<RepairedLink> added_;  ///< the points added and kept so far
};

/// A point of the linked vertex's segment on the way to each far point, up to the step (halved for
/// each point of that vertex taken back before), none within half its step of another.
std::vector<int> Repair::add_candidates(const std::vector<CrossingLink>& links) {
  const int cage = deformer_->cage_count();
  SpacingGrid added(step_);
  int next_id = 0;
  for (const RigPoint& p : rig_.points) next_id = std::max(next_id, p.id + 1);
  std::vector<int> ids;
  for (const CrossingLink& link : links) {
    const glm::dvec3 x = sub_rest_[link.vertex];
    const glm::dvec3 d = deformer_->nodes()[link.node] - x;
    const double far = glm::length(d);
    if (!(far > 0)) continue;
    const double s = std::min(0.5 * far, step_) * std::ldexp(1.0, -shrink_[link.vertex]);
    const glm::dvec3 q = x + d * (s / far);
    const int o = owner_[link.vertex];
    if (o >= 0 && !wrinkle_of(o)) continue;  // a joint without a wrinkle (none moves its points)
    if (added.any_within(q, 0.5 * s)) continue;
    added.add(q);
    const int id = next_id++;
    rig_.points.push_back({id, PointKind::Standard, q, 1.0, {}, {}, {}});
    if (o >= 0) wrinkle_of(o)->influenced_points.push_back(id);
    added_.push_back({id, o >= 0 ? rig_.skeleton.joint(o).name : "", full_of_[link.vertex],
                      link.node < cage ? -1 : rig_.points[link.node - cage].id});
    ids.push_back(id);
  }
  return ids;
}

/// Of the added points `ids`, those that are natural neighbours of a guarded vertex that may not
/// take weight from them (another digit's skin, its webs included, or a segment two joints away).
std::vector<int> Repair::harmful(const std::vector<int>& ids) const {
  const int cage = deformer_->cage_count();
  std::vector<char> candidate(deformer_->nodes().size(), 0);
  for (const int id : ids) candidate[cage + *rig_.point_index(id)] = 1;
  std::vector<char> bad(candidate.size(), 0);
  const int vertices = static_cast<int>(sub_rest_.size());
  for (int v = 0; v < vertices; ++v) {
    if (!guarded_[v] || deformer_->binding(v) != VertexBinding::Free) continue;
    for (const NeighborWeight& n : deformer_->row(v))
      if (n.u > 0 && candidate[n.id] && !bad[n.id] && !link_allowed(rig_.skeleton, owner_[v], joints_[n.id - cage])) bad[n.id] = 1;
  }
  std::vector<int> out;
  for (const int id : ids)
    if (bad[cage + *rig_.point_index(id)]) out.push_back(id);
  return out;
}

/// Takes the added points `ids` back out of the rig, and halves the step for their vertices.
void Repair::remove(const std::vector<int>& ids) {
  if (ids.empty()) return;
  const std::unordered_set<int> gone(ids.begin(), ids.end());
  std::unordered_map<int, int> sub_of;
  for (std::size_t k = 0; k < full_of_.size(); ++k) sub_of[full_of_[k]] = static_cast<int>(k);
  for (const RepairedLink& r : added_)
    if (gone.count(r.point_id)) ++shrink_[sub_of.at(r.vertex)];
  std::erase_if(added_, [&](const RepairedLink& r) { return gone.count(r.point_id) > 0; });
  std::erase_if(rig_.points, [&](const RigPoint& p) { return gone.count(p.id) > 0; });
  for (Wrinkle& w : rig_.wrinkles) std::erase_if(w.influenced_points, [&](int id) { return gone.count(id) > 0; });
}

RepairResult Repair::run(int max_rounds) {
  RepairResult result;
  const auto links = [&] { return crossing_links(rig_, motions_, *deformer_, owner_, checked_); };
  std::vector<CrossingLink> now = links();
  result.links_before = now.size();
  for (int round = 0; round < max_rounds && !now.empty(); ++round) {
    result.rounds = round + 1;
    const std::vector<int> tried = add_candidates(now);
    if (tried.empty()) break;
    freeze();
    // Every point added so far that is now a natural neighbour of skin that may not follow it
    // goes, until none is (taking points out can make others' regions reach further).
    for (;;) {
      std::vector<int> all;
      for (const RepairedLink& r : added_) all.push_back(r.point_id);
      const std::vector<int> bad = harmful(all);
      if (bad.empty()) break;
      remove(bad);
      freeze();
    }
    now = links();
    // When every point of this round had to be taken back, the next would only try them nearer.
    if (std::none_of(added_.begin(), added_.end(), [&](const RepairedLink& r) { return r.point_id >= tried.front(); })) break;
  }
  result.links_after = now.size();
  result.added = added_;
  return result;
}

}  // namespace

RepairResult repair_crossing_links(Rig& rig, std::span<const glm::dvec3> rest, const BoneLayout& bones, double step,
                                   int max_rounds, int threads) {
  if (!(step > 0)) throw InputError("repair_crossing_links: the step must be positive");
  return Repair(rig, rest, bones, step, threads).run(max_rounds);
}

}  // namespace handrig
