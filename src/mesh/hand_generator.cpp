#include "mesh/hand_generator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mesh/hand_skin.h"
#include "mesh/mesh_subdivision.h"

namespace handrig {
namespace {

/// Largest surface Delaunay ball radius of the default mesh, cm: edges of about 1.3 mm.
constexpr double kDefaultFacetSize = 0.105;

/// Rounds coordinates to 1e-6 cm: far below the mesh's resolution, and a compact OBJ.
void round_positions(Mesh& mesh) {
  for (glm::dvec3& p : mesh.positions)
    for (int i = 0; i < 3; ++i) p[i] = std::round(p[i] * 1e6) / 1e6 + 0.0;
}

}  // namespace

Hand make_hand(const HandOptions& options) {
  if (options.resolution < 0 || options.resolution > 3)
    throw std::invalid_argument("make_hand: resolution must be 0..3, not " + std::to_string(options.resolution));
  const hand_detail::HandShape shape(hand_detail::default_hand_layout());
  Hand hand;
  hand.mesh = hand_detail::mesh_hand_skin(shape, kDefaultFacetSize);
  for (int level = 0; level < options.resolution; ++level) {
    hand.mesh = subdivide_midpoint(hand.mesh);
    hand_detail::snap_to_skin(hand.mesh, shape);
  }
  round_positions(hand.mesh);
  hand.joints = default_hand_joints();
  return hand;
}

}  // namespace handrig
