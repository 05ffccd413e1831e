#include "render/instanced_tubes.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace handrig::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct TubeMesh {
  std::vector<std::array<float, 3>> vertices;
  std::vector<std::array<unsigned, 3>> triangles;
};

/// Open tube: 24 sectors, rings at z = 0 and z = 1, outward (counter-clockwise seen from outside).
TubeMesh unit_tube() {
  constexpr int sectors = 24;
  TubeMesh s;
  for (int ring = 0; ring < 2; ++ring)
    for (int i = 0; i < sectors; ++i) {
      const double a = 2 * kPi * i / sectors;
      s.vertices.push_back({float(std::cos(a)), float(std::sin(a)), float(ring)});
    }
  for (unsigned i = 0; i < sectors; ++i) {
    const unsigned j = (i + 1) % sectors;
    s.triangles.push_back({i, j, sectors + j});
    s.triangles.push_back({i, sectors + j, sectors + i});
  }
  return s;
}

}  // namespace

InstancedTubes::InstancedTubes(const GladGLContext& gl) : gl_(gl), vao_(gl), vertices_(gl), indices_(gl), instances_(gl) {
  const TubeMesh mesh = unit_tube();
  index_count_ = static_cast<GLsizei>(mesh.triangles.size() * 3);
  gl_.BindVertexArray(vao_.id());
  gl_.BindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(mesh.vertices[0])),
                 mesh.vertices.data(), GL_STATIC_DRAW);
  gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl_.EnableVertexAttribArray(0);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.triangles.size() * sizeof(mesh.triangles[0])),
                 mesh.triangles.data(), GL_STATIC_DRAW);
  gl_.BindBuffer(GL_ARRAY_BUFFER, instances_.id());
  for (int k = 0; k < 3; ++k) {
    const GLuint location = 2 + k;
    gl_.VertexAttribPointer(location, 4, GL_FLOAT, GL_FALSE, sizeof(TubeInstance),
                            reinterpret_cast<const void*>(static_cast<std::uintptr_t>(k * 4 * sizeof(float))));
    gl_.EnableVertexAttribArray(location);
    gl_.VertexAttribDivisor(location, 1);
  }
  gl_.BindVertexArray(0);
}

void InstancedTubes::draw(std::span<const TubeInstance> instances) {
  if (instances.empty()) return;
  gl_.BindBuffer(GL_ARRAY_BUFFER, instances_.id());
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size_bytes()), instances.data(), GL_STREAM_DRAW);
  gl_.BindVertexArray(vao_.id());
  gl_.DrawElementsInstanced(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr, static_cast<GLsizei>(instances.size()));
  gl_.BindVertexArray(0);
}

}  // namespace handrig::render
