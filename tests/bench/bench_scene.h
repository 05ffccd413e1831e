#pragma once
// The benchmark scene: a finger-like closed surface with a rig's worth of control points, a chain
// of four bones along its axis, and one posed frame of both (for DFFD and for skinning).
#include <cstddef>
#include <vector>

#include "dffd/deformer.h"
#include "mesh/mesh.h"

namespace handrig::bench {

/// A rigid motion x -> linear * x + translation.
struct Affine {
  glm::dmat3 linear;
  glm::dvec3 translation;

  glm::dvec3 operator()(const glm::dvec3& p) const { return linear * p + translation; }
  friend Affine operator*(const Affine& a, const Affine& b) {
    return {a.linear * b.linear, a.linear * b.translation + a.translation};
  }
};

/// A bone as a segment of the skeleton (rest pose, mesh units).
struct Bone {
  glm::dvec3 head, tail;
};

struct Scene {
  Mesh mesh;                    ///< closed capsule with knuckle, pad and crease bulges
  std::vector<glm::dvec3> normals;    ///< unit area-weighted vertex normals
  double radius = 0;            ///< tube radius before bulges
  double length = 0;            ///< axis from y = 0 to y = length; the surface spans [-radius, length + radius]
  std::vector<double> creases;  ///< heights of the three joints, bottom to top
  std::vector<Bone> bones;      ///< four bones along +Y, split at the creases

  /// Rig-like control points: crease rings and scattered points on the surface (constraint points
  /// bound to their vertex), a shell just outside it (standard), a few standard points inside.
  std::vector<ControlPoint> controls;
  std::size_t constraint_count = 0;

  std::vector<Affine> bone_pose;  ///< world transform of each bone in the posed frame
  ControlPose pose;               ///< control points in the posed frame, each Jacobian its rotation
  /// A standard point just outside the surface near the middle, not yet a control point: what
  /// refreeze_local inserts.
  ControlPoint probe;
};

/// Builds the scene with about `vertices` mesh vertices (at least 2000).
Scene make_scene(std::size_t vertices);

/// Mesh size for the benchmarks: HANDRIG_BENCH_VERTICES if set, else 100000.
std::size_t scene_vertex_target();

/// The scene every benchmark shares, built on first use with scene_vertex_target() vertices.
const Scene& shared_scene();

/// The options every benchmark freezes with: the default box cage, `degree`, `threads` (0: all cores).
DffdOptions bench_options(int degree, int threads);

/// A Deformer of the shared scene at `degree` (1 or 3) on all cores, frozen on first use and kept:
/// the deform benchmarks' subject, and the source of the nodes the Sibson benchmarks query.
const Deformer& shared_deformer(int degree);

/// Mean row length (natural neighbours) over the vertices with Free binding.
double mean_neighbours(const Deformer& deformer);

}  // namespace handrig::bench
