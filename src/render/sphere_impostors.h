#pragma once
// Spheres as impostors: one eye-facing square per SphereInstance (4 vertices from gl_VertexID, no
// mesh), ray-cast in the fragment shader (shaders/sphere.vert, sphere.frag). A thousand control
// points cost a few thousand triangles instead of hundreds of thousands. The instance buffer is
// re-filled every frame. Attribute locations 2 (centre, radius) and 3 (colour, highlight).
#include <span>

#include <glad/gl.h>

#include "render/gl_objects.h"
#include "render/overlay_instances.h"

namespace handrig::render {

class SphereImpostors {
 public:
  explicit SphereImpostors(const GladGLContext& gl);

  /// Draws one sphere per instance (the sphere program must be in use). With a multisampled
  /// target the silhouettes are anti-aliased through alpha-to-coverage; destination alpha is kept.
  void draw(std::span<const SphereInstance> instances);

 private:
  const GladGLContext& gl_;
  GlVertexArray vao_;
  GlBuffer instances_;
};

}  // namespace handrig::render
