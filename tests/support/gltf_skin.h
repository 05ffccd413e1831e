#pragma once
// A skinned glTF file read back with tinygltf and evaluated independently of handrig's own skinning
// code: joint matrices from the file's node hierarchy and inverse bind matrices, joint rotations
// from the DOF axes in the node's extras (Eigen's AngleAxis), morph weights from the extras'
// tables, then x' = sum_k w_k M_k (x + sum_t m_t d_t). Header-only; include where tinygltf is
// linked (TinyGLTF::TinyGLTF). Positions in the file's units.
#include <tiny_gltf.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace handrig::testing {

/// An accessor's elements as doubles (float, unsigned byte/short/int components), tightly packed.
inline std::vector<double> accessor_values(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(index);
  const tinygltf::BufferView& view = m.bufferViews.at(a.bufferView);
  const unsigned char* data = m.buffers.at(view.buffer).data.data() + view.byteOffset + a.byteOffset;
  const int components = tinygltf::GetNumComponentsInType(a.type);
  const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
  const std::size_t stride = view.byteStride ? view.byteStride : static_cast<std::size_t>(components * size);
  std::vector<double> out;
  for (std::size_t i = 0; i < a.count; ++i)
    for (int c = 0; c < components; ++c) {
      const unsigned char* p = data + i * stride + c * size;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); out.push_back(f); break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out.push_back(*p); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t s; std::memcpy(&s, p, 2); out.push_back(s); break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t s; std::memcpy(&s, p, 4); out.push_back(s); break; }
        default: throw std::runtime_error("unexpected component type");
      }
    }
  return out;
}

struct GltfDriver {
  int joint, dof;  // joint: index in the skin's joints (1.. for the skeleton's joints)
  std::vector<double> angles, values;
  int dof2 = -1;  // a bilinear table over (dof, dof2): values[i * angles2.size() + k]
  std::vector<double> angles2;
  int joint2 = -1;  // the skin joint of dof2 (-1: joint)
};

struct GltfSkin {
  tinygltf::Model model;
  std::vector<Eigen::Vector3d> positions;
  int influences = 0;
  std::vector<std::vector<std::pair<int, double>>> weights;  // per vertex: (skin joint, weight) with weight > 0
  std::vector<std::vector<Eigen::Vector3d>> targets;         // per target, per vertex
  std::vector<std::string> joint_names;                      // the skin's joints, handrig's names (extras' nodes map)
  std::vector<std::string> node_names;                       // the skin's joints as the nodes are named
  std::vector<int> parent;                                    // per skin joint, -1 for the root
  std::vector<Eigen::Vector3d> translation;                   // per skin joint, local
  std::vector<Eigen::Matrix4d> inverse_bind;
  std::vector<std::vector<Eigen::Vector3d>> axes;  // per skin joint, its DOF axes (extras)
  std::vector<std::vector<GltfDriver>> drivers;    // per target
  std::vector<int> indices;
};

/// Where `a` falls among `knots`: the knot below and the fraction towards the next (clamped).
inline std::pair<std::size_t, double> bracket(const std::vector<double>& knots, double a) {
  if (a <= knots.front()) return {0, 0.0};
  if (a >= knots.back()) return {knots.size() - 2, 1.0};
  std::size_t k = 1;
  while (knots[k] < a) ++k;
  return {k - 1, (a - knots[k - 1]) / (knots[k] - knots[k - 1])};
}

/// `angles` per skin joint.
inline double table(const GltfDriver& d, const std::vector<std::array<double, 2>>& angles) {
  if (d.angles.size() == 1) return d.values[0];
  const auto [i, s] = bracket(d.angles, angles[d.joint][d.dof]);
  if (d.dof2 < 0) return d.values[i] * (1 - s) + d.values[i + 1] * s;
  const auto [k, t] = bracket(d.angles2, angles[d.joint2 < 0 ? d.joint : d.joint2][d.dof2]);
  const std::size_t n = d.angles2.size();
  const auto v = [&](std::size_t a, std::size_t b) { return d.values[a * n + b]; };
  return (1 - s) * ((1 - t) * v(i, k) + t * v(i, k + 1)) + s * ((1 - t) * v(i + 1, k) + t * v(i + 1, k + 1));
}

