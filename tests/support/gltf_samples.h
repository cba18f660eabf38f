// The Khronos glTF samples of ../shared/data/gltf and what the reader makes of them: frames and
// rates are the animations' own key times, which are uniform in all four files.
#pragma once

namespace famc::testing {

struct KhronosGltf {
  const char* stem;  // file name without ".gltf"
  int vertices, frames, triangles;
  double frame_rate;
};

inline constexpr KhronosGltf kKhronosGltf[] = {{"SimpleSkin", 10, 12, 8, 2.0},
                                               {"SimpleMorph", 3, 5, 1, 1.0},
                                               {"RiggedSimple", 160, 50, 188, 24.0},
                                               {"RiggedFigure", 370, 2, 256, 0.8}};

}  // namespace famc::testing
