// famc/animation.h: the data model, a dynamic triangle mesh.
//
// One connectivity (triangles over V vertices, in the input's vertex order) and F frames of
// vertex positions, stored contiguously frame-major: positions[(f * V + v) * 3 + axis], float,
// in the input's units. Frame 0 is the key frame. An Animation is a plain value type; it owns
// its arrays; concurrent reads are safe, concurrent writes are not.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "famc/status.h"

namespace famc {

using Triangle = std::array<int32_t, 3>;

struct Animation {
  int32_t vertex_count = 0;
  int32_t frame_count = 0;
  std::vector<Triangle> triangles;
  std::vector<float> positions;          // frame_count * vertex_count * 3
  double frame_rate = 25.0;              // frames per second; 0 when unknown
  std::vector<std::string> frame_names;  // optional, one per frame (e.g. source file names)
  std::string name;                      // optional, e.g. the input's base name

  // Frame f as V*3 floats. Precondition: 0 <= f < frame_count.
  std::span<float> frame(int32_t f) {
    return {positions.data() + static_cast<size_t>(f) * vertex_count * 3,
            static_cast<size_t>(vertex_count) * 3};
  }
  std::span<const float> frame(int32_t f) const {
    return {positions.data() + static_cast<size_t>(f) * vertex_count * 3,
            static_cast<size_t>(vertex_count) * 3};
  }
  const float* position(int32_t f, int32_t v) const {
    return positions.data() + (static_cast<size_t>(f) * vertex_count + v) * 3;
  }
  float* position(int32_t f, int32_t v) {
    return positions.data() + (static_cast<size_t>(f) * vertex_count + v) * 3;
  }

  // Checks sizes, index ranges, degenerate (repeated-index) triangles and finite coordinates.
  // The message names the first offending frame/vertex/triangle.
  Status Validate() const;
};

// Diagonal of the axis-aligned bounding box over all frames (0 for an empty animation).
double BoundingBoxDiagonal(const Animation& animation);
// Diagonal of the bounding box of one frame.
double FrameBoundingBoxDiagonal(const Animation& animation, int32_t frame);

// Connected components of the face graph (vertices joined by triangle edges; a vertex used by no
// triangle is its own component). Returns a component id per vertex, ids 0..count-1 in order of
// first appearance by vertex index.
std::vector<int32_t> ConnectedComponents(int32_t vertex_count, std::span<const Triangle> triangles,
                                         int32_t* component_count);

// Returns a copy with frames [first, first + count) (for tests and quick looks).
Animation SubAnimation(const Animation& animation, int32_t first, int32_t count);

}  // namespace famc
