// glTF 2.0 import through tinygltf (Debian's shared libtinygltf): the file is parsed and its
// buffers and images loaded by tinygltf; every index, accessor and buffer range is checked here
// before it is read, so a malformed file gives a message naming its element, never a crash.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <optional>
#include <set>

#include "dffd/error.h"
#include "exchange/mesh_formats.h"

namespace handrig::exchange {
namespace {

namespace fs = std::filesystem;

class GltfReader {
 public:
  GltfReader(const std::string& path, const tinygltf::Model& model) : path_(path), model_(model) {}

  MeshFile read(const MeshReadOptions& options);

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(path_ + ": " + where + ": " + what);
  }
  template <class T>
  const T& at(const std::vector<T>& list, int index, const std::string& where, const char* what) const {
    if (index < 0 || static_cast<std::size_t>(index) >= list.size())
      fail(where, std::string("refers to ") + what + " " + std::to_string(index) + ", which does not exist (" +
                      std::to_string(list.size()) + " in the file)");
    return list[index];
  }

  void compute_world_transforms();
  glm::dmat4 local_transform(int n) const;
  /// The accessor's elements as doubles, `components` per element (normalised integers scaled).
  std::vector<double> read_floats(int accessor, int components, const std::string& where) const;
  std::vector<std::uint32_t> read_integers(int accessor, int components, const std::string& where) const;
  const unsigned char* element_data(const tinygltf::Accessor& a, const std::string& where, std::size_t element_bytes,
                                    std::size_t& stride) const;
  int choose_node(const MeshReadOptions& options) const;
  void read_primitive(int node, int p, Mesh& mesh, bool& uvs_everywhere, bool& normals_everywhere);
  void read_texture(const tinygltf::Primitive& primitive, MeshFileInfo& info) const;
  void read_joints(int node, MeshFileInfo& info) const;
  /// Appends the primitive's `count` vertices' weights to skin_weights_: the first set's joints
  /// `j` and weights `w` (4 per vertex, checked), then JOINTS_1/WEIGHTS_1 when present.
  void read_skin_weights(const tinygltf::Primitive& prim, const std::string& where, std::size_t count,
                         const std::vector<std::uint32_t>& j, const std::vector<double>& w);

  std::string path_;
  const tinygltf::Model& model_;
  std::vector<int> parent_;
  std::vector<glm::dmat4> world_;
  std::vector<glm::dmat4> skin_matrices_;  ///< per joint of the chosen node's skin: world * inverse bind
  std::vector<std::vector<std::pair<int, double>>> skin_weights_;  ///< per vertex read so far (MeshFileInfo::skin_weights)
};

glm::dmat4 GltfReader::local_transform(int n) const {
  const tinygltf::Node& node = model_.nodes[n];
  const std::string where = "/nodes/" + std::to_string(n);
  const auto finite = [&](const std::vector<double>& v, const char* field) {
    for (double x : v)
      if (!std::isfinite(x)) fail(where + "/" + field, "is not finite");
  };
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) fail(where + "/matrix", "has " + std::to_string(node.matrix.size()) + " numbers, not 16");
    finite(node.matrix, "matrix");
    return glm::make_mat4(node.matrix.data());  // column-major, as glTF stores it
  }
  glm::dmat4 m(1.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) fail(where + "/translation", "does not have 3 numbers");
    finite(node.translation, "translation");
    m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) fail(where + "/rotation", "does not have 4 numbers");
    finite(node.rotation, "rotation");
    const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (glm::length(q) == 0) fail(where + "/rotation", "is a zero quaternion");
    m = m * glm::mat4_cast(glm::normalize(q));
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) fail(where + "/scale", "does not have 3 numbers");
    finite(node.scale, "scale");
    m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  }
  return m;
}

