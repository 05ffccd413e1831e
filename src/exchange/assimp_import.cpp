// FBX, Collada and other formats through Assimp 5.2. Assimp is asked only to triangulate and to
// validate its own structure; it keeps one vertex per corner as the file splits them (the seams are
// welded later, vertex_weld.h), and the file's vertex order within each mesh.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "dffd/error.h"
#include "dffd/finite.h"
#include "exchange/mesh_formats.h"

namespace handrig::exchange {
namespace {

struct Candidate {
  const aiNode* node;
  aiMatrix4x4 world;
  bool skinned;
};

std::string node_name(const aiNode* node) { return node->mName.length ? node->mName.C_Str() : "(unnamed node)"; }

glm::dvec3 point(const aiMatrix4x4& m, const aiVector3D& v) {
  const aiVector3D p = m * v;
  return {p.x, p.y, p.z};
}

/// The file's unit from FBX's UnitScaleFactor (centimetres per file unit): a named unit, or a
/// factor to turn the positions into centimetres.
std::pair<std::string, double> fbx_units(const aiScene* scene) {
  double factor = 0;
  if (scene->mMetaData) {
    double d = 0;
    float f = 0;
    if (scene->mMetaData->Get("UnitScaleFactor", d)) factor = d;
    else if (scene->mMetaData->Get("UnitScaleFactor", f)) factor = f;
  }
  if (!(factor > 0) || !std::isfinite(factor)) return {"cm", 1.0};  // FBX's default
  const std::pair<double, const char*> named[] = {{1.0, "cm"}, {100.0, "m"}, {0.1, "mm"}, {2.54, "in"}};
  for (const auto& [value, unit] : named)
    if (std::abs(factor / value - 1) < 1e-6) return {unit, 1.0};
  return {"cm", factor};
}

std::string fbx_up_axis(const aiScene* scene) {
  if (!scene->mMetaData) return "";
  int axis = -1, sign = 1;
  if (!scene->mMetaData->Get("UpAxis", axis) || axis < 0 || axis > 2) return "";
  scene->mMetaData->Get("UpAxisSign", sign);
  return std::string(sign < 0 ? "-" : "+") + "XYZ"[axis];
}

constexpr unsigned kSteps = aiProcess_Triangulate | aiProcess_ValidateDataStructure;

/// Assimp's parsers (FBX above all) crash on some malformed files: the fuzzer found inputs that
/// end in SIGSEGV inside Assimp::Importer::ReadFile. So a child process parses the file first; if
/// it dies, the file is refused instead of taking the program (and unsaved work) with it.
void require_assimp_survives(const std::string& path) {
  const pid_t child = ::fork();
  if (child < 0) return;  // no child to spare: parse in this process as before
  if (child == 0) {
    Assimp::Importer importer;
    importer.ReadFile(path, kSteps);
    ::_exit(0);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status))
    throw InputError(path + ": Assimp's reader crashed on this file (signal " + std::to_string(WTERMSIG(status)) +
                     "): it is malformed or of a kind Assimp does not read safely");
}

}  // namespace

