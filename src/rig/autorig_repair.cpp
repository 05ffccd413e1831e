#include "rig/autorig_repair.h"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <ctime>
#include <iterator>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "dffd/box3.h"
#include "dffd/error.h"
#include "dffd/in_circumsphere.h"
#include "dffd/delaunay.h"
#include "dffd/vertex_index.h"
#include "rig/natural_neighbor_sets.h"
#include "rig/skin_by_owner.h"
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
        if (n.u > 0 && bad(v, n.id)) links.push_back({v, n.id, n.u});
  return links;
}

namespace {

/// The repair pass's working state: the rig, the skin's vertices it checks and guards, and the
/// natural neighbours of the skin found from the points' triangulation (natural_neighbor_sets.h):
/// no freeze until the pass is done.
class Repair {
 public:
  Repair(Rig& rig, std::span<const glm::dvec3> rest, const BoneLayout& bones, double step, double tolerance)
      : rig_(rig), rest_(rest), owner_(bones.owner), step_(step), tolerance_(tolerance) {
    // Links are cut for the free vertices beyond the webs; every free vertex guards against the
    // points added. Vertices bound to constraint points follow them and take no other weight.
    const std::vector<char> beyond = beyond_the_webs(rest, rig.skeleton, bones);
    guarded_.assign(rest.size(), 1);
    for (const RigPoint& p : rig.points)
      if (p.vertex && *p.vertex >= 0 && static_cast<std::size_t>(*p.vertex) < rest.size()) guarded_[*p.vertex] = 0;
    checked_.resize(rest.size());
    for (std::size_t v = 0; v < rest.size(); ++v) checked_[v] = beyond[v] && guarded_[v];
    for (const glm::dvec3& p : rest) mesh_box_.extend(p);
    shrink_.assign(rest.size(), 0);
  }

  RepairResult run(int max_rounds);

 private:
  /// What one look at the skin's natural neighbours found.
  struct Scan {
    std::vector<CrossingLink> links;  ///< crossing links of the checked vertices, by vertex then node
    std::vector<int> harmful;         ///< ids of added points giving guarded skin that may not follow them more than the tolerance
    std::size_t heavy = 0;            ///< links over kHeavyLink
    double worst = 0;                 ///< the largest sum of a vertex's crossing coordinates
  };
  /// Looks again at the skin the edits since the last scan can have changed; with `weigh`, or a
  /// tolerance, the coordinates of every link (else kUnweighed).
  Scan scan(bool weigh = false) const;
  /// The links of the current points with their coordinates, as scan(true) from scratch finds
  /// them, but recomputed only for the skin whose natural neighbours differ from those of the
  /// first scan's (the cells that differ between the two triangulations): the rest keeps the first
  /// scan's coordinates.
  Scan weigh_again() const;
  /// The scan's result from `crossing_`: its links, harmful points and weights.
  Scan collect(const std::vector<int>& labels, const std::unordered_map<int, int>& node_of, const std::vector<char>& repair_node) const;
  static constexpr double kUnweighed = 1.0;
  Wrinkle* wrinkle_of(int j) {
    const auto w = std::find_if(rig_.wrinkles.begin(), rig_.wrinkles.end(), [&](const Wrinkle& w) { return w.joint == rig_.skeleton.joint(j).name; });
    return w == rig_.wrinkles.end() ? nullptr : &*w;
  }
  std::vector<int> add_candidates(const Scan& now);
  void remove(const std::vector<int>& ids);