void GltfReader::compute_world_transforms() {
  const int n = static_cast<int>(model_.nodes.size());
  parent_.assign(n, -1);
  for (int i = 0; i < n; ++i)
    for (std::size_t c = 0; c < model_.nodes[i].children.size(); ++c) {
      const int child = model_.nodes[i].children[c];
      const std::string where = "/nodes/" + std::to_string(i) + "/children/" + std::to_string(c);
      at(model_.nodes, child, where, "node");
      if (parent_[child] >= 0 || child == i) fail(where, "node " + std::to_string(child) + " has two parents or is its own");
      parent_[child] = i;
    }
  world_.assign(n, glm::dmat4(1.0));
  std::vector<int> state(n, 0);  // 0 not done, 1 in progress, 2 done
  for (int i = 0; i < n; ++i) {
    std::vector<int> chain;
    for (int k = i; k >= 0 && state[k] != 2; k = parent_[k]) {
      if (state[k] == 1) fail("/nodes/" + std::to_string(k), "is its own ancestor (a cycle of children)");
      state[k] = 1;
      chain.push_back(k);
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int k = *it;
      world_[k] = (parent_[k] >= 0 ? world_[parent_[k]] : glm::dmat4(1.0)) * local_transform(k);
      state[k] = 2;
    }
  }
}

const unsigned char* GltfReader::element_data(const tinygltf::Accessor& a, const std::string& where,
                                              std::size_t element_bytes, std::size_t& stride) const {
  if (a.sparse.isSparse) fail(where, "sparse accessors are not supported");
  if (a.count == 0) fail(where, "has no elements");
  const tinygltf::BufferView& view = at(model_.bufferViews, a.bufferView, where + "/bufferView", "buffer view");
  const std::string view_where = "/bufferViews/" + std::to_string(a.bufferView);
  const tinygltf::Buffer& buffer = at(model_.buffers, view.buffer, view_where + "/buffer", "buffer");
  if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
    fail(view_where, "bytes " + std::to_string(view.byteOffset) + " .. " + std::to_string(view.byteOffset + view.byteLength) +
                         " lie outside buffer " + std::to_string(view.buffer) + " (" + std::to_string(buffer.data.size()) +
                         " bytes)");
  stride = view.byteStride ? view.byteStride : element_bytes;
  if (stride < element_bytes) fail(view_where + "/byteStride", "is smaller than one element (" + std::to_string(element_bytes) + " bytes)");
  const std::size_t needed = a.byteOffset + stride * (a.count - 1) + element_bytes;
  if (a.byteOffset > view.byteLength || needed > view.byteLength)
    fail(where, std::to_string(a.count) + " elements from byte " + std::to_string(a.byteOffset) + " need " +
                    std::to_string(needed) + " bytes; buffer view " + std::to_string(a.bufferView) + " has " +
                    std::to_string(view.byteLength));
  return buffer.data.data() + view.byteOffset + a.byteOffset;
}

std::vector<double> GltfReader::read_floats(int index, int components, const std::string& where) const {
  const tinygltf::Accessor& a = at(model_.accessors, index, where, "accessor");
  const std::string aw = "/accessors/" + std::to_string(index);
  if (tinygltf::GetNumComponentsInType(a.type) != components)
    fail(aw, "has " + std::to_string(tinygltf::GetNumComponentsInType(a.type)) + " components, " + std::to_string(components) + " expected");
  const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
  if (size <= 0) fail(aw + "/componentType", "is not a glTF component type");
  std::size_t stride = 0;
  const unsigned char* data = element_data(a, aw, static_cast<std::size_t>(size) * components, stride);
  std::vector<double> out(a.count * components);
  for (std::size_t e = 0; e < a.count; ++e)
    for (int c = 0; c < components; ++c) {
      const unsigned char* p = data + e * stride + c * size;
      double v = 0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); v = f; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = a.normalized ? *p / 255.0 : *p; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t u; std::memcpy(&u, p, 2); v = a.normalized ? u / 65535.0 : u; break; }
        case TINYGLTF_COMPONENT_TYPE_BYTE: { std::int8_t s; std::memcpy(&s, p, 1); v = a.normalized ? std::max(s / 127.0, -1.0) : s; break; }
        case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t s; std::memcpy(&s, p, 2); v = a.normalized ? std::max(s / 32767.0, -1.0) : s; break; }
        default: fail(aw + "/componentType", "is not a type glTF allows here");
      }
      if (!std::isfinite(v)) fail(aw, "element " + std::to_string(e) + " is not finite");
      out[e * components + c] = v;
    }
  return out;
}

