#include "dffd/sibson.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_utils_3.h>

#include <algorithm>

#include "dffd/delaunay.h"

namespace handrig {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
K::Point_3 P(const Vec3& p) { return {p.x, p.y, p.z}; }

int next_around_edge(int i, int j) { return CGAL::Triangulation_utils_3::next_around_edge(i, j); }

/// Signed volume of the tetrahedron (a, b, c, d), as CGAL's Compute_volume_3.
double volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(cross(b - a, c - a), d - a) / 6.0;
}

Vec3 midpoint(const Vec3& a, const Vec3& b) { return (a + b) * 0.5; }

}  // namespace

SibsonQuery::SibsonQuery(const TetMesh& tets)
    : t_(tets),
      marks_(tets.cell_count()),
      point_stamp_(tets.points.size(), 0),
      point_slot_(tets.points.size(), 0) {}

void SibsonQuery::next_epoch() {
  if (++epoch_ == 0) {  // wrapped: clear the stamps once every 2^32 queries
    std::fill(marks_.begin(), marks_.end(), CellMark{});
    epoch_ = 1;
  }
}

// Visibility walk with a random facet order (terminates in a Delaunay triangulation).
int SibsonQuery::locate(const Vec3& x, bool& outside) {
  outside = false;
  int c = (hint_ >= 0 && hint_ < static_cast<int>(t_.cell_count())) ? hint_ : 0;
  const K::Point_3 q = P(x);
  for (std::size_t steps = 0; steps < 4 * t_.cell_count() + 16; ++steps) {
    rng_ ^= rng_ << 13, rng_ ^= rng_ >> 7, rng_ ^= rng_ << 17;
    const int start = static_cast<int>(rng_ & 3);
    const auto& v = t_.cells[c];
    int next = -2;
    K::Point_3 p[4] = {P(t_.points[v[0]]), P(t_.points[v[1]]), P(t_.points[v[2]]), P(t_.points[v[3]])};
    for (int k = 0; k < 4 && next == -2; ++k) {
      const int i = (start + k) & 3;
      const K::Point_3 own = p[i];
      p[i] = q;
      if (CGAL::orientation(p[0], p[1], p[2], p[3]) == CGAL::NEGATIVE) next = t_.neighbors[c][i];
      p[i] = own;
    }
    if (next == -2) return c;
    if (next == -1) {
      outside = true;
      return c;
    }
    c = next;
  }
  outside = true;  // unreachable for a valid triangulation
  return c;
}

// Tests an untested cell and, if x is strictly inside its circumsphere, appends it to the region.
void SibsonQuery::test_cell(int cell, const Vec3& x) {
  CellMark& mark = marks_[cell];
  mark.stamp = epoch_;
  const auto& v = t_.cells[cell];
  // Floating-point filter on the stored sphere: the power of x, (x - p0).(x + p0 - 2c), is negative
  // inside. Its error is at most |x - p0| 2|c - c*| plus rounding; decide exactly only within that.
  constexpr double eps = 0x1p-52;
  const Vec3& p0 = t_.points[v[0]];
  const Vec3 e = x - p0, f = x + p0 - 2.0 * t_.circumcenters[cell];
  const double power = dot(e, f);
  const auto l1 = [](const Vec3& a) { return std::abs(a.x) + std::abs(a.y) + std::abs(a.z); };
  const double x1 = l1(x), p1 = l1(p0);
  const double rounding = 8 * eps * (x1 + p1) * (x1 + p1 + 2.0 * l1(t_.circumcenters[cell]));
  const double bound = l1(e) * 2.0 * t_.center_errors[cell] + rounding;
  bool inside;
  if (power < -bound) {
    inside = true;
  } else if (power > bound) {
    inside = false;
  } else {
    // Cells are positively oriented: the positive side of their oriented sphere is the inside.
    inside = CGAL::side_of_oriented_sphere(P(p0), P(t_.points[v[1]]), P(t_.points[v[2]]), P(t_.points[v[3]]), P(x)) ==
             CGAL::ON_POSITIVE_SIDE;
  }
  mark.local = inside ? static_cast<int>(conflict_.size()) : -1;
  if (inside) conflict_.push_back(cell);
}

