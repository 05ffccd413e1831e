#pragma once
// The skin's vertices in one spatial index per owning bone (bone_layout.h): which vertices of the
// given owners lie in a sphere. The repair pass asks it for the skin inside each Delaunay cell's
// circumsphere whose owner may not take weight from one of the cell's points, so it runs natural
// neighbour queries only where a crossing link can be, not at every vertex.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "dffd/vertex_index.h"

namespace handrig {

class SkinByOwner {
 public:
  /// The vertices v of `rest` with `which[v]` set, grouped by `owner[v]` (-1 to `owners` - 1).
  SkinByOwner(std::span<const glm::dvec3> rest, std::span<const int> owner, std::span<const char> which, int owners);

  /// Appends to `out` the vertices (indices into `rest`) within sqrt(`squared_radius`) of
  /// `center` (and possibly a few just outside: VertexIndex::in_ball) whose owner o has
  /// `owners[o + 1]` set.
  void in_ball(const glm::dvec3& center, double squared_radius, std::span<const char> owners, std::vector<int>& out) const;

 private:
  struct Group {
    std::vector<int> vertices;
    VertexIndex index;
  };
  std::vector<Group> groups_;  ///< by owner + 1; empty groups have no index
};

}  // namespace handrig
