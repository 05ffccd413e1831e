// Passes each triangle through and adds, per corner, its distance in pixels to the opposite edge
// (interpolated without perspective, the minimum over the three is the distance to the nearest
// edge): the wireframe is drawn in the same pass as the shading, anti-aliased, at any width.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 g_view_position[];
in vec3 g_view_normal[];
in float g_heat[];
in vec2 g_uv[];

uniform vec2 u_viewport;  // pixels

out vec3 v_view_position;
out vec3 v_view_normal;
out float v_heat;
out vec2 v_uv;
noperspective out vec3 v_edge_distance;
flat out float v_triangle_size;  // the triangle's smallest height, pixels

void main() {
  bool in_front = gl_in[0].gl_Position.w > 0.0 && gl_in[1].gl_Position.w > 0.0 && gl_in[2].gl_Position.w > 0.0;
  vec2 p[3];
  for (int i = 0; i < 3; ++i) p[i] = 0.5 * u_viewport * gl_in[i].gl_Position.xy / gl_in[i].gl_Position.w;
  vec2 e0 = p[2] - p[1], e1 = p[2] - p[0], e2 = p[1] - p[0];
  float twice_area = abs(e1.x * e2.y - e1.y * e2.x);
  vec3 heights = vec3(twice_area / max(length(e0), 1e-6), twice_area / max(length(e1), 1e-6),
                      twice_area / max(length(e2), 1e-6));
  if (!in_front) heights = vec3(1e6);  // crosses the eye plane: no wire, rather than garbage
  for (int i = 0; i < 3; ++i) {
    v_view_position = g_view_position[i];
    v_view_normal = g_view_normal[i];
    v_heat = g_heat[i];
    v_uv = g_uv[i];
    v_edge_distance = vec3(0.0);
    v_edge_distance[i] = heights[i];
    v_triangle_size = min(heights.x, min(heights.y, heights.z));
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
