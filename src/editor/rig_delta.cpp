#include "editor/rig_delta.h"

#include <unordered_map>

namespace handrig::editor {
namespace {

template <class T>
void record(std::optional<Swap<T>>& slot, const T& a, const T& b) {
  if (!(a == b)) slot = Swap<T>{a, b};
}

template <class T>
void take(const std::optional<Swap<T>>& slot, T& value, bool forward) {
  if (slot) value = forward ? slot->after : slot->before;
}

}  // namespace

RigDelta RigDelta::between(const Rig& a, const Rig& b) {
  RigDelta d;
  std::unordered_map<int, int> index_in_b;
  for (std::size_t k = 0; k < b.points.size(); ++k) index_in_b[b.points[k].id] = static_cast<int>(k);
  std::unordered_map<int, int> index_in_a;
  for (std::size_t k = 0; k < a.points.size(); ++k) index_in_a[a.points[k].id] = static_cast<int>(k);
  // Points on both sides are kept in place while their order agrees; a point whose relative order
  // changed is taken out and put back (removed from a, inserted into b), like a new one.
  std::vector<bool> kept_in_a(a.points.size(), false), kept_in_b(b.points.size(), false);
  int last_a = -1;
  for (std::size_t k = 0; k < b.points.size(); ++k) {
    const auto it = index_in_a.find(b.points[k].id);
    if (it == index_in_a.end() || it->second < last_a) continue;
    last_a = it->second;
    kept_in_a[it->second] = true;
    kept_in_b[k] = true;
    if (!(a.points[it->second] == b.points[k])) d.changed_.push_back({{it->second, a.points[it->second]}, {static_cast<int>(k), b.points[k]}});
  }
  for (std::size_t k = 0; k < a.points.size(); ++k)
    if (!kept_in_a[k]) d.a_.only.push_back({static_cast<int>(k), a.points[k]});
  for (std::size_t k = 0; k < b.points.size(); ++k)
    if (!kept_in_b[k]) d.b_.only.push_back({static_cast<int>(k), b.points[k]});
  record(d.mesh_path_, a.mesh_path, b.mesh_path);
  if (!same_rows_settings(a.dffd, b.dffd)) d.dffd_ = Swap<DffdOptions>{a.dffd, b.dffd};
  record(d.skeleton_, a.skeleton, b.skeleton);
  record(d.wrinkles_, a.wrinkles, b.wrinkles);
  record(d.pose_, a.pose, b.pose);
  return d;
}

Rig RigDelta::transform(const Rig& from, bool forward) const {
  const Side& gone = forward ? a_ : b_;
  const Side& come = forward ? b_ : a_;
  Rig to = from;
  for (auto it = gone.only.rbegin(); it != gone.only.rend(); ++it) to.points.erase(to.points.begin() + it->index);
  for (const IndexedPoint& p : come.only) to.points.insert(to.points.begin() + p.index, p.point);
  for (const auto& [in_a, in_b] : changed_) {
    const IndexedPoint& target = forward ? in_b : in_a;
    to.points[target.index] = target.point;
  }
  take(mesh_path_, to.mesh_path, forward);
  if (dffd_) to.dffd = forward ? dffd_->after : dffd_->before;
  take(skeleton_, to.skeleton, forward);
  take(wrinkles_, to.wrinkles, forward);
  take(pose_, to.pose, forward);
  return to;
}

Rig RigDelta::apply(const Rig& from) const { return transform(from, true); }
Rig RigDelta::revert(const Rig& from) const { return transform(from, false); }

PointEdits RigDelta::point_edits(bool forward) const {
  PointEdits edits;
  for (const IndexedPoint& p : (forward ? a_ : b_).only) edits.removed.push_back(p.point.id);
  for (const IndexedPoint& p : (forward ? b_ : a_).only) edits.inserted.push_back(p.point);
  for (const auto& [in_a, in_b] : changed_)
    edits.changed.push_back(forward ? std::pair{in_a.point, in_b.point} : std::pair{in_b.point, in_a.point});
  return edits;
}

bool RigDelta::empty() const {
  return a_.only.empty() && b_.only.empty() && changed_.empty() && !mesh_path_ && !dffd_ && !skeleton_ && !wrinkles_ && !pose_;
}

}  // namespace handrig::editor
