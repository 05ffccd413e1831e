#pragma once
// Linear blend skinning: the baseline a user would otherwise pick, written with the same care as
// the Deformer (one packed stream per vertex, TBB over blocks of 512 vertices, output into a
// caller's buffer) so that deform_d1 / deform_d3 are compared against a fast implementation.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "bench/bench_scene.h"

namespace handrig::bench {

/// A bone's skinning transform as a row-major 3x4 matrix [R | t].
using Mat34 = std::array<double, 12>;

Mat34 to_mat34(const Affine& a);

class LinearBlendSkin {
 public:
  static constexpr int kInfluences = 4;
  static constexpr std::size_t kBlockSize = 512;

  /// Binds each vertex to its kInfluences nearest bones (padded with zero weights when there are
  /// fewer), weights proportional to 1 / distance^4 to the bone segment, normalised to sum 1.
  /// At most 256 bones.
  LinearBlendSkin(std::span<const glm::dvec3> rest, std::span<const Bone> bones);

  std::size_t vertex_count() const { return skin_.size(); }
  std::size_t bone_count() const { return bone_count_; }

  /// out[v] = (sum_k w_k M_{b_k}) rest[v], on all cores: blends the matrices, then applies them.
  /// `transforms` has bone_count() entries, `out` vertex_count().
  void deform(std::span<const Mat34> transforms, std::span<glm::dvec3> out) const;

 private:
  struct SkinVertex {
    glm::dvec3 rest;
    std::array<float, kInfluences> weight;
    std::array<std::uint8_t, kInfluences> bone;
  };
  std::vector<SkinVertex> skin_;
  std::size_t bone_count_;
  void skin_range(const Mat34* transforms, std::size_t begin, std::size_t end, glm::dvec3* out) const;
};

}  // namespace handrig::bench
