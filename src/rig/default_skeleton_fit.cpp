#include "rig/default_skeleton_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <map>
#include <numeric>

#include "dffd/error.h"
#include "mesh/hand_generator.h"
#include "mesh/mesh_queries.h"
#include "mesh/vertex_weld.h"
#include "rig/hand_skeleton.h"
#include "rig/rigid.h"

namespace handrig {
namespace {

/// Connected pieces of the skin's cross-section where the coordinate `along` lies in [lo, hi]: the
/// components of the edges that reach into the slab (an edge crossing it counts, so that a coarse
/// mesh whose edges are longer than the slab still has its pieces).
int slab_pieces(const Mesh& mesh, const std::vector<double>& along, double lo, double hi) {
  const std::size_t n = mesh.vertex_count();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<bool> touched(n, false);
  const auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (std::max(along[a], along[b]) < lo || std::min(along[a], along[b]) > hi) continue;
      touched[a] = touched[b] = true;
      parent[find(a)] = find(b);
    }
  int pieces = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (touched[v] && find(static_cast<int>(v)) == static_cast<int>(v)) ++pieces;
  return pieces;
}

/// Each vertex's share of the skin's area (a third of its triangles'), so that the frame does not
/// depend on how finely each part is meshed.
std::vector<double> vertex_areas(const Mesh& mesh) {
  std::vector<double> area(mesh.vertex_count(), 0.0);
  for (const auto& t : mesh.triangles) {
    const double a = norm(cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]])) / 6;
    for (int v : t) area[v] += a;
  }
  return area;
}

bool is_closed(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
  for (const auto& [edge, count] : edges)
    if (count != 2) return false;
  return true;
}

}  // namespace

/// hand_frame() of the bundled hand, assets/hand.obj (a test keeps it in step with the file).
const HandFrame kBundledHandFrame{{-0.45146570949045456, 8.4663919375859447, -0.46604267273197997},
                                   {0.9919882492034906, 0.022247239267745154, 0.12435583535627673},
                                   {-0.019353999108916161, 0.99951428296641431, -0.024425823724640961},
                                   {-0.12483884075353226, 0.021823347385285765, 0.99193699666269941},
                                   19.045371270500603};

HandFrame hand_frame(const Mesh& file_mesh, const std::string& name) {
  // Seam copies welded: the finger slabs are counted as connected pieces of the closed skin.
  const Mesh mesh = welded_mesh(file_mesh, weld_equal_positions(file_mesh.positions));
  const auto cannot = [&](const std::string& why) {
    throw InputError(name + ": cannot fit the default hand skeleton: " + why + "; give one with --skeleton");
  };
  if (mesh.vertex_count() < 100) cannot("the mesh has too few vertices for a hand");
  // Principal axes of the skin's area (not of its vertices, whose density varies).
  const std::vector<double> area = vertex_areas(mesh);
  double total = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3& p = mesh.positions[v];
    mean += area[v] * Eigen::Vector3d(p.x, p.y, p.z);
    total += area[v];
  }
  if (!(total > 0)) cannot("the mesh has no area");
  mean /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3& p = mesh.positions[v];
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - mean;
    covariance += area[v] * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const auto column = [&](int k) { return glm::dvec3{solver.eigenvectors()(0, k), solver.eigenvectors()(1, k), solver.eigenvectors()(2, k)}; };
  glm::dvec3 length_axis = column(2);  // eigenvalues ascend
  const glm::dvec3 breadth_axis = column(1);
  const glm::dvec3 centre{mean.x(), mean.y(), mean.z()};

  std::vector<double> along(mesh.vertex_count());
  for (std::size_t v = 0; v < along.size(); ++v) along[v] = glm::dot(mesh.positions[v] - centre, length_axis);
  const auto [lo_it, hi_it] = std::minmax_element(along.begin(), along.end());
  const double lo = *lo_it, hi = *hi_it, extent = hi - lo;
  // The finger end's cross-section splits into fingers; the wrist end's is one piece.
  const int near_lo = slab_pieces(mesh, along, lo + 0.22 * extent, lo + 0.28 * extent);
  const int near_hi = slab_pieces(mesh, along, hi - 0.28 * extent, hi - 0.22 * extent);
  if (near_lo == near_hi) cannot("neither end of its long axis splits into fingers");
  if (near_lo > near_hi) {
    length_axis = -length_axis;
    for (double& a : along) a = -a;
  }
  const double wrist_end = *std::min_element(along.begin(), along.end());
  // The thumb side reaches furthest out from the wrist's middle over the lower half of the hand.
  double wrist_middle = 0, wrist_area = 0;
  for (std::size_t v = 0; v < along.size(); ++v)
    if (along[v] <= wrist_end + 0.1 * extent) {
      wrist_middle += area[v] * dot(mesh.positions[v] - centre, breadth_axis);
      wrist_area += area[v];
    }
  if (wrist_area > 0) wrist_middle /= wrist_area;
  double plus = 0, minus = 0;
  for (std::size_t v = 0; v < along.size(); ++v) {
    if (along[v] > wrist_end + 0.55 * extent) continue;
    const double side = dot(mesh.positions[v] - centre, breadth_axis) - wrist_middle;
    plus = std::max(plus, side);
    minus = std::max(minus, -side);
  }
  if (std::abs(plus - minus) < 0.05 * extent) cannot("it has no side that reaches out like a thumb");
  HandFrame frame;
  frame.centre = centre;
  frame.x = plus > minus ? -breadth_axis : breadth_axis;  // a right hand's thumb is on -x
  frame.y = length_axis;
  frame.z = glm::cross(frame.x, frame.y);  // the back of a right hand
  frame.length = extent;
  return frame;
}

