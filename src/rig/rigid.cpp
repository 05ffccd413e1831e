#include "rig/rigid.h"

#include <glm/gtc/matrix_transform.hpp>

namespace handrig {

glm::dmat3 axis_rotation(const glm::dvec3& axis, double degrees) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), axis));
}

}  // namespace handrig
