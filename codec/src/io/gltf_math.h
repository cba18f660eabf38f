// Internal: the little 4x4 matrix and quaternion arithmetic the glTF reader needs, in double.
// Matrices are column-major like glTF's (m[col * 4 + row]); quaternions are (x, y, z, w).
#pragma once

#include <array>
#include <cmath>

namespace famc::io::gltf {

using Mat4 = std::array<double, 16>;
using Quat = std::array<double, 4>;
using Vec3 = std::array<double, 3>;

inline Mat4 Identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

inline Mat4 Multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      r[col * 4 + row] = s;
    }
  return r;
}

// The affine point transform m * (p, 1).
inline Vec3 TransformPoint(const Mat4& m, const double* p) {
  return {m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
          m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
          m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14]};
}

// T * R * S, the local matrix of a node given by translation, rotation and scale (glTF 2.0
// section 3.5.3). `r` must be a unit quaternion.
inline Mat4 ComposeTrs(const Vec3& t, const Quat& r, const Vec3& s) {
  const double x = r[0], y = r[1], z = r[2], w = r[3];
  // clang-format off
  const Mat4 rot = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),     0,
                    2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),     0,
                    2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y), 0,
                    0,                       0,                       0,                       1};
  // clang-format on
  Mat4 m = rot;
  for (int row = 0; row < 3; ++row) {
    m[0 * 4 + row] *= s[0];
    m[1 * 4 + row] *= s[1];
    m[2 * 4 + row] *= s[2];
  }
  m[12] = t[0];
  m[13] = t[1];
  m[14] = t[2];
  return m;
}

// Unit quaternion in the direction of q; false when q has no length.
inline bool Normalize(Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 0) || !std::isfinite(n)) return false;
  for (double& c : q) c /= n;
  return true;
}

// Spherical linear interpolation along the shorter arc (glTF 2.0 appendix C, "Interpolation").
inline Quat Slerp(Quat a, const Quat& b, double s) {
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (d < 0) {
    for (double& c : a) c = -c;
    d = -d;
  }
  double wa = 1 - s, wb = s;
  if (d < 0.9995) {  // else nearly parallel: the linear blend (normalized below) is accurate
    const double angle = std::acos(d);
    const double sine = std::sin(angle);
    wa = std::sin((1 - s) * angle) / sine;
    wb = std::sin(s * angle) / sine;
  }
  Quat r = {wa * a[0] + wb * b[0], wa * a[1] + wb * b[1], wa * a[2] + wb * b[2],
            wa * a[3] + wb * b[3]};
  Normalize(r);
  return r;
}

}  // namespace famc::io::gltf
