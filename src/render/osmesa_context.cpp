// OSMesa through dlopen: OSMesaCreateContextAttribs for a 3.3 core profile, made current on a
// small client buffer that is never drawn to (the renderer draws into its own framebuffer object).
#include "render/osmesa_context.h"

#include <glad/gl.h>  // before osmesa.h: it stands in for GL/gl.h and defines GLAPI

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <string>
#include <vector>

namespace handrig::render {
namespace {

using CreateContextAttribs = OSMesaContext (*)(const int* attribs, OSMesaContext sharelist);
using MakeCurrent = GLboolean (*)(OSMesaContext, void* buffer, GLenum type, GLsizei width, GLsizei height);
using DestroyContext = void (*)(OSMesaContext);
using GetProcAddress = OSMESAproc (*)(const char* name);

constexpr int kBufferSize = 16;  ///< pixels per side of the client buffer

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : buffer_(kBufferSize * kBufferSize * 4) {
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      library_ = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (library_) break;
    }
    if (!library_)
      throw GlError(std::string("no OSMesa: cannot open libOSMesa.so.8 (") + dlerror() +
                    "); install Debian's libosmesa6, or set HANDRIG_GL_BACKEND=egl");
    try {
      create_ = symbol<CreateContextAttribs>("OSMesaCreateContextAttribs");
      make_current_ = symbol<MakeCurrent>("OSMesaMakeCurrent");
      destroy_ = symbol<DestroyContext>("OSMesaDestroyContext");
      get_proc_ = symbol<GetProcAddress>("OSMesaGetProcAddress");
      const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                             OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
      context_ = create_(attribs, nullptr);
      if (!context_) throw GlError("no OSMesa: OSMesaCreateContextAttribs for OpenGL 3.3 core failed");
      make_current();
      if (!gladLoadGLContextUserPtr(&gl_, load, this) || !gl_.VERSION_3_3)
        throw GlError("no OSMesa: the context does not provide OpenGL 3.3 core functions");
    } catch (...) {
      release();
      throw;
    }
  }
  ~OsMesaContext() override { release(); }

  void make_current() override {
    if (!make_current_(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize))
      throw GlError("OSMesaMakeCurrent failed");
  }
  const GladGLContext& gl() const override { return gl_; }
  std::string description() const override { return "OSMesa: " + describe_gl(gl_); }

 private:
  template <typename F>
  F symbol(const char* name) {
    void* p = dlsym(library_, name);
    if (!p) throw GlError(std::string("no OSMesa: libOSMesa lacks ") + name + " (Mesa too old?)");
    return reinterpret_cast<F>(p);
  }

  static GLADapiproc load(void* self, const char* name) {
    return reinterpret_cast<GLADapiproc>(static_cast<OsMesaContext*>(self)->get_proc_(name));
  }

  /// Destroys the context. The library stays loaded (dlopen counts references): Mesa's drivers
  /// do not support being unloaded while the process runs.
  void release() {
    if (context_) destroy_(context_);
    context_ = nullptr;
  }

  void* library_ = nullptr;
  CreateContextAttribs create_ = nullptr;
  MakeCurrent make_current_ = nullptr;
  DestroyContext destroy_ = nullptr;
  GetProcAddress get_proc_ = nullptr;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
  GladGLContext gl_{};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace handrig::render