std::vector<std::uint32_t> GltfReader::read_integers(int index, int components, const std::string& where) const {
  const tinygltf::Accessor& a = at(model_.accessors, index, where, "accessor");
  const std::string aw = "/accessors/" + std::to_string(index);
  if (tinygltf::GetNumComponentsInType(a.type) != components)
    fail(aw, "has " + std::to_string(tinygltf::GetNumComponentsInType(a.type)) + " components, " + std::to_string(components) + " expected");
  const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(aw + "/componentType", "is not an unsigned integer type");
  std::size_t stride = 0;
  const unsigned char* data = element_data(a, aw, static_cast<std::size_t>(size) * components, stride);
  std::vector<std::uint32_t> out(a.count * components);
  for (std::size_t e = 0; e < a.count; ++e)
    for (int c = 0; c < components; ++c) {
      const unsigned char* p = data + e * stride + c * size;
      std::uint32_t v = 0;
      if (size == 1) v = *p;
      else if (size == 2) { std::uint16_t u; std::memcpy(&u, p, 2); v = u; }
      else std::memcpy(&v, p, 4);
      out[e * components + c] = v;
    }
  return out;
}

int GltfReader::choose_node(const MeshReadOptions& options) const {
  std::vector<int> with_mesh, skinned;
  for (int n = 0; n < static_cast<int>(model_.nodes.size()); ++n) {
    const tinygltf::Node& node = model_.nodes[n];
    if (node.mesh < 0) continue;
    at(model_.meshes, node.mesh, "/nodes/" + std::to_string(n) + "/mesh", "mesh");
    if (node.skin >= 0) at(model_.skins, node.skin, "/nodes/" + std::to_string(n) + "/skin", "skin");
    with_mesh.push_back(n);
    if (node.skin >= 0) skinned.push_back(n);
  }
  const auto names = [&](const std::vector<int>& nodes) {
    std::string s;
    for (int n : nodes) s += (s.empty() ? "" : ", ") + ("'" + model_.meshes[model_.nodes[n].mesh].name + "'");
    return s;
  };
  if (!options.mesh_name.empty()) {
    for (int n : with_mesh)
      if (model_.nodes[n].name == options.mesh_name || model_.meshes[model_.nodes[n].mesh].name == options.mesh_name) return n;
    fail("/meshes", "no mesh or node is called '" + options.mesh_name + "'; the meshes are " + names(with_mesh));
  }
  if (with_mesh.empty()) fail("/nodes", "no node has a mesh");
  if (skinned.size() == 1) return skinned[0];
  if (skinned.size() > 1) fail("/skins", "several meshes are skinned (" + names(skinned) + "): choose one by name (--mesh NAME)");
  if (with_mesh.size() == 1) return with_mesh[0];
  fail("/meshes", "several meshes and none skinned (" + names(with_mesh) + "): choose one by name (--mesh NAME)");
}

