#include "bench/lbs.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace handrig::bench {
namespace {

double distance_to_segment(const glm::dvec3& p, const Bone& b) {
  const glm::dvec3 d = b.tail - b.head;
  const double t = std::clamp(glm::dot(p - b.head, d) / glm::dot(d, d), 0.0, 1.0);
  return glm::distance(p, b.head + d * t);
}

}  // namespace

Mat34 to_mat34(const Affine& a) {
  const glm::dmat3& r = a.linear;  // column-major: r[c][row]
  return {r[0][0], r[1][0], r[2][0], a.translation.x, r[0][1], r[1][1], r[2][1], a.translation.y,
          r[0][2], r[1][2], r[2][2], a.translation.z};
}

LinearBlendSkin::LinearBlendSkin(std::span<const glm::dvec3> rest, std::span<const Bone> bones) : bone_count_(bones.size()) {
  if (bones.empty() || bones.size() > 256) throw std::invalid_argument("LinearBlendSkin: 1 to 256 bones");
  skin_.resize(rest.size());
  std::vector<double> d(bones.size());
  std::vector<int> order(bones.size());
  for (std::size_t v = 0; v < rest.size(); ++v) {
    for (std::size_t b = 0; b < bones.size(); ++b) d[b] = std::max(distance_to_segment(rest[v], bones[b]), 1e-12);
    std::iota(order.begin(), order.end(), 0);
    const int used = std::min<int>(kInfluences, static_cast<int>(bones.size()));
    std::partial_sort(order.begin(), order.begin() + used, order.end(), [&](int a, int b) { return d[a] < d[b]; });
    SkinVertex& s = skin_[v];
    s.rest = rest[v];
    double total = 0;
    for (int k = 0; k < used; ++k) total += 1 / std::pow(d[order[k]], 4);
    for (int k = 0; k < kInfluences; ++k) {
      s.bone[k] = static_cast<std::uint8_t>(k < used ? order[k] : 0);
      s.weight[k] = k < used ? static_cast<float>(1 / std::pow(d[order[k]], 4) / total) : 0.0f;
    }
  }
}

// Built for AVX2 + FMA and for baseline x86-64 as the Deformer's kernel is (dffd/row_kernel.cpp),
// so that the baseline gets the same instructions.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("arch=haswell", "default")))
#endif
void LinearBlendSkin::skin_range(const Mat34* T, std::size_t begin, std::size_t end, glm::dvec3* o) const {
  const SkinVertex* skin = skin_.data();
  for (std::size_t v = begin; v < end; ++v) {
    const SkinVertex& s = skin[v];
    double m[12];
    const double* t = T[s.bone[0]].data();
    const double w0 = s.weight[0];
    for (int i = 0; i < 12; ++i) m[i] = w0 * t[i];
    for (int k = 1; k < kInfluences; ++k) {
      t = T[s.bone[k]].data();
      const double w = s.weight[k];
      for (int i = 0; i < 12; ++i) m[i] += w * t[i];
    }
    const glm::dvec3& p = s.rest;
    o[v] = {m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3], m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
            m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11]};
  }
}

void LinearBlendSkin::deform(std::span<const Mat34> transforms, std::span<glm::dvec3> out) const {
  if (transforms.size() != bone_count_ || out.size() != skin_.size())
    throw std::invalid_argument("LinearBlendSkin::deform: wrong number of transforms or output vertices");
  const std::size_t n = skin_.size();
  tbb::parallel_for(std::size_t(0), (n + kBlockSize - 1) / kBlockSize, [&](std::size_t block) {
    skin_range(transforms.data(), block * kBlockSize, std::min(n, (block + 1) * kBlockSize), out.data());
  });
}

}  // namespace handrig::bench
