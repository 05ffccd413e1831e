#include "rig/default_skeleton_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <map>
#include <numbers>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "dffd/error.h"
#include "mesh/hand_generator.h"
#include "mesh/mesh_queries.h"
#include "mesh/vertex_weld.h"
#include "rig/bone_layout.h"
#include "rig/digit_joints.h"
#include "rig/hand_skeleton.h"
#include "rig/knuckle_frame.h"
#include "rig/rigid.h"
#include "rig/skin_extremities.h"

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
    const double a = glm::length(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]])) / 6;
    for (int v : t) area[v] += a;
  }
  return area;
}

/// Per vertex, the joint whose bone (to each child; a last joint's to its digit's tip) is nearest;
/// -1 when there are none. Unlike bone_layout it needs no skin beyond the last joints.
std::vector<int> nearest_bones(const Mesh& mesh, const Skeleton& skeleton, const std::array<glm::dvec3, 5>& tips) {
  std::vector<BoneSegment> segments;
  const char* last[] = {"thumb_ip", "index_dip", "middle_dip", "ring_dip", "pinky_dip"};
  for (std::size_t j = 0; j < skeleton.size(); ++j)
    if (const int p = skeleton.joint(j).parent; p >= 0) segments.push_back({p, skeleton.joint(p).center, skeleton.joint(j).center});
  for (int d = 0; d < 5; ++d)
    if (const auto j = skeleton.find(last[d])) segments.push_back({*j, skeleton.joint(*j).center, tips[d]});
  std::vector<int> owner(mesh.vertex_count(), -1);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    double best = INFINITY;
    for (const BoneSegment& s : segments)
      if (const double d = segment_distance(s, mesh.positions[v]); d < best) best = d, owner[v] = s.joint;
  }
  return owner;
}

double width_of(const Mesh& mesh, const Skeleton& skeleton, const std::vector<int>& owner, const glm::dvec3& across) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    // The middle, ring and little finger's metacarpals: the index's skin meets the thumb's web,
    // which a spread thumb stretches out across.
    const std::string& bone = owner[v] < 0 ? std::string() : skeleton.joint(owner[v]).name;
    if (!bone.ends_with("_cmc") || bone.starts_with("thumb") || bone.starts_with("index")) continue;
    lo = std::min(lo, glm::dot(mesh.positions[v], across));
    hi = std::max(hi, glm::dot(mesh.positions[v], across));
  }
  return hi > lo ? hi - lo : 0;
}

/// The rotation taking unit `a` onto unit `b` (about their common normal).
glm::dmat3 rotation_onto(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 axis = glm::cross(a, b);
  const double s = glm::length(axis), c = glm::dot(a, b);
  if (s < 1e-12) return glm::dmat3(1.0);
  return axis_rotation(axis * (1.0 / s), std::atan2(s, c) * 180 / std::numbers::pi);
}

/// Per digit (thumb, index, middle, ring, pinky), its tip found on the skin, if it was.
using DigitTargets = std::array<std::optional<glm::dvec3>, 5>;

/// The skin's extremities farthest from the wrist end along the skin (skin_extremities) as the
/// digits' tips: the four farthest are the fingers' (index to pinky across the palm, along the
/// frame's x, away from the thumb), the fifth the thumb's. None when the skin has fewer than five,
/// or a finger's lies in the lower half of the hand (then it is not a hand's finger end).
DigitTargets digit_targets(const Mesh& mesh, const HandFrame& frame) {
  std::vector<int> sources;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if (glm::dot(mesh.positions[v] - frame.centre, frame.y) <= frame.wrist_end + 0.02 * frame.length) sources.push_back(static_cast<int>(v));
  std::vector<int> peaks = skin_extremities(mesh, sources, 0.08 * frame.length, 5);
  DigitTargets out;
  if (peaks.size() < 5) return out;
  std::vector<int> fingers(peaks.begin(), peaks.begin() + 4);
  for (const int f : fingers)
    if (glm::dot(mesh.positions[f] - frame.centre, frame.y) < frame.wrist_end + 0.5 * frame.length) return out;
  std::sort(fingers.begin(), fingers.end(),
            [&](int a, int b) { return glm::dot(mesh.positions[a], frame.x) < glm::dot(mesh.positions[b], frame.x); });
  out[0] = mesh.positions[peaks[4]];
  for (int f = 0; f < 4; ++f) out[f + 1] = mesh.positions[fingers[f]];
  return out;
}

