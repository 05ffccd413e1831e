#pragma once
// A 4x4 matrix of doubles for camera transforms, row-major like Mat3: m[4 * row + col], acting on
// column vectors (p' = M p). No GL: the renderer converts it to the float layout GL wants.
#include <array>

#include "dffd/vec3.h"

namespace handrig::view {

struct Mat4 {
  std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

  double& operator()(int r, int c) { return m[4 * r + c]; }
  double operator()(int r, int c) const { return m[4 * r + c]; }

  friend Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j) + a(i, 3) * b(3, j);
    return r;
  }

  /// Homogeneous coordinates (x, y, z, w) of M (p, 1).
  std::array<double, 4> apply(const Vec3& p) const {
    std::array<double, 4> r{};
    for (int i = 0; i < 4; ++i) r[i] = m[4 * i] * p.x + m[4 * i + 1] * p.y + m[4 * i + 2] * p.z + m[4 * i + 3];
    return r;
  }

  /// The 16 entries as floats in column-major order (OpenGL's glUniformMatrix4fv layout).
  std::array<float, 16> column_major_floats() const {
    std::array<float, 16> r{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) r[4 * j + i] = static_cast<float>(m[4 * i + j]);
    return r;
  }
};

}  // namespace handrig::view
