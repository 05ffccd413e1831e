#pragma once
// Faces turned over: a posed face whose normal points against its rest normal turned by the
// rotation of the bone that moves it, counted at a crease (near where a bend folds the skin) or
// away from every crease.
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "quality/web_crotches.h"
#include "rig/bone_layout.h"
#include "rig/rigid.h"

namespace handrig::quality {

struct Flips {
  int count = 0;
  int away_from_creases = 0;  ///< of them, outside every crease
  std::vector<int> faces;     ///< the faces turned over, in order
};

/// The faces of `rest` (its triangles, `posed` its V posed positions) turned over: the posed normal
/// against the rest normal turned by `world[owner]`, owner the joint of the face's first vertex
/// (bones.owner; -1: no rotation). A face counts as away from creases when its rest centroid lies
/// outside every ball of `creases`.
Flips turned_over_faces(const Mesh& rest, std::span<const glm::dvec3> posed, const BoneLayout& bones,
                        const std::vector<Rigid>& world, const std::vector<Crease>& creases);

}  // namespace handrig::quality
