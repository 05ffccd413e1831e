// Tubes (bones, wrinkle lines): the overlays' glossy material and selection highlight.
in vec3 v_view_position;
in vec3 v_view_normal;
in vec3 v_color;
in float v_highlight;

uniform mat4 u_projection;
uniform vec3 u_highlight_color;  // linear

out vec4 frag_color;

void main() {
  vec3 n = normalize(v_view_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = u_projection[3][3] > 0.5 ? vec3(0.0, 0.0, 1.0) : normalize(-v_view_position);  // parallel: along the view
  frag_color = vec4(to_display(shade_overlay(n, v, v_color, v_highlight, u_highlight_color)), 1.0);
}
