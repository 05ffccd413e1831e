#pragma once
// The OpenGL 3.3 core renderer: draws a Scene seen by a Camera into its own multisampled target,
// in whatever context it is handed, then captures the frame or presents it in a window.
#include <cstdint>
#include <memory>

#include "render/gl_context.h"
#include "render/image.h"
#include "render/scene.h"
#include "view/camera.h"

namespace handrig::render {

/// How often the renderer sent skin data to the GPU, for tests of "only what changed".
struct UploadCounts {
  int topology = 0;   ///< triangle uploads
  int positions = 0;  ///< position + normal uploads (normals recomputed each time)
  int positions_in_runs = 0;  ///< of those, sent only where positions or normals changed
  int heat = 0;       ///< heat map uploads
};

/// What the last frame drawn cost, milliseconds, with set_timing(true) (glFinish before each stamp):
/// `normals` the skin's normals (recomputed where it moved), `upload` sending positions, normals
/// and heat (and what else the GPU still had to do before the frame), `draw` the drawing and the
/// resolve; `triangles_fraction` the part of the skin's triangles drawn; `drawn_fraction` the part of the target's pixels redrawn (1: all of it).
struct DrawTimes {
  double normals = 0, upload = 0, draw = 0, drawn_fraction = 0;
  double triangles_fraction = 0;  ///< the part of the skin's triangles sent to be drawn
};

class Renderer {
 public:
  /// Compiles the shaders and creates the GPU objects in `context`, which must be current now and
  /// whenever the renderer is used or destroyed, and must outlive it. Throws GlError (a shader
  /// that does not compile names its file and quotes the driver's log).
  explicit Renderer(GlContext& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `scene` as `camera` sees it into a `width` x `height` multisampled target (resized on
  /// demand) and resolves it. The skin's triangles, positions (with their normals) and heat values
  /// are uploaded only when their versions differ from those last uploaded (scene.h).
  void draw(const Scene& scene, const view::Camera& camera, int width, int height);
  /// As draw(), unless the frame would be the last one again: the same size, camera, display and
  /// grid, the skin's versions known (non-zero) and unchanged, the same overlays. Then nothing is
  /// drawn and the last frame stands (capture() and present() give it). Returns whether it drew.
  /// For a window that redraws on every event, most of which change nothing in the scene. When
  /// only skin positions and overlay instances changed (a drag), only the rectangle of pixels
  /// bounding what moved, before and after, is redrawn (DamageRect): every layer in it, so the
  /// picture is the one draw() would give.
  bool draw_if_changed(const Scene& scene, const view::Camera& camera, int width, int height);
  /// The last frame drawn, RGBA8, row 0 at the top; alpha is 255.
  Image capture() const;
  /// Copies the last frame into the context's default framebuffer (a window), `width` x `height`.
  void present(int width, int height) const;
  /// Waits until the GPU has finished every command issued so far (for timing frames).
  void finish() const;
  /// Times the parts of each frame drawn from now on (times()); costs a glFinish per part.
  void set_timing(bool on);
  const DrawTimes& times() const;

  const UploadCounts& uploads() const { return uploads_; }
  /// Frames drawn (draw() and draw_if_changed() that drew), for tests of "only what changed".
  int frames_drawn() const { return frames_drawn_; }
  /// Samples per pixel of the multisampled target.
  int samples() const;

 private:
  bool draw_frame(const Scene& scene, const view::Camera& camera, int width, int height, bool always);

  struct Gpu;
  GlContext& context_;
  std::unique_ptr<Gpu> gpu_;
  UploadCounts uploads_;
  int frames_drawn_ = 0;
};

}  // namespace handrig::render
