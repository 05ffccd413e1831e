#pragma once
// Frozen coordinates of a run of consecutive mesh vertices, in compressed rows, with the per-entry
// coefficients that make a deformation frame O(neighbours) per vertex. Internal to the Deformer:
// an edit rebuilds only the blocks that hold changed vertices, and blocks are the unit of threading.
// A block is assembled in a Builder (scratch that grows) and then copied out at its exact size, so
// that the rows hold no spare capacity.
#include <cstdint>
#include <memory_resource>
#include <span>
#include <vector>

#include "dffd/deformer.h"
#include "dffd/row_kernel.h"

namespace handrig {

inline constexpr std::size_t kBlockSize = 16;

/// What coefficients depend on besides the coordinates: node rest positions, which nodes carry a
/// weight that may differ from 1 (inflation points, weights != 1), the degree.
struct RowContext {
  int degree = 3;
  bool double_coefficients = false;  ///< degree-3 rows keep alpha and beta in double
  std::vector<glm::dvec3> nodes;
  std::vector<std::uint8_t> weighted;
};

/// One frame's node state: deformed positions, Jacobians, weights (cage included), and the
/// motions (J - I, p' - p) the rows read. `generic` when a node not marked weighted has a weight
/// other than 1: every row then takes the general path.
struct FramePose {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dmat3> jacobians;
  std::vector<double> weights;
  std::vector<NodeMotion<double>> motions;       // degree 1, and degree 3 with double coefficients
  std::vector<NodeMotion<float>> single_motions;  // degree 3 with single coefficients
  bool generic = false;
};

class FrozenBlock {
 public:
  /// Assembles a block row by row; build() copies it out.
  class Builder {
   public:
    /// Starts a block of vertices first .. first + size - 1.
    void start(int first, int size);
    /// Appends the next row from its coordinates, computing its coefficients.
    void append_row(VertexBinding binding, std::span<const NeighborWeight> row, const RowContext& ctx);
    /// Appends row `local` of `src` as it is (`src` frozen with the same context).
    void append_copy(const FrozenBlock& src, int local);
    /// The block, stored in `memory` (the default heap if null), each array at its exact size.
    FrozenBlock build(std::pmr::memory_resource* memory) const;

   private:
    int first_ = 0, size_ = 0;
    std::vector<std::uint32_t> offsets_;
    std::vector<NeighborWeight> entries_;
    std::vector<VertexBinding> binding_;
    std::vector<RowKind> kind_;
    std::vector<RowCoefficient<float>> plain_;
    std::vector<RowCoefficient<double>> plain_double_;
    std::vector<WeightedCoefficient<float>> weighted_;
    std::vector<WeightedCoefficient<double>> weighted_double_;
    std::vector<WeightedRow> weighted_rows_;
    // Appends the coefficients of a row whose entry k is its one weighted neighbour; false (and
    // nothing appended) if they do not take the form row_kernel.h evaluates.
    template <class Real>
    bool push_weighted(std::span<const NeighborWeight> row, int k, const RowContext& ctx,
                       std::vector<WeightedCoefficient<Real>>& out);
  };

  /// A placeholder for vertices first .. first + size - 1 with no rows yet: only first() and size()
  /// may be read until a built block replaces it.
  FrozenBlock(int first, int size) : FrozenBlock(std::pmr::new_delete_resource()) { first_ = first, size_ = size; }

  int first() const { return first_; }
  int size() const { return size_; }
  std::span<const NeighborWeight> row(int local) const {
    return {entries_.data() + offsets_[local], entries_.data() + offsets_[local + 1]};
  }
  VertexBinding binding(int local) const { return binding_[local]; }
  std::size_t entry_count() const { return entries_.size(); }
  /// Heap bytes the block holds.
  std::size_t bytes() const;
  /// Node `node` was removed: node indices above it shift down by one.
  void forget_node(int node);

  /// Writes the deformed positions of this block's size() vertices, at rest at `rest`, into `out`.
  void deform(const FramePose& f, const RowContext& ctx, const glm::dvec3* rest, glm::dvec3* out) const;

 private:
  explicit FrozenBlock(std::pmr::memory_resource* m)
      : offsets_(m), entries_(m), binding_(m), kind_(m), plain_(m), plain_double_(m), weighted_(m),
        weighted_double_(m), weighted_rows_(m) {}

  int first_ = 0, size_ = 0;
  int generic_rows_ = 0;
  // Row r is entries offsets_[r] .. offsets_[r + 1] - 1 (offsets_ has size_ + 1 entries).
  std::pmr::vector<std::uint32_t> offsets_;
  std::pmr::vector<NeighborWeight> entries_;  // the rows: node, Sibson coordinate (double)
  std::pmr::vector<VertexBinding> binding_;
  std::pmr::vector<RowKind> kind_;
  // Degree 3, in row order, one of each pair as RowContext::double_coefficients says: the Plain
  // rows' entries, the OneWeighted rows' entries (and their weighted neighbour).
  std::pmr::vector<RowCoefficient<float>> plain_;
  std::pmr::vector<RowCoefficient<double>> plain_double_;
  std::pmr::vector<WeightedCoefficient<float>> weighted_;
  std::pmr::vector<WeightedCoefficient<double>> weighted_double_;
  std::pmr::vector<WeightedRow> weighted_rows_;

  // Where row `local`'s coefficients start in plain_* and weighted_*, and its weighted_rows_ index.
  struct Cursor {
    std::size_t plain = 0, weighted = 0, weighted_row = 0;
  };
  Cursor cursor(int local) const;
  glm::dvec3 deform_generic(int local, const FramePose& f, const RowContext& ctx, std::vector<double>& v,
                            std::vector<glm::dvec3>& p, std::vector<double>& a, std::vector<glm::dvec3>& b) const;
};

}  // namespace handrig
