// A triangle covering the screen, from gl_VertexID alone (no buffers); v_uv in [0, 1], v = 1 at the top.
out vec2 v_uv;

void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  v_uv = p;
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
}
