#include "quality/skin_contacts.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "mesh/mesh_queries.h"

namespace handrig::quality {

SkinContacts skin_contacts(const Mesh& welded, std::span<const glm::dvec3> positions) {
  Mesh posed = welded;
  posed.positions.assign(positions.begin(), positions.end());
  SkinContacts out;
  out.intersecting_pairs = static_cast<long>(self_intersecting_pairs(posed));
  const MeshInsideTest inside(posed);
  out.inside_vertices = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, posed.positions.size(), 256), 0L,
      [&](const tbb::blocked_range<std::size_t>& r, long n) {
        for (std::size_t v = r.begin(); v < r.end(); ++v) n += inside.contains(posed.positions[v]);
        return n;
      },
      [](long a, long b) { return a + b; });
  return out;
}

}  // namespace handrig::quality
