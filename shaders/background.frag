// Vertical gradient between two sRGB colours (palette.h), interpolated in sRGB as designers pick it.
in vec2 v_uv;
uniform vec3 u_top;
uniform vec3 u_bottom;
out vec4 frag_color;

void main() {
  float t = smoothstep(0.0, 1.0, v_uv.y);
  frag_color = vec4(mix(u_bottom, u_top, t), 1.0);
}
