// Internal: the glTF reader's transform arithmetic, on Eigen (double). Matrices are column-major
// like glTF's; quaternions are stored as glTF writes them, (x, y, z, w).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace famc::io::gltf {

using Mat4 = Eigen::Matrix4d;
using Quat = std::array<double, 4>;
using Vec3 = std::array<double, 3>;

inline Mat4 Identity() { return Mat4::Identity(); }

inline Mat4 Multiply(const Mat4& a, const Mat4& b) { return a * b; }

// Column-major 16 values (glTF's node.matrix, an inverse bind matrix) as a matrix.
template <typename T>
Mat4 MatrixFromColumnMajor(const T* values) {
  return Eigen::Map<const Eigen::Matrix<T, 4, 4>>(values).template cast<double>();
}

// The affine point transform m * (p, 1).
inline Vec3 TransformPoint(const Mat4& m, const double* p) {
  const Eigen::Vector3d q =
      m.topLeftCorner<3, 3>() * Eigen::Vector3d(p[0], p[1], p[2]) + m.topRightCorner<3, 1>();
  return {q.x(), q.y(), q.z()};
}

inline Eigen::Quaterniond ToEigen(const Quat& q) { return {q[3], q[0], q[1], q[2]}; }

// T * R * S, the local matrix of a node given by translation, rotation and scale (glTF 2.0
// section 3.5.3). `r` must be a unit quaternion.
inline Mat4 ComposeTrs(const Vec3& t, const Quat& r, const Vec3& s) {
  const Eigen::Affine3d trs =
      Eigen::Translation3d(t[0], t[1], t[2]) * ToEigen(r) * Eigen::Scaling(s[0], s[1], s[2]);
  return trs.matrix();
}

// Unit quaternion in the direction of q; false when q has no length.
inline bool Normalize(Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 0) || !std::isfinite(n)) return false;
  for (double& c : q) c /= n;
  return true;
}

// Spherical linear interpolation along the shorter arc (glTF 2.0 appendix C, "Interpolation").
inline Quat Slerp(const Quat& a, const Quat& b, double s) {
  const Eigen::Quaterniond r = ToEigen(a).slerp(s, ToEigen(b)).normalized();
  return {r.x(), r.y(), r.z(), r.w()};
}

}  // namespace famc::io::gltf
