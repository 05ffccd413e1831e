// The skin's material (its albedo from the base-colour texture when there is one), or the heat map over it, with an optional wireframe (not with SKIN_DIRECT:
// then there is no geometry shader to measure edges); translucent in x-ray.
in vec3 v_view_position;
in vec3 v_view_normal;
in float v_heat;
in vec2 v_uv;  // v = 1 at the texture's top row, which is uploaded first (t = 0)
#ifndef SKIN_DIRECT
noperspective in vec3 v_edge_distance;
flat in float v_triangle_size;
#endif

uniform mat4 u_projection;
uniform vec3 u_albedo;        // linear
uniform bool u_heat;
uniform bool u_textured;
uniform sampler2D u_texture;  // sRGB
uniform bool u_wireframe;
uniform vec3 u_wire_color;    // linear
uniform float u_alpha;        // 1 opaque, < 1 in x-ray

out vec4 frag_color;

/// Heat ramp from cold indigo through magenta and orange to hot yellow (red rises monotonically,
/// blue falls past the middle); sRGB stops, returned linear.
vec3 heat_ramp(float t) {
  const vec3 c0 = vec3(0.17, 0.20, 0.56), c1 = vec3(0.47, 0.14, 0.64), c2 = vec3(0.86, 0.20, 0.42),
             c3 = vec3(0.99, 0.55, 0.12), c4 = vec3(1.00, 0.93, 0.40);
  t = clamp(t, 0.0, 1.0) * 4.0;
  vec3 c = t < 1.0 ? mix(c0, c1, t) : t < 2.0 ? mix(c1, c2, t - 1.0) : t < 3.0 ? mix(c2, c3, t - 2.0) : mix(c3, c4, t - 3.0);
  return srgb_to_linear(c);
}

void main() {
  vec3 n = normalize(v_view_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = u_projection[3][3] > 0.5 ? vec3(0.0, 0.0, 1.0) : normalize(-v_view_position);  // parallel: along the view

  vec3 color;
  if (u_heat) {
    vec3 albedo;
    if (v_heat <= 0.0) {
      albedo = srgb_to_linear(vec3(0.42, 0.44, 0.50));  // outside the region: neutral grey-blue
    } else {
      albedo = heat_ramp(v_heat);
      float bands = v_heat * 10.0;  // faint contour every 0.1
      float line = abs(fract(bands - 0.5) - 0.5) / max(fwidth(bands), 1e-4);
      albedo *= mix(0.78, 1.0, smoothstep(0.0, 1.2, line));
    }
    float light = max(dot(n, kKeyDir), 0.0) * 0.55 + max(dot(n, kFillDir), 0.0) * 0.15 + 0.40;
    color = albedo * light * 1.2;
  } else {
    vec3 albedo = u_textured ? srgb_to_linear(texture(u_texture, vec2(v_uv.x, 1.0 - v_uv.y)).rgb) : u_albedo;
    color = shade_skin(n, v, albedo);
  }

  vec3 display = to_display(color);
#ifndef SKIN_DIRECT
  if (u_wireframe) {
    float d = min(v_edge_distance.x, min(v_edge_distance.y, v_edge_distance.z));
    float wire = 1.0 - smoothstep(0.2, 1.0, d);
    float density = smoothstep(2.0, 10.0, v_triangle_size);  // fade lines that would fill tiny triangles
    display = mix(display, u_wire_color, wire * mix(0.18, 0.5, density));
  }
#endif
  frag_color = vec4(display, u_alpha);
}
