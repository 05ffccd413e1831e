#include "rig/rigid.h"

#include <numbers>

namespace handrig {

glm::dmat3 axis_rotation(const glm::dvec3& axis, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a), t = 1 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  // glm::dmat3 takes its entries column by column: the transpose of the rows written here.
  return glm::transpose(glm::dmat3(t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
                                   t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
                                   t * x * z - s * y, t * y * z + s * x, t * z * z + c));
}

}  // namespace handrig
