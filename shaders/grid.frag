// Anti-aliased grid lines (minor every u_spacing, major every fifth, faint x and z axes through
// the origin), fading towards the edge of the square so that it has no visible border.
in vec2 v_ground;
uniform vec2 u_center;
uniform float u_half_extent;
uniform float u_spacing;
uniform vec3 u_line_color;  // sRGB

out vec4 frag_color;

float grid_line(vec2 coord) {
  vec2 width = max(fwidth(coord), vec2(1e-5));
  vec2 d = abs(fract(coord - 0.5) - 0.5) / width;
  return 1.0 - min(min(d.x, d.y), 1.0);
}

void main() {
  float fade = 1.0 - smoothstep(0.15, 1.0, length(v_ground - u_center) / u_half_extent);
  if (fade <= 0.0) discard;  // the square's corners beyond the fade: nothing to draw
  float minor = grid_line(v_ground / u_spacing);
  float major = grid_line(v_ground / (5.0 * u_spacing));
  vec2 axis_width = max(fwidth(v_ground), vec2(1e-5)) * 1.2;
  float x_axis = 1.0 - min(abs(v_ground.y) / axis_width.y, 1.0);  // the line z = 0, along x
  float z_axis = 1.0 - min(abs(v_ground.x) / axis_width.x, 1.0);  // the line x = 0, along z
  float alpha = max(minor * 0.06, major * 0.15);
  vec3 color = u_line_color;
  if (x_axis > 0.0) color = mix(color, vec3(0.80, 0.35, 0.35), x_axis), alpha = max(alpha, x_axis * 0.25);
  if (z_axis > 0.0) color = mix(color, vec3(0.35, 0.50, 0.85), z_axis), alpha = max(alpha, z_axis * 0.25);
  frag_color = vec4(color, alpha * fade);
}
