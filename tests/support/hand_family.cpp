// The test family of hands (hand_family.h): CGAL's edge collapse, seams, tinygltf's writer and
// Assimp's exporter, all behind the header.
#include "support/hand_family.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "dffd/finite.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_subdivision.h"
#include "mesh/normals.h"
#include "mesh/vertex_weld.h"
#include "rig/bone_layout.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "rig/rigid.h"

namespace handrig::testing {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace SMS = CGAL::Surface_mesh_simplification;

const char* const kDigits[] = {"thumb", "index", "middle", "ring", "pinky"};

glm::dvec3 times(const std::array<double, 9>& m, const glm::dvec3& v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z, m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

double determinant(const std::array<double, 9>& m) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

template <class T>
int add_data(tinygltf::Model& model, const std::vector<T>& values, int target) {
  tinygltf::Buffer& buffer = model.buffers[0];
  while (buffer.data.size() % 4) buffer.data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.data.size();
  view.byteLength = values.size() * sizeof(T);
  view.target = target;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  buffer.data.insert(buffer.data.end(), bytes, bytes + view.byteLength);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& model, int view, int component, int type, std::size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component;
  a.type = type;
  a.count = count;
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

}  // namespace

Mesh decimated(const Mesh& mesh, int vertices) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (const glm::dvec3& p : mesh.positions) v.push_back(sm.add_vertex(Kernel::Point_3(p.x, p.y, p.z)));
  for (const auto& t : mesh.triangles)
    if (sm.add_face(v[t[0]], v[t[1]], v[t[2]]) == SurfaceMesh::null_face()) throw std::runtime_error("decimated: not a manifold mesh");
  SMS::Count_stop_predicate<SurfaceMesh> stop(static_cast<std::size_t>(3 * vertices));  // edges of a closed mesh: about 3 V
  SMS::edge_collapse(sm, stop);
  sm.collect_garbage();
  Mesh out;
  for (const auto vi : sm.vertices()) {
    const auto& p = sm.point(vi);
    out.positions.push_back({p.x(), p.y(), p.z()});
  }
  for (const auto f : sm.faces()) {
    std::array<int, 3> t;
    int k = 0;
    for (const auto vi : sm.vertices_around_face(sm.halfedge(f))) t[k++] = static_cast<int>(vi.idx());
    out.triangles.push_back(t);
  }
  return out;
}

Mesh with_uv_seams(const Mesh& mesh, const glm::dvec3& back) {
  Mesh out;
  out.positions = mesh.positions;
  std::vector<int> chart(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const glm::dvec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
    chart[f] = glm::dot(n, back) >= 0 ? 1 : 0;
  }
  // A vertex's copy per chart: the original for the first chart it meets, a new vertex for the other.
  std::vector<std::array<int, 2>> copy(mesh.positions.size(), {-1, -1});
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int v : mesh.triangles[f])
      if (copy[v][0] < 0 && copy[v][1] < 0) copy[v][chart[f]] = v;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    std::array<int, 3> t;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f][k];
      if (copy[v][chart[f]] < 0) {
        copy[v][chart[f]] = static_cast<int>(out.positions.size());
        out.positions.push_back(mesh.positions[v]);
      }
      t[k] = copy[v][chart[f]];
    }
    out.triangles.push_back(t);
  }
  // Planar uvs per chart: the two axes square to `back`, the back chart on the right half.
  glm::dvec3 u = glm::normalize(glm::cross(back, std::abs(back.x) < 0.9 ? glm::dvec3{1, 0, 0} : glm::dvec3{0, 1, 0}));
  const glm::dvec3 w = glm::cross(back, u);
  Box3 box;
  for (const glm::dvec3& p : mesh.positions) box.extend({glm::dot(p, u), glm::dot(p, w), 0});
  std::vector<int> chart_of_vertex(out.positions.size(), 0);
  for (std::size_t f = 0; f < out.triangles.size(); ++f)
    for (int v : out.triangles[f]) chart_of_vertex[v] = chart[f];
  for (std::size_t v = 0; v < out.positions.size(); ++v) {
    const glm::dvec3& p = out.positions[v];
    const double s = (glm::dot(p, u) - box.lo.x) / (box.hi.x - box.lo.x), r = (glm::dot(p, w) - box.lo.y) / (box.hi.y - box.lo.y);
    out.uvs.push_back({0.5 * s + 0.5 * chart_of_vertex[v], r});
  }
  out.uv_triangles = out.triangles;
  out.normals = vertex_normals(out.positions, out.triangles);
  out.normal_triangles = out.triangles;
  return out;
}