MeshFile read_with_assimp(const std::string& path, const MeshReadOptions& options) {
  require_assimp_survives(path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, kSteps);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(path + ": Assimp cannot read it: " + importer.GetErrorString());
  const auto fail = [&](const std::string& where, const std::string& what) -> void {
    throw InputError(path + ": " + where + ": " + what);
  };

  std::vector<Candidate> candidates;
  std::map<std::string, const aiNode*> nodes_by_name;
  std::map<const aiNode*, aiMatrix4x4> world_of;
  std::function<void(const aiNode*, const aiMatrix4x4&, int)> walk = [&](const aiNode* node, const aiMatrix4x4& parent, int depth) {
    if (depth > 1000) fail("node '" + node_name(node) + "'", "the node tree is deeper than 1000");
    const aiMatrix4x4 world = parent * node->mTransformation;
    world_of[node] = world;
    nodes_by_name.emplace(node->mName.C_Str(), node);
    if (node->mNumMeshes) {
      bool skinned = false;
      for (unsigned k = 0; k < node->mNumMeshes; ++k) {
        if (node->mMeshes[k] >= scene->mNumMeshes) fail("node '" + node_name(node) + "'", "refers to a mesh that does not exist");
        skinned = skinned || scene->mMeshes[node->mMeshes[k]]->HasBones();
      }
      candidates.push_back({node, world, skinned});
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) walk(node->mChildren[c], world, depth + 1);
  };
  walk(scene->mRootNode, aiMatrix4x4(), 0);

  const auto names = [&](const std::vector<const Candidate*>& list) {
    std::string s;
    for (const Candidate* c : list) s += (s.empty() ? "'" : ", '") + node_name(c->node) + "'";
    return s;
  };
  std::vector<const Candidate*> all, skinned;
  for (const Candidate& c : candidates) {
    all.push_back(&c);
    if (c.skinned) skinned.push_back(&c);
  }
  const Candidate* chosen = nullptr;
  if (!options.mesh_name.empty()) {
    for (const Candidate& c : candidates) {
      bool match = node_name(c.node) == options.mesh_name;
      for (unsigned k = 0; k < c.node->mNumMeshes; ++k) match = match || scene->mMeshes[c.node->mMeshes[k]]->mName.C_Str() == options.mesh_name;
      if (match) chosen = &c;
      if (match) break;
    }
    if (!chosen) fail("meshes", "no mesh or node is called '" + options.mesh_name + "'; the meshes are " + names(all));
  } else if (skinned.size() == 1) {
    chosen = skinned[0];
  } else if (skinned.size() > 1) {
    fail("meshes", "several meshes are skinned (" + names(skinned) + "): choose one by name (--mesh NAME)");
  } else if (all.size() == 1) {
    chosen = all[0];
  } else {
    fail("meshes", all.empty() ? "the file has no mesh" : "several meshes and none skinned (" + names(all) + "): choose one by name (--mesh NAME)");
  }

  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool fbx = ext == ".fbx";
  const auto [units, to_cm] = fbx ? fbx_units(scene) : std::pair<std::string, double>{ext == ".dae" ? "m" : "", 1.0};

  MeshFile file;
  Mesh& mesh = file.mesh;
  file.info.name = node_name(chosen->node);
  file.info.units = units;
  file.info.up_axis = fbx ? fbx_up_axis(scene) : ext == ".dae" ? "+Y" : "";
  aiMatrix4x4 to_mesh_units;
  aiMatrix4x4::Scaling(aiVector3D(static_cast<float>(to_cm)), to_mesh_units);
  const aiMatrix4x4 world = to_mesh_units * chosen->world;
  aiMatrix3x3 normal_matrix(world);
  normal_matrix.Inverse().Transpose();

  bool uvs = true, normals = true;
  std::map<std::string, aiMatrix4x4> bind_of_bone;  // bone name -> its bind transform in mesh space
  struct BoneWeight {
    int vertex;
    std::string bone;
    double weight;
  };
  std::vector<BoneWeight> weights;  // the bones' vertex weights, for MeshFileInfo::skin_weights
  for (unsigned k = 0; k < chosen->node->mNumMeshes; ++k) {
    const aiMesh* m = scene->mMeshes[chosen->node->mMeshes[k]];
    const std::string where = "mesh '" + std::string(m->mName.C_Str()) + "' (node '" + node_name(chosen->node) + "')";
    const int base = static_cast<int>(mesh.positions.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const glm::dvec3 p = point(world, m->mVertices[v]);
      if (!is_finite(p)) fail(where, "vertex " + std::to_string(v) + " is not finite");
      mesh.positions.push_back(p);
    }
    if (m->HasNormals()) {
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        aiVector3D n = normal_matrix * m->mNormals[v];
        const float len = n.Length();
        n = len > 0 && std::isfinite(len) ? n / len : aiVector3D(0, 0, 1);
        mesh.normals.push_back({n.x, n.y, n.z});
      }
    } else {
      normals = false;
    }
    if (m->HasTextureCoords(0)) {
      for (unsigned v = 0; v < m->mNumVertices; ++v) mesh.uvs.push_back({m->mTextureCoords[0][v].x, m->mTextureCoords[0][v].y});
    } else {
      uvs = false;
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      std::array<int, 3> t;
      for (int c = 0; c < 3; ++c) {
        if (face.mIndices[c] >= m->mNumVertices) fail(where, "face " + std::to_string(f) + " refers to a vertex that does not exist");
        t[c] = base + static_cast<int>(face.mIndices[c]);
      }
      mesh.triangles.push_back(t);
    }
    for (unsigned b = 0; b < m->mNumBones; ++b) {
      for (unsigned k = 0; k < m->mBones[b]->mNumWeights; ++k) {
        const aiVertexWeight& w = m->mBones[b]->mWeights[k];
        if (w.mVertexId >= m->mNumVertices) fail(where, "bone '" + std::string(m->mBones[b]->mName.C_Str()) + "' weights a vertex that does not exist");
        if (w.mWeight > 0) weights.push_back({base + static_cast<int>(w.mVertexId), m->mBones[b]->mName.C_Str(), w.mWeight});
      }
      aiMatrix4x4 bind = m->mBones[b]->mOffsetMatrix;
      bind.Inverse();
      bind_of_bone[m->mBones[b]->mName.C_Str()] = world * bind;
    }
  }
  if (mesh.triangles.empty()) fail("node '" + node_name(chosen->node) + "'", "its meshes have no triangles");
  if (uvs) mesh.uv_triangles = mesh.triangles;
  else mesh.uvs.clear();
  if (normals) mesh.normal_triangles = mesh.triangles;
  else mesh.normals.clear();

  // The skeleton: the bones, then the nodes below a bone (tip joints carry no weights), each at its
  // bind place; a node below a bone is placed by its offset from that bone in the node tree.
  if (!bind_of_bone.empty()) {
    std::map<const aiNode*, int> joint_of_node;
    std::function<void(const aiNode*, int, const aiMatrix4x4&)> add = [&](const aiNode* node, int parent_joint, const aiMatrix4x4& parent_bind) {
      int here = parent_joint;
      aiMatrix4x4 bind = parent_bind;
      const auto it = bind_of_bone.find(node->mName.C_Str());
      const bool below_bone = parent_joint >= 0;
      if (it != bind_of_bone.end() || below_bone) {
        if (it != bind_of_bone.end()) {
          bind = it->second;
        } else {
          bind = parent_bind * node->mTransformation;
        }
        MeshFileInfo::Joint joint;
        joint.name = node->mName.C_Str();
        joint.parent = parent_joint;
        joint.position = point(bind, aiVector3D(0, 0, 0));
        here = static_cast<int>(file.info.joints.size());
        joint_of_node[node] = here;
        file.info.joints.push_back(joint);
      }
      for (unsigned c = 0; c < node->mNumChildren; ++c) add(node->mChildren[c], here, bind);
    };
    add(scene->mRootNode, -1, aiMatrix4x4());
    std::map<std::string, int> joint_of_name;
    for (std::size_t k = 0; k < file.info.joints.size(); ++k) joint_of_name.emplace(file.info.joints[k].name, static_cast<int>(k));
    file.info.skin_weights.resize(mesh.positions.size());
    for (const BoneWeight& w : weights)
      if (const auto it = joint_of_name.find(w.bone); it != joint_of_name.end()) file.info.skin_weights[w.vertex].emplace_back(it->second, w.weight);
  }
  return file;
}

}  // namespace handrig::exchange
