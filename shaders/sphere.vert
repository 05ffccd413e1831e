// Instanced sphere impostors: per sphere one square facing the eye (in a parallel projection: facing
// along the view direction), through the centre, just large enough to cover the silhouette (or a
// flagged sphere's warning ring) plus a pixel for the anti-aliased edge; sphere.frag casts the
// pixel's ray through each of its pixels. Corners come from gl_VertexID (a 4-vertex triangle strip).
layout(location = 2) in vec4 i_center_radius;  // world cm, cm
layout(location = 3) in vec4 i_color_marks;    // linear rgb; highlight 1 + flag 2

uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_viewport_height;  // pixels
uniform float u_ring_outer;       // outer radius of the warning ring, in sphere radii

out vec3 v_view_position;  // on the square, view space
flat out vec3 v_center;    // view space
flat out float v_radius;
flat out float v_pixel;  // a pixel's world size per unit of distance from the eye; parallel: its size
flat out vec3 v_color;
flat out float v_highlight;
flat out float v_flag;

void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  vec3 c = (u_view * vec4(i_center_radius.xyz, 1.0)).xyz;
  float r = i_center_radius.w;
  v_highlight = mod(i_color_marks.a, 2.0);
  v_flag = i_color_marks.a >= 2.0 ? 1.0 : 0.0;
  float extent = v_flag > 0.5 ? r * u_ring_outer : r;
  float pixel = 2.0 / (u_projection[1][1] * u_viewport_height);
  float half_size;
  vec3 u, v;
  if (u_projection[3][3] > 0.5) {
    // Parallel (glm::ortho: w = 1): the rays run along -z, the silhouette is a circle of radius e.
    half_size = extent + 1.5 * pixel;
    u = vec3(1.0, 0.0, 0.0);
    v = vec3(0.0, 1.0, 0.0);
  } else {
    // The cone of rays grazing a sphere of radius e cuts the plane through c facing the eye in a
    // circle of radius e d / sqrt(d^2 - e^2); an eye inside sees none of it (an empty square).
    float d = length(c);
    half_size = d > extent * 1.001 ? extent * d / sqrt(d * d - extent * extent) + 1.5 * pixel * d : 0.0;
    vec3 w = c / max(d, 1e-12);
    vec3 helper = abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    u = normalize(cross(helper, w));
    v = cross(w, u);
  }
  vec3 p = c + (corner.x * u + corner.y * v) * half_size;
  v_view_position = p;
  v_center = c;
  v_radius = r;
  v_pixel = pixel;
  v_color = i_color_marks.rgb;
  gl_Position = u_projection * vec4(p, 1.0);
}