FamilyHand bundled_family_hand(const std::string& source_dir, int vertices) {
  const Mesh full = read_mesh(source_dir + "/assets/hand.obj");
  const Rig rig = read_rig(source_dir + "/assets/hand.rig.json");
  FamilyHand hand;
  hand.name = "bundled";
  hand.truth = rig.skeleton;
  const BoneLayout layout = bone_layout(full.positions, rig.skeleton);
  for (const char* d : kDigits) {
    const std::string last = std::string(d) == "thumb" ? "thumb_ip" : std::string(d) + "_dip";
    hand.tips[std::string(d) + "_tip"] = layout.tips[*rig.skeleton.find(last)];
  }
  const Mesh simple = decimated(full, vertices);
  // Seams between palm and back: the back is +z in the bundled hand.
  hand.mesh = with_uv_seams(simple, {0, 0, 1});
  hand.length = glm::distance(hand.tips.at("middle_tip"), rig.skeleton.joint(*rig.skeleton.find("wrist")).center);
  return hand;
}

FamilyHand transformed(const FamilyHand& hand, const std::array<double, 9>& m, const glm::dvec3& t, const std::string& name) {
  FamilyHand out = hand;
  out.name = name;
  const bool mirror = determinant(m) < 0;
  const double scale = std::cbrt(std::abs(determinant(m)));
  for (glm::dvec3& p : out.mesh.positions) p = times(m, p) + t;
  for (glm::dvec3& n : out.mesh.normals) n = glm::normalize(times(m, n));
  if (mirror) {
    for (auto& tri : out.mesh.triangles) std::swap(tri[1], tri[2]);
    for (auto& tri : out.mesh.uv_triangles) std::swap(tri[1], tri[2]);
    for (auto& tri : out.mesh.normal_triangles) std::swap(tri[1], tri[2]);
    out.left = !hand.left;
  }
  std::vector<Joint> joints = hand.truth.joints();
  for (Joint& j : joints) {
    j.center = times(m, j.center) + t;
    for (Dof& d : j.dofs) d.axis = glm::normalize(times(m, d.axis) * (mirror ? -1.0 : 1.0));
  }
  out.truth = Skeleton(std::move(joints));
  for (auto& [k, p] : out.tips) p = times(m, p) + t;
  out.length = hand.length * scale;
  return out;
}

FamilyHand without_wrist_cap(const FamilyHand& hand, double fraction) {
  FamilyHand out = hand;
  out.name = hand.name + "_open";
  const glm::dvec3 wrist = hand.truth.joint(*hand.truth.find("wrist")).center;
  const glm::dvec3 along = glm::normalize(hand.tips.at("middle_tip") - wrist);
  double lowest = INFINITY;
  for (const glm::dvec3& p : hand.mesh.positions) lowest = std::min(lowest, glm::dot(p - wrist, along));
  const double cut = lowest + fraction * hand.length;
  Mesh& m = out.mesh;
  std::vector<std::array<int, 3>> tris, uvt, nt;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    bool below = true;
    for (int v : m.triangles[f]) below = below && glm::dot(m.positions[v] - wrist, along) < cut;
    if (below) continue;
    tris.push_back(m.triangles[f]);
    if (!m.uv_triangles.empty()) uvt.push_back(m.uv_triangles[f]);
    if (!m.normal_triangles.empty()) nt.push_back(m.normal_triangles[f]);
  }
  m.triangles = tris;
  m.uv_triangles = uvt;
  m.normal_triangles = nt;
  // Vertices no triangle uses any more go, keeping the order of the rest.
  std::vector<int> renumber(m.positions.size(), -1);
  for (const auto& t : m.triangles)
    for (int v : t) renumber[v] = 0;
  Mesh kept = m;
  kept.positions.clear();
  kept.uvs.clear();
  kept.normals.clear();
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    if (renumber[v] == 0) {
      renumber[v] = static_cast<int>(kept.positions.size());
      kept.positions.push_back(m.positions[v]);
      if (!m.uvs.empty()) kept.uvs.push_back(m.uvs[v]);
      if (!m.normals.empty()) kept.normals.push_back(m.normals[v]);
    }
  for (auto* list : {&kept.triangles, &kept.uv_triangles, &kept.normal_triangles})
    for (auto& t : *list)
      for (int& i : t) i = renumber[i];
  out.mesh = kept;
  return out;
}

