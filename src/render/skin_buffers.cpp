#include "render/skin_buffers.h"

#include <cstdint>
#include <vector>

namespace handrig::render {

SkinBuffers::SkinBuffers(const GladGLContext& gl)
    : gl_(gl), vao_(gl), positions_(gl), normals_(gl), heat_(gl), uvs_(gl), indices_(gl) {
  gl_.BindVertexArray(vao_.id());
  gl_.BindBuffer(GL_ARRAY_BUFFER, positions_.id());
  gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl_.EnableVertexAttribArray(0);
  gl_.BindBuffer(GL_ARRAY_BUFFER, normals_.id());
  gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl_.EnableVertexAttribArray(1);
  gl_.BindBuffer(GL_ARRAY_BUFFER, heat_.id());
  gl_.VertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl_.VertexAttrib1f(2, 0.0f);
  gl_.BindBuffer(GL_ARRAY_BUFFER, uvs_.id());
  gl_.VertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl_.VertexAttrib2f(3, 0.0f, 0.0f);
  gl_.BindVertexArray(0);
}

void SkinBuffers::set_topology(std::span<const std::array<int, 3>> triangles, std::span<const std::uint32_t> vertex_at) {
  vertex_count_ = vertex_at.size();
  vertex_at_.assign(vertex_at.begin(), vertex_at.end());
  index_count_ = static_cast<GLsizei>(triangles.size() * 3);
  gl_.BindVertexArray(vao_.id());
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size_bytes()), triangles.data(),
                 GL_STATIC_DRAW);
  const auto bytes = static_cast<GLsizeiptr>(vertex_count_ * 3 * sizeof(float));
  gl_.BindBuffer(GL_ARRAY_BUFFER, positions_.id());
  gl_.BufferData(GL_ARRAY_BUFFER, bytes, nullptr, GL_DYNAMIC_DRAW);
  gl_.BindBuffer(GL_ARRAY_BUFFER, normals_.id());
  gl_.BufferData(GL_ARRAY_BUFFER, bytes, nullptr, GL_DYNAMIC_DRAW);
  gl_.BindVertexArray(0);
}

void SkinBuffers::send(std::span<const glm::dvec3> positions, std::span<const std::array<float, 3>> normals, std::size_t first,
                       std::size_t count) {
  scratch_.resize(count * 3);
  scratch_normals_.resize(count * 3);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t v = vertex_at_[first + i];
    for (int c = 0; c < 3; ++c) scratch_[3 * i + c] = static_cast<float>(positions[v][c]), scratch_normals_[3 * i + c] = normals[v][c];
  }
  const auto offset = static_cast<GLintptr>(first * 3 * sizeof(float));
  const auto bytes = static_cast<GLsizeiptr>(count * 3 * sizeof(float));
  gl_.BindBuffer(GL_ARRAY_BUFFER, positions_.id());
  gl_.BufferSubData(GL_ARRAY_BUFFER, offset, bytes, scratch_.data());
  gl_.BindBuffer(GL_ARRAY_BUFFER, normals_.id());
  gl_.BufferSubData(GL_ARRAY_BUFFER, offset, bytes, scratch_normals_.data());
}

void SkinBuffers::update_positions(std::span<const glm::dvec3> positions, std::span<const std::array<float, 3>> normals) {
  send(positions, normals, 0, vertex_count_);
}

void SkinBuffers::update_positions_at(std::span<const glm::dvec3> positions, std::span<const std::array<float, 3>> normals,
                                      std::span<const std::uint32_t> slots) {
  constexpr std::uint32_t kGap = 32;  // slots: a run spans gaps this short
  runs_sent_ = 0;
  std::size_t k = 0;
  while (k < slots.size()) {
    const std::uint32_t first = slots[k];
    std::uint32_t last = first;
    while (k < slots.size() && slots[k] <= last + kGap) last = slots[k++];
    send(positions, normals, first, last - first + 1);
    ++runs_sent_;
  }
}

void SkinBuffers::update_heat(std::span<const float> heat) {
  gl_.BindVertexArray(vao_.id());
  if (heat.empty()) {
    gl_.DisableVertexAttribArray(2);
  } else {
    std::vector<float> placed(heat.size());
    for (std::size_t s = 0; s < placed.size(); ++s) placed[s] = heat[vertex_at_[s]];
    gl_.BindBuffer(GL_ARRAY_BUFFER, heat_.id());
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(placed.size() * sizeof(float)), placed.data(), GL_DYNAMIC_DRAW);
    gl_.EnableVertexAttribArray(2);
  }
  gl_.BindVertexArray(0);
}

void SkinBuffers::update_uvs(std::span<const std::array<float, 2>> uvs) {
  gl_.BindVertexArray(vao_.id());
  if (uvs.empty()) {
    gl_.DisableVertexAttribArray(3);
  } else {
    std::vector<std::array<float, 2>> placed(uvs.size());
    for (std::size_t s = 0; s < placed.size(); ++s) placed[s] = uvs[vertex_at_[s]];
    gl_.BindBuffer(GL_ARRAY_BUFFER, uvs_.id());
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(placed.size() * sizeof(placed[0])), placed.data(), GL_STATIC_DRAW);
    gl_.EnableVertexAttribArray(3);
  }
  gl_.BindVertexArray(0);
}

void SkinBuffers::draw() const {
  if (index_count_ == 0) return;
  gl_.BindVertexArray(vao_.id());
  gl_.DrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  gl_.BindVertexArray(0);
}

}  // namespace handrig::render

namespace handrig::render {

void SkinBuffers::draw(std::span<const std::pair<std::size_t, std::size_t>> runs) const {
  if (index_count_ == 0 || runs.empty()) return;
  gl_.BindVertexArray(vao_.id());
  for (const auto& [first, count] : runs)
    gl_.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(count * 3), GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first * 3 * sizeof(std::uint32_t))));
  gl_.BindVertexArray(0);
}

}  // namespace handrig::render
