// Internal: the geometry of one glTF mesh primitive: base positions, morph-target
// displacements, skin influences and triangles (strips and fans triangulated).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "famc/animation.h"
#include "famc/status.h"
#include "io/gltf_tinygltf.h"

namespace famc::io::gltf {

struct PrimitiveGeometry {
  int32_t vertex_count = 0;
  std::vector<float> positions;             // vertex_count * 3, the POSITION accessor's order
  std::vector<std::vector<float>> targets;  // per morph target: vertex_count * 3, or empty
  int influences = 0;                       // joints per vertex: 0 (unskinned), 4 or 8
  std::vector<uint32_t> joints;             // vertex_count * influences, < the skin's joints
  std::vector<float> weights;               // vertex_count * influences, summing to 1
  std::vector<Triangle> triangles;          // indices into this primitive's vertices
};

// Budgets left for the whole document: counts beyond them are kResourceExhausted before the
// accessors are read.
struct PrimitiveBudget {
  int64_t vertices = 0;
  int64_t triangles = 0;
};

// Reads primitive `primitive` of mesh `mesh`. `skin_joints` > 0 reads JOINTS_0/WEIGHTS_0 (and
// _1) and checks joint indices below it. Triangles that repeat a vertex (e.g. the joins of
// strips) are dropped. POINTS and LINES modes are kUnsupported.
StatusOr<PrimitiveGeometry> ReadPrimitive(const tinygltf::Model& model, int mesh, int primitive,
                                          int skin_joints, const PrimitiveBudget& budget);

// Appends the triangles that `mode` (TINYGLTF_MODE_TRIANGLES, _STRIP or _FAN) makes of the
// vertex sequence `indices` (glTF 2.0 section 3.7.2.1), keeping the strips' orientation and
// skipping degenerate ones. Returns false for any other mode.
bool Triangulate(int mode, const std::vector<uint32_t>& indices, std::vector<Triangle>& out);

}  // namespace famc::io::gltf