Skeleton fit_default_skeleton(const Mesh& file_mesh, const std::string& name) {
  const Mesh mesh = welded_mesh(file_mesh, weld_equal_positions(file_mesh.positions));
  const HandFrame in = hand_frame(mesh, name);
  const HandFrame& ref = kBundledHandFrame;
  const double scale = in.length / ref.length;
  // Reference coordinates -> the input's: through both hands' principal frames.
  const auto turn = [&](const glm::dvec3& a) {
    return in.x * glm::dot(a, ref.x) + in.y * glm::dot(a, ref.y) + in.z * glm::dot(a, ref.z);
  };
  const auto place = [&](const glm::dvec3& p) { return in.centre + turn(p - ref.centre) * scale; };
  std::vector<HandJoint> joints = default_hand_joints();
  for (HandJoint& j : joints) {
    j.center = place(j.center);
    for (HandDof& d : j.dofs) d.axis = glm::normalize(turn(d.axis));
  }
  if (!is_closed(mesh)) return hand_skeleton(joints);  // inside an open skin is not defined
  const MeshInsideTest inside(mesh);
  for (const HandJoint& j : joints)
    if (!inside.contains(j.center))
      throw InputError(name + ": cannot fit the default hand skeleton: joint " + j.name +
                       " would fall outside the skin; give one with --skeleton");
  return hand_skeleton(joints);
}

bool is_left_hand(const Mesh& mesh, const HandFrame& frame) {
  const std::size_t n = mesh.vertex_count();
  std::vector<double> along(n), thumbward(n);
  double lo = INFINITY, far = 0;
  for (std::size_t v = 0; v < n; ++v) {
    along[v] = dot(mesh.positions[v] - frame.centre, frame.y);
    thumbward[v] = -dot(mesh.positions[v] - frame.centre, frame.x);
    lo = std::min(lo, along[v]);
  }
  for (std::size_t v = 0; v < n; ++v)
    if (along[v] <= lo + 0.55 * frame.length) far = std::max(far, thumbward[v]);
  double z = 0;
  int count = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (along[v] <= lo + 0.55 * frame.length && thumbward[v] >= 0.7 * far) {
      z += dot(mesh.positions[v] - frame.centre, frame.z);
      ++count;
    }
  return count > 0 && z > 0;
}

FittedSkeleton fit_hand_skeleton(const Mesh& mesh, const std::string& name) {
  const HandFrame frame = hand_frame(mesh, name);
  if (!is_left_hand(mesh, frame)) return {fit_default_skeleton(mesh, name), false};
  const auto mirror = [&](const Vec3& p) { return p - frame.x * (2 * dot(p - frame.centre, frame.x)); };
  const auto mirror_axis = [&](const Vec3& a) { return -(a - frame.x * (2 * dot(a, frame.x))); };
  Mesh mirrored = mesh;
  for (Vec3& p : mirrored.positions) p = mirror(p);
  for (auto& t : mirrored.triangles) std::swap(t[1], t[2]);
  const Skeleton right = fit_default_skeleton(mirrored, name);
  std::vector<Joint> joints = right.joints();
  for (Joint& j : joints) {
    j.center = mirror(j.center);
    for (Dof& d : j.dofs) d.axis = normalized(mirror_axis(d.axis));
  }
  return {Skeleton(std::move(joints)), true};
}

}  // namespace handrig
