#include "dffd/delaunay.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>

#include "dffd/error.h"
#include "dffd/finite.h"

namespace handrig {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Cb = CGAL::Delaunay_triangulation_cell_base_3<K>;
using Cbi = CGAL::Triangulation_cell_base_with_info_3<int, K, Cb>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cbi>;
using DT = CGAL::Delaunay_triangulation_3<K, Tds>;
using Point = K::Point_3;

constexpr int kChangedCell = -2;  // a cell's info between an edit and rebuild_tets()

Point to_cgal(const glm::dvec3& p) { return {p.x, p.y, p.z}; }
glm::dvec3 from_cgal(const Point& p) { return {p.x(), p.y(), p.z()}; }

std::string label_of(const std::vector<std::string>& labels, std::size_t i) {
  return i < labels.size() ? labels[i] : "point " + std::to_string(i);
}

}  // namespace

void check_triangulable(std::span<const glm::dvec3> points, const std::vector<std::string>& labels) {
  if (points.size() < 4)
    throw InputError("DFFD needs at least 4 points to triangulate, got " + std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!is_finite(points[i])) throw InputError(label_of(labels, i) + ": position is not finite");
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](std::size_t i) { return std::array{points[i].x, points[i].y, points[i].z}; };
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return key(a) < key(b); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (points[order[k]] == points[order[k - 1]]) {
      auto [a, b] = std::minmax(order[k], order[k - 1]);
      throw InputError(label_of(labels, a) + " and " + label_of(labels, b) + " are at the same place");
    }
  // Span 3D: find a non-degenerate tetrahedron, exactly.
  const Point p0 = to_cgal(points[0]);
  std::size_t i1 = 1, i2 = 0, i3 = 0;
  for (i2 = 2; i2 < points.size(); ++i2)
    if (!CGAL::collinear(p0, to_cgal(points[i1]), to_cgal(points[i2]))) break;
  if (i2 < points.size())
    for (i3 = 3; i3 < points.size(); ++i3)
      if (i3 != i2 && !CGAL::coplanar(p0, to_cgal(points[i1]), to_cgal(points[i2]), to_cgal(points[i3]))) break;
  if (i2 >= points.size() || i3 >= points.size())
    throw InputError("the points do not span 3D: they all lie in one plane");
}

struct Delaunay::Impl {
  DT dt;
  std::vector<DT::Vertex_handle> handles;  // by point index

  Sphere sphere_of(DT::Cell_handle c) const {
    const Point& p0 = c->vertex(0)->point();
    const Point cc = CGAL::circumcenter(p0, c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point());
    return {from_cgal(cc), CGAL::squared_distance(cc, p0)};
  }
  // Also marks the cells as changed, so that rebuild_tets() recomputes their spheres and planes.
  // `incident`: the cells have the edited point as a vertex, and their spheres go to `change`.
  void add_spheres(const std::vector<DT::Cell_handle>& cells, Change& change, bool incident) const {
    for (DT::Cell_handle c : cells) {
      if (dt.is_infinite(c)) change.global = true;
      else if (incident) change.spheres.push_back(sphere_of(c));
      c->info() = kChangedCell;
    }
  }
  void check_new_point(const glm::dvec3& p, int ignore) const {
    if (!is_finite(p)) throw InputError("control point position is not finite");
    DT::Locate_type lt;
    int li, lj;
    DT::Cell_handle c = dt.locate(to_cgal(p), lt, li, lj);
    if (lt == DT::VERTEX && c->vertex(li)->info() != ignore)
      throw InputError("the new position coincides with point " + std::to_string(c->vertex(li)->info()));
  }
};

Delaunay::Delaunay(std::span<const glm::dvec3> points, const std::vector<std::string>& labels)
    : impl_(std::make_unique<Impl>()) {
  check_triangulable(points, labels);
  std::vector<std::pair<Point, int>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) input.emplace_back(to_cgal(points[i]), static_cast<int>(i));
  impl_->dt.insert(input.begin(), input.end());
  impl_->handles.resize(points.size());
  for (auto v = impl_->dt.finite_vertices_begin(); v != impl_->dt.finite_vertices_end(); ++v)
    impl_->handles[v->info()] = v;
  rebuild_tets(false);
}

Delaunay::~Delaunay() = default;
Delaunay::Delaunay(Delaunay&&) noexcept = default;
Delaunay& Delaunay::operator=(Delaunay&&) noexcept = default;

