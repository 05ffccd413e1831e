#pragma once
// Frozen coordinates of a run of consecutive mesh vertices, in compressed rows, with the per-entry
// coefficients that make a deformation frame O(neighbours) per vertex. Internal to the Deformer:
// an edit rebuilds only the blocks that hold changed vertices, and blocks are the unit of threading.
#include <cstdint>
#include <memory_resource>
#include <span>
#include <vector>

#include "dffd/deformer.h"

namespace handrig {

inline constexpr std::size_t kBlockSize = 512;

/// What coefficients depend on besides the coordinates: node rest positions, which nodes carry a
/// weight that may differ from 1 (inflation points, weights != 1), the degree.
struct RowContext {
  int degree = 3;
  std::vector<glm::dvec3> nodes;
  std::vector<std::uint8_t> weighted;
};

/// One frame's node state: deformed positions, Jacobians, weights (cage included). `generic` when a
/// node not marked weighted has a weight other than 1: every row then takes the general path.
struct FramePose {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dmat3> jacobians;
  std::vector<double> weights;
  bool generic = false;
};

class FrozenBlock {
 public:
  /// Rows of vertices first .. first + size - 1, stored in `memory` (the default heap if null).
  FrozenBlock(int first, int size, std::pmr::memory_resource* memory = nullptr)
      : first_(first), size_(size), offsets_(1, 0, alloc(memory)), entries_(alloc(memory)), ids_(alloc(memory)),
        alpha_(alloc(memory)), beta_(alloc(memory)), binding_(alloc(memory)), kind_(alloc(memory)),
        weighted_(alloc(memory)), poly_alpha_(alloc(memory)), poly_beta_(alloc(memory)) {}

  int first() const { return first_; }
  int size() const { return size_; }
  std::span<const NeighborWeight> row(int local) const {
    return {entries_.data() + offsets_[local], entries_.data() + offsets_[local + 1]};
  }
  VertexBinding binding(int local) const { return binding_[local]; }

  /// Room for `entries` row entries in all.
  void reserve(std::size_t entries, int degree);
  std::size_t entry_count() const { return entries_.size(); }
  /// Appends the next row from its coordinates, computing its coefficients.
  void append_row(VertexBinding binding, std::span<const NeighborWeight> row, const RowContext& ctx);
  /// Appends row `local` of `src` as it is.
  void append_copy(const FrozenBlock& src, int local);
  /// Node `node` was removed: node indices above it shift down by one.
  void forget_node(int node);

  /// Writes the deformed positions of this block's vertices into out[first() ...].
  void deform(const FramePose& f, const RowContext& ctx, std::span<const glm::dvec3> rest, std::span<glm::dvec3> out) const;

 private:
  enum class Kind : std::uint8_t { Fixed, Plain, OneWeighted, Generic };
  struct Weighted {
    int node;      // the one weighted neighbour
    double u;      // its coordinate
    int poly = 0;  // first of 4 * row-length poly entries
  };

  int first_, size_;
  static std::pmr::memory_resource* alloc(std::pmr::memory_resource* m) {
    return m ? m : std::pmr::new_delete_resource();
  }
  std::pmr::vector<int> offsets_;
  std::pmr::vector<NeighborWeight> entries_;
  std::pmr::vector<int> ids_;        // entries_[e].id, contiguous for the per-frame loop
  std::pmr::vector<double> alpha_;   // per entry: coefficient of p'
  std::pmr::vector<glm::dvec3> beta_;      // per entry: coefficient of J (degree 3)
  std::pmr::vector<VertexBinding> binding_;
  std::pmr::vector<Kind> kind_;
  std::pmr::vector<Weighted> weighted_;  // per row (meaningful for OneWeighted rows)
  // OneWeighted rows: numerator coefficients sampled at weights 1..4 (Lagrange form), [4 * e + s].
  std::pmr::vector<double> poly_alpha_;
  std::pmr::vector<glm::dvec3> poly_beta_;

  glm::dvec3 deform_generic(int local, const FramePose& f, const RowContext& ctx, std::vector<double>& v,
                      std::vector<glm::dvec3>& p, std::vector<double>& a, std::vector<glm::dvec3>& b) const;
};

}  // namespace handrig
