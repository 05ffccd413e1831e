#include "dffd/sibson.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_utils_3.h>

#include <algorithm>

#include "dffd/delaunay.h"
#include "dffd/in_circumsphere.h"

namespace handrig {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
K::Point_3 P(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

int next_around_edge(int i, int j) { return CGAL::Triangulation_utils_3::next_around_edge(i, j); }

/// Six times the signed volume of the tetrahedron (a, b, c, d): the edge walk's volumes all carry
/// the factor, which the normalisation removes.
double volume6(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) { return glm::dot(glm::cross(b - a, c - a), d - a); }

glm::dvec3 midpoint(const glm::dvec3& a, const glm::dvec3& b) { return (a + b) * 0.5; }

/// CGAL's orientation(a, b, c, d), the sign of det(b - a, c - a, d - a), decided in floating point
/// when Shewchuk's static bound allows and exactly otherwise.
CGAL::Orientation orientation(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const glm::dvec3 u = b - a, v = c - a, w = d - a;
  const double vw_x = v.y * w.z - v.z * w.y, vw_y = v.z * w.x - v.x * w.z, vw_z = v.x * w.y - v.y * w.x;
  const double det = u.x * vw_x + u.y * vw_y + u.z * vw_z;
  const double permanent = std::abs(u.x) * (std::abs(v.y * w.z) + std::abs(v.z * w.y)) +
                           std::abs(u.y) * (std::abs(v.z * w.x) + std::abs(v.x * w.z)) +
                           std::abs(u.z) * (std::abs(v.x * w.y) + std::abs(v.y * w.x));
  constexpr double kBound = (7.0 + 56.0 * 0x1p-53) * 0x1p-53;
  if (det > kBound * permanent) return CGAL::POSITIVE;
  if (-det > kBound * permanent) return CGAL::NEGATIVE;
  return CGAL::orientation(P(a), P(b), P(c), P(d));
}

/// Power of x with respect to the circumsphere (centre c) through p0, in the form that stays accurate
/// for the large spheres of flat cells.
double power(const glm::dvec3& x, const glm::dvec3& p0, const glm::dvec3& c) { return glm::dot(x - p0, x + p0 - 2.0 * c); }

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
int SibsonQuery::locate(const glm::dvec3& x, bool& outside) {
  outside = false;
  int c = (hint_ >= 0 && hint_ < static_cast<int>(t_.cell_count())) ? hint_ : 0;
  for (std::size_t steps = 0; steps < 4 * t_.cell_count() + 16; ++steps) {
    rng_ ^= rng_ << 13, rng_ ^= rng_ >> 7, rng_ ^= rng_ << 17;
    const int start = static_cast<int>(rng_ & 3);
    const auto& v = t_.cells[c];
    int next = -2;
    const glm::dvec3* p[4] = {&t_.points[v[0]], &t_.points[v[1]], &t_.points[v[2]], &t_.points[v[3]]};
    for (int k = 0; k < 4 && next == -2; ++k) {
      const int i = (start + k) & 3;
      const glm::dvec3* own = p[i];
      p[i] = &x;
      if (orientation(*p[0], *p[1], *p[2], *p[3]) == CGAL::NEGATIVE) next = t_.neighbors[c][i];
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
void SibsonQuery::test_cell(int cell, const glm::dvec3& x) {
  CellMark& mark = marks_[cell];
  mark.stamp = epoch_;
  const bool inside = inside_circumsphere(t_, cell, x);
  mark.local = inside ? static_cast<int>(conflict_.size()) : -1;
  if (inside) conflict_.push_back(cell);
}

// Centre of the sphere through x and the boundary facet of conflict cell `cell` opposite `facet`
// (a vertex of x's new Voronoi cell), computed once per facet. It lies on the old Voronoi edge
// between the centres of the two cells that share the facet, where the power of x, affine along
// that edge, goes from negative (inside `cell`'s sphere) to non-negative: found there, it stays
// on the edge even where x is within rounding of the facet's circumcircle (cospherical points),
// where the sphere through x and the facet is undetermined and a direct solve blows up.
const glm::dvec3& SibsonQuery::new_center(int cell, int facet, const glm::dvec3& x) {
  const int key = 4 * marks_[cell].local + facet;
  if (facet_state_[key] == 0) {
    facet_state_[key] = 1;
    const auto& v = t_.cells[cell];
    const int n = t_.neighbors[cell][facet];
    if (n >= 0) {
      const glm::dvec3& c = t_.spheres[cell].center;
      const glm::dvec3& d = t_.spheres[n].center;
      const double inside = power(x, t_.points[v[0]], c), outside = power(x, t_.points[t_.cells[n][0]], d);
      const double along = inside / (inside - outside);
      facet_center_[key] = c + (std::isfinite(along) ? std::clamp(along, 0.0, 1.0) : 0.5) * (d - c);
    } else {  // a hull facet, which x is clear of: solve for the sphere through x and the facet
      const glm::dvec3 A = t_.points[v[(facet + 1) & 3]] - x, B = t_.points[v[(facet + 2) & 3]] - x,
                 C = t_.points[v[(facet + 3) & 3]] - x;
      const glm::dvec3 bc = glm::cross(B, C), ca = glm::cross(C, A), ab = glm::cross(A, B);
      facet_center_[key] = x + (glm::dot(A, A) * bc + glm::dot(B, B) * ca + glm::dot(C, C) * ab) * (1.0 / (2.0 * glm::dot(A, bc)));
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

SibsonStatus SibsonQuery::find_conflict_region(const glm::dvec3& x, int& at_point) {
  conflict_.clear();
  if (t_.cell_count() == 0) return SibsonStatus::Outside;
  bool outside = false;
  const int c0 = locate(x, outside);
  hint_ = c0;
  if (outside) return SibsonStatus::Outside;
  for (int k = 0; k < 4; ++k)
    if (t_.points[t_.cells[c0][k]] == x) {
      at_point = t_.cells[c0][k];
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
  return SibsonStatus::Inside;
}

SibsonStatus SibsonQuery::neighbors(const glm::dvec3& x, std::vector<int>& out) {
  out.clear();
  int at_point = -1;
  const SibsonStatus status = find_conflict_region(x, at_point);
  if (status == SibsonStatus::AtPoint) out.push_back(at_point);
  if (status != SibsonStatus::Inside) return status;
  for (const int c : conflict_)
    for (const int k : t_.cells[c]) out.push_back(k);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return status;
}

SibsonStatus SibsonQuery::compute(const glm::dvec3& x, std::vector<NeighborWeight>& out) {
  out.clear();
  int at_point = -1;
  const SibsonStatus status = find_conflict_region(x, at_point);
  if (status == SibsonStatus::AtPoint) out.push_back({at_point, 1.0});
  if (status != SibsonStatus::Inside) return status;

  clear_accumulator();
  if (!watson_volumes(x)) {
    ++fallbacks_;
    clear_accumulator();
    facet_center_.resize(4 * conflict_.size());
    facet_state_.assign(4 * conflict_.size(), 0);
    edge_walk_volumes(x);
  }

  double total = 0;
  for (const auto& a : acc_) total += a.u;
  // Insertion sort: rows are short.
  for (std::size_t i = 1; i < acc_.size(); ++i) {
    const NeighborWeight a = acc_[i];
    std::size_t j = i;
    for (; j > 0 && acc_[j - 1].id > a.id; --j) acc_[j] = acc_[j - 1];
    acc_[j] = a;
  }
  for (const auto& a : acc_) {
    const double u = a.u / total;
    if (u > 0) out.push_back({a.id, u});
    else if (u < -1e-12) out.push_back({a.id, u});  // a real negative is a bug; keep it visible
  }
  return SibsonStatus::Inside;
}

// Watson's compound signed decomposition: for each conflict cell s and each of its vertices a, the
// tetrahedron (centre c of s, new centres g_f of the three facets f of s through a) — 4 volumes per
// cell and no walks. g_f = c + t_f n_f lies on the facet's axis, with t_f = power / (2 h_f), power
// = |x - c|^2 - r^2 and h_f = n_f . (x - anchor_f); so the volume is -power^3 det(n_f, n_f', n_f'')
// / (48 h_f h_f' h_f''): four dot products per cell with the determinants of TetMesh::planes. A
// cell x is within rounding of the sphere of contributes ~power^3, nothing, as in the limit.
// Fails (returns false) when x is nearly coplanar with a facet: its centre is then far out, the
// signed terms are huge and cancel, and the sum would lose digits. The test is on the cancellation
// itself: the terms' magnitudes may add up to at most kMaxCancellation times the result.
bool SibsonQuery::watson_volumes(const glm::dvec3& x) {
  // Costs at most ~3 digits of the 16. Measured on the auto-rig's rig of the 424k hand against the
  // edge walk: coordinates within 4e-11, where 1e2 sent 24% of the queries (skin vertices near the
  // planes of facets between constraint points on the skin) to the edge walk, 1e3 3.4%.
  constexpr double kMaxCancellation = 1e3;
  double total = 0, magnitude = 0;
  for (const int c : conflict_) {
    const auto& v = t_.cells[c];
    const FacetPlanes& f = t_.planes[c];
    double h[4];
    for (int m = 0; m < 4; ++m) h[m] = glm::dot(f.normal[m], x - t_.points[v[f.anchor[m]]]);
    const double p = power(x, t_.points[v[0]], t_.spheres[c].center);
    // One division per cell: 1 / (h_b h_c h_d) = h_k / (h_0 h_1 h_2 h_3).
    const double q = -(p * p * p) / (48.0 * ((h[0] * h[1]) * (h[2] * h[3])));
    for (int k = 0; k < 4; ++k) {
      const double vol = q * f.det[k] * h[k];
      if (!std::isfinite(vol)) return false;  // x on a facet's plane
      total += vol;
      magnitude += std::abs(vol);
      add(v[k], vol);
    }
  }
  return total > 0 && magnitude <= kMaxCancellation * total;
}

// The robust decomposition (CGAL's): per conflict cell and facet, signed tetrahedra between old
// Voronoi vertices, new ones and edge midpoints, walking around the edges of boundary facets.
void SibsonQuery::edge_walk_volumes(const glm::dvec3& x) {
  for (const int c1 : conflict_) {
    const glm::dvec3& C1 = t_.spheres[c1].center;
    const auto& v1 = t_.cells[c1];
    for (int i = 0; i < 4; ++i) {
      const int c2 = t_.neighbors[c1][i];
      const bool inner = c2 >= 0 && in_region(c2);
      if (inner) {
        const glm::dvec3& C2 = t_.spheres[c2].center;
        for (int j = 1; j < 4; ++j) {
          const int vp = v1[(i + j) & 3];
          const int vr = v1[next_around_edge(i, (i + j) & 3)];
          const glm::dvec3& Pp = t_.points[vp];
          add(vp, volume6(C2, C1, midpoint(Pp, t_.points[vr]), midpoint(Pp, x)));
        }
        continue;
      }
      const glm::dvec3 C_1 = new_center(c1, i, x);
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
        const glm::dvec3& C3 = t_.spheres[c3].center;
        const glm::dvec3& C_3 = new_center(c3, num_next, x);
        const glm::dvec3& Pp = t_.points[vp];
        const glm::dvec3 mid_pr = midpoint(Pp, t_.points[vr]);
        const glm::dvec3 mid_pq = midpoint(Pp, x);
        add(vp, volume6(C_1, C1, mid_pr, mid_pq) - volume6(C_1, C_3, mid_pr, mid_pq) +
                    volume6(C3, C_3, mid_pr, mid_pq));
      }
    }
  }

}

std::vector<NeighborWeight> sibson_coordinates(std::span<const glm::dvec3> points, const glm::dvec3& x) {
  Delaunay dt(points, {});
  SibsonQuery query(dt.tets());
  std::vector<NeighborWeight> out;
  query.compute(x, out);
  return out;
}

}  // namespace handrig
