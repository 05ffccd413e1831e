#include "quality/skinning.h"

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/dual_quaternion.hpp>

namespace handrig::quality {

std::vector<glm::dvec3> linear_blend(std::span<const glm::dvec3> rest, const VertexWeights& weights, const std::vector<Rigid>& world) {
  std::vector<glm::dvec3> out(rest.size());
  for (std::size_t v = 0; v < rest.size(); ++v) {
    if (weights[v].empty()) {
      out[v] = rest[v];
      continue;
    }
    glm::dvec3 x(0.0);
    for (const Influence& i : weights[v]) x += (i.joint < 0 ? rest[v] : world[i.joint](rest[v])) * i.weight;
    out[v] = x;
  }
  return out;
}

std::vector<glm::dvec3> dual_quaternion_blend(std::span<const glm::dvec3> rest, const VertexWeights& weights,
                                              const std::vector<Rigid>& world) {
  std::vector<glm::tdualquat<double>> dq(world.size());
  for (std::size_t j = 0; j < world.size(); ++j) dq[j] = glm::tdualquat<double>(glm::quat_cast(world[j].rotation), world[j].translation);
  const glm::tdualquat<double> still(glm::dquat(1, 0, 0, 0), glm::dvec3(0.0));
  std::vector<glm::dvec3> out(rest.size());
  for (std::size_t v = 0; v < rest.size(); ++v) {
    if (weights[v].empty()) {
      out[v] = rest[v];
      continue;
    }
    const glm::tdualquat<double>& first = weights[v][0].joint < 0 ? still : dq[weights[v][0].joint];
    glm::dquat real(0, 0, 0, 0), dual(0, 0, 0, 0);
    for (const Influence& i : weights[v]) {
      const glm::tdualquat<double>& q = i.joint < 0 ? still : dq[i.joint];
      const double s = glm::dot(q.real, first.real) < 0 ? -i.weight : i.weight;  // the shorter way round
      real = real + q.real * s;
      dual = dual + q.dual * s;
    }
    const glm::tdualquat<double> blend = glm::normalize(glm::tdualquat<double>(real, dual));
    out[v] = blend * rest[v];
  }
  return out;
}

}  // namespace handrig::quality