std::string webxr_name(const std::string& joint) {
  if (joint == "wrist") return "wrist";
  const std::string digit = joint.substr(0, joint.find('_')), seg = joint.substr(joint.find('_') + 1);
  if (digit == "thumb") {
    const std::map<std::string, std::string> t{{"cmc", "thumb-metacarpal"}, {"mcp", "thumb-phalanx-proximal"},
                                               {"ip", "thumb-phalanx-distal"}, {"tip", "thumb-tip"}};
    return t.at(seg);
  }
  const std::map<std::string, std::string> f{{"cmc", "metacarpal"}, {"mcp", "phalanx-proximal"}, {"pip", "phalanx-intermediate"},
                                             {"dip", "phalanx-distal"}, {"tip", "tip"}};
  return digit + "-finger-" + f.at(seg);
}

std::string mixamo_name(const std::string& joint, bool left) {
  const std::string hand = std::string("mixamorig:") + (left ? "LeftHand" : "RightHand");
  if (joint == "wrist") return hand;
  std::string digit = joint.substr(0, joint.find('_'));
  const std::string seg = joint.substr(joint.find('_') + 1);
  digit[0] = static_cast<char>(std::toupper(digit[0]));
  const std::map<std::string, int> finger{{"cmc", 0}, {"mcp", 1}, {"pip", 2}, {"dip", 3}, {"tip", 4}};
  const std::map<std::string, int> thumb{{"cmc", 1}, {"mcp", 2}, {"ip", 3}, {"tip", 4}};
  const int n = digit == "Thumb" ? thumb.at(seg) : finger.at(seg);
  if (n == 0) return "";  // Mixamo has no finger metacarpals
  return hand + digit + std::to_string(n);
}

std::vector<std::vector<std::pair<std::string, double>>> blended_weights(const FamilyHand& hand) {
  const Skeleton& s = hand.truth;
  const BoneLayout layout = bone_layout(hand.mesh.positions, s, hand.tips);
  const int root = s.order().front();
  std::vector<std::vector<std::pair<std::string, double>>> out(hand.mesh.positions.size());
  for (std::size_t v = 0; v < out.size(); ++v) {
    const int o = layout.owner[v] >= 0 ? layout.owner[v] : root;
    const int r = layout.runner_up[v] >= 0 ? layout.runner_up[v] : root;
    const bool across_joint = r != o && (s.joint(r).parent == o || s.joint(o).parent == r);
    const double band = 0.25 * glm::distance(s.joint(o).center, layout.tips[o]);
    const double w = across_joint ? 0.5 * std::clamp(1 - (layout.runner_up_distance[v] - layout.owner_distance[v]) / band, 0.0, 1.0) : 0.0;
    out[v].emplace_back(s.joint(o).name, 1 - w);
    if (w > 0) out[v].emplace_back(s.joint(r).name, w);
  }
  return out;
}