inline GltfSkin read_gltf_skin(const std::string& path) {
  GltfSkin s;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadBinaryFromFile(&s.model, &err, &warn, path)) throw std::runtime_error(path + ": " + err);
  const tinygltf::Model& m = s.model;
  const tinygltf::Primitive& prim = m.meshes.at(0).primitives.at(0);
  const std::vector<double> p = accessor_values(m, prim.attributes.at("POSITION"));
  for (std::size_t i = 0; i < p.size(); i += 3) s.positions.emplace_back(p[i], p[i + 1], p[i + 2]);
  for (const double i : accessor_values(m, prim.indices)) s.indices.push_back(static_cast<int>(i));
  const std::size_t G = s.positions.size();
  s.weights.resize(G);
  for (int set = 0; prim.attributes.count("JOINTS_" + std::to_string(set)); ++set) {
    const std::vector<double> j = accessor_values(m, prim.attributes.at("JOINTS_" + std::to_string(set)));
    const std::vector<double> w = accessor_values(m, prim.attributes.at("WEIGHTS_" + std::to_string(set)));
    s.influences += 4;
    for (std::size_t v = 0; v < G; ++v)
      for (int k = 0; k < 4; ++k)
        if (w[4 * v + k] != 0) s.weights[v].emplace_back(static_cast<int>(j[4 * v + k]), w[4 * v + k]);
  }
  for (const auto& target : prim.targets) {
    const std::vector<double> d = accessor_values(m, target.at("POSITION"));
    std::vector<Eigen::Vector3d> t;
    for (std::size_t i = 0; i < d.size(); i += 3) t.emplace_back(d[i], d[i + 1], d[i + 2]);
    s.targets.push_back(t);
  }
  const tinygltf::Skin& skin = m.skins.at(0);
  std::map<int, int> slot_of_node;
  for (std::size_t k = 0; k < skin.joints.size(); ++k) slot_of_node[skin.joints[k]] = static_cast<int>(k);
  s.parent.assign(skin.joints.size(), -1);
  const std::vector<double> ibm = accessor_values(m, skin.inverseBindMatrices);
  for (std::size_t k = 0; k < skin.joints.size(); ++k) {
    const tinygltf::Node& node = m.nodes.at(skin.joints[k]);
    s.joint_names.push_back(node.name);
    s.node_names.push_back(node.name);
    s.translation.emplace_back(node.translation.size() == 3 ? Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2])
                                                            : Eigen::Vector3d::Zero());
    for (const int child : node.children) s.parent.at(slot_of_node.at(child)) = static_cast<int>(k);
    Eigen::Matrix4d b;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) b(r, c) = ibm[16 * k + 4 * c + r];  // column-major
    s.inverse_bind.push_back(b);
  }
  const tinygltf::Value& extras = m.nodes.at(0).extras.Get("handrig_correctives");
  const tinygltf::Value& nodes = extras.Get("nodes");
  std::map<std::string, std::string> joint_of_node;
  for (const std::string& key : nodes.Keys()) joint_of_node[nodes.Get(key).Get<std::string>()] = key;
  for (std::string& name : s.joint_names)
    if (const auto it = joint_of_node.find(name); it != joint_of_node.end()) name = it->second;
  s.axes.resize(skin.joints.size());
  for (std::size_t k = 1; k < skin.joints.size(); ++k) {
    const tinygltf::Value& dofs = extras.Get("joints").Get(s.joint_names[k]);
    for (std::size_t d = 0; d < dofs.ArrayLen(); ++d) {
      const tinygltf::Value& a = dofs.Get(static_cast<int>(d)).Get("axis");
      s.axes[k].emplace_back(a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble(), a.Get(2).GetNumberAsDouble());
    }
  }
  const tinygltf::Value& targets = extras.Get("targets");
  for (std::size_t t = 0; t < targets.ArrayLen(); ++t) {
    const tinygltf::Value& drivers = targets.Get(static_cast<int>(t)).Get("drivers");
    std::vector<GltfDriver> list;
    for (std::size_t i = 0; i < drivers.ArrayLen(); ++i) {
      const tinygltf::Value& d = drivers.Get(static_cast<int>(i));
      GltfDriver g{-1, -1, {}, {}};
      const std::string joint2 = d.Has("joint2") ? d.Get("joint2").Get<std::string>() : d.Get("joint").Get<std::string>();
      for (std::size_t k = 0; k < s.joint_names.size(); ++k) {
        if (s.joint_names[k] == d.Get("joint").Get<std::string>()) g.joint = static_cast<int>(k);
        if (d.Has("joint2") && s.joint_names[k] == joint2) g.joint2 = static_cast<int>(k);
      }
      const auto dof_index = [&](const std::string& joint, const std::string& dof) {
        const tinygltf::Value& dofs = extras.Get("joints").Get(joint);
        for (std::size_t k = 0; k < dofs.ArrayLen(); ++k)
          if (dofs.Get(static_cast<int>(k)).Get("dof").Get<std::string>() == dof) return static_cast<int>(k);
        throw std::runtime_error("joint " + joint + " has no DOF " + dof);
      };
      g.dof = dof_index(d.Get("joint").Get<std::string>(), d.Get("dof").Get<std::string>());
      if (d.Has("dof2")) g.dof2 = dof_index(joint2, d.Get("dof2").Get<std::string>());
      const auto numbers = [&](const char* key) {
        std::vector<double> out;
        for (std::size_t k = 0; k < d.Get(key).ArrayLen(); ++k) out.push_back(d.Get(key).Get(static_cast<int>(k)).GetNumberAsDouble());
        return out;
      };
      g.angles = numbers("angles");
      g.values = numbers("values");
      if (d.Has("dof2")) g.angles2 = numbers("angles2");
      list.push_back(g);
    }
    s.drivers.push_back(list);
  }
  return s;
}

