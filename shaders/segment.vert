// Instanced tapered tubes (bones, polyline segments): a unit tube, x = cos, y = sin of the angle
// round it and z = 0 at the start, 1 at the end, placed from `from` to `to` with radii r0, r1.
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec4 i_from_radius;      // world cm, radius at from
layout(location = 3) in vec4 i_to_radius;        // world cm, radius at to
layout(location = 4) in vec4 i_color_highlight;  // linear rgb, highlight 0 or 1

uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_view_position;
out vec3 v_view_normal;
out vec3 v_color;
out float v_highlight;

void main() {
  vec3 axis = i_to_radius.xyz - i_from_radius.xyz;
  float len = max(length(axis), 1e-6);
  vec3 w = axis / len;
  vec3 helper = abs(w.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 u = normalize(cross(w, helper));
  vec3 v = cross(w, u);
  vec3 radial = u * a_position.x + v * a_position.y;
  float r = mix(i_from_radius.w, i_to_radius.w, a_position.z);
  vec3 world = i_from_radius.xyz + axis * a_position.z + radial * r;
  vec3 normal = normalize(radial * len + w * (i_from_radius.w - i_to_radius.w));  // the cone's slope

  vec4 view_position = u_view * vec4(world, 1.0);
  v_view_position = view_position.xyz;
  v_view_normal = mat3(u_view) * normal;
  v_color = i_color_highlight.rgb;
  v_highlight = i_color_highlight.a;
  gl_Position = u_projection * view_position;
}