void write_skinned_gltf(const std::string& path, const FamilyHand& hand, std::string (*name_of)(const std::string&),
                        const std::vector<std::string>& order, FamilyWeights weighting) {
  std::vector<std::string> names = order;
  if (names.empty()) {
    for (const Joint& j : hand.truth.joints()) names.push_back(j.name);
    for (const auto& [k, p] : hand.tips) names.push_back(k);
  }
  std::map<std::string, glm::dvec3> place;
  for (const Joint& j : hand.truth.joints()) place[j.name] = j.center;
  for (const auto& [k, p] : hand.tips) place[k] = p;
  std::vector<std::string> written;
  for (const std::string& n : names)
    if (!name_of(n).empty()) written.push_back(n);

  const Mesh& mesh = hand.mesh;
  const BoneLayout layout = bone_layout(mesh.positions, hand.truth);
  const std::vector<std::vector<std::pair<std::string, double>>> blended =
      weighting == FamilyWeights::blended ? blended_weights(hand) : std::vector<std::vector<std::pair<std::string, double>>>{};
  std::vector<float> positions, normals, uvs, weights, ibm;
  std::vector<std::uint16_t> joints;
  std::vector<std::uint32_t> indices;
  const std::vector<glm::dvec3> vn = vertex_normals(mesh.positions, mesh.triangles);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    for (int c = 0; c < 3; ++c) positions.push_back(static_cast<float>(mesh.positions[v][c]));
    for (int c = 0; c < 3; ++c) normals.push_back(static_cast<float>(vn[v][c]));
    uvs.push_back(static_cast<float>(mesh.uvs.empty() ? 0.0 : mesh.uvs[v][0]));
    uvs.push_back(static_cast<float>(mesh.uvs.empty() ? 0.0 : 1.0 - mesh.uvs[v][1]));
    const auto index_of = [&](const std::string& joint) {
      const auto it = std::find(written.begin(), written.end(), joint);
      return static_cast<std::uint16_t>(it == written.end() ? 0 : it - written.begin());
    };
    if (weighting == FamilyWeights::blended) {
      std::array<std::uint16_t, 4> j{0, 0, 0, 0};
      std::array<float, 4> w{0, 0, 0, 0};
      for (std::size_t k = 0; k < blended[v].size() && k < 4; ++k) j[k] = index_of(blended[v][k].first), w[k] = static_cast<float>(blended[v][k].second);
      joints.insert(joints.end(), j.begin(), j.end());
      weights.insert(weights.end(), w.begin(), w.end());
      continue;
    }
    const int owner = layout.owner[v] >= 0 ? layout.owner[v] : *hand.truth.find("wrist");
    joints.insert(joints.end(), {index_of(hand.truth.joint(owner).name), 0, 0, 0});
    weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  }
  for (const auto& t : mesh.triangles)
    for (int v : t) indices.push_back(static_cast<std::uint32_t>(v));

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "handrig tests";
  model.buffers.resize(1);
  const int pos = add_accessor(model, add_data(model, positions, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_FLOAT,
                               TINYGLTF_TYPE_VEC3, mesh.positions.size());
  Box3 box;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) box.extend({positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]});
  model.accessors[pos].minValues = {box.lo.x, box.lo.y, box.lo.z};
  model.accessors[pos].maxValues = {box.hi.x, box.hi.y, box.hi.z};
  const int nor = add_accessor(model, add_data(model, normals, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_FLOAT,
                               TINYGLTF_TYPE_VEC3, mesh.positions.size());
  const int tex = add_accessor(model, add_data(model, uvs, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_FLOAT,
                               TINYGLTF_TYPE_VEC2, mesh.positions.size());
  const int jnt = add_accessor(model, add_data(model, joints, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                               TINYGLTF_TYPE_VEC4, mesh.positions.size());
  const int wgt = add_accessor(model, add_data(model, weights, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_FLOAT,
                               TINYGLTF_TYPE_VEC4, mesh.positions.size());
  const int idx = add_accessor(model, add_data(model, indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());

  tinygltf::Primitive prim;
  prim.attributes = {{"POSITION", pos}, {"NORMAL", nor}, {"TEXCOORD_0", tex}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}};
  prim.indices = idx;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gmesh;
  gmesh.name = "Hand";
  gmesh.primitives.push_back(prim);
  model.meshes.push_back(gmesh);

  // Node 0: the root, holding the mesh node and the joints side by side (a flat list).
  tinygltf::Node root;
  root.name = "HandRoot";
  model.nodes.push_back(root);
  tinygltf::Node mesh_node;
  mesh_node.name = "HandMesh";
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  model.nodes.push_back(mesh_node);
  model.nodes[0].children.push_back(1);
  tinygltf::Skin skin;
  for (const std::string& n : written) {
    tinygltf::Node joint;
    joint.name = name_of(n);
    const glm::dvec3 p = place.at(n);
    joint.translation = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
    model.nodes.push_back(joint);
    const int node = static_cast<int>(model.nodes.size()) - 1;
    model.nodes[0].children.push_back(node);
    skin.joints.push_back(node);
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -static_cast<float>(joint.translation[0]),
                         -static_cast<float>(joint.translation[1]), -static_cast<float>(joint.translation[2]), 1};
    ibm.insert(ibm.end(), m, m + 16);
  }
  skin.inverseBindMatrices =
      add_accessor(model, add_data(model, ibm, 0), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, written.size());
  model.skins.push_back(skin);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  const bool binary = path.ends_with(".glb");
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, path, true, true, !binary, binary)) throw std::runtime_error("cannot write " + path);
}