  Rig& rig_;
  std::span<const glm::dvec3> rest_;
  std::span<const int> owner_;
  double step_, tolerance_;
  Box3 mesh_box_;
  std::vector<char> checked_, guarded_;
  std::vector<int> shrink_;  ///< per vertex: how often a point added for it was taken back
  std::vector<RepairedLink> added_;  ///< the points added and kept so far
  mutable std::vector<glm::dvec3> nodes_;  ///< the nodes of the last scan (cage corners first)
  mutable int cage_ = 0;
  // What the last scan kept for the next, which looks again only at the vertices inside the
  // circumspheres of the cells that changed: the triangulation, each node's label (a point's id,
  // or -1 - k for cage corner k), and per vertex its crossing links as (label, coordinate).
  mutable std::optional<NaturalNeighborSets> sets_;
  mutable std::vector<int> labels_;
  mutable std::vector<std::vector<std::pair<int, double>>> crossing_;
  mutable std::optional<SkinByOwner> skin_;  ///< the guarded skin, by owner
  mutable std::unordered_map<int, std::vector<char>> barred_;  ///< per label: the owners (+ 1) it is barred to
  /// Per vertex: for each point barred to its owner, how many cells holding the vertex have it.
  mutable std::vector<std::vector<std::pair<int, int>>> counts_;
  mutable std::vector<char> at_point_;  ///< per vertex: found exactly at a point
  // The first scan's triangulation, labels and crossing links with their coordinates, for weigh_again().
  mutable std::optional<NaturalNeighborSets> first_sets_;
  mutable std::vector<int> first_labels_;
  mutable std::vector<std::vector<std::pair<int, double>>> first_crossing_;
};

/// The cells of `t` as their nodes' labels, sorted, with the cell's index.
std::vector<std::pair<std::array<int, 4>, int>> labelled_cells(const TetMesh& t, const std::vector<int>& labels) {
  std::vector<std::pair<std::array<int, 4>, int>> out(t.cell_count());
  for (std::size_t c = 0; c < t.cell_count(); ++c) {
    std::array<int, 4> key;
    for (int i = 0; i < 4; ++i) key[i] = labels[t.cells[c][i]];
    std::sort(key.begin(), key.end());
    out[c] = {key, static_cast<int>(c)};
  }
  std::sort(out.begin(), out.end());
  return out;
}

Repair::Scan Repair::scan(bool weigh) const {
  const std::vector<ControlPoint> controls = rig_.control_points();
  nodes_ = cage_corners(rig_.dffd.cage, rig_box(mesh_box_, controls));
  cage_ = static_cast<int>(nodes_.size());
  for (const ControlPoint& c : controls) nodes_.push_back(c.rest);
  const std::vector<std::vector<int>> joints = point_joints(assign_point_motions(rig_));
  // allowed[(owner + 1) * nodes + node]: whether skin of that owner may take weight from the node.
  const int nodes = static_cast<int>(nodes_.size());
  const int joint_count = static_cast<int>(rig_.skeleton.size());
  std::vector<char> allowed(static_cast<std::size_t>(joint_count + 1) * nodes);
  static const std::vector<int> none;
  for (int o = -1; o < joint_count; ++o)
    for (int k = 0; k < nodes; ++k) allowed[(o + 1) * nodes + k] = link_allowed(rig_.skeleton, o, k < cage_ ? none : joints[k - cage_]);
  std::vector<char> repair_node(nodes, 0);
  for (const RepairedLink& r : added_) repair_node[cage_ + *rig_.point_index(r.point_id)] = 1;

  std::vector<int> labels(nodes);
  for (int k = 0; k < nodes; ++k) labels[k] = k < cage_ ? -1 - k : rig_.points[k - cage_].id;
  std::unordered_map<int, int> node_of;
  for (int k = 0; k < nodes; ++k) node_of[labels[k]] = k;

  // Each guarded vertex's crossing links are the points barred to its owner of the cells whose
  // circumspheres hold it. Kept as counts per vertex and point, from the skin found inside each
  // cell's sphere (the inverse of a natural-neighbour query): all cells the first time (or when the
  // cage moved), else only those the edits destroyed (-1) or created (+1). A vertex whose counts
  // changed is looked at again.
  NaturalNeighborSets sets(nodes_);
  const bool same_cage = sets_ && std::equal(nodes_.begin(), nodes_.begin() + cage_, sets_->tets().points.begin(),
                                             sets_->tets().points.begin() + cage_) && cage_ > 0;
  if (!skin_) skin_.emplace(rest_, owner_, guarded_, joint_count);
  const int owners = joint_count + 1;
  if (!same_cage) {
    barred_.clear();
    counts_.assign(rest_.size(), {});
    crossing_.assign(rest_.size(), {});
    at_point_.assign(rest_.size(), 0);
  }
  // Per point label, the owners (+ 1) barred from it; a point taken out keeps its entry for the
  // cells that held it.
  for (int k = 0; k < nodes; ++k)
    if (!barred_.count(labels[k])) {
      std::vector<char> b(owners);
      for (int o = 0; o < owners; ++o) b[o] = !allowed[static_cast<std::size_t>(o) * nodes + k];
      barred_.emplace(labels[k], std::move(b));
    }
  struct Cell {
    const TetMesh* t;
    int index;
    std::array<int, 4> labels;  ///< of t.cells[index]'s points, in that order
    int sign;
  };
  std::vector<Cell> cells;
  const auto cell_of = [](const TetMesh& t, const std::vector<int>& label_of, int c, int sign) {
    Cell out{&t, c, {}, sign};
    for (int q = 0; q < 4; ++q) out.labels[q] = label_of[t.cells[c][q]];
    return out;
  };
  if (!same_cage) {
    for (std::size_t c = 0; c < sets.tets().cell_count(); ++c) cells.push_back(cell_of(sets.tets(), labels, static_cast<int>(c), 1));
  } else {
    const auto before = labelled_cells(sets_->tets(), labels_), after = labelled_cells(sets.tets(), labels);
    const auto differ = [&](const auto& a, const auto& b, const TetMesh& t, const std::vector<int>& label_of, int sign) {
      for (std::size_t i = 0, j = 0; i < a.size(); ++i) {
        while (j < b.size() && b[j].first < a[i].first) ++j;
        if (j == b.size() || b[j].first != a[i].first) cells.push_back(cell_of(t, label_of, a[i].second, sign));
      }
    };
    differ(before, after, sets_->tets(), labels_, -1);
    differ(after, before, sets.tets(), labels, 1);
  }
  struct Change {
    int vertex, label, sign;
  };
  tbb::enumerable_thread_specific<std::vector<Change>> changes;
  tbb::enumerable_thread_specific<std::vector<int>> at_point, in_changed;
  const std::vector<char> every_owner(owners, 1);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells.size(), 16), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<char> barred(owners);
    std::vector<int> found;
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const Cell& c = cells[i];
      const std::array<const std::vector<char>*, 4> bars{&barred_.at(c.labels[0]), &barred_.at(c.labels[1]), &barred_.at(c.labels[2]),
                                                         &barred_.at(c.labels[3])};
      bool any = false;
      for (int o = 0; o < owners; ++o) {
        barred[o] = (*bars[0])[o] | (*bars[1])[o] | (*bars[2])[o] | (*bars[3])[o];
        any |= barred[o] != 0;
      }
      const CellSphere& sphere = c.t->spheres[c.index];
      const double radius2 = circumsphere_query_radius2(sphere);
      // With a tolerance the coordinates matter, and those of every vertex in a changed cell's
      // sphere change, whoever the cell's points are.
      if (tolerance_ > 0 && same_cage) skin_->in_ball(sphere.center, radius2, every_owner, in_changed.local());
      if (!any) continue;
      found.clear();
      skin_->in_ball(sphere.center, radius2, barred, found);
      for (const int v : found) {
        const glm::dvec3& x = rest_[v];
        bool at = false;
        for (const int q : c.t->cells[c.index]) at |= c.t->points[q] == x;
        if (at) {
          at_point.local().push_back(v);
          continue;
        }
        if (!inside_circumsphere(*c.t, c.index, x)) continue;
        for (int q = 0; q < 4; ++q)
          if ((*bars[q])[owner_[v] + 1]) changes.local().push_back({v, c.labels[q], c.sign});
      }
    }
  });
  // The changes merged into the counts in parallel: bucketed by block of vertices (a counting
  // sort over the threads' lists), then each block's merged by one task. A vertex's counts are
  // sums, the same in whatever order its changes come.
  std::vector<const std::vector<Change>*> lists;
  for (const auto& list : changes) lists.push_back(&list);
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (rest_.size() + kBlock - 1) / kBlock;
  std::vector<std::vector<std::size_t>> at(lists.size(), std::vector<std::size_t>(blocks + 1, 0));
  tbb::parallel_for(std::size_t(0), lists.size(), [&](std::size_t l) {
    for (const Change& e : *lists[l]) ++at[l][e.vertex / kBlock + 1];
  });
  std::vector<std::size_t> block_first(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    std::size_t next = block_first[b];
    for (auto& a : at) {
      const std::size_t n = a[b + 1];
      a[b] = next;  // where list l's changes of block b go
      next += n;
    }
    block_first[b + 1] = next;
  }
  std::vector<Change> bucketed(block_first.back());
  tbb::parallel_for(std::size_t(0), lists.size(), [&](std::size_t l) {
    for (const Change& e : *lists[l]) bucketed[at[l][e.vertex / kBlock]++] = e;
  });
  std::vector<char> look(rest_.size(), 0);
  tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
    for (std::size_t i = block_first[b]; i < block_first[b + 1]; ++i) {
      const Change& e = bucketed[i];
      auto& row = counts_[e.vertex];
      const auto it = std::find_if(row.begin(), row.end(), [&](const auto& c) { return c.first == e.label; });
      if (it == row.end()) row.push_back({e.label, e.sign});
      else if ((it->second += e.sign) == 0) row.erase(it);
      look[e.vertex] = 1;
    }
  });
  for (const auto& list : in_changed)
    for (const int v : list) look[v] = 1;
  for (const auto& list : at_point)
    for (const int v : list) at_point_[v] = 1;
  // Of those, the ones with a point they may not take weight from, and then their coordinates, for
  // the weight of each link (with no tolerance, whether a point is a natural neighbour is all the
  // pass needs: the coordinates wait for weigh()). A vertex exactly at a point (in no sphere
  // strictly) has that point alone for its natural neighbour: the queries decide it.
  std::vector<char> suspect(rest_.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rest_.size(), 8192), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      if (!look[v] || at_point_[v]) continue;
      crossing_[v].clear();
      for (const auto& [label, count] : counts_[v]) crossing_[v].push_back({label, kUnweighed});
      suspect[v] = !crossing_[v].empty();
    }
  });
  sets.for_each(rest_, at_point_, [&](int v, std::span<const int> around) {
    const char* ok = &allowed[static_cast<std::size_t>(owner_[v] + 1) * nodes];
    crossing_[v].clear();
    suspect[v] = 0;
    for (const int k : around)
      if (!ok[k]) suspect[v] = 1, crossing_[v].push_back({labels[k], kUnweighed});
  });
  if (tolerance_ > 0 || weigh)
    sets.for_each_coordinates(rest_, suspect, [&](int v, std::span<const NeighborWeight> row) {
      const char* ok = &allowed[static_cast<std::size_t>(owner_[v] + 1) * nodes];
      crossing_[v].clear();
      for (const NeighborWeight& n : row)
        if (!ok[n.id] && n.u > 0) crossing_[v].push_back({labels[n.id], n.u});
    });
  if (!first_sets_ && weigh) {
    first_sets_.emplace(nodes_);
    first_labels_ = labels;
    first_crossing_ = crossing_;
  }
  sets_.emplace(std::move(sets));
  labels_ = std::move(labels);
  return collect(labels_, node_of, repair_node);
}

