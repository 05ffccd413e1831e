#include "editor/live_deformer.h"

#include <algorithm>

#include "dffd/error.h"

namespace handrig::editor {
namespace {

DffdOptions options_of(const Rig& rig, int threads) {
  DffdOptions options = rig.dffd;
  options.threads = threads;
  return options;
}

ControlPoint control_of(const RigPoint& p) { return {p.position, p.kind, p.weight, p.vertex}; }

bool same_settings(const DffdOptions& a, const DffdOptions& b) {
  return a.degree == b.degree && a.cage.enabled == b.cage.enabled && a.cage.scale == b.cage.scale;
}

}  // namespace

LiveDeformer::LiveDeformer(const Rig& rig, std::span<const Vec3> rest_vertices, int threads)
    : rest_(rest_vertices.begin(), rest_vertices.end()),
      threads_(threads),
      deformer_(rest_, rig.control_points(), options_of(rig, threads)) {
  for (const RigPoint& p : rig.points) {
    control_[p.id] = static_cast<int>(ids_.size());
    ids_.push_back(p.id);
  }
}

void LiveDeformer::rebuild(const Rig& rig) {
  Deformer fresh(rest_, rig.control_points(), options_of(rig, threads_));
  std::vector<int> ids;
  std::unordered_map<int, int> control;
  for (const RigPoint& p : rig.points) {
    control[p.id] = static_cast<int>(ids.size());
    ids.push_back(p.id);
  }
  deformer_ = std::move(fresh);
  ids_ = std::move(ids);
  control_ = std::move(control);
  last_update_ = {true, rest_.size()};
}

void LiveDeformer::update(const Rig& from, const Rig& to, const PointEdits& edits) {
  if (!same_settings(from.dffd, to.dffd)) {
    rebuild(to);
    return;
  }
  last_update_ = {};
  try {
    apply_locally(edits);
  } catch (const InputError&) {
    // A local edit failed part-way: the deformer matches neither rig. Freeze one of them whole.
    try {
      rebuild(to);
    } catch (const InputError&) {
      rebuild(from);
      throw;
    }
  }
}

void LiveDeformer::apply_locally(const PointEdits& edits) {
  for (const int id : edits.removed) remove(id);
  for (const RigPoint& p : edits.inserted) insert(p);
  for (const auto& [before, after] : edits.changed) change(before, after);
}

void LiveDeformer::record(const EditStats& stats) {
  last_update_.full = last_update_.full || stats.full;
  last_update_.recomputed = std::min(rest_.size(), last_update_.recomputed + stats.recomputed);
}

void LiveDeformer::insert(const RigPoint& point) {
  record(deformer_.insert_control_point(control_of(point)));
  control_[point.id] = static_cast<int>(ids_.size());
  ids_.push_back(point.id);
}

void LiveDeformer::remove(int id) {
  const int k = control_.at(id);
  record(deformer_.remove_control_point(k));
  ids_.erase(ids_.begin() + k);
  control_.erase(id);
  for (int i = k; i < static_cast<int>(ids_.size()); ++i) control_[ids_[i]] = i;
}

void LiveDeformer::change(const RigPoint& before, const RigPoint& after) {
  const bool binds = after.kind == PointKind::Constraint && (before.kind != PointKind::Constraint || before.vertex != after.vertex);
  if (binds) {
    // The Deformer binds a vertex only when a point is inserted.
    remove(before.id);
    insert(after);
    return;
  }
  const int k = control_.at(after.id);
  if (!(before.position == after.position)) record(deformer_.move_control_point(k, after.position));
  if (before.kind != after.kind || before.weight != after.weight) deformer_.set_control_point_weight(k, after.kind, after.weight);
}

void LiveDeformer::deform(const Rig& rig, const ControlPose& pose, std::span<Vec3> out) const {
  const std::size_t n = rig.points.size();
  ControlPose ordered;
  ordered.positions.resize(n);
  ordered.jacobians.resize(n);
  ordered.weights.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = control_.at(rig.points[i].id);
    ordered.positions[k] = pose.positions[i];
    ordered.jacobians[k] = pose.jacobians.empty() ? std::nullopt : pose.jacobians[i];
    ordered.weights[k] = pose.weights.empty() ? rig.points[i].weight : pose.weights[i];
  }
  deformer_.deform(ordered, out);
}

}  // namespace handrig::editor