/// Each digit's chain turned about its base joint and scaled so that its tip (`tips`, placed with
/// the skeleton, moved with it) lands on the skin's furthest point that way among the vertices its
/// bones own.
void aim_digits(const Mesh& mesh, std::vector<HandJoint>& joints, std::array<glm::dvec3, 5>& tips, const DigitTargets& targets) {
  const Skeleton skeleton = hand_skeleton(joints);
  const std::vector<int> owner = nearest_bones(mesh, skeleton, tips);
  const auto index = [&](const std::string& n) {
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (joints[j].name == n) return static_cast<int>(j);
    return -1;
  };
  const std::array<std::array<const char*, 3>, 5> chains{{{"thumb_cmc", "thumb_mcp", "thumb_ip"},
                                                          {"index_mcp", "index_pip", "index_dip"},
                                                          {"middle_mcp", "middle_pip", "middle_dip"},
                                                          {"ring_mcp", "ring_pip", "ring_dip"},
                                                          {"pinky_mcp", "pinky_pip", "pinky_dip"}}};
  for (int d = 0; d < 5; ++d) {
    std::array<int, 3> chain;
    for (int k = 0; k < 3; ++k) chain[k] = index(chains[d][k]);
    const glm::dvec3 base = joints[chain[0]].center;
    const glm::dvec3 to_tip = tips[d] - base;
    if (!(glm::length(to_tip) > 0)) continue;
    const glm::dvec3 way = glm::normalize(to_tip);
    // The digit's tip on the skin (skin_extremities), else the farthest skin its bones own that way.
    double reach = -INFINITY;
    glm::dvec3 far;
    if (targets[d]) {
      far = *targets[d];
      reach = glm::length(far - base);
    } else {
      for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
        const int o = owner[v];
        if (o != chain[1] && o != chain[2]) continue;
        const double a = glm::dot(mesh.positions[v] - base, way);
        if (a > reach) reach = a, far = mesh.positions[v];
      }
    }
    if (!(reach > 0)) continue;
    const glm::dmat3 r = rotation_onto(way, glm::normalize(far - base));
    const double k = glm::length(far - base) / glm::length(to_tip);
    tips[d] = far;
    for (int m = 0; m < 3; ++m) {
      HandJoint& j = joints[chain[m]];
      if (m > 0) j.center = base + r * (j.center - base) * k;
      // The thumb's saddle joint keeps the palm's axes; the others turn with their digit.
      if (m > 0 || d > 0)
        for (HandDof& dof : j.dofs) dof.axis = glm::normalize(r * dof.axis);
    }
  }
}

/// The rotation that best takes the directions a onto b, from h = sum a b^T (Kabsch).
glm::dmat3 kabsch(const Eigen::Matrix3d& h) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  glm::dmat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[j][i] = r(i, j);  // glm is column-major
  return out;
}

glm::dvec3 joint_center(const std::vector<HandJoint>& joints, const std::string& name) {
  for (const HandJoint& j : joints)
    if (j.name == name) return j.center;
  throw std::logic_error("no default joint " + name);
}

/// The least tilt of the palm (degrees) that the fingers' lines correct: below it, what the
/// lines show is their own noise (1.2 to 2.6 degrees on the family's hands with straight fingers;
/// fingers curled 20 to 25 degrees at each joint show 15).
constexpr double kLeastTilt = 5;

bool is_closed(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
  for (const auto& [edge, count] : edges)
    if (count != 2) return false;
  return true;
}

/// wrist_end_middle() of `mesh` with `frame`'s long axis replaced by `y` (unit).
glm::dvec3 wrist_end_along(const Mesh& mesh, const HandFrame& frame, const glm::dvec3& y) {
  HandFrame tilted = frame;
  tilted.y = y;
  tilted.wrist_end = INFINITY;
  for (const glm::dvec3& p : mesh.positions) tilted.wrist_end = std::min(tilted.wrist_end, glm::dot(p - frame.centre, y));
  return wrist_end_middle(mesh, tilted);
}

}  // namespace