Repair::Scan Repair::collect(const std::vector<int>& labels, const std::unordered_map<int, int>& node_of,
                             const std::vector<char>& repair_node) const {
  const int nodes = static_cast<int>(labels.size());
  tbb::enumerable_thread_specific<std::vector<CrossingLink>> links;
  tbb::enumerable_thread_specific<std::vector<int>> harmful;
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(rest_.size()), 8192), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v < r.end(); ++v)
      for (const auto& [label, u] : crossing_[v]) {
        const int k = node_of.at(label);
        if (checked_[v]) links.local().push_back({v, k, u});
        if (repair_node[k] && u > tolerance_) harmful.local().push_back(k);
      }
  });
  Scan out;
  for (const auto& l : links) out.links.insert(out.links.end(), l.begin(), l.end());
  std::sort(out.links.begin(), out.links.end(), [](const CrossingLink& a, const CrossingLink& b) { return std::pair(a.vertex, a.node) < std::pair(b.vertex, b.node); });
  std::vector<char> bad(nodes, 0);
  for (const auto& h : harmful)
    for (const int k : h) bad[k] = 1;
  for (int k = cage_; k < nodes; ++k)
    if (bad[k]) out.harmful.push_back(rig_.points[k - cage_].id);
  for (std::size_t i = 0, j = 0; i < out.links.size(); i = j) {
    double sum = 0;
    for (j = i; j < out.links.size() && out.links[j].vertex == out.links[i].vertex; ++j) sum += out.links[j].u;
    out.worst = std::max(out.worst, sum);
  }
  out.heavy = static_cast<std::size_t>(std::count_if(out.links.begin(), out.links.end(), [&](const CrossingLink& l) { return l.u > kHeavyLink; }));
  return out;
}

