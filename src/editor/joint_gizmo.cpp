#include "editor/joint_gizmo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "rig/skeleton.h"

namespace handrig::editor {
namespace {

constexpr double kRingFraction[2] = {0.05, 0.065};  // of the rest mesh's diagonal
constexpr int kHitSamples = 96;
constexpr double kEdgeOnCosine = 0.25;  // |cos| between view ray and axis below this: edge-on
constexpr double kEdgeOnDegPerPx = 0.5;

/// A unit vector normal to unit `axis`: `hint` made normal to it, or any normal when they are parallel.
glm::dvec3 normal_to(const glm::dvec3& axis, const glm::dvec3& hint) {
  glm::dvec3 n = hint - axis * glm::dot(hint, axis);
  if (glm::length(n) < 1e-9) n = std::abs(axis.x) < 0.9 ? glm::cross(axis, glm::dvec3{1, 0, 0}) : glm::cross(axis, glm::dvec3{0, 1, 0});
  return glm::normalize(n);
}

/// The rest direction from joint `j` towards its first child, else away from its parent, else +y.
glm::dvec3 bone_direction(const Skeleton& skeleton, int j) {
  const glm::dvec3 c = skeleton.joint(j).center;
  for (std::size_t k = 0; k < skeleton.size(); ++k)
    if (skeleton.joint(static_cast<int>(k)).parent == j) {
      const glm::dvec3 d = skeleton.joint(static_cast<int>(k)).center - c;
      if (glm::length(d) > 1e-12) return d;
    }
  if (const int p = skeleton.joint(j).parent; p >= 0 && glm::length(c - skeleton.joint(p).center) > 1e-12)
    return c - skeleton.joint(p).center;
  return {0, 1, 0};
}

double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + ab * t));
}

}  // namespace

glm::dvec3 GizmoRing::at(double degrees) const { return center + frame * (axis_rotation(local_axis, degrees) * zero) * radius; }

std::vector<GizmoRing> joint_rings(const EditorState& state, int joint) {
  const Skeleton& skeleton = state.rig().skeleton;
  const Joint& jt = skeleton.joint(joint);
  const std::vector<Rigid> world = forward_kinematics(skeleton, state.angles());
  const glm::dmat3 parent = jt.parent >= 0 ? world[jt.parent].rotation : glm::dmat3(1.0);
  const double diagonal = state.rest_box().diagonal();
  const glm::dvec3 bone = bone_direction(skeleton, joint);
  const auto& angles = state.angles()[joint];
  std::vector<GizmoRing> rings;
  for (int d = 0; d < static_cast<int>(jt.dofs.size()) && d < 2; ++d) {
    GizmoRing r;
    r.joint = joint;
    r.dof = d;
    r.center = world[joint](jt.center);
    r.local_axis = jt.dofs[d].axis;
    // DOF 0 turns in the parent's frame; DOF 1 (applied first) also rides on DOF 0's turn.
    r.frame = d == 0 ? parent : parent * axis_rotation(jt.dofs[0].axis, angles[0]);
    r.axis = glm::normalize(r.frame * r.local_axis);
    // The bone's rest direction before this DOF turns it: DOF 1's turn is applied before DOF 0's.
    const glm::dvec3 before = d == 0 && jt.dofs.size() > 1 ? axis_rotation(jt.dofs[1].axis, angles[1]) * bone : bone;
    r.zero = normal_to(r.local_axis, before);
    r.radius = kRingFraction[d] * (diagonal > 0 ? diagonal : 1.0);
    r.angle = angles[d];
    r.min = jt.dofs[d].min;
    r.max = jt.dofs[d].max;
    rings.push_back(r);
  }
  return rings;
}