glm::dvec3 wrist_end_middle(const Mesh& mesh, const HandFrame& frame) {
  const std::vector<double> area = vertex_areas(mesh);
  glm::dvec3 sum(0.0);
  double total = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if (glm::dot(mesh.positions[v] - frame.centre, frame.y) <= frame.wrist_end + 0.05 * frame.length) {
      sum += mesh.positions[v] * area[v];
      total += area[v];
    }
  // A skin open at the wrist (no cap) gets the cap it lacks: each edge of its open rim within
  // that band fanned to the rim's middle, so that its end weighs as a closed skin's does.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
  const auto in_band = [&](int v) { return glm::dot(mesh.positions[v] - frame.centre, frame.y) <= frame.wrist_end + 0.05 * frame.length; };
  std::vector<std::pair<int, int>> rim;
  glm::dvec3 rim_middle(0.0);
  for (const auto& [edge, count] : edges)
    if (count == 1 && in_band(edge.first) && in_band(edge.second)) {
      rim.push_back(edge);
      rim_middle += (mesh.positions[edge.first] + mesh.positions[edge.second]) * 0.5;
    }
  if (!rim.empty()) {
    rim_middle /= static_cast<double>(rim.size());
    for (const auto& [a, b] : rim) {
      const glm::dvec3 &p = mesh.positions[a], &q = mesh.positions[b];
      const double cap = 0.5 * glm::length(glm::cross(p - rim_middle, q - rim_middle));
      for (const glm::dvec3& corner : {p, q, rim_middle}) sum += corner * (cap / 3);
      total += cap;
    }
  }
  const glm::dvec3 c = total > 0 ? sum / total : frame.centre;
  return c + frame.y * (frame.wrist_end - glm::dot(c - frame.centre, frame.y));
}

/// (A test keeps it in step with assets/hand.obj.)
const glm::dvec3 kBundledWristEndMiddle{0.16497345517137482, -0.070431626991445118, 0.025522908225515915};

/// (A test keeps them and kBundledPalmWidth in step with assets/hand.obj.)
const double kBundledPalmWidth = 6.2115454746959555;
const std::array<glm::dvec3, 5> kBundledTips{{{-5.6349882392601582, 11.072036191822907, -2.5915732100393858},
                                        {-3.5908590724291605, 17.518057946840564, -0.91715326761834293},
                                        {-0.91661050420207646, 18.945109393018438, -0.91668122664246976},
                                        {1.8242618205521692, 18.027359952523963, -0.96438832574485889},
                                        {4.2898693192984965, 15.410378676596183, -0.9595822226371078}}};

/// hand_frame() of the bundled hand, assets/hand.obj (a test keeps it in step with the file).
const HandFrame kBundledHandFrame{{-0.45146570949045456, 8.4663919375859447, -0.46604267273197997},
                                   {0.9919882492034906, 0.022247239267745154, 0.12435583535627673},
                                   {-0.019353999108916161, 0.99951428296641431, -0.024425823724640961},
                                   {-0.12483884075353226, 0.021823347385285765, 0.99193699666269941},
                                   19.045371270500603, -8.5566145412324914};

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
    const glm::dvec3& p = mesh.positions[v];
    mean += area[v] * Eigen::Vector3d(p.x, p.y, p.z);
    total += area[v];
  }
  if (!(total > 0)) cannot("the mesh has no area");
  mean /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const glm::dvec3& p = mesh.positions[v];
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
      wrist_middle += area[v] * glm::dot(mesh.positions[v] - centre, breadth_axis);
      wrist_area += area[v];
    }
  if (wrist_area > 0) wrist_middle /= wrist_area;
  double plus = 0, minus = 0;
  for (std::size_t v = 0; v < along.size(); ++v) {
    if (along[v] > wrist_end + 0.55 * extent) continue;
    const double side = glm::dot(mesh.positions[v] - centre, breadth_axis) - wrist_middle;
    plus = std::max(plus, side);
    minus = std::max(minus, -side);
  }
  bool thumb_on_plus = plus > minus;
  if (std::abs(plus - minus) < 0.05 * extent) {
    // A thumb tucked against the palm, or fingers curled over it, reaches out no farther than the
    // other side: then the thumb's tip tells, the fifth end of the skin from the wrist (after the
    // four fingers'), on its side of the fingertips.
    std::vector<int> sources;
    for (std::size_t v = 0; v < along.size(); ++v)
      if (along[v] <= wrist_end + 0.02 * extent) sources.push_back(static_cast<int>(v));
    const std::vector<int> ends = skin_extremities(mesh, sources, 0.08 * extent, 5);
    if (ends.size() < 5) cannot("it has no side that reaches out like a thumb, and fewer than five digit ends");
    glm::dvec3 fingertips(0.0);
    for (int k = 0; k < 4; ++k) fingertips += mesh.positions[ends[k]] * 0.25;
    const double side = glm::dot(mesh.positions[ends[4]] - fingertips, breadth_axis);
    if (std::abs(side) < 0.05 * extent) cannot("it has no side that reaches out like a thumb, and no digit end to one side of the others");
    thumb_on_plus = side > 0;
  }
  HandFrame frame;
  frame.centre = centre;
  frame.x = thumb_on_plus ? -breadth_axis : breadth_axis;  // a right hand's thumb is on -x
  frame.y = length_axis;
  frame.z = glm::cross(frame.x, frame.y);  // the back of a right hand
  frame.length = extent;
  frame.wrist_end = wrist_end;
  return frame;
}