/// The skin for given local joint rotations (per skin joint) and morph weights.
inline std::vector<Eigen::Vector3d> pose_gltf_skin(const GltfSkin& s, const std::vector<Eigen::Quaterniond>& local,
                                                   const std::vector<double>& morph) {
  const std::size_t J = s.joint_names.size();
  std::vector<Eigen::Matrix4d> world(J), joint(J);
  for (std::size_t k = 0; k < J; ++k) {  // parents come first in the skin's joint order
    Eigen::Matrix4d l = Eigen::Matrix4d::Identity();
    l.topLeftCorner<3, 3>() = local[k].toRotationMatrix();
    l.topRightCorner<3, 1>() = s.translation[k];
    world[k] = s.parent[k] < 0 ? l : Eigen::Matrix4d(world[s.parent[k]] * l);
    joint[k] = world[k] * s.inverse_bind[k];
  }
  std::vector<Eigen::Vector3d> out(s.positions.size());
  for (std::size_t v = 0; v < s.positions.size(); ++v) {
    Eigen::Vector3d x = s.positions[v];
    for (std::size_t t = 0; t < s.targets.size(); ++t) x += morph[t] * s.targets[t][v];
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (const auto& [k, w] : s.weights[v]) y += w * (joint[k] * x.homogeneous()).head<3>();
    out[v] = y;
  }
  return out;
}

/// The skin for joint angles in degrees (per skin joint, per DOF): R(ax0, a0) R(ax1, a1), morph
/// weights from the extras' tables.
inline std::vector<Eigen::Vector3d> pose_gltf_skin(const GltfSkin& s, const std::vector<std::array<double, 2>>& angles) {
  std::vector<Eigen::Quaterniond> local(s.joint_names.size(), Eigen::Quaterniond::Identity());
  for (std::size_t k = 1; k < local.size(); ++k)
    for (std::size_t d = 0; d < s.axes[k].size(); ++d)
      local[k] = local[k] * Eigen::Quaterniond(Eigen::AngleAxisd(angles[k][d] * M_PI / 180, s.axes[k][d]));
  std::vector<double> morph;
  for (const std::vector<GltfDriver>& list : s.drivers) {
    double w = 0;
    for (const GltfDriver& d : list) w += table(d, angles);
    morph.push_back(w);
  }
  return pose_gltf_skin(s, local, morph);
}

/// The skin at `time` (seconds) of animation `a`, from its channels as glTF defines them: the
/// first and last values held beyond the ends; LINEAR: slerp (rotations) or lerp (weights) between
/// the samples around the time; STEP: the sample at or before it.
inline std::vector<Eigen::Vector3d> animated_gltf_skin(const GltfSkin& s, int a, double time) {
  const tinygltf::Animation& anim = s.model.animations.at(a);
  const tinygltf::Skin& skin = s.model.skins.at(0);
  std::vector<Eigen::Quaterniond> local(s.joint_names.size(), Eigen::Quaterniond::Identity());
  std::vector<double> morph(s.targets.size(), 0.0);
  for (const tinygltf::AnimationChannel& c : anim.channels) {
    const tinygltf::AnimationSampler& sampler = anim.samplers.at(c.sampler);
    const std::vector<double> in = accessor_values(s.model, sampler.input);
    const std::vector<double> out = accessor_values(s.model, sampler.output);
    std::size_t i = 0;  // in[i] <= time < in[i + 1], or an end
    while (i + 1 < in.size() && in[i + 1] <= time + 1e-7) ++i;
    double f = 0;
    if (i + 1 < in.size() && time > in[i] && sampler.interpolation == "LINEAR") f = (time - in[i]) / (in[i + 1] - in[i]);
    const std::size_t next = std::min(i + 1, in.size() - 1);
    if (c.target_path == "rotation") {
      const auto q = [&](std::size_t k) { return Eigen::Quaterniond(out[4 * k + 3], out[4 * k], out[4 * k + 1], out[4 * k + 2]).normalized(); };
      for (std::size_t k = 0; k < skin.joints.size(); ++k)
        if (skin.joints[k] == c.target_node) local[k] = q(i).slerp(f, q(next));
    } else if (c.target_path == "weights") {
      const std::size_t n = morph.size();
      for (std::size_t t = 0; t < n; ++t) morph[t] = out[i * n + t] * (1 - f) + out[next * n + t] * f;
    }
  }
  return pose_gltf_skin(s, local, morph);
}

}  // namespace handrig::testing