void GltfReader::read_primitive(int n, int p, Mesh& mesh, bool& uvs_everywhere, bool& normals_everywhere) {
  const tinygltf::Node& node = model_.nodes[n];
  const tinygltf::Primitive& prim = model_.meshes[node.mesh].primitives[p];
  const std::string where = "/meshes/" + std::to_string(node.mesh) + "/primitives/" + std::to_string(p);
  const auto attribute = [&](const char* name) -> std::optional<int> {
    const auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? std::nullopt : std::optional<int>(it->second);
  };
  const std::optional<int> position = attribute("POSITION");
  if (!position) fail(where + "/attributes", "has no POSITION");
  const std::vector<double> xyz = read_floats(*position, 3, where + "/attributes/POSITION");
  const std::size_t count = xyz.size() / 3;

  // Each vertex's bind matrix: the skin's blend of joint matrices, or the node's world transform.
  std::vector<glm::dmat4> bind(count, world_[n]);
  if (node.skin >= 0) {
    const std::optional<int> joints = attribute("JOINTS_0"), weights = attribute("WEIGHTS_0");
    if (!joints || !weights) fail(where + "/attributes", "the node is skinned but the primitive has no JOINTS_0 and WEIGHTS_0");
    const std::vector<std::uint32_t> j = read_integers(*joints, 4, where + "/attributes/JOINTS_0");
    const std::vector<double> w = read_floats(*weights, 4, where + "/attributes/WEIGHTS_0");
    if (j.size() != 4 * count || w.size() != 4 * count)
      fail(where + "/attributes", "JOINTS_0 and WEIGHTS_0 do not have one element per position");
    for (std::size_t v = 0; v < count; ++v) {
      glm::dmat4 m(0.0);
      double sum = 0;
      for (int k = 0; k < 4; ++k) {
        const double wk = w[4 * v + k];
        if (wk < 0) fail(where + "/attributes/WEIGHTS_0", "vertex " + std::to_string(v) + " has a negative weight");
        if (wk == 0) continue;
        if (j[4 * v + k] >= skin_matrices_.size())
          fail(where + "/attributes/JOINTS_0", "vertex " + std::to_string(v) + " names joint " + std::to_string(j[4 * v + k]) +
                                                   " of a skin with " + std::to_string(skin_matrices_.size()));
        m += wk * skin_matrices_[j[4 * v + k]];
        sum += wk;
      }
      if (sum > 0) bind[v] = m / sum;
    }
    read_skin_weights(prim, where, count, j, w);
  }

  const int base = static_cast<int>(mesh.positions.size());
  for (std::size_t v = 0; v < count; ++v) {
    const glm::dvec4 q = bind[v] * glm::dvec4(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2], 1.0);
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || q.w == 0)
      fail(where + "/attributes/POSITION", "vertex " + std::to_string(v) + " is not finite once transformed");
    mesh.positions.push_back({q.x / q.w, q.y / q.w, q.z / q.w});
  }

  if (const std::optional<int> normal = attribute("NORMAL")) {
    const std::vector<double> nxyz = read_floats(*normal, 3, where + "/attributes/NORMAL");
    if (nxyz.size() != xyz.size()) fail(where + "/attributes/NORMAL", "does not have one normal per position");
    for (std::size_t v = 0; v < count; ++v) {
      const glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(bind[v])));
      glm::dvec3 d = nm * glm::dvec3(nxyz[3 * v], nxyz[3 * v + 1], nxyz[3 * v + 2]);
      const double len = glm::length(d);
      if (len > 0 && std::isfinite(len)) d /= len;
      else d = glm::dvec3(0, 0, 1);
      mesh.normals.push_back({d.x, d.y, d.z});
    }
  } else {
    normals_everywhere = false;
  }
  if (const std::optional<int> uv = attribute("TEXCOORD_0")) {
    const std::vector<double> st = read_floats(*uv, 2, where + "/attributes/TEXCOORD_0");
    if (st.size() != 2 * count) fail(where + "/attributes/TEXCOORD_0", "does not have one uv per position");
    for (std::size_t v = 0; v < count; ++v) mesh.uvs.push_back({st[2 * v], 1.0 - st[2 * v + 1]});  // glTF's v runs down
  } else {
    uvs_everywhere = false;
  }

  std::vector<std::uint32_t> corners;
  if (prim.indices >= 0) {
    corners = read_integers(prim.indices, 1, where + "/indices");
  } else {
    corners.resize(count);
    for (std::size_t v = 0; v < count; ++v) corners[v] = static_cast<std::uint32_t>(v);
  }
  for (std::size_t k = 0; k < corners.size(); ++k)
    if (corners[k] >= count)
      fail(where + "/indices", "index " + std::to_string(k) + " is " + std::to_string(corners[k]) + ", but the primitive has " +
                                   std::to_string(count) + " vertices");
  const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a == b || b == c || a == c) return;  // degenerate strip/fan joints
    mesh.triangles.push_back({base + static_cast<int>(a), base + static_cast<int>(b), base + static_cast<int>(c)});
  };
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (corners.size() % 3) fail(where + "/indices", std::to_string(corners.size()) + " indices are not whole triangles");
    for (std::size_t k = 0; k + 2 < corners.size(); k += 3) add(corners[k], corners[k + 1], corners[k + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t k = 0; k + 2 < corners.size(); ++k)
      k % 2 ? add(corners[k + 1], corners[k], corners[k + 2]) : add(corners[k], corners[k + 1], corners[k + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) add(corners[0], corners[k], corners[k + 1]);
  }
}

