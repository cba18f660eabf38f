#include "orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace famc::player {
namespace {

Vec3 Sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
float Dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 Normalized(const Vec3& a) {
  const float n = std::sqrt(Dot(a, a));
  return n > 0 ? Vec3{a[0] / n, a[1] / n, a[2] / n} : a;
}

}  // namespace

Mat4 Multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return m;
}

Mat4 LookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = Normalized(Sub(target, eye));
  const Vec3 s = Normalized(Cross(f, up));
  const Vec3 u = Cross(s, f);
  return {s[0], u[0], -f[0], 0, s[1],         u[1],         -f[1],       0,
          s[2], u[2], -f[2], 0, -Dot(s, eye), -Dot(u, eye), Dot(f, eye), 1};
}

Mat4 Perspective(float fov_y, float aspect, float near_plane, float far_plane) {
  const float f = 1.0f / std::tan(fov_y / 2);
  Mat4 m{};
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (far_plane + near_plane) / (near_plane - far_plane);
  m[11] = -1;
  m[14] = 2 * far_plane * near_plane / (near_plane - far_plane);
  return m;
}

void OrbitCamera::Frame(std::span<const float> positions) {
  Vec3 lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
          std::numeric_limits<float>::max()};
  Vec3 hi{-lo[0], -lo[1], -lo[2]};
  for (size_t i = 0; i + 2 < positions.size(); i += 3)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], positions[i + a]);
      hi[a] = std::max(hi[a], positions[i + a]);
    }
  if (positions.size() < 3) lo = hi = Vec3{0, 0, 0};
  const Vec3 d = Sub(hi, lo);
  target = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  const float diagonal = std::max(std::sqrt(Dot(d, d)), 1e-6f);
  distance = 0.5f * diagonal / std::tan(fov_y / 2) * 1.5f;  // margin for the motion
}

void OrbitCamera::Orbit(float dx_pixels, float dy_pixels) {
  yaw -= dx_pixels * 0.01f;
  pitch = std::clamp(pitch + dy_pixels * 0.01f, -1.55f, 1.55f);
}

void OrbitCamera::Zoom(float steps) { distance *= std::pow(0.9f, steps); }

Vec3 OrbitCamera::Eye() const {
  const float c = std::cos(pitch);
  return {target[0] + distance * c * std::sin(yaw), target[1] + distance * std::sin(pitch),
          target[2] + distance * c * std::cos(yaw)};
}

Mat4 OrbitCamera::ViewProjection(float aspect) const {
  const Mat4 view = LookAt(Eye(), target, {0, 1, 0});
  return Multiply(Perspective(fov_y, aspect, distance * 0.01f, distance * 10), view);
}

}  // namespace famc::player
