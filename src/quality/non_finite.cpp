#include "quality/non_finite.h"

#include <algorithm>

#include "dffd/finite.h"

namespace handrig::quality {

int non_finite_vertices(std::span<const glm::dvec3> posed) {
  return static_cast<int>(std::count_if(posed.begin(), posed.end(), [](const glm::dvec3& p) { return !is_finite(p); }));
}

}  // namespace handrig::quality
