#include "rig/default_skeleton_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <numeric>

#include "dffd/error.h"
#include "mesh/hand_generator.h"
#include "mesh/mesh_queries.h"
#include "rig/hand_skeleton.h"
#include "rig/rigid.h"

namespace handrig {
namespace {

/// Connected pieces of the mesh's vertices whose coordinate `along` lies in [lo, hi].
int slab_pieces(const Mesh& mesh, const std::vector<double>& along, double lo, double hi) {
  const std::size_t n = mesh.vertex_count();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  const auto in = [&](int v) { return along[v] >= lo && along[v] <= hi; };
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (in(a) && in(b)) parent[find(a)] = find(b);
    }
  int pieces = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (in(static_cast<int>(v)) && find(static_cast<int>(v)) == static_cast<int>(v)) ++pieces;
  return pieces;
}

}  // namespace

/// hand_frame() of the bundled hand, assets/hand.obj (a test keeps it in step with the file).
const HandFrame kBundledHandFrame{{-0.4486564495204996, 8.7868466037151887, -0.47902900702257928},
                                   {0.99233571769982654, 0.013009424737989665, 0.12288441009809382},
                                   {-0.0099250980332097095, 0.9996209864335116, -0.025678315963567525},
                                   {-0.12317189535848308, 0.024261870284052967, 0.99208872881618759},
                                   19.022601231045897};

HandFrame hand_frame(const Mesh& mesh, const std::string& name) {
  const auto cannot = [&](const std::string& why) {
    throw InputError(name + ": cannot fit the default hand skeleton: " + why + "; give one with --skeleton");
  };
  if (mesh.vertex_count() < 100) cannot("the mesh has too few vertices for a hand");
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const glm::dvec3& p : mesh.positions) mean += Eigen::Vector3d(p.x, p.y, p.z);
  mean /= static_cast<double>(mesh.vertex_count());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const glm::dvec3& p : mesh.positions) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - mean;
    covariance += d * d.transpose();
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
  // The thumb side reaches furthest out from the hand's axis over the lower half of the hand.
  double plus = 0, minus = 0;
  for (std::size_t v = 0; v < along.size(); ++v) {
    if (along[v] > wrist_end + 0.55 * extent) continue;
    const double side = glm::dot(mesh.positions[v] - centre, breadth_axis);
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

Skeleton fit_default_skeleton(const Mesh& mesh, const std::string& name) {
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