Repair::Scan Repair::weigh_again() const {
  if (!first_sets_ || !sets_) {
    sets_.reset();
    return scan(true);
  }
  const std::vector<ControlPoint> controls = rig_.control_points();
  const std::vector<glm::dvec3> cage = cage_corners(rig_.dffd.cage, rig_box(mesh_box_, controls));
  const TetMesh& now = sets_->tets();
  const TetMesh& first = first_sets_->tets();
  const int cage_count = static_cast<int>(cage.size());
  // A cage that moved moves every vertex's neighbours: weigh everything afresh.
  if (cage_count != cage_ || first.points.size() < cage.size() || now.points.size() < cage.size() ||
      !std::equal(cage.begin(), cage.end(), first.points.begin()) || !std::equal(cage.begin(), cage.end(), now.points.begin())) {
    sets_.reset();
    return scan(true);
  }
  const int nodes = static_cast<int>(nodes_.size());
  std::unordered_map<int, int> node_of;
  for (int k = 0; k < nodes; ++k) node_of[labels_[k]] = k;
  std::vector<char> repair_node(nodes, 0);
  for (const RepairedLink& r : added_) repair_node[cage_ + *rig_.point_index(r.point_id)] = 1;
  const std::vector<std::vector<int>> joints = point_joints(assign_point_motions(rig_));
  const int joint_count = static_cast<int>(rig_.skeleton.size());
  static const std::vector<int> none;
  // The skin inside the spheres of the cells of either triangulation that the other lacks.
  const auto before = labelled_cells(first, first_labels_), after = labelled_cells(now, labels_);
  std::vector<std::pair<const TetMesh*, int>> differing;
  const auto differ = [&](const auto& a, const auto& b, const TetMesh& t) {
    for (std::size_t i = 0, j = 0; i < a.size(); ++i) {
      while (j < b.size() && b[j].first < a[i].first) ++j;
      if (j == b.size() || b[j].first != a[i].first) differing.push_back({&t, a[i].second});
    }
  };
  differ(before, after, first);
  differ(after, before, now);
  const std::vector<char> every_owner(joint_count + 1, 1);
  tbb::enumerable_thread_specific<std::vector<int>> touched_lists;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, differing.size(), 16), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const CellSphere& sphere = differing[i].first->spheres[differing[i].second];
      skin_->in_ball(sphere.center, circumsphere_query_radius2(sphere), every_owner, touched_lists.local());
    }
  });
  std::vector<char> touched(rest_.size(), 0);
  for (const auto& list : touched_lists)
    for (const int v : list) touched[v] = 1;
  for (std::size_t v = 0; v < rest_.size(); ++v) {
    touched[v] |= at_point_[v];
    if (!touched[v]) crossing_[v] = first_crossing_[v];
  }
  std::vector<char> allowed(static_cast<std::size_t>(joint_count + 1) * nodes);
  for (int o = -1; o < joint_count; ++o)
    for (int k = 0; k < nodes; ++k) allowed[(o + 1) * nodes + k] = link_allowed(rig_.skeleton, o, k < cage_ ? none : joints[k - cage_]);
  // Of those, the ones with a natural neighbour they may not take weight from get their coordinates.
  std::vector<char> suspect(rest_.size(), 0);
  sets_->for_each(rest_, touched, [&](int v, std::span<const int> around) {
    const char* ok = &allowed[static_cast<std::size_t>(owner_[v] + 1) * nodes];
    crossing_[v].clear();
    for (const int k : around) suspect[v] |= !ok[k];
  });
  sets_->for_each_coordinates(rest_, suspect, [&](int v, std::span<const NeighborWeight> row) {
    const char* ok = &allowed[static_cast<std::size_t>(owner_[v] + 1) * nodes];
    crossing_[v].clear();
    for (const NeighborWeight& n : row)
      if (!ok[n.id] && n.u > 0) crossing_[v].push_back({labels_[n.id], n.u});
  });
  return collect(labels_, node_of, repair_node);
}

