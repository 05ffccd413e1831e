#pragma once
// A unit open tube drawn once per TubeInstance, with its own instance buffer re-filled every frame
// (overlays are small). Attribute locations: 0 the tube's vertex; instances 2, 3, 4 (one vec4 each).
#include <span>

#include <glad/gl.h>

#include "render/gl_objects.h"
#include "render/overlay_instances.h"

namespace handrig::render {

class InstancedTubes {
 public:
  explicit InstancedTubes(const GladGLContext& gl);

  /// Draws one tube per instance (the program must be in use).
  void draw(std::span<const TubeInstance> instances);

 private:
  const GladGLContext& gl_;
  GlVertexArray vao_;
  GlBuffer vertices_, indices_, instances_;
  GLsizei index_count_ = 0;
};

}  // namespace handrig::render
