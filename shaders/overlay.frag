// Spheres and tubes: the glossy material; a selected one is lifted and ringed in gold at its
// silhouette, keeping its own colour inside.
in vec3 v_view_position;
in vec3 v_view_normal;
in vec3 v_color;
in float v_highlight;

uniform vec3 u_highlight_color;  // linear

out vec4 frag_color;

void main() {
  vec3 n = normalize(v_view_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(-v_view_position);
  vec3 color = shade_glossy(n, v, v_color) * (1.0 + 0.35 * v_highlight);
  float ring = smoothstep(0.45, 0.70, 1.0 - max(dot(n, v), 0.0));  // the outer band of the silhouette
  color = mix(color, u_highlight_color * 1.6, ring * v_highlight);
  frag_color = vec4(to_display(color), 1.0);
}
