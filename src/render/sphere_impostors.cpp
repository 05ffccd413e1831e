#include "render/sphere_impostors.h"

#include <cstdint>

namespace handrig::render {

SphereImpostors::SphereImpostors(const GladGLContext& gl) : gl_(gl), vao_(gl), instances_(gl) {
  gl_.BindVertexArray(vao_.id());
  gl_.BindBuffer(GL_ARRAY_BUFFER, instances_.id());
  for (int k = 0; k < 2; ++k) {
    const GLuint location = 2 + k;
    gl_.VertexAttribPointer(location, 4, GL_FLOAT, GL_FALSE, sizeof(SphereInstance),
                            reinterpret_cast<const void*>(static_cast<std::uintptr_t>(k * 4 * sizeof(float))));
    gl_.EnableVertexAttribArray(location);
    gl_.VertexAttribDivisor(location, 1);
  }
  gl_.BindVertexArray(0);
}

void SphereImpostors::draw(std::span<const SphereInstance> instances) {
  if (instances.empty()) return;
  gl_.BindBuffer(GL_ARRAY_BUFFER, instances_.id());
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size_bytes()), instances.data(), GL_STREAM_DRAW);
  gl_.Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);  // alpha is coverage, not opacity
  gl_.BindVertexArray(vao_.id());
  gl_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(instances.size()));
  gl_.BindVertexArray(0);
  gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl_.Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
}

}  // namespace handrig::render
