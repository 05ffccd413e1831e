#pragma once
// Points in a uniform grid of cubes, to ask whether any lies within a radius (at most the cube's
// side) of a place: the auto-rig's spacing test for the points it spawns.
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

namespace handrig {

class SpacingGrid {
 public:
  explicit SpacingGrid(double cell) : cell_(cell) {}
  void add(const glm::dvec3& p) { cells_[key(cell_of(p))].push_back(p); }
  bool any_within(const glm::dvec3& p, double r) const {
    const auto c = cell_of(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (const glm::dvec3& q : it->second)
            if (glm::distance(p, q) < r) return true;
        }
    return false;
  }

 private:
  std::array<long, 3> cell_of(const glm::dvec3& p) const {
    return {std::lround(std::floor(p.x / cell_)), std::lround(std::floor(p.y / cell_)), std::lround(std::floor(p.z / cell_))};
  }
  static long key(const std::array<long, 3>& c) { return (c[0] * 73856093L) ^ (c[1] * 19349663L) ^ (c[2] * 83492791L); }
  double cell_;
  std::unordered_map<long, std::vector<glm::dvec3>> cells_;
};

}  // namespace handrig
