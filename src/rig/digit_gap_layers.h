#pragma once
// Dense layers of control points in the narrow gaps between neighbouring digits. Each digit gets its
// own layer a fraction of the way across the gap from its skin, moved by the joint of the skin it
// came from, so that no empty Delaunay sphere reaches from one digit's skin to the points of the
// other: bending one finger then leaves its neighbours' skin where it was (no crosstalk).
#include <span>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"

namespace handrig {

class MeshInsideTest;

/// Per mesh vertex, the digit of its skin: for vertices of bones two or more joints below the root
/// (phalanges), the joint one below the root that their bone hangs from; the palm (the bones of the
/// root's children but the thumb's metacarpal, `thumb_metacarpal`, which goes with its thumb) is
/// one more digit, numbered by the root; -1 elsewhere (the root's own bone, the forearm).
std::vector<int> vertex_digits(const Skeleton& skeleton, const BoneLayout& bones, const std::string& thumb_metacarpal = "thumb_cmc");

/// Per vertex of a digit: the distance to the nearest skin vertex of another digit, capped at `cap`
/// (also for vertices of no digit), and that vertex (-1 when none lies within `cap`).
struct DigitGaps {
  std::vector<double> gap;
  std::vector<int> across;
};
DigitGaps digit_gaps(std::span<const glm::dvec3> positions, const std::vector<int>& digit, double cap);

struct GapLayerOptions {
  double fraction = 0.4;  ///< how far out from its own skin a layer sits, as a fraction of the local gap
  double spacing = 0.4;   ///< spacing of a layer's points, as a fraction of the local gap
  double reach = 0;       ///< mesh units: skin whose gap is narrower gets a layer...
  double min_gap = 0;     ///< mesh units: ...and wider (where digits touch, the points would pile up)
  /// ...when the cosine between its normal and the way to the other digit exceeds this (not the webs)
  double facing = 0.2;
};

/// A layer point: where it sits and the joint whose bone owns the skin it stands on.
struct GapLayerPoint {
  glm::dvec3 position;
  int joint = -1;
  double gap = 0;  ///< the local gap it sits in, mesh units
  int across = -1;  ///< the nearest skin vertex of the other digit, across the gap
};

/// The layers of all digits over `mesh` (closed, rest pose) with vertex normals `normals`: points
/// out along the normal of digit skin narrower than `reach` from another digit and facing it, a `fraction` of its
/// gap out, spread by Poisson-disk sampling of the vertices and triangle centres, narrowest first;
/// none inside the skin or nearer another digit's skin than its own. Deterministic. `inside`: the
/// mesh's inside test when the caller has one (null: built here).
std::vector<GapLayerPoint> digit_gap_layers(const Mesh& mesh, std::span<const glm::dvec3> normals, const BoneLayout& bones,
                                            const std::vector<int>& digit, const DigitGaps& gaps,
                                            const GapLayerOptions& options, const MeshInsideTest* inside = nullptr);

}  // namespace handrig
