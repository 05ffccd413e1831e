// Sphere impostors: the pixel's ray (from the eye; in a parallel projection from the pixel's point in
// the eye's plane along the view direction) hits the sphere (or misses: discarded), the hit
// gives the normal and the depth (gl_FragDepth), shaded as the other overlays. Alpha is the pixel's
// coverage of the silhouette, turned into samples by alpha-to-coverage, so edges stay anti-aliased.
// A flagged sphere also gets a flat ring in the warning colour around it, in the plane of its front.
in vec3 v_view_position;
flat in vec3 v_center;
flat in float v_radius;
flat in float v_pixel;
flat in vec3 v_color;
flat in float v_highlight;
flat in float v_flag;

uniform mat4 u_projection;
uniform vec3 u_highlight_color;  // linear
uniform vec3 u_flag_color;       // sRGB, drawn as it is
uniform float u_ring_inner;      // the warning ring's radii, in sphere radii
uniform float u_ring_outer;

out vec4 frag_color;

float depth_of(vec3 view_point) {
  vec4 clip = u_projection * vec4(view_point, 1.0);
  return 0.5 + 0.5 * clip.z / clip.w;
}

void main() {
  bool parallel = u_projection[3][3] > 0.5;
  vec3 origin = parallel ? vec3(v_view_position.xy, 0.0) : vec3(0.0);
  vec3 ray = parallel ? vec3(0.0, 0.0, -1.0) : normalize(v_view_position);
  vec3 to_center = v_center - origin;
  float along = dot(ray, to_center);  // distance to the ray's closest approach to the centre
  if (along <= 0.0) discard;
  float miss = sqrt(max(dot(to_center, to_center) - along * along, 0.0));
  float pixel = parallel ? v_pixel : v_pixel * along;
  float coverage = clamp(0.5 + (v_radius - miss) / pixel, 0.0, 1.0);
  if (coverage <= 0.0) {
    float ring = v_flag * clamp(0.5 + (u_ring_outer * v_radius - miss) / pixel, 0.0, 1.0) *
                 clamp(0.5 + (miss - u_ring_inner * v_radius) / pixel, 0.0, 1.0);
    if (ring <= 0.0) discard;
    gl_FragDepth = depth_of(origin + ray * (along - v_radius));
    frag_color = vec4(u_flag_color, ring);
    return;
  }
  // Just outside the silhouette (the anti-aliased fringe) the nearest point of the rim stands in.
  vec3 hit = origin + ray * (along - sqrt(max(v_radius * v_radius - miss * miss, 0.0)));
  vec3 n = miss < v_radius ? normalize(hit - v_center) : normalize(origin + ray * along - v_center);
  gl_FragDepth = depth_of(hit);
  frag_color = vec4(to_display(shade_overlay(n, -ray, v_color, v_highlight, u_highlight_color)), coverage);
}
