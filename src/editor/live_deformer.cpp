#include "editor/live_deformer.h"

#include <algorithm>
#include <iterator>

#include "dffd/error.h"
#include "rig/point_groups.h"
#include "rig/posing.h"

namespace handrig::editor {
namespace {

DffdOptions options_of(const Rig& rig, int threads) {
  DffdOptions options = rig.dffd;
  options.threads = threads;
  return options;
}

ControlPoint control_of(const RigPoint& p) { return {p.position, p.kind, p.weight, p.vertex}; }

/// `into` with the rows of `more` for the vertices it does not hold yet (both sorted).
SavedRows merge_first(const SavedRows& into, const SavedRows& more) {
  SavedRows out;
  std::size_t a = 0, b = 0;
  const auto take = [&out](const SavedRows& from, std::size_t k) {
    out.vertices.push_back(from.vertices[k]);
    out.bindings.push_back(from.bindings[k]);
    const auto r = from.row(k);
    out.entries.insert(out.entries.end(), r.begin(), r.end());
    out.ends.push_back(out.entries.size());
  };
  while (a < into.vertices.size() || b < more.vertices.size()) {
    if (b == more.vertices.size() || (a < into.vertices.size() && into.vertices[a] <= more.vertices[b])) {
      if (b < more.vertices.size() && into.vertices[a] == more.vertices[b]) ++b;
      take(into, a++);
    } else {
      take(more, b++);
    }
  }
  return out;
}

/// The union of two sorted vertex lists.
std::vector<int> united(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

LiveDeformer::LiveDeformer(const Rig& rig, std::span<const glm::dvec3> rest_vertices, int threads)
    : rest_(rest_vertices.begin(), rest_vertices.end()), weld_(weld_equal_positions(rest_)), threads_(threads), now_(frozen(rig)) {
  regroup_all(rig);
}

std::vector<int> LiveDeformer::groups_of_controls(const Rig& rig, int& count) const {
  const PointGroups groups = group_points(assign_point_motions(rig));
  std::unordered_map<int, int> index;  // rig id -> index in rig.points
  for (std::size_t i = 0; i < rig.points.size(); ++i) index[rig.points[i].id] = static_cast<int>(i);
  std::vector<int> out(now_.ids.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = groups.group_of_point[index.at(now_.ids[k])];
  count = static_cast<int>(groups.motion.size());
  return out;
}

void LiveDeformer::regroup_all(const Rig& rig) {
  int count = 0;
  const std::vector<int> groups = groups_of_controls(rig, count);
  grouped_.reset();  // its memory first
  grouped_.emplace(now_.deformer, groups, count);
}

void LiveDeformer::regroup(const Rig& rig, const std::vector<int>& old_ids, const std::vector<int>& vertices) {
  int count = 0;
  const std::vector<int> groups = groups_of_controls(rig, count);
  const int cage = now_.deformer.cage_count();
  std::vector<int> node_of_old(cage + old_ids.size());
  for (int c = 0; c < cage; ++c) node_of_old[c] = c;
  for (std::size_t j = 0; j < old_ids.size(); ++j) {
    const auto k = now_.control.find(old_ids[j]);
    node_of_old[cage + j] = k == now_.control.end() ? -1 : cage + k->second;
  }
  grouped_->update(now_.deformer, groups, count, node_of_old, vertices);
}

FrozenRig LiveDeformer::frozen(const Rig& rig) const {
  FrozenRig f{Deformer(rest_, rig.control_points(), options_of(rig, threads_)), {}, {}};
  for (const RigPoint& p : rig.points) {
    f.control[p.id] = static_cast<int>(f.ids.size());
    f.ids.push_back(p.id);
  }
  return f;
}

void LiveDeformer::rebuild(const Rig& rig) {
  FrozenRig f = frozen(rig);  // may throw: then nothing changed
  grouped_.reset();           // its memory first
  now_ = std::move(f);
  regroup_all(rig);
  last_update_ = {true, rest_.size()};
}

FrozenChange LiveDeformer::update(const Rig& from, const Rig& to, const PointEdits& edits) {
  FrozenChange change;
  // A full freeze either way: done here, so that the step can keep the deformer it replaces.
  if (!same_rows_settings(from.dffd, to.dffd) || now_.deformer.moves_cage(to.control_points())) {
    change.other = std::make_shared<FrozenRig>(frozen(to));
    std::swap(now_, *change.other);
    regroup_all(to);
    last_update_ = {true, rest_.size()};
    change.kind = FrozenChange::Kind::full;
    return change;
  }
  last_update_ = {};
  SavedRows first_seen;
  const std::vector<int> old_ids = now_.ids;
  try {
    apply_locally(edits, first_seen);
  } catch (const InputError&) {
    // A local edit failed part-way: the deformer matches neither rig. Freeze one of them whole.
    try {
      rebuild(to);
    } catch (const InputError&) {
      rebuild(from);
      throw;
    }
    change.kind = FrozenChange::Kind::inexact;
    return change;
  }
  if (last_update_.full) {  // the cage moved: the Deformer froze everything anew
    regroup_all(to);
    change.kind = FrozenChange::Kind::inexact;
    return change;
  }
  regroup(to, old_ids, first_seen.vertices);
  if (!first_seen.vertices.empty()) {
    change.kind = FrozenChange::Kind::local;
    change.after = current(first_seen.vertices);
    change.before = std::move(first_seen);
  }
  return change;
}

void LiveDeformer::replay(const Rig& from, const Rig& to, const PointEdits& edits, FrozenChange& change, bool undo) {
  if (change.kind == FrozenChange::Kind::full) {
    std::swap(now_, *change.other);
    regroup_all(to);
    last_update_ = {true, rest_.size()};
    return;
  }
  if (change.kind != FrozenChange::Kind::local) {
    update(from, to, edits);
    return;
  }
  last_update_ = {};
  SavedRows first_seen;
  const std::vector<int> old_ids = now_.ids;
  try {
    apply_locally(edits, first_seen);
  } catch (const InputError&) {
    rebuild(to);
    return;
  }
  if (last_update_.full) {
    regroup_all(to);
    return;
  }
  const SavedRows& target = undo ? change.before : change.after;
  // What only this replay touched goes back to how it was; the step's own rows to the target.
  if (restore(rows_without(first_seen, target.vertices)) && restore(target)) {
    regroup(to, old_ids, united(first_seen.vertices, target.vertices));
  } else {
    regroup(to, old_ids, first_seen.vertices);
  }
}

FrozenChange LiveDeformer::merged(const FrozenChange& first, const FrozenChange& second) const {
  using Kind = FrozenChange::Kind;
  if (first.kind == Kind::none) return second;
  if (second.kind == Kind::none || first.kind == Kind::full) return first;
  FrozenChange m;
  if (first.kind == Kind::local && second.kind == Kind::local) {
    m.kind = Kind::local;
    m.before = merge_first(first.before, second.before);
    m.after = current(m.before.vertices);
  } else {
    m.kind = Kind::inexact;
  }
  return m;
}

void LiveDeformer::apply_locally(const PointEdits& edits, SavedRows& first_seen) {
  for (const int id : edits.removed) remove(id, first_seen);
  for (const RigPoint& p : edits.inserted) insert(p, first_seen);
  for (const auto& [before, after] : edits.changed) change(before, after, first_seen);
}

void LiveDeformer::record(const EditStats& stats, SavedRows& first_seen) {
  last_update_.full = last_update_.full || stats.full;
  last_update_.recomputed = std::min(rest_.size(), last_update_.recomputed + stats.recomputed);
  if (!stats.previous.vertices.empty()) first_seen = merge_first(first_seen, keyed(stats.previous));
}

SavedRows LiveDeformer::keyed(const SavedRows& rows) const {
  SavedRows out = rows;
  const int cage = now_.deformer.cage_count();
  for (NeighborWeight& e : out.entries) e.id = e.id < cage ? -1 - e.id : now_.ids.at(e.id - cage);
  return out;
}

SavedRows LiveDeformer::current(const std::vector<int>& vertices) const { return keyed(now_.deformer.saved_rows(vertices)); }

bool LiveDeformer::restore(const SavedRows& rows) {
  SavedRows out = rows;
  const int cage = now_.deformer.cage_count();
  for (NeighborWeight& e : out.entries) {
    if (e.id < 0) {
      e.id = -1 - e.id;
      continue;
    }
    const auto k = now_.control.find(e.id);
    if (k == now_.control.end()) return false;
    e.id = cage + k->second;
  }
  now_.deformer.restore_rows(out);
  return true;
}

void LiveDeformer::insert(const RigPoint& point, SavedRows& first_seen) {
  record(now_.deformer.insert_control_point(control_of(point)), first_seen);  // keyed before the ids change
  now_.control[point.id] = static_cast<int>(now_.ids.size());
  now_.ids.push_back(point.id);
}

void LiveDeformer::remove(int id, SavedRows& first_seen) {
  const int k = now_.control.at(id);
  record(now_.deformer.remove_control_point(k), first_seen);
  now_.ids.erase(now_.ids.begin() + k);
  now_.control.erase(id);
  for (int i = k; i < static_cast<int>(now_.ids.size()); ++i) now_.control[now_.ids[i]] = i;
}

void LiveDeformer::change(const RigPoint& before, const RigPoint& after, SavedRows& first_seen) {
  const bool binds = after.kind == PointKind::Constraint && (before.kind != PointKind::Constraint || before.vertex != after.vertex);
  if (binds) {
    // The Deformer binds a vertex only when a point is inserted.
    remove(before.id, first_seen);
    insert(after, first_seen);
    return;
  }
  const int k = now_.control.at(after.id);
  if (!(before.position == after.position)) record(now_.deformer.move_control_point(k, after.position), first_seen);
  if (before.kind != after.kind || before.weight != after.weight)
    record(now_.deformer.set_control_point_weight(k, after.kind, after.weight), first_seen);
}

void LiveDeformer::deform(const Rig& rig, const ControlPose& pose, std::span<glm::dvec3> out) const {
  const std::size_t n = rig.points.size();
  ControlPose ordered;
  ordered.positions.resize(n);
  ordered.jacobians.resize(n);
  ordered.weights.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = now_.control.at(rig.points[i].id);
    ordered.positions[k] = pose.positions[i];
    ordered.jacobians[k] = pose.jacobians.empty() ? std::nullopt : pose.jacobians[i];
    ordered.weights[k] = pose.weights.empty() ? rig.points[i].weight : pose.weights[i];
  }
  grouped_->deform(now_.deformer, ordered, out);
  close_seams(weld_, out);
}

}  // namespace handrig::editor