// Centre of the sphere through x and the facet of conflict cell `cell` opposite `facet`, computed
// relative to x once per facet and stored for both conflict cells that share it (the decompositions
// rely on both seeing the same bits). Also records whether x is clear of the facet's plane.
const Vec3& SibsonQuery::new_center(int cell, int facet, const Vec3& x) {
  const int key = 4 * marks_[cell].local + facet;
  if (facet_state_[key] == 0) {
    const auto& v = t_.cells[cell];
    const Vec3 A = t_.points[v[(facet + 1) & 3]] - x, B = t_.points[v[(facet + 2) & 3]] - x,
               C = t_.points[v[(facet + 3) & 3]] - x;
    const Vec3 bc = cross(B, C), ca = cross(C, A), ab = cross(A, B);
    const double den = 2.0 * dot(A, bc);
    const double a2 = dot(A, A), b2 = dot(B, B), c2 = dot(C, C);
    const Vec3 center = x + (a2 * bc + b2 * ca + c2 * ab) / den;
    const std::uint8_t state = std::isfinite(center.x + center.y + center.z) ? 1 : 2;
    facet_center_[key] = center;
    facet_state_[key] = state;
    const int n = t_.neighbors[cell][facet];
    if (n >= 0 && in_region(n)) {
      const int twin = 4 * marks_[n].local + t_.mirror[cell][facet];
      facet_center_[twin] = center;
      facet_state_[twin] = state;
    }
  }
  return facet_center_[key];
}

void SibsonQuery::clear_accumulator() {
  acc_.clear();
  if (++point_epoch_ == 0) {
    std::fill(point_stamp_.begin(), point_stamp_.end(), 0);
    point_epoch_ = 1;
  }
}

void SibsonQuery::add(int point, double vol) {
  if (point_stamp_[point] != point_epoch_) {
    point_stamp_[point] = point_epoch_;
    point_slot_[point] = static_cast<int>(acc_.size());
    acc_.push_back({point, 0.0});
  }
  acc_[point_slot_[point]].u += vol;
}