void GltfReader::read_texture(const tinygltf::Primitive& primitive, MeshFileInfo& info) const {
  if (primitive.material < 0) return;
  const tinygltf::Material& material = at(model_.materials, primitive.material, "/meshes/*/primitives/*/material", "material");
  const int t = material.pbrMetallicRoughness.baseColorTexture.index;
  if (t < 0) return;
  const std::string where = "/materials/" + std::to_string(primitive.material) + "/pbrMetallicRoughness/baseColorTexture/index";
  const tinygltf::Texture& texture = at(model_.textures, t, where, "texture");
  if (texture.source < 0) return;
  const tinygltf::Image& image = at(model_.images, texture.source, "/textures/" + std::to_string(t) + "/source", "image");
  const std::string iw = "/images/" + std::to_string(texture.source);
  if (image.width <= 0 || image.height <= 0 || image.image.empty()) fail(iw, "the image could not be decoded");
  if (image.bits != 8) fail(iw, "has " + std::to_string(image.bits) + "-bit channels; 8-bit images are supported");
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  if (image.component < 1 || image.component > 4 || image.image.size() != pixels * image.component)
    fail(iw, "the decoded image has an unexpected size");
  info.base_colour.width = image.width;
  info.base_colour.height = image.height;
  info.base_colour.rgba.resize(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    const unsigned char* s = &image.image[i * image.component];
    unsigned char* d = &info.base_colour.rgba[i * 4];
    d[0] = s[0];
    d[1] = image.component >= 3 ? s[1] : s[0];
    d[2] = image.component >= 3 ? s[2] : s[0];
    d[3] = image.component == 4 ? s[3] : image.component == 2 ? s[1] : 255;
  }
}

void GltfReader::read_skin_weights(const tinygltf::Primitive& prim, const std::string& where, std::size_t count,
                                   const std::vector<std::uint32_t>& j, const std::vector<double>& w) {
  std::vector<std::uint32_t> j1;
  std::vector<double> w1;
  const auto joints1 = prim.attributes.find("JOINTS_1"), weights1 = prim.attributes.find("WEIGHTS_1");
  if (joints1 != prim.attributes.end() && weights1 != prim.attributes.end()) {
    j1 = read_integers(joints1->second, 4, where + "/attributes/JOINTS_1");
    w1 = read_floats(weights1->second, 4, where + "/attributes/WEIGHTS_1");
    if (j1.size() != 4 * count || w1.size() != 4 * count)
      fail(where + "/attributes", "JOINTS_1 and WEIGHTS_1 do not have one element per position");
  }
  for (std::size_t v = 0; v < count; ++v) {
    std::vector<std::pair<int, double>>& out = skin_weights_.emplace_back();
    for (int k = 0; k < 4; ++k)
      if (w[4 * v + k] > 0) out.emplace_back(static_cast<int>(j[4 * v + k]), w[4 * v + k]);
    for (std::size_t k = 0; k < 4 && !w1.empty(); ++k) {
      if (!(w1[4 * v + k] > 0)) continue;
      if (j1[4 * v + k] >= skin_matrices_.size())
        fail(where + "/attributes/JOINTS_1", "vertex " + std::to_string(v) + " names joint " + std::to_string(j1[4 * v + k]) +
                                                 " of a skin with " + std::to_string(skin_matrices_.size()));
      out.emplace_back(static_cast<int>(j1[4 * v + k]), w1[4 * v + k]);
    }
  }
}

