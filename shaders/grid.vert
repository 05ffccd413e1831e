// The ground: a square in the plane y = u_height around u_center (x, z), from gl_VertexID alone.
uniform mat4 u_view;
uniform mat4 u_projection;
uniform vec2 u_center;
uniform float u_half_extent;
uniform float u_height;

out vec2 v_ground;  // world (x, z), cm

void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  v_ground = u_center + corner * u_half_extent;
  gl_Position = u_projection * u_view * vec4(v_ground.x, u_height, v_ground.y, 1.0);
}
