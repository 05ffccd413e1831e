#include "exchange/gltf_export.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <sstream>
#include <tuple>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "dffd/error.h"
#include "mesh/atomic_file.h"
#include "mesh/normals.h"

namespace handrig {
namespace {

/// The model being built and its one buffer.
struct Builder {
  tinygltf::Model model;
  std::vector<unsigned char>& bytes() { return model.buffers[0].data; }

  Builder() {
    model.asset.version = "2.0";
    model.asset.generator = "handrig";
    model.buffers.emplace_back();
  }

  /// A buffer view of `data` (4-byte aligned) and an accessor over it.
  template <typename T>
  int accessor(const std::vector<T>& data, int component, int type, std::size_t count, int target,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    std::vector<unsigned char>& b = bytes();
    while (b.size() % 4) b.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = b.size();
    view.byteLength = data.size() * sizeof(T);
    view.target = target;
    b.resize(b.size() + view.byteLength);
    std::memcpy(b.data() + view.byteOffset, data.data(), view.byteLength);
    model.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
    a.byteOffset = 0;
    a.componentType = component;
    a.type = type;
    a.count = count;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  int vec3s(const std::vector<float>& xyz, int target) {
    std::vector<double> lo(3, 0), hi(3, 0);
    const std::size_t n = xyz.size() / 3;
    for (int a = 0; a < 3 && n; ++a) {
      lo[a] = hi[a] = xyz[a];
      for (std::size_t i = 0; i < n; ++i) {
        lo[a] = std::min<double>(lo[a], xyz[3 * i + a]);
        hi[a] = std::max<double>(hi[a], xyz[3 * i + a]);
      }
    }
    return accessor(xyz, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, target, lo, hi);
  }
};

tinygltf::Value to_value(const nlohmann::json& j) {
  if (j.is_object()) {
    tinygltf::Value::Object o;
    for (const auto& item : j.items()) o[item.key()] = to_value(item.value());
    return tinygltf::Value(std::move(o));
  }
  if (j.is_array()) {
    tinygltf::Value::Array a;
    for (const auto& e : j) a.push_back(to_value(e));
    return tinygltf::Value(std::move(a));
  }
  if (j.is_string()) return tinygltf::Value(j.get<std::string>());
  if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
  if (j.is_number_integer()) return tinygltf::Value(j.get<int>());
  if (j.is_number()) return tinygltf::Value(j.get<double>());
  return {};
}

/// The local rotation of joint j as a glTF quaternion [x, y, z, w].
std::vector<double> joint_quaternion(const Joint& joint, const std::array<double, 2>& angles) {
  const glm::dquat q = glm::normalize(glm::quat_cast(joint_rotation(joint, angles)));
  return {q.x, q.y, q.z, q.w};
}

void check(bool ok, const std::string& path, const std::string& what) {
  if (!ok) throw InputError(path + ": cannot export: " + what);
}

/// The joint nodes (1: forearm, 2 + j: joint j) and the skin of node 0.
void add_skeleton(Builder& b, const GltfExport& scene) {
  const Skeleton& s = *scene.skeleton;
  const double k = scene.scale;
  const glm::dvec3 origin = s.joint(s.order().front()).center;
  tinygltf::Skin skin;
  skin.name = scene.name + "_skin";
  std::vector<float> ibm;
  const auto add_ibm = [&](const glm::dvec3& c) {
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(-k * c.x), float(-k * c.y), float(-k * c.z), 1};
    ibm.insert(ibm.end(), m, m + 16);
  };
  tinygltf::Node forearm;
  forearm.name = "forearm";
  forearm.translation = {k * origin.x, k * origin.y, k * origin.z};
  b.model.nodes.push_back(forearm);
  skin.joints.push_back(1);
  add_ibm(origin);
  for (std::size_t j = 0; j < s.size(); ++j) {
    const Joint& joint = s.joint(j);
    const glm::dvec3 from = joint.parent >= 0 ? s.joint(joint.parent).center : origin;
    tinygltf::Node node;
    node.name = joint.source_name.empty() ? joint.name : joint.source_name;
    const glm::dvec3 t = (joint.center - from) * k;
    node.translation = {t.x, t.y, t.z};
    b.model.nodes.push_back(node);
    skin.joints.push_back(static_cast<int>(2 + j));
    add_ibm(joint.center);
  }
  for (std::size_t j = 0; j < s.size(); ++j) {
    const int parent = s.joint(j).parent;
    b.model.nodes[parent >= 0 ? 2 + parent : 1].children.push_back(static_cast<int>(2 + j));
  }
  skin.skeleton = 1;
  skin.inverseBindMatrices = b.accessor(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, s.size() + 1, 0);
  b.model.skins.push_back(skin);
  b.model.nodes[0].skin = 0;
}

void add_animation(Builder& b, const GltfExport& scene, const GltfAnimation& a, const std::string& path) {
  const Skeleton& s = *scene.skeleton;
  check(!a.times.empty() && a.poses.size() == a.times.size(), path, "animation " + a.name + " has no frames");
  check(a.morph_weights.empty() || a.morph_weights.size() == a.times.size(), path, "animation " + a.name + ": morph weights per frame");
  check(a.step.empty() || a.step.size() == s.size() + 1, path, "animation " + a.name + ": one interpolation per joint and the weights");
  const auto interpolation = [&](std::size_t channel) { return !a.step.empty() && a.step[channel] ? "STEP" : "LINEAR"; };
  std::vector<float> times(a.times.begin(), a.times.end());
  for (std::size_t i = 1; i < times.size(); ++i)
    check(times[i] > times[i - 1], path, "animation " + a.name + ": times not increasing (as floats) at " + std::to_string(a.times[i]) + " s");
  const int input = b.accessor(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, times.size(), 0,
                               {times.front()}, {times.back()});
  tinygltf::Animation anim;
  anim.name = a.name;
  for (std::size_t j = 0; j < s.size(); ++j) {
    std::vector<float> q;
    std::vector<double> previous;
    for (const JointAngles& pose : a.poses) {
      check(pose.size() == s.size(), path, "animation " + a.name + ": a pose of the wrong size");
      std::vector<double> r = joint_quaternion(s.joint(j), pose[j]);
      if (!previous.empty() && r[0] * previous[0] + r[1] * previous[1] + r[2] * previous[2] + r[3] * previous[3] < 0)
        for (double& x : r) x = -x;  // the short way round for the engine's slerp
      previous = r;
      q.insert(q.end(), r.begin(), r.end());
    }
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = b.accessor(q, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, a.times.size(), 0);
    sampler.interpolation = interpolation(j);
    anim.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
    channel.target_node = static_cast<int>(2 + j);
    channel.target_path = "rotation";
    anim.channels.push_back(channel);
  }
  if (!a.morph_weights.empty() && !scene.targets.empty()) {
    std::vector<float> w;
    for (const std::vector<double>& frame : a.morph_weights) {
      check(frame.size() == scene.targets.size(), path, "animation " + a.name + ": one morph weight per target");
      w.insert(w.end(), frame.begin(), frame.end());
    }
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = b.accessor(w, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, w.size(), 0);
    sampler.interpolation = interpolation(s.size());
    anim.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
    channel.target_node = 0;
    channel.target_path = "weights";
    anim.channels.push_back(channel);
  }
  b.model.animations.push_back(anim);
}

/// JOINTS_n / WEIGHTS_n for slots 4n .. 4n + 3.
void add_weights(Builder& b, const GltfExport& scene, const GltfVertexSplit& split, tinygltf::Primitive& prim,
                 const std::string& path) {
  const GltfSkinWeights& w = scene.weights;
  const std::size_t n = static_cast<std::size_t>(w.influences);
  const std::size_t V = scene.mesh->vertex_count();
  check(n >= 1 && n <= 8 && w.joints.size() == V * n && w.weights.size() == V * n, path, "skin weights of the wrong size");
  const std::size_t sets = (n + 3) / 4, G = split.source.size();
  std::vector<std::vector<std::uint16_t>> joints(sets, std::vector<std::uint16_t>(4 * G, 0));
  std::vector<std::vector<float>> weights(sets, std::vector<float>(4 * G, 0.0f));
  for (std::size_t g = 0; g < G; ++g) {
    const std::size_t v = static_cast<std::size_t>(split.source[g]);
    std::vector<float> f(n);
    double total = 0;
    std::size_t largest = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const int j = w.joints[v * n + k];
      check(j >= -1 && j < static_cast<int>(scene.skeleton->size()), path, "a skin weight names no joint");
      check(w.weights[v * n + k] >= 0, path, "a negative skin weight");
      f[k] = static_cast<float>(w.weights[v * n + k]);
      if (f[k] > f[largest]) largest = k;
    }
    for (std::size_t k = 0; k < n; ++k)
      if (k != largest) total += f[k];
    f[largest] = static_cast<float>(1.0 - total);  // sums to 1 in float as closely as it can
    for (std::size_t k = 0; k < n; ++k) {
      if (f[k] == 0) continue;
      joints[k / 4][4 * g + k % 4] = static_cast<std::uint16_t>(w.joints[v * n + k] + 1);
      weights[k / 4][4 * g + k % 4] = f[k];
    }
  }
  for (std::size_t s = 0; s < sets; ++s) {
    const std::string i = std::to_string(s);
    prim.attributes["JOINTS_" + i] = b.accessor(joints[s], TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, G,
                                                TINYGLTF_TARGET_ARRAY_BUFFER);
    prim.attributes["WEIGHTS_" + i] =
        b.accessor(weights[s], TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, G, TINYGLTF_TARGET_ARRAY_BUFFER);
  }
}

}  // namespace

