// The frame: background gradient, then (opaque) skin and overlays, then the ground grid blended
// over them; in x-ray the skin comes last, translucent, so overlays inside and behind it show.
#include "render/renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <optional>

#include "dffd/box3.h"
#include "mesh/vertex_changes.h"
#include "render/closed_surface.h"
#include "render/damage_rect.h"
#include "render/frame_key.h"
#include "render/instanced_tubes.h"
#include "render/overlay_instances.h"
#include "render/palette.h"
#include "render/render_target.h"
#include "render/shader_program.h"
#include "render/skin_buffers.h"
#include "render/skin_chunks.h"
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

/// Where the grid lies and how large it is (its shader's uniforms), from the scene's extent.
struct GridPlacement {
  float center_x = 0, center_z = 0, half_extent = 0, height = 0, spacing = 0;
  friend bool operator==(const GridPlacement&, const GridPlacement&) = default;
};

GridPlacement grid_placement(const Scene& scene, const view::Camera& camera) {
  Box3 box;
  if (scene.grid.box) {
    box.extend((*scene.grid.box)[0]), box.extend((*scene.grid.box)[1]);
  } else {
    for (const auto& p : scene.skin.positions) box.extend(p);
    for (const auto& s : scene.spheres) box.extend(s.center);
    for (const auto& j : scene.skeleton.joints) box.extend(j);
  }
  if (box.empty()) box.extend(camera.target);
  const double size = std::max(box.diagonal(), 1.0);
  const double spacing = scene.grid.spacing > 0 ? scene.grid.spacing : 1.0;
  return {static_cast<float>(std::round(box.center().x / spacing) * spacing),
          static_cast<float>(std::round(box.center().z / spacing) * spacing),
          static_cast<float>(std::ceil(2.5 * size / spacing) * spacing),
          static_cast<float>(scene.grid.height.value_or(box.lo.y - 0.02 * size)), static_cast<float>(spacing)};
}

/// Everything but the skin's positions and the overlays' instances is as in the last frame.
bool only_moved(const FrameKey& next, const FrameKey& last) {
  return next.width == last.width && next.height == last.height && next.view == last.view &&
         next.projection == last.projection && next.display == last.display && next.grid == last.grid &&
         next.has_skin == last.has_skin && next.topology_version == last.topology_version &&
         next.vertex_count == last.vertex_count && next.triangle_count == last.triangle_count &&
         next.heat_count == last.heat_count && next.texture == last.texture &&
         next.overlays.spheres.size() == last.overlays.spheres.size() &&
         next.overlays.tubes.size() == last.overlays.tubes.size();
}

/// Adds a sphere's image (its selection ring included) or a tube's to `damage`.
void add_overlay(DamageRect& damage, const SphereInstance& s) {
  const float extent = s.color_marks[3] >= 2 ? s.center_radius[3] * kRingOuter : s.center_radius[3];
  damage.add_cube({s.center_radius[0], s.center_radius[1], s.center_radius[2]}, extent);
}
void add_overlay(DamageRect& damage, const TubeInstance& t) {
  const float r = std::max(t.from_radius[3], t.to_radius[3]);
  damage.add_cube({t.from_radius[0], t.from_radius[1], t.from_radius[2]}, r);
  damage.add_cube({t.to_radius[0], t.to_radius[1], t.to_radius[2]}, r);
}

/// The instances that differ between two frames of equal counts, where they were and where they are.
void add_moved_overlays(const OverlayInstances& next, const OverlayInstances& last, DamageRect& damage) {
  for (std::size_t i = 0; i < next.spheres.size() && !damage.all(); ++i)
    if (!(next.spheres[i] == last.spheres[i])) add_overlay(damage, next.spheres[i]), add_overlay(damage, last.spheres[i]);
  for (std::size_t i = 0; i < next.tubes.size() && !damage.all(); ++i)
    if (!(next.tubes[i] == last.tubes[i])) add_overlay(damage, next.tubes[i]), add_overlay(damage, last.tubes[i]);
}