SibsonStatus SibsonQuery::compute(const Vec3& x, std::vector<NeighborWeight>& out) {
  out.clear();
  conflict_.clear();
  if (t_.cell_count() == 0) return SibsonStatus::Outside;
  bool outside = false;
  const int c0 = locate(x, outside);
  hint_ = c0;
  if (outside) return SibsonStatus::Outside;
  for (int k = 0; k < 4; ++k)
    if (t_.points[t_.cells[c0][k]] == x) {
      out.push_back({t_.cells[c0][k], 1.0});
      return SibsonStatus::AtPoint;
    }

  next_epoch();
  // Conflict region: cells whose circumsphere holds x, grown from the cell that contains it.
  const K::Point_3 q = P(x);
  marks_[c0] = {epoch_, 0};
  conflict_.push_back(c0);
  for (std::size_t head = 0; head < conflict_.size(); ++head) {
    const int c = conflict_[head];
    for (int i = 0; i < 4; ++i) {
      const int n = t_.neighbors[c][i];
      if (n < 0) {
        // A hull facet: x on its plane is on the hull (the plane supports the hull).
        const auto& v = t_.cells[c];
        K::Point_3 p[4] = {P(t_.points[v[0]]), P(t_.points[v[1]]), P(t_.points[v[2]]), P(t_.points[v[3]])};
        p[i] = q;
        if (CGAL::orientation(p[0], p[1], p[2], p[3]) != CGAL::POSITIVE) {
          conflict_.clear();
          return SibsonStatus::Outside;
        }
        continue;
      }
      if (marks_[n].stamp != epoch_) test_cell(n, x);
    }
  }

  facet_center_.resize(4 * conflict_.size());
  facet_state_.assign(4 * conflict_.size(), 0);
  clear_accumulator();
  if (!watson_volumes(x)) {
    ++fallbacks_;
    clear_accumulator();
    edge_walk_volumes(x);
  }

  double total = 0;
  for (const auto& a : acc_) total += a.u;
  std::sort(acc_.begin(), acc_.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  for (const auto& a : acc_) {
    const double u = a.u / total;
    if (u > 0) out.push_back({a.id, u});
    else if (u < -1e-12) out.push_back({a.id, u});  // a real negative is a bug; keep it visible
  }
  return SibsonStatus::Inside;
}

// Watson's compound signed decomposition: for each conflict cell s and each of its vertices a, the
// tetrahedron (centre of s, new centres of the three facets of s through a) — 4 volumes per cell and
// no walks. Fails (returns false) when x is nearly coplanar with a facet: that facet's centre is then
// far out, the signed terms are huge and cancel, and the sum would lose digits. The test is on the
// cancellation itself: the terms' magnitudes may add up to at most kMaxCancellation times the result.
bool SibsonQuery::watson_volumes(const Vec3& x) {
  // (a, b, c, d) even permutations of a positively oriented cell, one per choice of a.
  static constexpr int kEven[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
  constexpr double kMaxCancellation = 1e2;  // costs at most ~2 digits of the 16
  double total = 0, magnitude = 0;
  for (const int c : conflict_) {
    const auto& v = t_.cells[c];
    Vec3 g[4];
    for (int m = 0; m < 4; ++m) {
      g[m] = new_center(c, m, x);
      if (facet_state_[4 * marks_[c].local + m] != 1) return false;
    }
    const Vec3& C = t_.circumcenters[c];
    for (int k = 0; k < 4; ++k) {
      const auto& P = kEven[k];
      const double vol = -volume(C, g[P[1]], g[P[2]], g[P[3]]);  // this vertex order is negative
      total += vol;
      magnitude += std::abs(vol);
      add(v[k], vol);
    }
  }
  return total > 0 && magnitude <= kMaxCancellation * total;
}

// The robust decomposition (CGAL's): per conflict cell and facet, signed tetrahedra between old
// Voronoi vertices, new ones and edge midpoints, walking around the edges of boundary facets.
void SibsonQuery::edge_walk_volumes(const Vec3& x) {
  for (const int c1 : conflict_) {
    const Vec3& C1 = t_.circumcenters[c1];
    const auto& v1 = t_.cells[c1];
    for (int i = 0; i < 4; ++i) {
      const int c2 = t_.neighbors[c1][i];
      const bool inner = c2 >= 0 && in_region(c2);
      if (inner) {
        const Vec3& C2 = t_.circumcenters[c2];
        for (int j = 1; j < 4; ++j) {
          const int vp = v1[(i + j) & 3];
          const int vr = v1[next_around_edge(i, (i + j) & 3)];
          const Vec3& Pp = t_.points[vp];
          add(vp, volume(C2, C1, midpoint(Pp, t_.points[vr]), midpoint(Pp, x)));
        }
        continue;
      }
      const Vec3 C_1 = new_center(c1, i, x);
      for (int j = 1; j < 4; ++j) {
        const int vp = v1[(i + j) & 3];
        const int vr = v1[next_around_edge(i, (i + j) & 3)];
        // Turn around the oriented edge (vr, vp) through the conflict region.
        int c3 = c1;
        int num_next = next_around_edge((i + j) & 3, i);
        int next = t_.neighbors[c3][num_next];
        while (next >= 0 && in_region(next)) {
          c3 = next;
          int ir = 0, ip = 0;
          for (int k = 0; k < 4; ++k) {
            if (t_.cells[c3][k] == vr) ir = k;
            if (t_.cells[c3][k] == vp) ip = k;
          }
          num_next = next_around_edge(ir, ip);
          next = t_.neighbors[c3][num_next];
        }
        const Vec3& C3 = t_.circumcenters[c3];
        const Vec3& C_3 = new_center(c3, num_next, x);
        const Vec3& Pp = t_.points[vp];
        const Vec3 mid_pr = midpoint(Pp, t_.points[vr]);
        const Vec3 mid_pq = midpoint(Pp, x);
        add(vp, volume(C_1, C1, mid_pr, mid_pq) - volume(C_1, C_3, mid_pr, mid_pq) +
                    volume(C3, C_3, mid_pr, mid_pq));
      }
    }
  }

}

std::vector<NeighborWeight> sibson_coordinates(std::span<const Vec3> points, const Vec3& x) {
  Delaunay dt(points, {});
  SibsonQuery query(dt.tets());
  std::vector<NeighborWeight> out;
  query.compute(x, out);
  return out;
}

}  // namespace handrig
