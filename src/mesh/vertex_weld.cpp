// Exact welding through a hash of the three coordinates' bits (zero's sign ignored).
#include "mesh/vertex_weld.h"

#include <cstdint>
#include <cstring>
#include <vector>

namespace handrig {
namespace {

struct Key {
  std::uint64_t bits[3];
  friend bool operator==(const Key&, const Key&) = default;
};

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint64_t b : k.bits) h = (h ^ b) * 1099511628211ull + (h >> 29);
    return static_cast<std::size_t>(h);
  }
};

Key key_of(const glm::dvec3& p) {
  Key k;
  for (int i = 0; i < 3; ++i) {
    const double c = p[i] == 0.0 ? 0.0 : p[i];  // -0.0 and 0.0 are one place
    std::memcpy(&k.bits[i], &c, sizeof c);
  }
  return k;
}

}  // namespace

VertexWeld weld_equal_positions(std::span<const glm::dvec3> positions) {
  VertexWeld weld;
  weld.welded.resize(positions.size());
  // Open addressing over a power of two of slots, at most half full: each slot holds a place's
  // number (-1: free), the place's key is that of its first copy. No allocation per vertex.
  std::size_t slots = 16;
  while (slots < 2 * positions.size()) slots *= 2;
  std::vector<int> table(slots, -1);
  std::vector<Key> keys;
  keys.reserve(positions.size());
  const KeyHash hash;
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const Key k = key_of(positions[v]);
    std::uint64_t h = hash(k);  // mixed (MurmurHash3's finaliser): the low bits of round numbers' hashes are alike
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 33;
    std::size_t slot = static_cast<std::size_t>(h) & (slots - 1);
    while (table[slot] >= 0 && !(keys[table[slot]] == k)) slot = (slot + 1) & (slots - 1);
    if (table[slot] < 0) {
      table[slot] = static_cast<int>(weld.first.size());
      weld.first.push_back(static_cast<int>(v));
      keys.push_back(k);
    }
    weld.welded[v] = table[slot];
  }
  return weld;
}

Mesh welded_mesh(const Mesh& mesh, const VertexWeld& weld) {
  Mesh out = mesh;
  out.positions.resize(weld.first.size());
  for (std::size_t u = 0; u < weld.first.size(); ++u) out.positions[u] = mesh.positions[weld.first[u]];
  for (auto& t : out.triangles)
    for (int& i : t) i = weld.welded[i];
  return out;
}

void close_seams(const VertexWeld& weld, std::span<glm::dvec3> positions) {
  if (weld.identity()) return;
  for (std::size_t v = 0; v < positions.size(); ++v) positions[v] = positions[weld.first[weld.welded[v]]];
}

}  // namespace handrig
