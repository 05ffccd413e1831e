#include "dffd/vertex_index.h"

#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/iterator/counting_iterator.hpp>

#include <iterator>

namespace handrig {
namespace {

using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;

// Points are stored by index; the traits look positions up in a property map.
struct PositionMap {
  using key_type = std::size_t;
  using value_type = Point;
  using reference = const Point&;
  using category = boost::readable_property_map_tag;
  const std::vector<Point>* points;
  friend reference get(const PositionMap& m, std::size_t i) { return (*m.points)[i]; }
};

using Base = CGAL::Search_traits_3<K>;
using Traits = CGAL::Search_traits_adapter<std::size_t, PositionMap, Base>;
using Tree = CGAL::Kd_tree<Traits>;
using Ball = CGAL::Fuzzy_sphere<Traits>;

}  // namespace

struct VertexIndex::Impl {
  std::vector<Point> points;
  std::unique_ptr<Tree> tree;
};

VertexIndex::VertexIndex(std::span<const glm::dvec3> vertices) : impl_(std::make_unique<Impl>()) {
  impl_->points.reserve(vertices.size());
  for (const glm::dvec3& v : vertices) impl_->points.emplace_back(v.x, v.y, v.z);
  if (impl_->points.empty()) return;  // CGAL's tree asserts it has points; in_ball() finds none
  impl_->tree = std::make_unique<Tree>(boost::counting_iterator<std::size_t>(0),
                                       boost::counting_iterator<std::size_t>(vertices.size()), Tree::Splitter(),
                                       Traits(PositionMap{&impl_->points}));
  impl_->tree->build();
}

VertexIndex::~VertexIndex() = default;
VertexIndex::VertexIndex(VertexIndex&&) noexcept = default;
VertexIndex& VertexIndex::operator=(VertexIndex&&) noexcept = default;

void VertexIndex::in_ball(const glm::dvec3& center, double squared_radius, std::vector<int>& out) const {
  if (impl_->points.empty()) return;
  const double r = std::sqrt(squared_radius);
  const Ball ball(Point(center.x, center.y, center.z), r * (1 + 1e-9) + 1e-300, 0.0,
                  Traits(PositionMap{&impl_->points}));
  std::vector<std::size_t> found;
  impl_->tree->search(std::back_inserter(found), ball);
  for (std::size_t i : found) out.push_back(static_cast<int>(i));
}

}  // namespace handrig