bool convert_with_assimp(const std::string& from, const std::string& to, const std::string& format_id,
                         const std::map<std::string, std::string>& rename) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(from, 0);
  if (!scene) throw std::runtime_error("Assimp cannot read " + from + ": " + importer.GetErrorString());
  aiScene* editable = const_cast<aiScene*>(scene);
  const auto renamed = [&](aiString& s) {
    if (const auto it = rename.find(s.C_Str()); it != rename.end()) s.Set(it->second);
  };
  std::vector<aiNode*> stack{editable->mRootNode};
  while (!stack.empty()) {
    aiNode* n = stack.back();
    stack.pop_back();
    renamed(n->mName);
    for (unsigned c = 0; c < n->mNumChildren; ++c) stack.push_back(n->mChildren[c]);
  }
  for (unsigned m = 0; m < editable->mNumMeshes; ++m)
    for (unsigned b = 0; b < editable->mMeshes[m]->mNumBones; ++b) renamed(editable->mMeshes[m]->mBones[b]->mName);
  Assimp::Exporter exporter;
  bool known = false;
  for (std::size_t k = 0; k < exporter.GetExportFormatCount(); ++k) known = known || format_id == exporter.GetExportFormatDescription(k)->id;
  if (!known) return false;
  if (exporter.Export(editable, format_id, to) != AI_SUCCESS) throw std::runtime_error("Assimp cannot write " + to + ": " + exporter.GetErrorString());
  return true;
}

std::string assimp_export_formats() {
  Assimp::Exporter exporter;
  std::string s;
  for (std::size_t k = 0; k < exporter.GetExportFormatCount(); ++k) s += std::string(k ? " " : "") + exporter.GetExportFormatDescription(k)->id;
  return s;
}

}  // namespace handrig::testing

