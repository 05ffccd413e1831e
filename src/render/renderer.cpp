// The frame: background gradient, then (opaque) skin and overlays, then the ground grid blended
// over them; in x-ray the skin comes last, translucent, so overlays inside and behind it show.
#include "render/renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "dffd/box3.h"
#include "render/closed_surface.h"
#include "render/frame_key.h"
#include "render/instanced_tubes.h"
#include "render/overlay_instances.h"
#include "render/palette.h"
#include "render/render_target.h"
#include "render/shader_program.h"
#include "render/skin_buffers.h"
#include "render/sphere_impostors.h"
#include "render/vertex_normals.h"

namespace handrig::render {
namespace {

constexpr float kXrayAlpha = 0.38f;
constexpr float kRingInner = 1.3f, kRingOuter = 1.7f;  // a flagged sphere's warning ring, in its radii

std::array<float, 3> srgb(const Rgb& c) { return {c.r, c.g, c.b}; }

/// The topology and positions versions last uploaded; nullopt: nothing yet.
struct Uploaded {
  std::optional<std::uint64_t> topology, positions;
  std::size_t vertex_count = 0, triangle_count = 0;
};

/// The camera's matrices for GL and the target's size in pixels.
struct Matrices {
  glm::mat4 view, projection;  ///< the camera's matrices in the floats GL takes
  int width, height;
};

}  // namespace

struct Renderer::Gpu {
  explicit Gpu(const GladGLContext& gl)
      : gl(gl),
        target(gl),
        background(gl, "background", {{GL_VERTEX_SHADER, {"background.vert"}}, {GL_FRAGMENT_SHADER, {"background.frag"}}}),
        skin_program(gl, "skin",
                     {{GL_VERTEX_SHADER, {"skin.vert"}},
                      {GL_GEOMETRY_SHADER, {"skin.geom"}},
                      {GL_FRAGMENT_SHADER, {"lighting.glsl", "skin.frag"}}}),
        skin_direct_program(gl, "skin (no wireframe)",
                            {{GL_VERTEX_SHADER, {"skin_direct.glsl", "skin.vert"}},
                             {GL_FRAGMENT_SHADER, {"skin_direct.glsl", "lighting.glsl", "skin.frag"}}}),
        sphere_program(gl, "sphere",
                       {{GL_VERTEX_SHADER, {"sphere.vert"}}, {GL_FRAGMENT_SHADER, {"lighting.glsl", "sphere.frag"}}}),
        tube_program(gl, "segment",
                     {{GL_VERTEX_SHADER, {"segment.vert"}}, {GL_FRAGMENT_SHADER, {"lighting.glsl", "overlay.frag"}}}),
        grid_program(gl, "grid", {{GL_VERTEX_SHADER, {"grid.vert"}}, {GL_FRAGMENT_SHADER, {"grid.frag"}}}),
        skin(gl),
        texture(gl),
        spheres(gl),
        tubes(gl),
        empty_vao(gl) {}

  /// Sends the skin's triangles, positions + normals and heat to the GPU, each only if changed.
  void upload(const Skin& skin, UploadCounts& counts) {
    const bool topology_changed = skin.topology_version == 0 || uploaded.topology != skin.topology_version ||
                                  uploaded.vertex_count != skin.positions.size() ||
                                  uploaded.triangle_count != skin.triangles.size();
    if (topology_changed) {
      this->skin.set_topology(skin.triangles, skin.positions.size());
      cull_skin = is_closed_outward(skin.positions, skin.triangles);
      uploaded.topology = skin.topology_version;
      uploaded.vertex_count = skin.positions.size();
      uploaded.triangle_count = skin.triangles.size();
      this->skin.update_uvs(skin.uvs.size() == skin.positions.size() ? std::span<const std::array<float, 2>>(skin.uvs)
                                                                     : std::span<const std::array<float, 2>>());
      ++counts.topology;
    }
    if (topology_changed || skin.positions_version == 0 || uploaded.positions != skin.positions_version) {
      this->skin.update_positions(skin.positions, normals.update(skin.positions, skin.triangles, topology_changed));
      uploaded.positions = skin.positions_version;
      ++counts.positions;
      const bool heat_usable = skin.heat.size() == skin.positions.size();
      this->skin.update_heat(heat_usable ? std::span<const float>(skin.heat) : std::span<const float>());
      ++counts.heat;
    }
    if (skin.texture && skin.texture != texture_image) upload_texture(skin.texture);
  }

