// Shared by the lit fragment shaders (compiled before them, after the #version line): the lights,
// the two materials (skin, glossy overlay), tone mapping and the conversion to sRGB. Lighting is
// done in linear RGB in view space, so the lights follow the camera and every view is lit alike.

const vec3 kKeyDir = normalize(vec3(-0.62, 0.68, 0.40));   // towards the key light: upper left, front
const vec3 kKeyColor = vec3(1.00, 0.95, 0.88) * 2.1;
const vec3 kFillDir = normalize(vec3(0.80, -0.10, 0.45));  // fill: right, slightly below, cool and dim
const vec3 kFillColor = vec3(0.55, 0.66, 0.90) * 0.38;
const vec3 kRimDir = normalize(vec3(0.30, 0.45, -0.84));   // rim: behind the object, above right
const vec3 kRimColor = vec3(1.00, 0.82, 0.70) * 1.6;
const vec3 kSkyAmbient = vec3(0.26, 0.29, 0.34);
const vec3 kGroundAmbient = vec3(0.13, 0.11, 0.10);

vec3 srgb_to_linear(vec3 c) { return pow(c, vec3(2.2)); }

/// Filmic curve (Narkowicz's fit of ACES), then gamma 2.2: linear radiance -> display sRGB.
vec3 to_display(vec3 x) {
  x *= 0.80;
  vec3 mapped = clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
  return pow(mapped, vec3(1.0 / 2.2));
}

vec3 hemisphere_ambient(vec3 n) { return mix(kGroundAmbient, kSkyAmbient, n.y * 0.5 + 0.5); }

// Integer powers by multiplication: cheaper than pow() (exp2 of log2) on a CPU rasteriser.
float pow3(float x) { return x * x * x; }
float pow5(float x) { float x2 = x * x; return x2 * x2 * x; }
float pow24(float x) { float x3 = x * x * x; float x6 = x3 * x3; float x12 = x6 * x6; return x12 * x12; }
float pow60(float x) { float x5 = pow5(x); float x15 = x5 * x5 * x5; float x30 = x15 * x15; return x30 * x30; }

/// Skin: a diffuse term that wraps further round the terminator in red than in green and blue
/// (light scattered under the skin warms the shadow edge), a broad weak sheen, and a warm rim where
/// the surface turns away from the eye. n, v unit, view space; albedo linear.
vec3 shade_skin(vec3 n, vec3 v, vec3 albedo) {
  const vec3 wrap = vec3(0.70, 0.34, 0.24);
  const vec3 scatter_tint = vec3(1.0, 0.62, 0.50);  // what light picks up under the skin
  float key_ndl = dot(n, kKeyDir);
  vec3 key_diffuse = max((vec3(key_ndl) + wrap) / (1.0 + wrap), 0.0);
  key_diffuse *= key_diffuse;  // softer falloff into the wrap
  float fill_ndl = dot(n, kFillDir);
  vec3 fill_diffuse = max((vec3(fill_ndl) + wrap) / (1.0 + wrap), 0.0);

  float ndv = max(dot(n, v), 0.0);
  vec3 h = normalize(kKeyDir + v);
  float fresnel = 0.028 + 0.972 * pow5(1.0 - max(dot(h, v), 0.0));
  float sheen = pow24(max(dot(n, h), 0.0)) * (0.6 + 3.0 * fresnel) * smoothstep(0.0, 0.3, key_ndl);

  float rim_mask = pow3(1.0 - ndv);
  float rim = rim_mask * (0.45 + 0.55 * max(dot(n, kRimDir) + 0.4, 0.0));

  vec3 color = albedo * (kKeyColor * key_diffuse + kFillColor * fill_diffuse);
  color += albedo * scatter_tint * hemisphere_ambient(n) * 0.55;
  color += kKeyColor * sheen * 0.12;
  color += kRimColor * rim * albedo * scatter_tint * 1.1;
  return color;
}

/// Overlays (control points, bones, lines): Lambert, a tight highlight and a faint rim, so that they
/// read as solid objects distinct from the skin.
vec3 shade_glossy(vec3 n, vec3 v, vec3 albedo) {
  float key_ndl = max(dot(n, kKeyDir), 0.0);
  float fill_ndl = max(dot(n, kFillDir), 0.0);
  vec3 h = normalize(kKeyDir + v);
  float spec = pow60(max(dot(n, h), 0.0)) * step(0.0, dot(n, kKeyDir));
  float rim = pow3(1.0 - max(dot(n, v), 0.0));
  vec3 color = albedo * (kKeyColor * 0.85 * key_ndl + kFillColor * fill_ndl + hemisphere_ambient(n) * 1.2);
  color += vec3(0.9) * spec * 0.55;
  color += kRimColor * rim * 0.18 * albedo;
  return color;
}

/// An overlay (sphere or tube) of colour `albedo`: glossy; a selected one (highlight 1) is lifted and
/// ringed in `highlight_color` at its silhouette, keeping its own colour inside.
vec3 shade_overlay(vec3 n, vec3 v, vec3 albedo, float highlight, vec3 highlight_color) {
  vec3 color = shade_glossy(n, v, albedo) * (1.0 + 0.35 * highlight);
  float ring = smoothstep(0.45, 0.70, 1.0 - max(dot(n, v), 0.0));  // the outer band of the silhouette
  return mix(color, highlight_color * 1.6, ring * highlight);
}
