#pragma once
// Hands nobody tuned the rig for, made by the tests from the bundled hand (assets/hand.obj and its
// rig's skeleton): decimated by CGAL's edge collapse, UV seams split, turned, scaled to metres,
// mirrored, posed, lengthened, opened at the wrist; written as skinned glTF (tinygltf) with a flat
// list of WebXR-named joints and tip joints, or through Assimp's exporter with Mixamo names. The
// true joints travel with each hand so that a test can compare what import and fitting find.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/rig.h"
#include "rig/skeleton.h"

namespace handrig::testing {

/// `mesh` simplified by CGAL's edge collapse (Lindstrom-Turk) to about `vertices` vertices; a closed
/// mesh stays closed. Texture coordinates and normals are dropped.
Mesh decimated(const Mesh& mesh, int vertices);

/// `mesh` with UV seams: each triangle goes to the palm chart or the back chart by the sign of its
/// normal along `back`, gets planar texture coordinates in its chart, and every vertex shared by
/// both charts is split into one copy per chart (the copies' positions equal to the bit). Vertex
/// order: the originals in order, then the copies.
Mesh with_uv_seams(const Mesh& mesh, const glm::dvec3& back);

/// A hand of the family: its skin, and its true skeleton in the default names (centres and axes,
/// moved with the skin) with the fingertips.
struct FamilyHand {
  std::string name;
  Mesh mesh;
  Skeleton truth;
  std::map<std::string, glm::dvec3> tips;  ///< `{digit}_tip`
  bool left = false;
  double length = 0;  ///< wrist to the middle fingertip, mesh units
};

/// The bundled hand decimated to about `vertices` vertices with seams, its skeleton and tips, in
/// centimetres as bundled. `source_dir` is the source tree (HANDRIG_SOURCE_DIR).
FamilyHand bundled_family_hand(const std::string& source_dir, int vertices);

/// Joint angles by joint name, degrees, per DOF (flex first), for posed_family_hand.
using FamilyPose = std::map<std::string, std::array<double, 2>>;

/// Fingers slightly curled: MCP 25, PIP 25, DIP 20 degrees of flex; the thumb's MCP 15, IP 20.
FamilyPose curled_fingers_pose();
/// The thumb tucked against the palm: its CMC flexed 20 degrees, its MCP 15.
FamilyPose tucked_thumb_pose();
/// Fingers spread apart at the MCPs: index 12, ring 8, pinky 15 degrees of abduction away from the
/// middle finger, which stays.
FamilyPose spread_fingers_pose();

/// The bundled hand posed by its own rig (DFFD) at `pose` before decimation to about `vertices`
/// with seams: its true joints moved with their parents' transforms, their axes turned with their
/// own, its tips with their last joints'. A curled hand, a tucked thumb.
FamilyHand posed_family_hand(const std::string& source_dir, int vertices, const FamilyPose& pose, const std::string& name);

/// The bundled hand with other proportions: in each digit, the proximal phalanx (a finger's
/// MCP -> PIP, the thumb's MCP -> IP) `proximal` times as long and the distal one (DIP or IP ->
/// tip) `distal` times, the skin stretched along each bone piecewise linearly (each vertex moved
/// with the nearest bone's, bone_layout, point nearest to it), then decimated to about `vertices`
/// with seams; the true joints and tips moved the same way.
FamilyHand proportioned_family_hand(const std::string& source_dir, int vertices, double proximal, double distal);

/// The bundled hand with another thumb: the skin its thumb's bones own (bone_layout) scaled about
/// the nearest point of the thumb's chain (CMC, MCP, IP, tip), `across` times along that bone's
/// flex axis (across the thumb) and `through` times square to it and the bone (back to pad); the
/// scaling comes in from none at 30% to all at 80% of the metacarpal's length from the CMC, so that
/// the thenar keeps its place. Then decimated to about `vertices` with seams; the true joints and
/// tips stay (they lie on the bones). A flatter or a rounder thumb than the bundled one.
FamilyHand thumb_shaped_family_hand(const std::string& source_dir, int vertices, double across, double through, const std::string& name);

/// The bundled hand as bundled (assets/hand.obj, no decimation), midpoint-subdivided `levels`
/// times (about 4x the vertices each), with seams: a big mesh (two levels: about 424,000 vertices).
FamilyHand subdivided_family_hand(const std::string& source_dir, int levels);

/// One of the poses the family's tests check a rig in, and what it did to the skin.
struct PoseCheck {
  std::string name;  ///< "index PIP 90", "middle MCP 90" or "fist"
  JointAngles angles;
  std::vector<glm::dvec3> posed;  ///< the posed skin, a position per vertex of the mesh
  std::size_t non_finite = 0;     ///< vertices not finite
  std::size_t seams_open = 0;     ///< seam copies not equal to their first copy, bit for bit
};

/// Poses `rig` over `mesh`'s vertices at index PIP 90, middle MCP 90 and a fist (the fingers' MCP
/// 85, PIP 100, DIP 60 degrees; the thumb's MCP 40, IP 50).
std::vector<PoseCheck> check_poses(const Rig& rig, const Mesh& mesh);

/// A rigid motion or mirror x -> m x + t applied to the hand (mesh, centres, tips, axes: a mirror
/// turns each axis `a` into `-m a` and reverses the triangles).
FamilyHand transformed(const FamilyHand& hand, const std::array<double, 9>& m, const glm::dvec3& t, const std::string& name);

/// The family's first member as a rigger brings it: the bundled hand decimated to about 1,200
/// vertices, in metres with its fingers along -y (made once, then shared).
const FamilyHand& metre_hand_down_y(const std::string& source_dir);

/// The skin's triangles whose three vertices lie within `fraction` of the hand's length from the
/// wrist end (below the wrist joint) removed: a wrist without a cap.
FamilyHand without_wrist_cap(const FamilyHand& hand, double fraction);

/// The WebXR name of a default joint or tip (`index_mcp` -> `index-finger-phalanx-proximal`).
std::string webxr_name(const std::string& joint);
/// The Mixamo name (`index_mcp` -> `mixamorig:RightHandIndex1`, left: `LeftHand...`).
std::string mixamo_name(const std::string& joint, bool left);

/// How write_skinned_gltf weights the skin.
enum class FamilyWeights {
  rigid,    ///< each vertex fully to its nearest bone
  blended,  ///< as an artist's rig: blended_weights
};

/// Smooth weights like an artist's: each vertex to its nearest bone, blended with the bone across
/// the nearest joint (the runner-up bone, when it is the parent's or a child's) from 1/2 where the
/// two bones are equally near down to 0 where the runner-up is farther by a quarter of the owner's
/// bone length. The forearm below the root counts as the root. Per vertex: (joint, weight), one
/// or two, summing to 1.
std::vector<std::vector<std::pair<std::string, double>>> blended_weights(const FamilyHand& hand);

/// Writes the hand as a skinned glTF 2.0 file (.glb or .gltf by extension) with tinygltf: one mesh
/// with positions, normals and uvs; a flat list of joints (all children of one root node, no parent
/// chain) named by `name_of`, tips included, the skin weighted as `weights` says; the joints
/// listed in `order` (default: the skeleton's order, then the tips).
void write_skinned_gltf(const std::string& path, const FamilyHand& hand, std::string (*name_of)(const std::string&),
                        const std::vector<std::string>& order = {}, FamilyWeights weights = FamilyWeights::rigid);

/// Converts a glTF file to another format through Assimp's importer and exporter (`format_id`:
/// "fbx", "collada"), renaming the nodes and bones by `rename`. Returns false when Assimp cannot
/// export that format.
bool convert_with_assimp(const std::string& from, const std::string& to, const std::string& format_id,
                         const std::map<std::string, std::string>& rename);

/// The ids of the formats Assimp can export, space-separated.
std::string assimp_export_formats();

}  // namespace handrig::testing

namespace handrig::testing {

/// Gives the glTF file at `path` (as write_skinned_gltf writes it) a base-colour texture: a
/// `size` x `size` PNG checker of `squares` x `squares` squares, `a` and `b` (RGB) alternating,
/// `a` in the top-left corner, embedded in the file; its mesh's primitives get the material.
void add_checker_texture(const std::string& path, int size, int squares, const std::array<unsigned char, 3>& a,
                         const std::array<unsigned char, 3>& b);

}  // namespace handrig::testing