Skeleton fit_default_skeleton(const Mesh& file_mesh, const std::string& name, const FitOptions& options, std::vector<std::string>* notes) {
  const Mesh mesh = welded_mesh(file_mesh, weld_equal_positions(file_mesh.positions));
  const HandFrame in = hand_frame(mesh, name);
  const HandFrame& ref = kBundledHandFrame;
  // Reference coordinates -> the input's: through both hands' principal frames, from the wrist's end.
  glm::dmat3 correction = glm::dmat3(1.0);
  const auto turn = [&](const glm::dvec3& a) {
    return correction * (in.x * glm::dot(a, ref.x) + in.y * glm::dot(a, ref.y) + in.z * glm::dot(a, ref.z));
  };
  glm::dvec3 in_end = wrist_end_middle(mesh, in);
  const glm::dvec3 ref_end = kBundledWristEndMiddle;
  std::vector<HandJoint> joints;
  std::array<glm::dvec3, 5> tips;
  const auto place_all = [&](double scale) {
    const auto place = [&](const glm::dvec3& p) { return in_end + turn(p - ref_end) * scale; };
    joints = default_hand_joints();
    for (HandJoint& j : joints) {
      j.center = place(j.center);
      for (HandDof& d : j.dofs) d.axis = glm::normalize(turn(d.axis));
    }
    for (int d = 0; d < 5; ++d) tips[d] = place(kBundledTips[d]);
  };
  place_all(in.length / ref.length);
  // The digits' tips on the skin.
  const DigitTargets targets = digit_targets(mesh, in);
  // The principal axes tilt with a spread thumb: turn the skeleton so that the wrist's end and the
  // four fingertips match the skin's best (Kabsch, about the wrist's end).
  {
    const Skeleton placed = hand_skeleton(joints);
    const std::vector<int> owner = nearest_bones(mesh, placed, tips);
    const char* fingers[] = {"index", "middle", "ring", "pinky"};
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    int found = 0;
    for (int f = 0; f < 4; ++f) {
      const int mcp = *placed.find(std::string(fingers[f]) + "_mcp"), pip = *placed.find(std::string(fingers[f]) + "_pip"),
                dip = *placed.find(std::string(fingers[f]) + "_dip");
      const glm::dvec3 base = placed.joint(mcp).center, way = glm::normalize(tips[f + 1] - base);
      double reach = -INFINITY;
      glm::dvec3 far;
      if (targets[f + 1]) {
        far = *targets[f + 1];
        reach = 1;
      } else {
        for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
          if ((owner[v] == pip || owner[v] == dip) && glm::dot(mesh.positions[v] - base, way) > reach)
            reach = glm::dot(mesh.positions[v] - base, way), far = mesh.positions[v];
      }
      if (!(reach > 0)) continue;
      const glm::dvec3 a = glm::normalize(tips[f + 1] - in_end), b = glm::normalize(far - in_end);
      h += Eigen::Vector3d(a.x, a.y, a.z) * Eigen::Vector3d(b.x, b.y, b.z).transpose();
      ++found;
    }
    if (found >= 3) {
      correction = kabsch(h);
      // The wrist's end found again along the corrected long axis: the tilted one cuts the
      // forearm aslant, and the middle of that cut lies off the forearm's axis.
      in_end = wrist_end_along(mesh, in, glm::normalize(turn(ref.y)));
      place_all(in.length / ref.length);
    }
  }
  // The palm's width sets the scale: a hand with long fingers is longer, not bigger. Measured with
  // the digits aimed at their tips on the skin, so that a spread thumb's skin goes to the thumb's
  // bones, and across from the index's tip to the little finger's, not along the principal axis a
  // spread thumb tilts.
  aim_digits(mesh, joints, tips, targets);
  const Skeleton first = hand_skeleton(joints);
  const double width = palm_width(mesh, first, tips, glm::normalize(turn(ref.y)));
  double scale = in.length / ref.length;
  if (width > 0) place_all(scale = width / kBundledPalmWidth);
  aim_digits(mesh, joints, tips, targets);
  if (options.knuckles_from_skin) {
    const auto palm_back = [&] {
      std::map<std::string, glm::dvec3> centres;
      for (const HandJoint& j : joints) centres[j.name] = j.center;
      return knuckle_frame(centres, false).back;
    };
    // Fingers curled at their MCPs tilt the principal axes and the fingertips' directions, and
    // the palm with them: turned back (about the wrist's end) so that the MCPs sit on their
    // fingers' lines into the palm, when that is more than the lines' own noise.
    // The wrist's end is found again along the corrected long axis (a tilted one cuts the forearm
    // aslant), and the lines looked at once more from there.
    for (int round = 0; round < 2; ++round) {
      const std::array<std::optional<glm::dvec3>, 4> on_lines = mcps_on_finger_lines(mesh, joints, tips, palm_back(), in.length);
      Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
      int lines = 0;
      const char* fingers[] = {"index_mcp", "middle_mcp", "ring_mcp", "pinky_mcp"};
      for (int f = 0; f < 4; ++f) {
        if (!on_lines[f]) continue;
        const glm::dvec3 a = joint_center(joints, fingers[f]) - in_end, b = *on_lines[f] - in_end;
        h += Eigen::Vector3d(a.x, a.y, a.z) * Eigen::Vector3d(b.x, b.y, b.z).transpose();
        ++lines;
      }
      if (lines < 3) break;
      const glm::dmat3 tilt = kabsch(h);
      const double angle = std::acos(std::clamp((tilt[0][0] + tilt[1][1] + tilt[2][2] - 1) / 2, -1.0, 1.0)) * 180 / std::numbers::pi;
      if (angle <= kLeastTilt) break;
      correction = tilt * correction;
      in_end = wrist_end_along(mesh, in, glm::normalize(turn(ref.y)));
      place_all(scale);
      aim_digits(mesh, joints, tips, targets);
    }
    std::vector<std::string> placed;
    place_digit_joints(mesh, joints, tips, palm_back(), in.length, placed);
    if (notes) notes->insert(notes->end(), placed.begin(), placed.end());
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
    along[v] = glm::dot(mesh.positions[v] - frame.centre, frame.y);
    thumbward[v] = -glm::dot(mesh.positions[v] - frame.centre, frame.x);
    lo = std::min(lo, along[v]);
  }
  for (std::size_t v = 0; v < n; ++v)
    if (along[v] <= lo + 0.55 * frame.length) far = std::max(far, thumbward[v]);
  double z = 0;
  int count = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (along[v] <= lo + 0.55 * frame.length && thumbward[v] >= 0.7 * far) {
      z += glm::dot(mesh.positions[v] - frame.centre, frame.z);
      ++count;
    }
  return count > 0 && z > 0;
}

