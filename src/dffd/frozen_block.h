#pragma once
// Frozen coordinates of a run of consecutive mesh vertices, in compressed rows, with the per-entry
// coefficients that make a deformation frame O(neighbours) per vertex. Internal to the Deformer:
// an edit rebuilds only the blocks that hold changed vertices, and blocks are the unit of threading.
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
  bool double_coefficients = false;  ///< plain degree-3 rows keep alpha and beta in double
  std::vector<glm::dvec3> nodes;
  std::vector<std::uint8_t> weighted;
};

/// One frame's node state: deformed positions, Jacobians, weights (cage included), and the
/// motions (J - I, p' - p) the plain rows read. `generic` when a node not marked
/// weighted has a weight other than 1: every row then takes the general path.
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
  /// Rows of vertices first .. first + size - 1, stored in `memory` (the default heap if null).
  FrozenBlock(int first, int size, std::pmr::memory_resource* memory = nullptr)
      : first_(first), size_(size), offsets_(1, 0, alloc(memory)), entries_(alloc(memory)), single_(alloc(memory)),
        double_(alloc(memory)), binding_(alloc(memory)), kind_(alloc(memory)), weighted_(alloc(memory)),
        poly_alpha_(alloc(memory)), poly_beta_(alloc(memory)) {}

  int first() const { return first_; }
  int size() const { return size_; }
  std::span<const NeighborWeight> row(int local) const {
    return {entries_.data() + offsets_[local], entries_.data() + offsets_[local + 1]};
  }
  VertexBinding binding(int local) const { return binding_[local]; }

  /// Room for `entries` row entries in all.
  void reserve(std::size_t entries, const RowContext& ctx);
  std::size_t entry_count() const { return entries_.size(); }
  /// Heap bytes the block holds (capacities, not sizes).
  std::size_t bytes() const;
  /// Appends the next row from its coordinates, computing its coefficients.
  void append_row(VertexBinding binding, std::span<const NeighborWeight> row, const RowContext& ctx);
  /// Appends row `local` of `src` as it is (`src` frozen with the same context flags).
  void append_copy(const FrozenBlock& src, int local);
  /// Node `node` was removed: node indices above it shift down by one.
  void forget_node(int node);

  /// Writes the deformed positions of this block's vertices into out[first() ...].
  void deform(const FramePose& f, const RowContext& ctx, std::span<const glm::dvec3> rest, std::span<glm::dvec3> out) const;

 private:
  enum class Kind : std::uint8_t { Fixed, Single, Plain, OneWeighted, Generic };
  struct Weighted {
    int local;     // its row
    int node;      // the one weighted neighbour
    double u;      // its coordinate
    int poly = 0;  // first of 4 * row-length poly entries
  };

  int first_, size_;
  static std::pmr::memory_resource* alloc(std::pmr::memory_resource* m) {
    return m ? m : std::pmr::new_delete_resource();
  }
  // Row r is entries offsets_[r] .. offsets_[r + 1] - 1 (offsets_ has size_ + 1 entries once full).
  std::pmr::vector<std::uint32_t> offsets_;
  std::pmr::vector<NeighborWeight> entries_;  // the rows: node, Sibson coordinate (double)
  // Degree 3, per entry (one of the two, as RowContext::double_coefficients says): node, beta,
  // alpha; filled for Plain rows only, zero elsewhere.
  std::pmr::vector<RowCoefficient<float>> single_;
  std::pmr::vector<RowCoefficient<double>> double_;
  std::pmr::vector<VertexBinding> binding_;
  std::pmr::vector<Kind> kind_;
  std::pmr::vector<Weighted> weighted_;  // the OneWeighted rows, in row order
  // OneWeighted rows: numerator coefficients sampled at weights 1..4 (Lagrange form), [4 * e + s].
  std::pmr::vector<double> poly_alpha_;
  std::pmr::vector<glm::dvec3> poly_beta_;

  void push_coefficients(std::span<const NeighborWeight> row, std::span<const double> alpha,
                         std::span<const glm::dvec3> beta);
  glm::dvec3 deform_generic(int local, const FramePose& f, const RowContext& ctx, std::vector<double>& v,
                      std::vector<glm::dvec3>& p, std::vector<double>& a, std::vector<glm::dvec3>& b) const;
};

}  // namespace handrig
