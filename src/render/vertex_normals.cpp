#include "render/vertex_normals.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace handrig::render {
namespace {

glm::dvec3 face_normal(std::span<const glm::dvec3> positions, const std::array<int, 3>& t) {
  return glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
}

std::array<float, 3> unit(const glm::dvec3& sum) {
  const double len = glm::length(sum);
  return len > 0 && std::isfinite(len) ? std::array<float, 3>{float(sum.x / len), float(sum.y / len), float(sum.z / len)}
                                       : std::array<float, 3>{0, 0, 1};
}

}  // namespace

std::vector<std::array<float, 3>> area_weighted_normals(std::span<const glm::dvec3> positions,
                                                        std::span<const std::array<int, 3>> triangles) {
  std::vector<glm::dvec3> sum(positions.size());
  for (const auto& t : triangles) {
    const glm::dvec3 n = face_normal(positions, t);
    for (int k : t) sum[k] += n;
  }
  std::vector<std::array<float, 3>> normals(positions.size());
  for (std::size_t i = 0; i < sum.size(); ++i) normals[i] = unit(sum[i]);
  return normals;
}

void IncrementalNormals::rebuild(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles) {
  const std::size_t V = positions.size();
  previous_.assign(positions.begin(), positions.end());
  face_.resize(triangles.size());
  first_face_.assign(V + 1, 0);
  for (const auto& t : triangles)
    for (int k : t) ++first_face_[k + 1];
  for (std::size_t v = 0; v < V; ++v) first_face_[v + 1] += first_face_[v];
  faces_of_.resize(first_face_[V]);
  std::vector<std::uint32_t> fill(first_face_.begin(), first_face_.end() - 1);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    face_[f] = face_normal(positions, triangles[f]);
    for (int k : triangles[f]) faces_of_[fill[k]++] = static_cast<std::uint32_t>(f);
  }
  mark_.assign(V, 0);
  face_mark_.assign(triangles.size(), 0);
  normals_.resize(V);
  tbb::parallel_for(std::size_t(0), V, [&](std::size_t v) { normal_of(static_cast<std::uint32_t>(v)); });
  recomputed_ = V;
  renormed_all_ = true;
}

void IncrementalNormals::all_anew(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles) {
  // Each vertex sums its triangles in ascending order from zero, as area_weighted_normals does.
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) { face_[f] = face_normal(positions, triangles[f]); });
  tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t v) { normal_of(static_cast<std::uint32_t>(v)); });
  recomputed_ = positions.size();
  renormed_all_ = true;
}

void IncrementalNormals::renormalise(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles) {
  // In parallel: the triangles of the moved vertices, each claimed once (an atomic mark) by the
  // thread that recomputes it, then the corners of those triangles, each claimed once.
  const auto claim = [](std::uint8_t& mark) { return std::atomic_ref<std::uint8_t>(mark).exchange(1, std::memory_order_relaxed) == 0; };
  tbb::enumerable_thread_specific<std::vector<std::uint32_t>> claimed;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, dirty_.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<std::uint32_t>& mine = claimed.local();
    for (std::size_t i = r.begin(); i < r.end(); ++i)
      for (std::uint32_t k = first_face_[dirty_[i]]; k < first_face_[dirty_[i] + 1]; ++k)
        if (const std::uint32_t f = faces_of_[k]; claim(face_mark_[f])) face_[f] = face_normal(positions, triangles[f]), mine.push_back(f);
  });
  faces_.clear();
  for (std::vector<std::uint32_t>& mine : claimed) faces_.insert(faces_.end(), mine.begin(), mine.end()), mine.clear();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces_.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<std::uint32_t>& mine = claimed.local();
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      face_mark_[faces_[i]] = 0;
      for (const int k : triangles[faces_[i]])
        if (claim(mark_[k])) mine.push_back(static_cast<std::uint32_t>(k));
    }
  });
  dirty_.clear();
  for (const std::vector<std::uint32_t>& mine : claimed) dirty_.insert(dirty_.end(), mine.begin(), mine.end());
  // Ascending: sorted when few, else read off the marks (a pass over V bytes beats n log n).
  if (dirty_.size() * 32 < positions.size()) {
    std::sort(dirty_.begin(), dirty_.end());
  } else {
    dirty_.clear();
    for (std::uint32_t v = 0; v < positions.size(); ++v)
      if (mark_[v]) dirty_.push_back(v);
  }
  tbb::parallel_for(std::size_t(0), dirty_.size(), [&](std::size_t i) {
    normal_of(dirty_[i]);
    mark_[dirty_[i]] = 0;
  });
  recomputed_ = dirty_.size();
  renormed_all_ = false;
}

std::span<const std::array<float, 3>> IncrementalNormals::update_at(std::span<const glm::dvec3> positions,
                                                                    std::span<const std::array<int, 3>> triangles,
                                                                    std::span<const std::uint32_t> moved) {
  if (positions.size() != previous_.size() || triangles.size() != face_.size()) {
    rebuild(positions, triangles);
    return normals_;
  }
  for (const std::uint32_t v : moved) previous_[v] = positions[v];
  if (moved.size() > positions.size() / 8) {
    all_anew(positions, triangles);
    return normals_;
  }
  dirty_.assign(moved.begin(), moved.end());
  renormalise(positions, triangles);
  return normals_;
}

void IncrementalNormals::normal_of(std::uint32_t v) {
  glm::dvec3 sum{};
  for (std::uint32_t i = first_face_[v]; i < first_face_[v + 1]; ++i) sum += face_[faces_of_[i]];
  normals_[v] = unit(sum);
}

std::span<const std::array<float, 3>> IncrementalNormals::update(std::span<const glm::dvec3> positions,
                                                                 std::span<const std::array<int, 3>> triangles,
                                                                 bool topology_changed) {
  if (topology_changed || positions.size() != previous_.size() || triangles.size() != face_.size()) {
    rebuild(positions, triangles);
    return normals_;
  }
  dirty_.clear();
  for (std::uint32_t v = 0; v < positions.size(); ++v)
    if (positions[v] != previous_[v]) previous_[v] = positions[v], dirty_.push_back(v);
  if (dirty_.size() > positions.size() / 8) {
    // Most of the skin moved: one pass over the triangles is cheaper than the lists.
    all_anew(positions, triangles);
    return normals_;
  }
  renormalise(positions, triangles);
  return normals_;
}

}  // namespace handrig::render