namespace handrig::testing {

void add_checker_texture(const std::string& path, int size, int squares, const std::array<unsigned char, 3>& a,
                         const std::array<unsigned char, 3>& b) {
  tinygltf::TinyGLTF io;
  tinygltf::Model model;
  std::string error, warning;
  const bool binary = path.ends_with(".glb");
  const bool read = binary ? io.LoadBinaryFromFile(&model, &error, &warning, path) : io.LoadASCIIFromFile(&model, &error, &warning, path);
  if (!read) throw std::runtime_error("cannot read " + path + ": " + error);
  tinygltf::Image image;
  image.name = "checker";
  image.width = image.height = size;
  image.component = 4;
  image.bits = 8;
  image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image.mimeType = "image/png";
  image.image.resize(static_cast<std::size_t>(size) * size * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool first = (x * squares / size + y * squares / size) % 2 == 0;
      unsigned char* p = &image.image[(static_cast<std::size_t>(y) * size + x) * 4];
      for (int c = 0; c < 3; ++c) p[c] = first ? a[c] : b[c];
      p[3] = 255;
    }
  model.images.push_back(image);
  tinygltf::Texture texture;
  texture.source = static_cast<int>(model.images.size()) - 1;
  model.textures.push_back(texture);
  tinygltf::Material material;
  material.name = "Checker";
  material.pbrMetallicRoughness.baseColorTexture.index = static_cast<int>(model.textures.size()) - 1;
  model.materials.push_back(material);
  for (tinygltf::Mesh& mesh : model.meshes)
    for (tinygltf::Primitive& primitive : mesh.primitives) primitive.material = static_cast<int>(model.materials.size()) - 1;
  if (!io.WriteGltfSceneToFile(&model, path, true, true, !binary, binary)) throw std::runtime_error("cannot write " + path);
}

const FamilyHand& metre_hand_down_y(const std::string& source_dir) {
  static const FamilyHand hand = transformed(bundled_family_hand(source_dir, 1200), {-0.01, 0, 0, 0, -0.01, 0, 0, 0, 0.01}, {0, 0, 0}, "m");
  return hand;
}

}  // namespace handrig::testing

namespace handrig::testing {

namespace {

/// The last joint of each digit, in kDigits' order.
std::string last_joint(const std::string& digit) { return digit == "thumb" ? "thumb_ip" : digit + "_dip"; }

/// The bundled hand's full skin, rig and tips.
struct Bundled {
  Mesh mesh;
  Rig rig;
  std::map<std::string, glm::dvec3> tips;
};
Bundled bundled(const std::string& source_dir) {
  Bundled b{read_mesh(source_dir + "/assets/hand.obj"), read_rig(source_dir + "/assets/hand.rig.json"), {}};
  const BoneLayout layout = bone_layout(b.mesh.positions, b.rig.skeleton);
  for (const char* d : kDigits) b.tips[std::string(d) + "_tip"] = layout.tips[*b.rig.skeleton.find(last_joint(d))];
  return b;
}

FamilyHand finished(const std::string& name, const Mesh& rest, const Skeleton& truth, const std::map<std::string, glm::dvec3>& tips,
                    int vertices) {
  FamilyHand hand;
  hand.name = name;
  hand.truth = truth;
  hand.tips = tips;
  hand.mesh = with_uv_seams(vertices > 0 ? decimated(rest, vertices) : rest, {0, 0, 1});
  hand.length = glm::distance(tips.at("middle_tip"), truth.joint(*truth.find("wrist")).center);
  return hand;
}

}  // namespace

FamilyPose curled_fingers_pose() {
  FamilyPose pose{{"thumb_mcp", {15, 0}}, {"thumb_ip", {20, 0}}};
  for (const char* f : {"index", "middle", "ring", "pinky"}) {
    pose[std::string(f) + "_mcp"] = {25, 0};
    pose[std::string(f) + "_pip"] = {25, 0};
    pose[std::string(f) + "_dip"] = {20, 0};
  }
  return pose;
}

FamilyPose tucked_thumb_pose() { return {{"thumb_cmc", {20, 0}}, {"thumb_mcp", {15, 0}}}; }

FamilyPose spread_fingers_pose() { return {{"index_mcp", {0, 12}}, {"ring_mcp", {0, 8}}, {"pinky_mcp", {0, 15}}}; }

FamilyHand posed_family_hand(const std::string& source_dir, int vertices, const FamilyPose& pose, const std::string& name) {
  const Bundled b = bundled(source_dir);
  const Skeleton& s = b.rig.skeleton;
  JointAngles angles = s.rest_angles();
  for (const auto& [joint, a] : pose) {
    const std::optional<int> j = s.find(joint);
    if (!j) throw std::invalid_argument("posed_family_hand: no joint " + joint);
    angles[*j] = a;
  }
  Mesh rest = b.mesh;
  rest.positions = RigDeformer(b.rig, b.mesh.positions).pose(angles);
  const std::vector<Rigid> fk = forward_kinematics(s, angles);
  std::vector<Joint> joints = s.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int p = joints[j].parent;
    if (p < 0) continue;
    joints[j].center = fk[p](joints[j].center);
    // The axes turn with the joint's own transform: a hand modelled in this pose has its joints'
    // frames along its bones (a spread finger's flex axis square to it; a flexed joint's flex axis
    // is turned about itself, so stays).
    for (Dof& d : joints[j].dofs) d.axis = glm::normalize(fk[j].rotation * d.axis);
  }
  std::map<std::string, glm::dvec3> tips = b.tips;
  for (const char* d : kDigits) tips[std::string(d) + "_tip"] = fk[*s.find(last_joint(d))](b.tips.at(std::string(d) + "_tip"));
  return finished(name, rest, Skeleton(joints), tips, vertices);
}

