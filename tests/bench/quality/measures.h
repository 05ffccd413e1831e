#pragma once
// What the quality tool measures on a posed skin (README.md here): broken vertices, faces turned
// over, volume of a segment pair, self-intersections, crosstalk between fingers.
#include <span>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"
#include "rig/skeleton.h"

namespace handrig::quality {

/// Faces whose posed normal points against their rest normal turned by the rotation of the joint
/// that moves their bone (the face's first vertex's owner).
struct Flips {
  int count = 0;
  int away_from_creases = 0;  ///< of them, farther than `crease_radius` from every bent joint
};

int non_finite_vertices(std::span<const Vec3> posed);

Flips turned_over_faces(const Mesh& rest, std::span<const Vec3> posed, const BoneLayout& bones,
                        const std::vector<Rigid>& world, const std::vector<int>& bent_joints, double crease_radius);

/// Volume enclosed by the faces all of whose vertices belong to `joints`, with each of the
/// region's boundary loops closed by a fan from its centroid, cm^3.
double region_volume(const Mesh& mesh, std::span<const Vec3> positions, const BoneLayout& bones,
                     const std::vector<int>& joints);

/// The largest displacement from rest of a vertex whose bone belongs to one of `joints` and that
/// lies at least `from` (a fraction of the bone's length) along its bone, and the vertex (-1: none).
struct Displacement {
  double distance = 0;  ///< mesh units
  int vertex = -1;
};
Displacement largest_displacement(std::span<const Vec3> rest, std::span<const Vec3> posed, const BoneLayout& bones,
                                  const std::vector<int>& joints, double from = 0);

}  // namespace handrig::quality