void GltfReader::read_joints(int n, MeshFileInfo& info) const {
  const tinygltf::Skin& skin = model_.skins[model_.nodes[n].skin];
  std::map<int, int> index_of_node;
  for (std::size_t k = 0; k < skin.joints.size(); ++k) index_of_node[skin.joints[k]] = static_cast<int>(k);
  for (const int node : skin.joints) {
    MeshFileInfo::Joint joint;
    joint.name = model_.nodes[node].name.empty() ? "node" + std::to_string(node) : model_.nodes[node].name;
    for (int p = parent_[node]; p >= 0; p = parent_[p])
      if (const auto it = index_of_node.find(p); it != index_of_node.end()) {
        joint.parent = it->second;
        break;
      }
    const glm::dvec4 c = world_[node][3];
    joint.position = {c.x, c.y, c.z};
    info.joints.push_back(joint);
  }
}

MeshFile GltfReader::read(const MeshReadOptions& options) {
  compute_world_transforms();
  const int n = choose_node(options);
  const tinygltf::Node& node = model_.nodes[n];
  const tinygltf::Mesh& gmesh = model_.meshes[node.mesh];
  const std::string mesh_where = "/meshes/" + std::to_string(node.mesh);

  if (node.skin >= 0) {
    const tinygltf::Skin& skin = model_.skins[node.skin];
    const std::string sw = "/skins/" + std::to_string(node.skin);
    if (skin.joints.empty()) fail(sw + "/joints", "a skin without joints");
    std::set<int> seen;
    for (std::size_t k = 0; k < skin.joints.size(); ++k) {
      at(model_.nodes, skin.joints[k], sw + "/joints/" + std::to_string(k), "node");
      if (!seen.insert(skin.joints[k]).second) fail(sw + "/joints/" + std::to_string(k), "names node " + std::to_string(skin.joints[k]) + " twice");
    }
    std::vector<double> inverse_bind;
    if (skin.inverseBindMatrices >= 0) {
      inverse_bind = read_floats(skin.inverseBindMatrices, 16, sw + "/inverseBindMatrices");
      if (inverse_bind.size() != 16 * skin.joints.size())
        fail(sw + "/inverseBindMatrices", "has " + std::to_string(inverse_bind.size() / 16) + " matrices for " +
                                              std::to_string(skin.joints.size()) + " joints");
    }
    for (std::size_t k = 0; k < skin.joints.size(); ++k)
      skin_matrices_.push_back(world_[skin.joints[k]] * (inverse_bind.empty() ? glm::dmat4(1.0) : glm::make_mat4(&inverse_bind[16 * k])));
  }

  MeshFile file;
  Mesh& mesh = file.mesh;
  file.info.name = !gmesh.name.empty() ? gmesh.name : !node.name.empty() ? node.name : mesh_where;
  file.info.units = "m";
  file.info.up_axis = "+Y";
  bool uvs = true, normals = true;
  for (std::size_t p = 0; p < gmesh.primitives.size(); ++p) {
    const int mode = gmesh.primitives[p].mode < 0 ? TINYGLTF_MODE_TRIANGLES : gmesh.primitives[p].mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) continue;
    read_primitive(n, static_cast<int>(p), mesh, uvs, normals);
  }
  if (mesh.triangles.empty()) fail(mesh_where, "has no triangles (mesh '" + gmesh.name + "')");
  if (uvs) {
    mesh.uv_triangles = mesh.triangles;
  } else {
    mesh.uvs.clear();
  }
  if (normals) {
    mesh.normal_triangles = mesh.triangles;
  } else {
    mesh.normals.clear();
  }
  if (!gmesh.primitives.empty()) read_texture(gmesh.primitives[0], file.info);
  if (node.skin >= 0) read_joints(n, file.info);
  if (node.skin >= 0) file.info.skin_weights = std::move(skin_weights_);
  return file;
}

}  // namespace

MeshFile read_gltf(const std::string& path, const MeshReadOptions& options) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                                : loader.LoadASCIIFromFile(&model, &error, &warning, path);
  if (!ok) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    std::replace(error.begin(), error.end(), '\n', ' ');
    throw InputError(path + ": not a readable glTF 2.0 file: " + (error.empty() ? "tinygltf gave no reason" : error));
  }
  return GltfReader(path, model).read(options);
}

}  // namespace handrig::exchange
