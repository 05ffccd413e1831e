// The skin: positions and normals in world space (cm), a heat value per vertex in [0, 1].
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_heat;

uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 g_view_position;
out vec3 g_view_normal;
out float g_heat;

void main() {
  vec4 view_position = u_view * vec4(a_position, 1.0);
  g_view_position = view_position.xyz;
  g_view_normal = mat3(u_view) * a_normal;
  g_heat = a_heat;
  gl_Position = u_projection * view_position;
}
