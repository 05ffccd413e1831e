#include "rig/skin_by_owner.h"

#include <optional>

#include <tbb/parallel_for.h>

namespace handrig {

SkinByOwner::SkinByOwner(std::span<const glm::dvec3> rest, std::span<const int> owner, std::span<const char> which, int owners) {
  std::vector<std::vector<int>> members(owners + 1);
  for (std::size_t v = 0; v < rest.size(); ++v)
    if (which[v] && owner[v] >= -1 && owner[v] < owners) members[owner[v] + 1].push_back(static_cast<int>(v));
  std::vector<std::optional<Group>> built(members.size());
  tbb::parallel_for(std::size_t(0), members.size(), [&](std::size_t o) {
    std::vector<glm::dvec3> at;
    at.reserve(members[o].size());
    for (const int v : members[o]) at.push_back(rest[v]);
    built[o].emplace(Group{std::move(members[o]), VertexIndex(at)});
  });
  for (auto& g : built) groups_.push_back(std::move(*g));
}

void SkinByOwner::in_ball(const glm::dvec3& center, double squared_radius, std::span<const char> owners, std::vector<int>& out) const {
  for (std::size_t o = 0; o < groups_.size(); ++o) {
    if (!owners[o] || groups_[o].vertices.empty()) continue;
    const std::size_t before = out.size();
    groups_[o].index.in_ball(center, squared_radius, out);
    for (std::size_t i = before; i < out.size(); ++i) out[i] = groups_[o].vertices[out[i]];
  }
}

}  // namespace handrig
