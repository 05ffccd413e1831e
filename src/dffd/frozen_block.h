#pragma once
// Frozen coordinates of a run of consecutive mesh vertices, in compressed rows (node and float
// coordinate, 8 bytes an entry) with the two sums a row needs (row_kernel.h) that make a
// deformation frame O(neighbours) per vertex. Internal to the Deformer:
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

/// What the rows depend on besides the coordinates: node rest positions, which nodes carry a
/// weight that may differ from 1 (inflation points, weights != 1), the degree, the precision.
struct RowContext {
  int degree = 3;
  bool double_rows = false;  ///< keep the coordinates in double too, and deform from them in double
  std::vector<glm::dvec3> nodes;
  std::vector<std::uint8_t> weighted;
  glm::dvec3 origin{};  ///< the centre of the mesh: single-precision positions are relative to it
};

/// One frame's node state: deformed positions, Jacobians, weights (cage included), and what the
/// rows read: the displacements p' - p (degree 1) or the nodes' frames (degree 3 in single
/// precision). `generic` when a node not marked weighted has a weight other than 1: every row
/// then takes the general path.
struct FramePose {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dmat3> jacobians;
  std::vector<double> weights;
  std::vector<glm::dvec3> displacements;  // degree 1
  std::vector<NodeFrame> frames;          // degree 3, single precision
  bool generic = false;
};

class FrozenBlock {
 public:
  /// Assembles a block row by row; build() copies it out.
  class Builder {
   public:
    /// Starts a block of vertices first .. first + size - 1.
    void start(int first, int size);
    /// Appends the next row from its coordinates (rounded to float unless ctx.double_rows), `rest`
    /// its vertex at rest.
    void append_row(VertexBinding binding, std::span<const NeighborWeight> row, const glm::dvec3& rest,
                    const RowContext& ctx);
    /// Appends row `local` of `src` as it is (`src` frozen with the same context).
    void append_copy(const FrozenBlock& src, int local);
    /// The block, stored in `memory` (the default heap if null), each array at its exact size.
    FrozenBlock build(std::pmr::memory_resource* memory) const;

   private:
    int first_ = 0, size_ = 0;
    std::vector<std::uint32_t> offsets_;
    std::vector<std::uint32_t> nodes_;
    std::vector<float> u_;
    std::vector<double> u_double_;
    std::vector<VertexBinding> binding_;
    std::vector<RowKind> kind_;
    std::vector<RowShape> shapes_;
    std::vector<std::uint32_t> weighted_at_;
  };

  /// A placeholder for vertices first .. first + size - 1 with no rows yet: only first() and size()
  /// may be read until a built block replaces it.
  FrozenBlock(int first, int size) : FrozenBlock(std::pmr::new_delete_resource()) { first_ = first, size_ = size; }

  int first() const { return first_; }
  int size() const { return size_; }
  /// Row `local`: its entries (node, coordinate), sorted by node.
  std::size_t row_size(int local) const { return offsets_[local + 1] - offsets_[local]; }
  NeighborWeight entry(int local, std::size_t i) const {
    const std::size_t e = offsets_[local] + i;
    return {static_cast<int>(nodes_[e]), u_double_.empty() ? double(u_[e]) : u_double_[e]};
  }
  void row(int local, std::vector<NeighborWeight>& out) const;
  VertexBinding binding(int local) const { return binding_[local]; }
  std::size_t entry_count() const { return nodes_.size(); }
  /// Heap bytes the block holds.
  std::size_t bytes() const;
  /// Node `node` was removed: node indices above it shift down by one.
  void forget_node(int node);

  /// Row `local` alone, at rest at `rest`, from its coordinates in double (any kind, any weights).
  glm::dvec3 deform_row(int local, const glm::dvec3& rest, const FramePose& f, const RowContext& ctx) const;
  /// Writes the deformed positions of this block's size() vertices, at rest at `rest`, into `out`.
  void deform(const FramePose& f, const RowContext& ctx, const glm::dvec3* rest, glm::dvec3* out) const;

 private:
  explicit FrozenBlock(std::pmr::memory_resource* m)
      : offsets_(m), nodes_(m), u_(m), u_double_(m), binding_(m), kind_(m), shapes_(m), weighted_at_(m) {}

  int first_ = 0, size_ = 0;
  int generic_rows_ = 0;
  // Row r is entries offsets_[r] .. offsets_[r + 1] - 1 (offsets_ has size_ + 1 entries).
  std::pmr::vector<std::uint32_t> offsets_;
  std::pmr::vector<std::uint32_t> nodes_;  // the rows' nodes
  std::pmr::vector<float> u_;              // their Sibson coordinates, rounded to float
  std::pmr::vector<double> u_double_;      // the same in double (RowContext::double_rows only)
  std::pmr::vector<VertexBinding> binding_;
  std::pmr::vector<RowKind> kind_;
  // Degree 3 in single precision, in row order: the Plain and OneWeighted rows' sums, the
  // OneWeighted rows' weighted entries.
  std::pmr::vector<RowShape> shapes_;
  std::pmr::vector<std::uint32_t> weighted_at_;

  // Where row `local`'s shape and weighted entry are in shapes_ and weighted_at_.
  struct Cursor {
    std::size_t shape = 0, weighted = 0;
  };
  Cursor cursor(int local) const;
  // Row `local` (vertex at rest at `rest`) from its coordinates in double: any weights, either degree.
  glm::dvec3 deform_generic(int local, const glm::dvec3& rest, const FramePose& f, const RowContext& ctx,
                            std::vector<double>& v, std::vector<glm::dvec3>& p, std::vector<double>& a,
                            std::vector<glm::dvec3>& b) const;
};

}  // namespace handrig
