// The skin: positions and normals in world space (cm), a heat value per vertex in [0, 1], texture
// coordinates. Feeds
// skin.geom (wireframe) or, with SKIN_DIRECT defined (skin_direct.glsl), skin.frag itself.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_heat;
layout(location = 3) in vec2 a_uv;

#ifdef SKIN_DIRECT
#define g_view_position v_view_position
#define g_view_normal v_view_normal
#define g_heat v_heat
#define g_uv v_uv
#endif

uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 g_view_position;
out vec3 g_view_normal;
out float g_heat;
out vec2 g_uv;

void main() {
  vec4 view_position = u_view * vec4(a_position, 1.0);
  g_view_position = view_position.xyz;
  g_view_normal = mat3(u_view) * a_normal;
  g_heat = a_heat;
  g_uv = a_uv;
  gl_Position = u_projection * view_position;
}
