#include "support/point_sets.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dffd/box3.h"

namespace handrig::testing {

std::vector<glm::dvec3> uniform_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<glm::dvec3> p(n);
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

std::vector<glm::dvec3> clustered_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  std::normal_distribution<double> g(0.0, 0.03);
  std::vector<glm::dvec3> centers(5);
  for (auto& c : centers) c = {u(rng), u(rng), u(rng)};
  std::vector<glm::dvec3> p;
  for (int i = 0; i < 8; ++i) p.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  while (p.size() < n) {
    const glm::dvec3& c = centers[p.size() % centers.size()];
    p.push_back({c.x + g(rng), c.y + g(rng), c.z + g(rng)});
  }
  return p;
}

std::vector<glm::dvec3> jittered_grid(std::size_t n, double jitter, std::uint64_t seed) {
  const int k = std::max(2, static_cast<int>(std::lround(std::cbrt(static_cast<double>(n)))));
  const double h = 1.0 / (k - 1);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * h, jitter * h);
  std::vector<glm::dvec3> p;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l) p.push_back({i * h + u(rng), j * h + u(rng), l * h + u(rng)});
  return p;
}

std::vector<glm::dvec3> tube_rings(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 1.0), jitter(-1e-3, 1e-3);
  const double radius = 0.2;
  const int per_ring = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(n))), 4, 16);
  const int rings = std::max(2, static_cast<int>(n / (per_ring + 1)));
  const double spacing = 2 * std::numbers::pi * radius / per_ring;  // as far apart as along a ring
  std::vector<glm::dvec3> p;
  for (int r = 0; r < rings; ++r) {
    const double y = r * spacing;
    const double offset = phase(rng);
    for (int i = 0; i < per_ring; ++i) {
      const double a = 2 * std::numbers::pi * (i + offset) / per_ring;
      const double rr = radius * (1 + jitter(rng));
      p.push_back({rr * std::cos(a), y + jitter(rng) * spacing, rr * std::sin(a)});
    }
    p.push_back({0.0, y, 0.0});
  }
  p.push_back({0.0, -spacing, 0.0});
  p.push_back({0.0, rings * spacing, 0.0});
  return p;
}

std::vector<glm::dvec3> queries_in_box(const std::vector<glm::dvec3>& points, std::size_t n, double margin, std::uint64_t seed) {
  Box3 box;
  for (const auto& q : points) box.extend(q);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(margin, 1.0 - margin);
  std::vector<glm::dvec3> out(n);
  for (auto& x : out)
    for (int i = 0; i < 3; ++i) x[i] = box.lo[i] + u(rng) * (box.hi[i] - box.lo[i]);
  return out;
}

std::vector<ControlPoint> as_controls(const std::vector<glm::dvec3>& points) {
  std::vector<ControlPoint> c;
  for (const auto& p : points) c.push_back({p, PointKind::Standard, 1.0, std::nullopt});
  return c;
}

}  // namespace handrig::testing
