#pragma once
// Unit shapes drawn once per instance: a sphere (for SphereInstance) and an open tube (for
// TubeInstance), each with its own instance buffer, re-filled every frame (overlays are small).
// Attribute locations: 0 the shape's vertex; instances from 2 on, one vec4 per location.
#include <span>

#include <glad/gl.h>

#include "render/gl_objects.h"
#include "render/overlay_instances.h"

namespace handrig::render {

class InstancedShape {
 public:
  enum class Shape { sphere, tube };
  /// A sphere reads 2 vec4s per instance (SphereInstance), a tube 3 (TubeInstance).
  InstancedShape(const GladGLContext& gl, Shape shape);

  /// Draws one shape per instance record of the shape's type (the program must be in use).
  void draw(std::span<const SphereInstance> instances) { draw_raw(instances.data(), instances.size(), sizeof(SphereInstance)); }
  void draw(std::span<const TubeInstance> instances) { draw_raw(instances.data(), instances.size(), sizeof(TubeInstance)); }

 private:
  void draw_raw(const void* data, std::size_t count, std::size_t stride);

  const GladGLContext& gl_;
  GlVertexArray vao_;
  GlBuffer vertices_, indices_, instances_;
  GLsizei index_count_ = 0;
};

}  // namespace handrig::render