  /// The base-colour texture, with mipmaps; the image is held so that its address stays its own.
  void upload_texture(const std::shared_ptr<const Image>& image) {
    gl.BindTexture(GL_TEXTURE_2D, texture.id());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image->width, image->height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image->rgba.data());
    gl.GenerateMipmap(GL_TEXTURE_2D);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    texture_image = image;
  }

  /// Default state (another user of the context, e.g. ImGui, may have changed it), cleared target.
  void begin(int width, int height) {
    target.resize(width, height);
    target.bind();
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_BLEND);
    gl.Enable(GL_MULTISAMPLE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    const Rgb flat = palette::background_bottom;
    gl.ClearColor(flat.r, flat.g, flat.b, 1.0f);
    gl.ClearDepth(1.0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.DepthFunc(GL_LESS);
  }

  void draw_background() {
    gl.Disable(GL_DEPTH_TEST);
    background.use();
    background.set("u_top", srgb(palette::background_top));
    background.set("u_bottom", srgb(palette::background_bottom));
    gl.BindVertexArray(empty_vao.id());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.Enable(GL_DEPTH_TEST);
  }

  /// The skin, opaque (alpha 1) or translucent in x-ray (blended, front faces only, no depth write).
  /// Opaque, a closed outward skin's back faces are culled: hidden anyway, they would cost as much
  /// as the front ones.
  void draw_skin(const Scene& scene, const Matrices& m, float alpha) {
    const bool translucent = alpha < 1;
    if (translucent || cull_skin) {
      gl.Enable(GL_CULL_FACE);
      gl.CullFace(GL_BACK);
      gl.FrontFace(GL_CCW);
    }
    if (translucent) {
      gl.Enable(GL_BLEND);
      gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
      gl.DepthMask(GL_FALSE);
    }
    const Skin& s = scene.skin;
    const ShaderProgram& program = scene.display.wireframe ? skin_program : skin_direct_program;
    program.use();
    program.set("u_view", m.view);
    program.set("u_projection", m.projection);
    program.set("u_viewport", static_cast<float>(m.width), static_cast<float>(m.height));
    program.set("u_albedo", to_linear(palette::skin));
    program.set("u_heat", scene.display.heat && s.heat.size() == s.positions.size() ? 1 : 0);
    const bool textured = next.texture != nullptr;
    program.set("u_textured", textured ? 1 : 0);
    program.set("u_texture", 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, textured ? texture.id() : 0);
    program.set("u_wireframe", scene.display.wireframe ? 1 : 0);
    program.set("u_wire_color", srgb(palette::wire));
    program.set("u_alpha", alpha);
    skin.draw();
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.Disable(GL_CULL_FACE);
    if (translucent) {
      gl.DepthMask(GL_TRUE);
      gl.Disable(GL_BLEND);
    }
  }

  void draw_overlays(const OverlayInstances& instances, const Matrices& m) {
    for (ShaderProgram* p : {&sphere_program, &tube_program}) {
      p->use();
      p->set("u_view", m.view);
      p->set("u_projection", m.projection);
      p->set("u_highlight_color", to_linear(palette::selected));
    }
    sphere_program.use();
    sphere_program.set("u_viewport_height", static_cast<float>(m.height));
    sphere_program.set("u_flag_color", srgb(palette::flag));
    sphere_program.set("u_ring_inner", kRingInner);
    sphere_program.set("u_ring_outer", kRingOuter);
    spheres.draw(instances.spheres);
    tube_program.use();
    tubes.draw(instances.tubes);
  }

  /// The grid, blended over what is drawn, centred under the scene and sized to it.
  void draw_grid(const Scene& scene, const view::Camera& camera, const Matrices& m) {
    Box3 box;
    for (const auto& p : scene.skin.positions) box.extend(p);
    for (const auto& s : scene.spheres) box.extend(s.center);
    for (const auto& j : scene.skeleton.joints) box.extend(j);
    if (box.empty()) box.extend(camera.target);
    const double size = std::max(box.diagonal(), 1.0);
    const double spacing = scene.grid.spacing > 0 ? scene.grid.spacing : 1.0;
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    gl.DepthMask(GL_FALSE);
    grid_program.use();
    grid_program.set("u_view", m.view);
    grid_program.set("u_projection", m.projection);
    grid_program.set("u_center", static_cast<float>(std::round(box.center().x / spacing) * spacing),
                     static_cast<float>(std::round(box.center().z / spacing) * spacing));
    grid_program.set("u_half_extent", static_cast<float>(std::ceil(2.5 * size / spacing) * spacing));
    grid_program.set("u_height", static_cast<float>(scene.grid.height.value_or(box.lo.y - 0.02 * size)));
    grid_program.set("u_spacing", static_cast<float>(spacing));
    grid_program.set("u_line_color", srgb(palette::grid_line));
    gl.BindVertexArray(empty_vao.id());
    gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
  }

  const GladGLContext& gl;
  RenderTarget target;
  ShaderProgram background, skin_program, skin_direct_program, sphere_program, tube_program, grid_program;
  SkinBuffers skin;
  GlTexture texture;
  std::shared_ptr<const Image> texture_image;  ///< the image in `texture`, null before the first
  SphereImpostors spheres;
  InstancedTubes tubes;
  GlVertexArray empty_vao;  ///< core profile draws need a bound VAO even without attributes
  Uploaded uploaded;
  IncrementalNormals normals;  ///< of the uploaded skin, recomputed where it moved
  bool cull_skin = false;  ///< the uploaded skin is closed and faces outwards
  FrameKey next, last;  ///< the frame being drawn, the last one drawn (valid when `drawn`)
  bool drawn = false;
};

Renderer::Renderer(GlContext& context) : context_(context), gpu_(std::make_unique<Gpu>(context.gl())) {}

Renderer::~Renderer() = default;

int Renderer::samples() const { return gpu_->target.samples(); }

void Renderer::draw(const Scene& scene, const view::Camera& camera, int width, int height) {
  draw_frame(scene, camera, width, height, true);
}

bool Renderer::draw_if_changed(const Scene& scene, const view::Camera& camera, int width, int height) {
  return draw_frame(scene, camera, width, height, false);
}

bool Renderer::draw_frame(const Scene& scene, const view::Camera& camera, int width, int height, bool always) {
  Gpu& g = *gpu_;
  const Matrices m{glm::mat4(camera.view_matrix()), glm::mat4(camera.projection_matrix(static_cast<double>(width) / height)),
                   width, height};
  make_frame_key(scene, m.view, m.projection, width, height, g.next);
  if (!always && g.drawn && same_picture(g.next, g.last)) return false;
  g.drawn = false;
  const bool has_skin = g.next.has_skin;
  if (has_skin) g.upload(scene.skin, uploads_);
  g.begin(width, height);

  if (scene.display.background_gradient) g.draw_background();
  const bool xray = scene.display.xray;
  if (has_skin && !xray) g.draw_skin(scene, m, 1.0f);
  if (scene.display.overlays) g.draw_overlays(g.next.overlays, m);
  if (scene.display.grid) g.draw_grid(scene, camera, m);
  if (has_skin && xray) g.draw_skin(scene, m, kXrayAlpha);

  const GladGLContext& gl = g.gl;
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  g.target.resolve();
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR)
    throw GlError("OpenGL error " + std::to_string(error) + " while drawing the frame");
  std::swap(g.next, g.last);
  g.drawn = true;
  ++frames_drawn_;
  return true;
}

Image Renderer::capture() const { return gpu_->target.read(); }

void Renderer::present(int width, int height) const { gpu_->target.blit_to_default(width, height); }

void Renderer::finish() const { gpu_->gl.Finish(); }

}  // namespace handrig::render