GltfVertexSplit split_gltf_vertices(const Mesh& mesh) {
  GltfVertexSplit out;
  const std::size_t V = mesh.vertex_count();
  out.source.resize(V);
  for (std::size_t v = 0; v < V; ++v) out.source[v] = static_cast<int>(v);
  const bool uvs = !mesh.uv_triangles.empty(), normals = !mesh.normal_triangles.empty();
  std::vector<std::pair<int, int>> first(V, {-2, -2});  // the (uv, normal) the vertex's own copy has
  std::map<std::tuple<int, int, int>, int> copies;
  out.corner_vertex.resize(mesh.face_count() * 3);
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.triangles[f][c];
      const std::pair<int, int> key{uvs ? mesh.uv_triangles[f][c] : -1, normals ? mesh.normal_triangles[f][c] : -1};
      int g = v;
      if (first[v].first == -2) {
        first[v] = key;
      } else if (first[v] != key) {
        const auto [it, added] = copies.try_emplace({v, key.first, key.second}, static_cast<int>(out.source.size()));
        if (added) out.source.push_back(v);
        g = it->second;
      }
      out.corner_vertex[3 * f + c] = g;
    }
  return out;
}

void write_gltf(const std::string& path, const GltfExport& scene) {
  const bool binary = path.ends_with(".glb");
  check(binary || path.ends_with(".gltf"), path, "the file name must end in .glb or .gltf");
  check(scene.mesh && scene.mesh->vertex_count() > 0, path, "no mesh");
  const Mesh& mesh = *scene.mesh;
  const double k = scene.scale;
  const GltfVertexSplit split = split_gltf_vertices(mesh);
  const std::size_t G = split.source.size();

  // Each glTF vertex's uv and normal: the first corner using it says which.
  std::vector<int> uv_of(G, -1), normal_of(G, -1);
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int g = split.corner_vertex[3 * f + c];
      if (!mesh.uv_triangles.empty() && uv_of[g] < 0) uv_of[g] = mesh.uv_triangles[f][c];
      if (!mesh.normal_triangles.empty() && normal_of[g] < 0) normal_of[g] = mesh.normal_triangles[f][c];
    }
  const std::vector<glm::dvec3> own_normals =
      mesh.normal_triangles.empty() ? vertex_normals(mesh.positions, mesh.triangles) : std::vector<glm::dvec3>{};

  Builder b;
  tinygltf::Node mesh_node;
  mesh_node.name = scene.name;
  mesh_node.mesh = 0;
  b.model.nodes.push_back(mesh_node);

  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  std::vector<float> positions, normals, uvs;
  for (std::size_t g = 0; g < G; ++g) {
    const glm::dvec3 p = mesh.positions[split.source[g]] * k;
    positions.insert(positions.end(), {float(p.x), float(p.y), float(p.z)});
    glm::dvec3 n = normal_of[g] >= 0 ? mesh.normals[normal_of[g]] : (own_normals.empty() ? glm::dvec3{} : own_normals[split.source[g]]);
    n = glm::length(n) > 0 ? n * (1.0 / glm::length(n)) : glm::dvec3{0, 0, 1};
    normals.insert(normals.end(), {float(n.x), float(n.y), float(n.z)});
    if (!mesh.uv_triangles.empty()) {
      const std::array<double, 2> uv = uv_of[g] >= 0 ? mesh.uvs[uv_of[g]] : std::array<double, 2>{0, 0};
      uvs.insert(uvs.end(), {float(uv[0]), float(1.0 - uv[1])});  // glTF's v runs down the image
    }
  }
  prim.attributes["POSITION"] = b.vec3s(positions, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["NORMAL"] = b.accessor(normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, G, TINYGLTF_TARGET_ARRAY_BUFFER);
  if (!uvs.empty())
    prim.attributes["TEXCOORD_0"] = b.accessor(uvs, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, G, TINYGLTF_TARGET_ARRAY_BUFFER);
  // The base-colour texture: when the mesh carries one (glTF/FBX import), it becomes an image, a
  // texture and a material with pbrMetallicRoughness.baseColorTexture here, and prim.material
  // points at it. Without one the primitive has no material (the glTF default).
  if (G > 65535) {
    std::vector<std::uint32_t> indices(split.corner_vertex.begin(), split.corner_vertex.end());
    prim.indices = b.accessor(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size(),
                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  } else {
    std::vector<std::uint16_t> indices(split.corner_vertex.begin(), split.corner_vertex.end());
    prim.indices = b.accessor(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, indices.size(),
                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }

  tinygltf::Mesh gm;
  gm.name = scene.name;
  if (scene.skeleton) {
    add_weights(b, scene, split, prim, path);
    // Morph targets: dense deltas over all glTF vertices (a split vertex's copies move together).
    tinygltf::Value::Array names;
    for (const GltfMorphTarget& t : scene.targets) {
      check(t.vertices.size() == t.deltas.size(), path, "morph target " + t.name + ": one delta per vertex");
      std::vector<glm::dvec3> delta(mesh.vertex_count());
      for (std::size_t i = 0; i < t.vertices.size(); ++i) {
        check(t.vertices[i] >= 0 && t.vertices[i] < static_cast<int>(mesh.vertex_count()), path,
              "morph target " + t.name + ": a vertex out of range");
        delta[t.vertices[i]] = t.deltas[i];
      }
      std::vector<float> xyz;
      for (std::size_t g = 0; g < G; ++g) {
        const glm::dvec3 d = delta[split.source[g]] * k;
        xyz.insert(xyz.end(), {float(d.x), float(d.y), float(d.z)});
      }
      prim.targets.push_back({{"POSITION", b.vec3s(xyz, TINYGLTF_TARGET_ARRAY_BUFFER)}});
      names.push_back(tinygltf::Value(t.name));
      gm.weights.push_back(0);
    }
    if (!names.empty()) gm.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(names)}});
    add_skeleton(b, scene);
  }
  gm.primitives.push_back(prim);
  b.model.meshes.push_back(gm);
  if (!scene.node_extras_json.empty()) b.model.nodes[0].extras = to_value(nlohmann::json::parse(scene.node_extras_json));
  if (scene.skeleton)
    for (const GltfAnimation& a : scene.animations) add_animation(b, scene, a, path);

  tinygltf::Scene s;
  s.name = scene.name;
  s.nodes.push_back(0);
  if (scene.skeleton) s.nodes.push_back(1);
  b.model.scenes.push_back(s);
  b.model.defaultScene = 0;
  b.model.buffers[0].name = scene.name;

  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  check(writer.WriteGltfSceneToStream(&b.model, stream, !binary, binary), path, "tinygltf could not serialise the model");
  write_atomically(path, stream.str());
}

}  // namespace handrig