/// The instances of `all` whose image (grown by `margin` pixels) meets `rect`, in their order.
void instances_meeting(const OverlayInstances& all, const glm::mat4& view_projection, int width, int height,
                       const PixelRect& rect, int margin, OverlayInstances& out) {
  out.spheres.clear();
  out.tubes.clear();
  const auto meets = [&](const auto& instance) {
    DamageRect box(view_projection, width, height);
    add_overlay(box, instance);
    return meet(box.rect(margin), rect);
  };
  for (const SphereInstance& s : all.spheres)
    if (meets(s)) out.spheres.push_back(s);
  for (const TubeInstance& t : all.tubes)
    if (meets(t)) out.tubes.push_back(t);
}

using Runs = std::vector<std::pair<std::size_t, std::size_t>>;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point from) { return std::chrono::duration<double, std::milli>(Clock::now() - from).count(); }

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
  /// Adds to `damage` the skin's triangles whose corners moved or whose normals were recomputed,
  /// where they were drawn and where they are now; a new topology or heat damages everything.
  void upload(const Skin& skin, UploadCounts& counts, DamageRect& damage) {
    const bool topology_changed = skin.topology_version == 0 || uploaded.topology != skin.topology_version ||
                                  uploaded.vertex_count != skin.positions.size() ||
                                  uploaded.triangle_count != skin.triangles.size();
    if (topology_changed) {
      chunks.build(skin.positions, skin.triangles);
      this->skin.set_topology(chunks.slotted(), chunks.vertex_at());
      cull_skin = is_closed_outward(skin.positions, skin.triangles);
      uploaded.topology = skin.topology_version;
      uploaded.vertex_count = skin.positions.size();
      uploaded.triangle_count = skin.triangles.size();
      this->skin.update_uvs(skin.uvs.size() == skin.positions.size() ? std::span<const std::array<float, 2>>(skin.uvs)
                                                                     : std::span<const std::array<float, 2>>());
      ++counts.topology;
      damage.add_all();
    }
    if (topology_changed || skin.positions_version == 0 || uploaded.positions != skin.positions_version) {
      Clock::time_point t = Clock::now();
      const std::size_t V = skin.positions.size();
      // What moved: as the scene says (a drag), else found by comparing every vertex.
      const bool hinted = !topology_changed && skin.changed_since != 0 && uploaded.positions == skin.changed_since &&
                          drawn_positions.size() == V;
      const bool whole = topology_changed || drawn_positions.size() != V;
      if (!whole && !hinted) changed_vertices(drawn_positions, skin.positions, found);
      const std::span<const std::uint32_t> moved = hinted ? std::span<const std::uint32_t>(skin.changed) : std::span<const std::uint32_t>(found);
      const auto vertex_normals = whole ? normals.update(skin.positions, skin.triangles, topology_changed)
                                        : normals.update_at(skin.positions, skin.triangles, moved);
      times.normals += ms_since(t);
      t = Clock::now();
      if (whole) {
        if (V > 0) damage.add_all();
        drawn_positions.assign(skin.positions.begin(), skin.positions.end());
        corner_mark.assign(V, 0);
        if (!topology_changed) chunks.move_all(skin.positions);
        this->skin.update_positions(skin.positions, vertex_normals);
      } else {
        add_skin_damage(skin, moved, damage);
        // The vertices whose position or normal changed, sent in runs.
        const auto renormed = normals.renormed();
        if (normals.recomputed() == V) {
          this->skin.update_positions(skin.positions, vertex_normals);
        } else {
          // In slots: where the chunks put them, together.
          const auto slot_of = chunks.slot_of();
          sent.clear();
          for (const std::uint32_t v : moved) sent.push_back(slot_of[v]);
          for (const std::uint32_t v : renormed) sent.push_back(slot_of[v]);
          std::sort(sent.begin(), sent.end());
          sent.erase(std::unique(sent.begin(), sent.end()), sent.end());
          this->skin.update_positions_at(skin.positions, vertex_normals, sent);
          ++counts.positions_in_runs;
        }
      }
      uploaded.positions = skin.positions_version;
      ++counts.positions;
      if (!hinted) {
        const bool heat_usable = skin.heat.size() == skin.positions.size();
        this->skin.update_heat(heat_usable ? std::span<const float>(skin.heat) : std::span<const float>());
        if (heat_usable && skin.heat != drawn_heat) damage.add_all();
        drawn_heat.assign(skin.heat.begin(), skin.heat.end());
        ++counts.heat;
      }
      times.upload += ms_since(t);
    }
    if (skin.texture && skin.texture != texture_image) upload_texture(skin.texture), damage.add_all();
  }

  /// After normals.update_at(): the triangles whose corners moved (`moved`) or whose normals
  /// changed (those with a corner in a moved vertex's triangles), their corners where they were
  /// and are now; the chunks holding them get new boxes.
  void add_skin_damage(const Skin& skin, std::span<const std::uint32_t> moved, DamageRect& damage) {
    if (moved.empty()) return;
    // Marks: 1 moved, 2 a corner of a moved vertex's triangle (its normal changed), 3 damaged.
    const auto mark_corners = [&](std::span<const std::uint32_t> from, std::uint8_t mark, std::vector<std::uint32_t>& to) {
      for (const std::uint32_t v : from)
        for (const std::uint32_t f : normals.triangles_of(v))
          for (const int k : skin.triangles[f])
            if (corner_mark[k] < mark) corner_mark[k] = mark, to.push_back(static_cast<std::uint32_t>(k));
    };
    for (const std::uint32_t v : moved) corner_mark[v] = 1;
    renormed.clear();
    mark_corners(moved, 2, renormed);
    corners.clear();
    mark_corners(renormed, 3, corners);
    for (const std::uint32_t k : corners) {
      damage.add_point(glm::vec3(drawn_positions[k]));
      drawn_positions[k] = skin.positions[k];
      damage.add_point(glm::vec3(drawn_positions[k]));
      corner_mark[k] = 0;
    }
    for (const std::uint32_t k : renormed) corner_mark[k] = 0;
    for (const std::uint32_t k : moved) corner_mark[k] = 0, drawn_positions[k] = skin.positions[k];  // one in no triangle
    // The chunks of the triangles whose corners moved: those of the moved vertices.
    moved_faces.clear();
    for (const std::uint32_t v : moved)
      for (const std::uint32_t f : normals.triangles_of(v)) moved_faces.push_back(f);
    chunks.moved_at(skin.positions, moved_faces);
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
  /// Only the pixels of `scissor` are cleared and drawn.
  void begin(int width, int height, const PixelRect& scissor) {
    target.bind();
    const bool all = scissor.x0 == 0 && scissor.y0 == 0 && scissor.x1 == width && scissor.y1 == height;
    if (all) gl.Disable(GL_SCISSOR_TEST);
    else gl.Enable(GL_SCISSOR_TEST), gl.Scissor(scissor.x0, scissor.y0, scissor.x1 - scissor.x0, scissor.y1 - scissor.y0);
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
  void draw_skin(const Scene& scene, const Matrices& m, float alpha, const Runs* runs) {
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
    if (runs) skin.draw(*runs);
    else skin.draw();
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
  void draw_grid(const GridPlacement& place, const Matrices& m) {
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    gl.DepthMask(GL_FALSE);
    grid_program.use();
    grid_program.set("u_view", m.view);
    grid_program.set("u_projection", m.projection);
    grid_program.set("u_center", place.center_x, place.center_z);
    grid_program.set("u_half_extent", place.half_extent);
    grid_program.set("u_height", place.height);
    grid_program.set("u_spacing", place.spacing);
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
  SkinChunks chunks;           ///< the uploaded skin's triangles in chunks
  OverlayInstances culled;     ///< scratch: the overlays meeting a partial frame's pixels
  std::vector<glm::dvec3> drawn_positions;  ///< the uploaded skin's positions
  std::vector<float> drawn_heat;           ///< and its heat values
  std::vector<std::uint32_t> found, renormed, corners;  ///< scratch: vertices moved, renormalised, of damaged triangles
  std::vector<std::uint32_t> sent, moved_faces;        ///< scratch: vertices uploaded, triangles whose corners moved
  std::vector<std::uint8_t> corner_mark;   ///< scratch, per vertex
  GridPlacement grid, last_grid;           ///< of the frame being drawn, of the last one
  DrawTimes times;
  bool timing = false;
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
  g.times = {};
  const GladGLContext& gl = g.gl;
  g.target.resize(width, height);  // throws for a size the driver cannot draw
  if (g.timing) gl.Finish();
  // Only what moved is redrawn when nothing else changed (the window's frames while a joint or a
  // point is dragged); draw() always draws everything.
  DamageRect damage(m.projection * m.view, width, height);
  g.grid = grid_placement(scene, camera);
  if (always || !g.drawn || !only_moved(g.next, g.last) || !(g.grid == g.last_grid)) damage.add_all();
  else add_moved_overlays(g.next.overlays, g.last.overlays, damage);
  g.drawn = false;
  const bool has_skin = g.next.has_skin;
  if (has_skin) g.upload(scene.skin, uploads_, damage);
  if (g.timing) {
    const Clock::time_point t = Clock::now();
    gl.Finish();
    g.times.upload += ms_since(t);
  }
  // 2 pixels beyond the bounds: the anti-aliased fringe of silhouettes and sphere impostors.
  const PixelRect rect = damage.rect(2);
  g.times.drawn_fraction = static_cast<double>(rect.area()) / (static_cast<double>(width) * height);
  const Clock::time_point draw_start = Clock::now();
  if (!rect.empty()) {
    // A partial frame sends only the skin's chunks and the overlays that can reach its pixels:
    // the others have none there, so the pixels are those of a full frame.
    const bool partial = !damage.all();
    Runs runs;
    if (partial && has_skin) runs = g.chunks.runs_meeting(m.projection * m.view, width, height, rect, 2);
    if (partial) instances_meeting(g.next.overlays, m.projection * m.view, width, height, rect, 2, g.culled);
    const Runs* skin_runs = partial ? &runs : nullptr;
    if (has_skin) {
      std::size_t sent = 0;
      for (const auto& run : runs) sent += run.second;
      g.times.triangles_fraction = partial ? static_cast<double>(sent) / static_cast<double>(g.chunks.ordered().size()) : 1.0;
    }
    g.begin(width, height, rect);
    if (scene.display.background_gradient) g.draw_background();
    const bool xray = scene.display.xray;
    if (has_skin && !xray) g.draw_skin(scene, m, 1.0f, skin_runs);
    if (scene.display.overlays) g.draw_overlays(partial ? g.culled : g.next.overlays, m);
    if (scene.display.grid) g.draw_grid(g.grid, m);
    if (has_skin && xray) g.draw_skin(scene, m, kXrayAlpha, skin_runs);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    g.target.resolve(rect.x0, rect.y0, rect.x1, rect.y1);
    gl.Disable(GL_SCISSOR_TEST);
  }
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR)
    throw GlError("OpenGL error " + std::to_string(error) + " while drawing the frame");
  if (g.timing) gl.Finish(), g.times.draw = ms_since(draw_start);
  std::swap(g.next, g.last);
  g.last_grid = g.grid;
  g.drawn = true;
  ++frames_drawn_;
  return true;
}

void Renderer::set_timing(bool on) { gpu_->timing = on; }

const DrawTimes& Renderer::times() const { return gpu_->times; }

Image Renderer::capture() const { return gpu_->target.read(); }

void Renderer::present(int width, int height) const { gpu_->target.blit_to_default(width, height); }

void Renderer::finish() const { gpu_->gl.Finish(); }

}  // namespace handrig::render
