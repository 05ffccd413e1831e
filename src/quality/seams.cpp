#include "quality/seams.h"

#include <algorithm>

namespace handrig::quality {

OpenedSeams opened_seams(const VertexWeld& weld, std::span<const glm::dvec3> posed) {
  OpenedSeams out;
  for (std::size_t v = 0; v < weld.welded.size(); ++v) {
    const int first = weld.first[weld.welded[v]];
    if (first == static_cast<int>(v) || posed[v] == posed[first]) continue;
    ++out.copies;
    out.widest = std::max(out.widest, glm::distance(posed[v], posed[first]));
  }
  return out;
}

}  // namespace handrig::quality
