// An orbit camera around a target point, and the 4x4 matrices it needs (column-major floats, the
// layout glUniformMatrix4fv expects without transposition).
#pragma once

#include <array>
#include <span>

namespace famc::player {

using Vec3 = std::array<float, 3>;
using Mat4 = std::array<float, 16>;  // column-major

Mat4 Multiply(const Mat4& a, const Mat4& b);
// Right-handed view matrix (camera at `eye` looking at `target`, +y up).
Mat4 LookAt(const Vec3& eye, const Vec3& target, const Vec3& up);
// OpenGL clip space; fov_y in radians.
Mat4 Perspective(float fov_y, float aspect, float near_plane, float far_plane);

struct OrbitCamera {
  Vec3 target{0, 0, 0};
  float distance = 1;
  float yaw = 0.6f;    // radians around +y
  float pitch = 0.3f;  // radians above the horizontal plane, clamped to (-pi/2, pi/2)
  float fov_y = 0.785398f;

  // Looks at the centre of the bounding box of `positions` (x, y, z triples) from a distance
  // that fits its diagonal in the view.
  void Frame(std::span<const float> positions);
  // Pixel deltas of a left-button drag.
  void Orbit(float dx_pixels, float dy_pixels);
  // Wheel steps: positive moves closer.
  void Zoom(float steps);
  Vec3 Eye() const;
  Mat4 ViewProjection(float aspect) const;
};

}  // namespace famc::player