std::vector<PoseCheck> check_poses(const Rig& rig, const Mesh& mesh) {
  const RigDeformer deformer(rig, mesh.positions);
  const VertexWeld weld = weld_equal_positions(mesh.positions);
  const Skeleton& s = rig.skeleton;
  const auto set = [&](JointAngles& a, const std::string& joint, double deg) { a[*s.find(joint)][0] = deg; };
  std::vector<PoseCheck> out(3);
  out[0].name = "index PIP 90", out[1].name = "middle MCP 90", out[2].name = "fist";
  for (PoseCheck& c : out) c.angles = s.rest_angles();
  set(out[0].angles, "index_pip", 90);
  set(out[1].angles, "middle_mcp", 90);
  for (const char* f : {"index", "middle", "ring", "pinky"}) {
    set(out[2].angles, std::string(f) + "_mcp", 85);
    set(out[2].angles, std::string(f) + "_pip", 100);
    set(out[2].angles, std::string(f) + "_dip", 60);
  }
  set(out[2].angles, "thumb_mcp", 40);
  set(out[2].angles, "thumb_ip", 50);
  for (PoseCheck& c : out) {
    c.posed = deformer.pose(c.angles);
    for (std::size_t v = 0; v < c.posed.size(); ++v) {
      c.non_finite += !is_finite(c.posed[v]);
      c.seams_open += std::memcmp(&c.posed[v], &c.posed[weld.first[weld.welded[v]]], sizeof(glm::dvec3)) != 0;
    }
  }
  return out;
}

FamilyHand proportioned_family_hand(const std::string& source_dir, int vertices, double proximal, double distal) {
  const Bundled b = bundled(source_dir);
  const Skeleton& s = b.rig.skeleton;
  const BoneLayout layout = bone_layout(b.mesh.positions, s);
  // Per digit: its three bones (start, end, scale) from the base outwards.
  struct Bone {
    int joint;
    glm::dvec3 start, end;
    double scale;
  };
  std::map<int, std::pair<int, int>> bone_of;  // joint -> (digit, bone)
  std::vector<std::array<Bone, 3>> digits;
  for (const char* d : kDigits) {
    const std::string n = d;
    const std::array<std::string, 3> chain = n == "thumb" ? std::array<std::string, 3>{"thumb_cmc", "thumb_mcp", "thumb_ip"}
                                                          : std::array<std::string, 3>{n + "_mcp", n + "_pip", n + "_dip"};
    const std::array<double, 3> scale = n == "thumb" ? std::array<double, 3>{1, proximal, distal} : std::array<double, 3>{proximal, 1, distal};
    std::array<Bone, 3> bones;
    for (int k = 0; k < 3; ++k) {
      const int j = *s.find(chain[k]);
      bones[k] = {j, s.joint(j).center, k < 2 ? s.joint(*s.find(chain[k + 1])).center : b.tips.at(n + "_tip"), scale[k]};
      bone_of[j] = {static_cast<int>(digits.size()), k};
    }
    digits.push_back(bones);
  }
  // The motion of a point of bone k at `t` along it: the bones before it lengthened, and its own up to t.
  const auto shift = [&](const std::array<Bone, 3>& bones, int k, double t) {
    glm::dvec3 m(0.0);
    for (int i = 0; i < k; ++i) m += (bones[i].end - bones[i].start) * (bones[i].scale - 1);
    const glm::dvec3 way = bones[k].end - bones[k].start;
    const double length = glm::length(way);
    return m + way / length * (std::clamp(t, 0.0, length) * (bones[k].scale - 1));
  };
  Mesh rest = b.mesh;
  for (std::size_t v = 0; v < rest.positions.size(); ++v) {
    const auto it = bone_of.find(layout.owner[v]);
    if (it == bone_of.end()) continue;
    const std::array<Bone, 3>& bones = digits[it->second.first];
    const Bone& bone = bones[it->second.second];
    rest.positions[v] += shift(bones, it->second.second, glm::dot(rest.positions[v] - bone.start, glm::normalize(bone.end - bone.start)));
  }
  std::vector<Joint> joints = s.joints();
  std::map<std::string, glm::dvec3> tips = b.tips;
  for (std::size_t d = 0; d < digits.size(); ++d) {
    const std::array<Bone, 3>& bones = digits[d];
    for (int k = 1; k < 3; ++k) joints[bones[k].joint].center += shift(bones, k, 0);
    tips[std::string(kDigits[d]) + "_tip"] += shift(bones, 2, INFINITY);
  }
  return finished("proportioned", rest, Skeleton(joints), tips, vertices);
}

