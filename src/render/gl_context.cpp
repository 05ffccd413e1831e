#include "render/gl_context.h"

#include <glad/gl.h>

namespace handrig::render {

std::string describe_gl(const GladGLContext& gl) {
  auto text = [&](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(gl.GetString(name));
    return std::string(s ? s : "?");
  };
  return text(GL_VERSION) + ", " + text(GL_RENDERER);
}

}  // namespace handrig::render
