#pragma once
// A place on the skin picked in the viewport, as the editor keeps it: a triangle and barycentric
// coordinates, which mean the same point on the posed skin and on the rest mesh.
#include <array>

namespace handrig::editor {

struct SkinPick {
  int triangle = -1;                    ///< index into the mesh's triangles
  std::array<double, 3> barycentric{};  ///< weights of the triangle's corners 0, 1, 2; >= 0, sum 1
  friend bool operator==(const SkinPick&, const SkinPick&) = default;
};

}  // namespace handrig::editor
