#pragma once
// Writing glTF 2.0 (.glb binary, or .gltf with the buffer embedded), with tinygltf's writer
// (tinygltf is used only in gltf_export.cpp). The skin keeps the source mesh's vertex order: a
// vertex whose corners carry several (uv, normal) pairs is split, its copies appended after the
// mesh's vertices. Normals are the mesh's own, or area-weighted vertex normals when it has none.
//
// The skeleton, when given, becomes a node hierarchy under a root joint `forearm` (at the first
// root joint's centre; what no joint moves is skinned to it): each joint is a node translated from
// its parent's centre to its own, rotated by its local rotation R(ax0, a0) R(ax1, a1) (DESIGN.md
// §3), with inverse bind matrix translate(-centre), so that the glTF joint matrix equals handrig's
// forward kinematics T_j. Joint nodes are named as the source file
// named the joint (Joint::source_name), else as the skeleton does. Lengths are multiplied by `scale`
// (e.g. 0.01 from centimetres to glTF's metres).
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/skeleton.h"

namespace handrig {

/// LBS weights over the skeleton: `influences` slots a vertex (1..8) of the mesh's V vertices;
/// joint -1 is the forearm.
struct GltfSkinWeights {
  int influences = 4;
  std::vector<int> joints;      ///< V * influences
  std::vector<double> weights;  ///< V * influences, >= 0, summing to 1 per vertex
};

/// A morph target: position deltas (mesh units) of some of the mesh's vertices.
struct GltfMorphTarget {
  std::string name;
  std::vector<int> vertices;
  std::vector<glm::dvec3> deltas;
};

/// An animation sampled at times: joint angles (and morph weights, one per target) per time; a
/// channel interpolates linearly between them (glTF LINEAR), or holds each value until the next
/// time (STEP) where `step` says.
struct GltfAnimation {
  std::string name;
  std::vector<double> times;                      ///< seconds, increasing
  std::vector<JointAngles> poses;                 ///< one per time
  std::vector<std::vector<double>> morph_weights;  ///< one per time (empty: no morph channel)
  std::vector<bool> step;  ///< per joint, then one for the morph weights: STEP (empty: all LINEAR)
};

struct GltfExport {
  const Mesh* mesh = nullptr;        ///< rest (or posed) skin with its uvs and normals
  const Skeleton* skeleton = nullptr;  ///< null: a plain mesh, no skin
  GltfSkinWeights weights;            ///< with a skeleton
  std::vector<GltfMorphTarget> targets;
  std::vector<GltfAnimation> animations;
  /// JSON text put in the mesh node's `extras` (empty: none), e.g. the correctives' weight map.
  std::string node_extras_json;
  double scale = 1;  ///< applied to every length
  std::string name = "hand";
};

/// Writes `scene` to `path` (.glb: binary; .gltf: JSON with an embedded buffer), atomically.
/// Throws InputError naming the file for another extension, a failed write or inconsistent input
/// (weights, targets or animations of the wrong size, a joint out of range).
void write_gltf(const std::string& path, const GltfExport& scene);

/// The glTF vertex each of the mesh's corners uses (F * 3, face-major) and the mesh vertex each
/// glTF vertex comes from: the first V glTF vertices are the mesh's own, in order.
struct GltfVertexSplit {
  std::vector<int> corner_vertex;
  std::vector<int> source;
};
GltfVertexSplit split_gltf_vertices(const Mesh& mesh);

}  // namespace handrig
