#pragma once
// What the renderer draws: plain data, no rig types. The editor and the command line fill it from
// the rig (control points -> spheres, wrinkles -> polylines, skeleton -> joints), tests from
// primitives. All positions and sizes in world units (cm).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "render/image.h"

namespace handrig::render {

/// The skin: a triangle mesh, drawn with vertex normals recomputed from `positions` (area-weighted)
/// whenever they change.
struct Skin {
  std::vector<glm::dvec3> positions;               ///< V vertices, cm (rest or deformed)
  std::vector<std::array<int, 3>> triangles;  ///< F triangles, counter-clockwise seen from outside
  /// Change counters: the renderer re-uploads the triangles when `topology_version` differs from
  /// the one it holds, the positions (and normals) when `positions_version` does. The value 0
  /// means "unknown": always upload. Bump them when you change the data.
  std::uint64_t topology_version = 0;
  std::uint64_t positions_version = 0;
  /// Optional hint (the editor's drag): the positions differ from those of positions version
  /// `changed_since` only at the vertices `changed` (ascending), and the heat values not at all.
  /// A renderer holding that version then recomputes, bounds and sends only those vertices and
  /// their neighbours' normals instead of comparing every vertex; 0: no hint.
  std::uint64_t changed_since = 0;
  std::vector<std::uint32_t> changed;
  /// Optional heat map: V values in [0, 1] (e.g. one control point's Sibson coordinates), drawn
  /// over the skin when `Display::heat` is set; empty for none. Uploaded with the positions.
  std::vector<float> heat;
  /// Optional texture coordinates: V (u, v) pairs, v = 1 at the texture's top row (skin_uvs.h);
  /// empty for none. Uploaded with the topology.
  std::vector<std::array<float, 2>> uvs;
  /// Optional base-colour texture (sRGB, row 0 at the top), drawn as the skin's albedo through
  /// `uvs` when `Display::texture` is set; null for none. Uploaded when it is another image.
  std::shared_ptr<const Image> texture;
};

/// What a sphere stands for; it chooses its colour (see palette.h).
enum class SphereKind : std::uint8_t { standard, constraint, inflation, marker };

struct Sphere {
  glm::dvec3 center;
  double radius = 0.2;  ///< cm
  SphereKind kind = SphereKind::standard;
  bool selected = false;  ///< drawn with the selection highlight
  bool flagged = false;   ///< drawn with a warning ring around it (e.g. a control point in no wrinkle)
};

/// A line through points (a wrinkle line), drawn as a thin tube; some points are marked with a
/// small sphere (a wrinkle's axis points).
struct Polyline {
  std::vector<glm::dvec3> points;
  bool closed = false;          ///< join the last point back to the first
  double radius = 0.05;         ///< tube radius, cm
  std::vector<int> marked;      ///< indices into `points` drawn as markers
  double marker_radius = 0.15;  ///< cm
  bool selected = false;
};

/// The skeleton: joints (drawn as spheres) and one bone from each joint's parent to it.
struct Skeleton {
  std::vector<glm::dvec3> joints;   ///< J joint centres, cm
  std::vector<int> parents;   ///< J entries: the parent's index, or -1 for a root
  double joint_radius = 0.3;  ///< cm; bones taper from 0.8x this at the parent to 0.3x at the child
  int selected = -1;          ///< joint drawn highlighted, -1 for none
};

/// The DFFD cage: its corners drawn as small spheres and its edges as thin tubes, in the cage colour.
struct Cage {
  std::vector<glm::dvec3> corners;              ///< cm
  std::vector<std::array<int, 2>> edges;  ///< pairs of indices into `corners`
  double radius = 0.03;                   ///< edge tube radius, cm; corners are 2.5x as large
};

/// The ground grid: a plane y = height seen through a fading grid of lines.
struct Grid {
  std::optional<double> height;  ///< cm; nullopt: just below the skin's lowest point
  double spacing = 1;            ///< between minor lines, cm; every fifth line is major
  /// The box (lo, hi corners, cm) the grid is centred and sized under; nullopt: the box of the
  /// skin, spheres and joints drawn. A fixed box (the rest shape's) keeps the grid still while
  /// the hand is posed.
  std::optional<std::array<glm::dvec3, 2>> box;
  friend bool operator==(const Grid&, const Grid&) = default;
};

/// Which layers to draw and how.
struct Display {
  bool skin = true;
  bool wireframe = false;  ///< the skin's edges over its shading
  bool heat = false;       ///< colour the skin by Skin::heat instead of its material
  bool texture = false;    ///< the skin's albedo from Skin::texture (when it has one and uvs)
  bool overlays = true;    ///< spheres, polylines, skeleton, cage
  bool xray = false;       ///< translucent skin: overlays inside and behind it stay visible
  bool grid = true;
  bool background_gradient = true;  ///< else a flat background
  friend bool operator==(const Display&, const Display&) = default;
};

struct Scene {
  Skin skin;
  std::vector<Sphere> spheres;
  std::vector<Polyline> polylines;
  Skeleton skeleton;
  Cage cage;
  Grid grid;
  Display display;
};

}  // namespace handrig::render
