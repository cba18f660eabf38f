// Small procedural animations for unit tests (deterministic, no files).
#pragma once

#include <cmath>
#include <cstdint>

#include "famc/animation.h"

namespace famc::testing {

// A (n x n)-vertex grid sheet bending along x with a travelling wave, plus (when `with_cube`) a
// separate 8-vertex cube that translates and rotates rigidly: two connected components.
inline Animation WavySheet(int n = 12, int frames = 20, bool with_cube = true) {
  Animation a;
  const int sheet = n * n;
  a.vertex_count = sheet + (with_cube ? 8 : 0);
  a.frame_count = frames;
  a.frame_rate = 25;
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int v = i * n + j;
      a.triangles.push_back({v, v + 1, v + n + 1});
      a.triangles.push_back({v, v + n + 1, v + n});
    }
  if (with_cube) {
    const int c = sheet;
    const int faces[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                              {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
    for (const auto& f : faces) a.triangles.push_back({c + f[0], c + f[1], c + f[2]});
  }
  a.positions.resize(static_cast<size_t>(frames) * a.vertex_count * 3);
  for (int f = 0; f < frames; ++f) {
    const double t = f / 25.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double x = double(j) / (n - 1), y = double(i) / (n - 1);
        float* p = a.position(f, i * n + j);
        p[0] = static_cast<float>(x);
        p[1] = static_cast<float>(y);
        p[2] = static_cast<float>(0.15 * std::sin(6.0 * x - 4.0 * t) * x);
      }
    if (with_cube) {
      const double ang = 1.5 * t, ca = std::cos(ang), sa = std::sin(ang);
      for (int k = 0; k < 8; ++k) {
        const double cx = (k & 1) ? 0.1 : -0.1, cy = (k & 2) ? 0.1 : -0.1,
                     cz = (k & 4) ? 0.1 : -0.1;
        float* p = a.position(f, sheet + k);
        p[0] = static_cast<float>(1.4 + ca * cx - sa * cy + 0.2 * t);
        p[1] = static_cast<float>(0.5 + sa * cx + ca * cy);
        p[2] = static_cast<float>(0.3 + cz);
      }
    }
  }
  return a;
}

}  // namespace famc::testing