FittedSkeleton fit_hand_skeleton(const Mesh& mesh, const std::string& name, const FitOptions& options) {
  const HandFrame frame = hand_frame(mesh, name);
  FittedSkeleton out;
  if (!is_left_hand(mesh, frame)) {
    out.skeleton = fit_default_skeleton(mesh, name, options, &out.notes);
    return out;
  }
  const auto mirror = [&](const glm::dvec3& p) { return p - frame.x * (2 * glm::dot(p - frame.centre, frame.x)); };
  const auto mirror_axis = [&](const glm::dvec3& a) { return -(a - frame.x * (2 * glm::dot(a, frame.x))); };
  Mesh mirrored = mesh;
  for (glm::dvec3& p : mirrored.positions) p = mirror(p);
  for (auto& t : mirrored.triangles) std::swap(t[1], t[2]);
  const Skeleton right = fit_default_skeleton(mirrored, name, options, &out.notes);
  std::vector<Joint> joints = right.joints();
  for (Joint& j : joints) {
    j.center = mirror(j.center);
    for (Dof& d : j.dofs) d.axis = glm::normalize(mirror_axis(d.axis));
  }
  out.skeleton = Skeleton(std::move(joints));
  out.left = true;
  return out;
}

double palm_width(const Mesh& mesh, const Skeleton& skeleton, const std::array<glm::dvec3, 5>& tips, const glm::dvec3& up) {
  const glm::dvec3 span = tips[4] - tips[1];
  const glm::dvec3 across = span - up * glm::dot(span, up);
  if (!(glm::length(across) > 0)) return 0;
  return width_of(mesh, skeleton, nearest_bones(mesh, skeleton, tips), glm::normalize(across));
}

}  // namespace handrig