/// A point of the linked vertex's segment on the way to each far point, up to the step (halved for
/// each point of that vertex taken back before), none within half its step of another.
std::vector<int> Repair::add_candidates(const Scan& now) {
  SpacingGrid added(step_);
  int next_id = 0;
  for (const RigPoint& p : rig_.points) next_id = std::max(next_id, p.id + 1);
  std::vector<CrossingLink> heavy;
  std::copy_if(now.links.begin(), now.links.end(), std::back_inserter(heavy), [&](const CrossingLink& l) { return l.u > tolerance_; });
  std::vector<int> ids;
  for (const CrossingLink& link : heavy) {
    const glm::dvec3 x = rest_[link.vertex];
    const glm::dvec3 d = nodes_[link.node] - x;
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
    added_.push_back({id, o >= 0 ? rig_.skeleton.joint(o).name : "", link.vertex,
                      link.node < cage_ ? -1 : rig_.points[link.node - cage_].id});
    ids.push_back(id);
  }
  return ids;
}

/// Takes the added points `ids` back out of the rig, and halves the step for their vertices.
void Repair::remove(const std::vector<int>& ids) {
  if (ids.empty()) return;
  const std::unordered_set<int> gone(ids.begin(), ids.end());
  for (const RepairedLink& r : added_)
    if (gone.count(r.point_id)) ++shrink_[r.vertex];
  std::erase_if(added_, [&](const RepairedLink& r) { return gone.count(r.point_id) > 0; });
  std::erase_if(rig_.points, [&](const RigPoint& p) { return gone.count(p.id) > 0; });
  for (Wrinkle& w : rig_.wrinkles) std::erase_if(w.influenced_points, [&](int id) { return gone.count(id) > 0; });
}