FamilyHand thumb_shaped_family_hand(const std::string& source_dir, int vertices, double across, double through, const std::string& name) {
  const Bundled b = bundled(source_dir);
  const Skeleton& s = b.rig.skeleton;
  const BoneLayout layout = bone_layout(b.mesh.positions, s);
  const int chain[3] = {*s.find("thumb_cmc"), *s.find("thumb_mcp"), *s.find("thumb_ip")};
  const glm::dvec3 points[4] = {s.joint(chain[0]).center, s.joint(chain[1]).center, s.joint(chain[2]).center, b.tips.at("thumb_tip")};
  const double metacarpal = glm::distance(points[0], points[1]);
  Mesh rest = b.mesh;
  for (std::size_t v = 0; v < rest.positions.size(); ++v) {
    if (layout.owner[v] != chain[0] && layout.owner[v] != chain[1] && layout.owner[v] != chain[2]) continue;
    const glm::dvec3 x = b.mesh.positions[v];
    // The nearest point of the chain, its bone and its arc length from the CMC.
    double best = INFINITY, arc = 0, from = 0;
    glm::dvec3 near(0.0), bone(0.0);
    int k_best = 0;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 way = points[k + 1] - points[k];
      const double length = glm::length(way);
      const double t = std::clamp(glm::dot(x - points[k], way) / (length * length), 0.0, 1.0);
      const glm::dvec3 p = points[k] + way * t;
      if (const double d = glm::distance(x, p); d < best) best = d, near = p, bone = way / length, arc = from + t * length, k_best = k;
      from += length;
    }
    const glm::dvec3 flex = s.joint(chain[k_best]).dofs[0].axis;
    const glm::dvec3 a = glm::normalize(flex - bone * glm::dot(flex, bone)), c = glm::cross(bone, a);
    const double w = std::clamp((arc / metacarpal - 0.3) / 0.5, 0.0, 1.0);
    const double share = w * w * (3 - 2 * w);
    const glm::dvec3 o = x - near;
    rest.positions[v] = near + bone * glm::dot(o, bone) + a * (glm::dot(o, a) * (1 + share * (across - 1))) +
                        c * (glm::dot(o, c) * (1 + share * (through - 1)));
  }
  return finished(name, rest, s, b.tips, vertices);
}

FamilyHand subdivided_family_hand(const std::string& source_dir, int levels) {
  const Bundled b = bundled(source_dir);
  Mesh big = b.mesh;
  for (int k = 0; k < levels; ++k) big = subdivide_midpoint(big);
  return finished("subdivided", big, b.rig.skeleton, b.tips, 0);
}

}  // namespace handrig::testing
