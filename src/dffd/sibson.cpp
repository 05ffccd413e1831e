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

/// Circumcentre of four points (the Voronoi vertex of the new tetrahedron facet + x).
Vec3 circumcenter(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  const K::Point_3 c = CGAL::circumcenter(P(p), P(q), P(r), P(s));
  return {c.x(), c.y(), c.z()};
}

Vec3 midpoint(const Vec3& a, const Vec3& b) { return (a + b) * 0.5; }

}  // namespace

SibsonQuery::SibsonQuery(const TetMesh& tets)
    : t_(tets),
      cell_stamp_(tets.cell_count(), 0),
      cell_conflict_(tets.cell_count(), 0),
      facet_stamp_(4 * tets.cell_count(), 0),
      facet_center_(4 * tets.cell_count()),
      point_stamp_(tets.points.size(), 0),
      point_slot_(tets.points.size(), 0) {}

void SibsonQuery::next_epoch() {
  if (++epoch_ == 0) {  // wrapped: clear the stamps once every 2^32 queries
    std::fill(cell_stamp_.begin(), cell_stamp_.end(), 0);
    std::fill(facet_stamp_.begin(), facet_stamp_.end(), 0);
    std::fill(point_stamp_.begin(), point_stamp_.end(), 0);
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
    for (int k = 0; k < 4 && next == -2; ++k) {
      const int i = (start + k) & 3;
      K::Point_3 p[4] = {P(t_.points[v[0]]), P(t_.points[v[1]]), P(t_.points[v[2]]), P(t_.points[v[3]])};
      p[i] = q;
      if (CGAL::orientation(p[0], p[1], p[2], p[3]) == CGAL::NEGATIVE) next = t_.neighbors[c][i];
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

bool SibsonQuery::in_conflict(int cell, const Vec3& x) {
  if (cell_stamp_[cell] != epoch_) {
    cell_stamp_[cell] = epoch_;
    const auto& v = t_.cells[cell];
    cell_conflict_[cell] = CGAL::side_of_bounded_sphere(P(t_.points[v[0]]), P(t_.points[v[1]]), P(t_.points[v[2]]),
                                                        P(t_.points[v[3]]), P(x)) == CGAL::ON_BOUNDED_SIDE;
  }
  return cell_conflict_[cell];
}

const Vec3& SibsonQuery::new_center(int cell, int facet, const Vec3& x) {
  const int key = 4 * cell + facet;
  if (facet_stamp_[key] != epoch_) {
    facet_stamp_[key] = epoch_;
    const auto& v = t_.cells[cell];
    facet_center_[key] = circumcenter(t_.points[v[(facet + 1) & 3]], t_.points[v[(facet + 2) & 3]],
                                      t_.points[v[(facet + 3) & 3]], x);
  }
  return facet_center_[key];
}

void SibsonQuery::add(int point, double vol) {
  if (point_stamp_[point] != epoch_) {
    point_stamp_[point] = epoch_;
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
  cell_stamp_[c0] = epoch_;
  cell_conflict_[c0] = 1;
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
      if (cell_stamp_[n] != epoch_ && in_conflict(n, x)) conflict_.push_back(n);
    }
  }

  // Stolen volumes, decomposed into signed tetrahedra as CGAL's reference does, over flat arrays.
  acc_.clear();
  for (const int c1 : conflict_) {
    const Vec3& C1 = t_.circumcenters[c1];
    const auto& v1 = t_.cells[c1];
    for (int i = 0; i < 4; ++i) {
      const int c2 = t_.neighbors[c1][i];
      const bool inner = c2 >= 0 && cell_conflict_[c2] && cell_stamp_[c2] == epoch_;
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
        while (next >= 0 && cell_stamp_[next] == epoch_ && cell_conflict_[next]) {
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

std::vector<NeighborWeight> sibson_coordinates(std::span<const Vec3> points, const Vec3& x) {
  Delaunay dt(points, {});
  SibsonQuery query(dt.tets());
  std::vector<NeighborWeight> out;
  query.compute(x, out);
  return out;
}

}  // namespace handrig