RepairResult Repair::run(int max_rounds) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  RepairResult result;
  Scan now = scan(true);
  result.links_before = now.links.size();
  result.heavy_before = now.heavy;
  result.worst_before = now.worst;
  for (int round = 0; round < max_rounds && !now.links.empty(); ++round) {
    result.rounds = round + 1;
    const std::vector<int> tried = add_candidates(now);
    if (tried.empty()) break;
    // Every point added so far that is now a natural neighbour of skin that may not follow it
    // goes, until none is (taking points out can make others' regions reach further).
    for (now = scan(); !now.harmful.empty(); now = scan()) remove(now.harmful);
    // When every point of this round had to be taken back, the next would only try them nearer.
    if (std::none_of(added_.begin(), added_.end(), [&](const RepairedLink& r) { return r.point_id >= tried.front(); })) break;
  }
  if (result.rounds > 0 && tolerance_ == 0) now = weigh_again();  // the coordinates, for the report
  result.links_after = now.links.size();
  result.heavy_after = now.heavy;
  result.worst_after = now.worst;
  result.added = added_;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return result;
}

}  // namespace

RepairResult repair_crossing_links(Rig& rig, std::span<const glm::dvec3> rest, const BoneLayout& bones, double step,
                                   int max_rounds, int threads, double tolerance) {
  if (!(step > 0)) throw InputError("repair_crossing_links: the step must be positive");
  if (threads <= 0) return Repair(rig, rest, bones, step, tolerance).run(max_rounds);
  tbb::task_arena arena(threads);
  return arena.execute([&] { return Repair(rig, rest, bones, step, tolerance).run(max_rounds); });
}

}  // namespace handrig