std::optional<std::size_t> ring_at(const std::vector<GizmoRing>& rings, const view::Camera& camera, const view::Viewport& viewport,
                                   view::Pixel pixel, double radius_px) {
  std::optional<std::size_t> best;
  double best_distance = radius_px;
  const glm::dvec2 p{pixel.x, pixel.y};
  for (std::size_t k = 0; k < rings.size(); ++k) {
    std::optional<glm::dvec2> previous;
    for (int s = 0; s <= kHitSamples; ++s) {
      const auto sp = view::project(camera, viewport, rings[k].at(360.0 * s / kHitSamples));
      if (!sp) {
        previous.reset();
        continue;
      }
      const glm::dvec2 q{sp->pixel.x, sp->pixel.y};
      if (previous) {
        if (const double d = segment_distance(p, *previous, q); d <= best_distance) best_distance = d, best = k;
      }
      previous = q;
    }
  }
  return best;
}

RingDrag::RingDrag(const GizmoRing& ring, const view::Camera& camera, const view::Viewport& viewport, view::Pixel start)
    : ring_(ring), camera_(camera), viewport_(viewport), last_(start), angle_(ring.angle) {
  const view::Ray ray = view::pixel_ray(camera, viewport, start);
  edge_on_ = std::abs(glm::dot(ray.direction, ring.axis)) < kEdgeOnCosine;
  if (!edge_on_) {
    last_hit_ = on_plane(start);
    return;
  }
  // The ring's point under the grab (the nearest to the eye of those within 1.5 pixels of the
  // nearest on screen: an edge-on ring's front and back project onto one line), and the screen
  // direction it takes when the DOF grows; where that is almost nothing, up the screen.
  std::vector<std::pair<double, double>> samples;  // (pixel distance, depth) at 360 k / n degrees
  double nearest = std::numeric_limits<double>::infinity();
  for (int s = 0; s < kHitSamples; ++s) {
    const auto sp = view::project(camera, viewport, ring.at(360.0 * s / kHitSamples));
    samples.emplace_back(sp ? std::hypot(sp->pixel.x - start.x, sp->pixel.y - start.y) : std::numeric_limits<double>::infinity(),
                         sp ? sp->depth : 0.0);
    nearest = std::min(nearest, samples.back().first);
  }
  double at_deg = ring.angle, depth = std::numeric_limits<double>::infinity();
  for (int s = 0; s < kHitSamples; ++s)
    if (samples[s].first <= nearest + 1.5 && samples[s].second < depth) depth = samples[s].second, at_deg = 360.0 * s / kHitSamples;
  const auto a = view::project(camera, viewport, ring.at(at_deg)), b = view::project(camera, viewport, ring.at(at_deg + 1));
  if (a && b) {
    const glm::dvec2 step{b->pixel.x - a->pixel.x, b->pixel.y - a->pixel.y};
    if (glm::length(step) > 0.05) tangent_px_ = glm::normalize(step);
  }
}

std::optional<glm::dvec3> RingDrag::on_plane(view::Pixel pixel) const {
  const view::Ray ray = view::pixel_ray(camera_, viewport_, pixel);
  const double along = glm::dot(ray.direction, ring_.axis);
  if (std::abs(along) < 1e-9) return std::nullopt;
  const double t = glm::dot(ring_.center - ray.origin, ring_.axis) / along;
  if (t <= 0) return std::nullopt;
  const glm::dvec3 v = ray.at(t) - ring_.center;
  if (glm::length(v) < 1e-9 * ring_.radius) return std::nullopt;  // on the axis: no direction
  return v;
}

double RingDrag::angle_at(view::Pixel pixel) {
  if (edge_on_) {
    angle_ += glm::dot(glm::dvec2{pixel.x - last_.x, pixel.y - last_.y}, tangent_px_) * kEdgeOnDegPerPx;
  } else if (const auto hit = on_plane(pixel)) {
    if (last_hit_) {
      const double sine = glm::dot(glm::cross(*last_hit_, *hit), ring_.axis), cosine = glm::dot(*last_hit_, *hit);
      angle_ += glm::degrees(std::atan2(sine, cosine));
    }
    last_hit_ = hit;
  }
  last_ = pixel;
  return angle_;
}

}  // namespace handrig::editor
