// Instanced spheres: a unit sphere mesh placed and scaled per instance.
layout(location = 0) in vec3 a_position;  // on the unit sphere, also its normal
layout(location = 2) in vec4 i_center_radius;    // world cm, cm
layout(location = 3) in vec4 i_color_highlight;  // linear rgb, highlight 0 or 1

uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_view_position;
out vec3 v_view_normal;
out vec3 v_color;
out float v_highlight;

void main() {
  vec4 view_position = u_view * vec4(i_center_radius.xyz + a_position * i_center_radius.w, 1.0);
  v_view_position = view_position.xyz;
  v_view_normal = mat3(u_view) * a_position;
  v_color = i_color_highlight.rgb;
  v_highlight = i_color_highlight.a;
  gl_Position = u_projection * view_position;
}