Change Delaunay::insert(const glm::dvec3& p) {
  impl_->check_new_point(p, -1);
  Change change;
  const Point q = to_cgal(p);
  std::vector<DT::Cell_handle> destroyed;
  DT::Cell_handle start = impl_->dt.locate(q);
  impl_->dt.find_conflicts(q, start, CGAL::Emptyset_iterator(), std::back_inserter(destroyed));
  impl_->add_spheres(destroyed, change, false);
  DT::Vertex_handle v = impl_->dt.insert(q, start);
  v->info() = static_cast<int>(impl_->handles.size());
  impl_->handles.push_back(v);
  std::vector<DT::Cell_handle> created;
  impl_->dt.incident_cells(v, std::back_inserter(created));
  impl_->add_spheres(created, change, true);
  rebuild_tets(true);
  return change;
}

Change Delaunay::remove(int index) {
  Change change;
  DT::Vertex_handle v = impl_->handles.at(index);
  std::vector<DT::Cell_handle> destroyed;
  impl_->dt.incident_cells(v, std::back_inserter(destroyed));
  impl_->add_spheres(destroyed, change, true);
  std::vector<DT::Cell_handle> created;
  impl_->dt.remove_and_give_new_cells(v, std::back_inserter(created));
  impl_->add_spheres(created, change, false);
  impl_->handles.erase(impl_->handles.begin() + index);
  for (std::size_t i = index; i < impl_->handles.size(); ++i) impl_->handles[i]->info() = static_cast<int>(i);
  rebuild_tets(true);
  return change;
}

Change Delaunay::move(int index, const glm::dvec3& p) {
  impl_->check_new_point(p, index);
  Change change;
  DT::Vertex_handle v = impl_->handles.at(index);
  std::vector<DT::Cell_handle> cells;
  impl_->dt.incident_cells(v, std::back_inserter(cells));
  impl_->add_spheres(cells, change, true);
  cells.clear();
  impl_->dt.remove_and_give_new_cells(v, std::back_inserter(cells));
  impl_->add_spheres(cells, change, false);
  const Point q = to_cgal(p);
  cells.clear();
  DT::Cell_handle start = impl_->dt.locate(q);
  impl_->dt.find_conflicts(q, start, CGAL::Emptyset_iterator(), std::back_inserter(cells));
  impl_->add_spheres(cells, change, false);
  v = impl_->dt.insert(q, start);
  v->info() = index;
  impl_->handles[index] = v;
  cells.clear();
  impl_->dt.incident_cells(v, std::back_inserter(cells));
  impl_->add_spheres(cells, change, true);
  rebuild_tets(true);
  return change;
}

std::vector<int> Delaunay::neighbors_of(int index) const {
  std::vector<DT::Vertex_handle> adjacent;
  impl_->dt.finite_adjacent_vertices(impl_->handles.at(index), std::back_inserter(adjacent));
  std::vector<int> ids;
  for (auto w : adjacent) ids.push_back(w->info());
  std::sort(ids.begin(), ids.end());
  return ids;
}

void Delaunay::rebuild_tets(bool keep_unchanged) {
  DT& dt = impl_->dt;
  TetMesh t;
  t.points.resize(impl_->handles.size());
  for (std::size_t i = 0; i < impl_->handles.size(); ++i) t.points[i] = from_cgal(impl_->handles[i]->point());
  // Cells an edit left alone still hold their previous index: their spheres and planes are copied.
  std::vector<int> previous;
  int next = 0;
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    if (dt.is_infinite(c)) {
      c->info() = -1;
      continue;
    }
    previous.push_back(keep_unchanged ? c->info() : kChangedCell);
    c->info() = next++;
  }
  t.cells.resize(next);
  t.neighbors.resize(next);
  t.spheres.resize(next);
  t.planes.resize(next);
  std::vector<int> changed;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    const int id = c->info();
    for (int i = 0; i < 4; ++i) {
      t.cells[id][i] = c->vertex(i)->info();
      t.neighbors[id][i] = c->neighbor(i)->info();
    }
    if (const int old = previous[id]; old >= 0) {
      t.spheres[id] = tets_.spheres[old];
      t.planes[id] = tets_.planes[old];
    } else {
      changed.push_back(id);
    }
  }
  // The spheres are the costly part: computed from the flat arrays, on all cores.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, changed.size(), 256), [&](const auto& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) {
      const int id = changed[k];
      const auto& v = t.cells[id];
      t.spheres[id] = cell_sphere(t.points[v[0]], t.points[v[1]], t.points[v[2]], t.points[v[3]]);
      t.planes[id] = facet_planes(t, id);
    }
  });
  tets_ = std::move(t);
}

}  // namespace handrig
