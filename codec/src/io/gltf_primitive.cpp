// Mesh primitives (glTF 2.0 section 3.7.2 "Meshes").
#include "io/gltf_primitive.h"

#include <numeric>

#include "io/gltf_accessor.h"

namespace famc::io::gltf {
namespace {

const std::vector<int> kPositionComponents = {
    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
    TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};  // KHR_mesh_quantization allows the integer ones
const std::vector<int> kUnsignedComponents = {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT};

const char* ModeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "POINTS";
    case TINYGLTF_MODE_LINE:
      return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
      return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
      return "LINE_STRIP";
    default:
      return "an unknown mode";
  }
}

int Attribute(const std::map<std::string, int>& attributes, const std::string& name) {
  const auto it = attributes.find(name);
  return it == attributes.end() ? -1 : it->second;
}

// JOINTS_n / WEIGHTS_n for n = 0 and, when present, 1 (8 influences), weights normalized.
Status ReadSkinAttributes(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                          const std::string& what, int skin_joints, PrimitiveGeometry& g) {
  const int sets = Attribute(prim.attributes, "JOINTS_1") >= 0 ? 2 : 1;
  g.influences = 4 * sets;
  const auto v_count = static_cast<size_t>(g.vertex_count);
  g.joints.assign(v_count * g.influences, 0);
  g.weights.assign(v_count * g.influences, 0.0f);
  for (int set = 0; set < sets; ++set) {
    const std::string n = std::to_string(set);
    const int joints = Attribute(prim.attributes, "JOINTS_" + n);
    const int weights = Attribute(prim.attributes, "WEIGHTS_" + n);
    if (joints < 0 || weights < 0)
      return ParseError(what + ": skinned, but JOINTS_" + n + " or WEIGHTS_" + n + " is missing");
    AccessorSpec joint_spec{
        what + " JOINTS_" + n,
        {TINYGLTF_TYPE_VEC4},
        {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
        g.vertex_count};
    AccessorSpec weight_spec{what + " WEIGHTS_" + n,
                             {TINYGLTF_TYPE_VEC4},
                             {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                             g.vertex_count};
    FAMC_ASSIGN_OR_RETURN(const IndexAccessor j, ReadIndexAccessor(model, joints, joint_spec));
    FAMC_ASSIGN_OR_RETURN(const FloatAccessor w, ReadFloatAccessor(model, weights, weight_spec));
    if (j.count != g.vertex_count || w.count != g.vertex_count)
      return ParseError(what + ": JOINTS_" + n + "/WEIGHTS_" + n +
                        " do not have one element per vertex");
    for (size_t v = 0; v < v_count; ++v)
      for (int k = 0; k < 4; ++k) {
        const size_t at = v * g.influences + set * 4 + k;
        g.joints[at] = j.values[v * 4 + k];
        g.weights[at] = w.values[v * 4 + k];
        if (g.weights[at] < 0)
          return ParseError(what + ": vertex " + std::to_string(v) + " has a negative weight");
        if (g.joints[at] >= static_cast<uint32_t>(skin_joints)) {
          if (g.weights[at] > 0)
            return ParseError(what + ": vertex " + std::to_string(v) + " uses joint " +
                              std::to_string(g.joints[at]) + ", but the skin has " +
                              std::to_string(skin_joints));
          g.joints[at] = 0;  // an unused influence; keeps every index valid
        }
      }
  }
  for (size_t v = 0; v < v_count; ++v) {
    float* w = g.weights.data() + v * g.influences;
    const float sum = std::accumulate(w, w + g.influences, 0.0f);
    if (!(sum > 0))
      return ParseError(what + ": vertex " + std::to_string(v) + " has no skin weight");
    for (int k = 0; k < g.influences; ++k) w[k] /= sum;
  }
  return Status::Ok();
}

}  // namespace

bool Triangulate(int mode, const std::vector<uint32_t>& idx, std::vector<Triangle>& out) {
  auto add = [&out](uint32_t a, uint32_t b, uint32_t c) {
    if (a != b && b != c && a != c)
      out.push_back({static_cast<int32_t>(a), static_cast<int32_t>(b), static_cast<int32_t>(c)});
  };
  const size_t n = idx.size();
  switch (mode) {
    case TINYGLTF_MODE_TRIANGLES:
      for (size_t i = 0; i + 2 < n; i += 3) add(idx[i], idx[i + 1], idx[i + 2]);
      return true;
    case TINYGLTF_MODE_TRIANGLE_STRIP:  // p_i = {v_i, v_{i+1+i%2}, v_{i+2-i%2}}
      for (size_t i = 0; i + 2 < n; ++i) add(idx[i], idx[i + 1 + i % 2], idx[i + 2 - i % 2]);
      return true;
    case TINYGLTF_MODE_TRIANGLE_FAN:  // p_i = {v_{i+1}, v_{i+2}, v_0}, same orientation
      for (size_t i = 0; i + 2 < n; ++i) add(idx[0], idx[i + 1], idx[i + 2]);
      return true;
    default:
      return false;
  }
}

StatusOr<PrimitiveGeometry> ReadPrimitive(const tinygltf::Model& model, int mesh, int primitive,
                                          int skin_joints, const PrimitiveBudget& budget) {
  const tinygltf::Primitive& prim =
      model.meshes[static_cast<size_t>(mesh)].primitives[static_cast<size_t>(primitive)];
  const std::string what =
      "mesh " + std::to_string(mesh) + " primitive " + std::to_string(primitive);
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      prim.mode != TINYGLTF_MODE_TRIANGLE_FAN)
    return UnsupportedError(what + ": mode " + std::to_string(prim.mode) + " (" +
                            ModeName(prim.mode) + ") is not a triangle mode; only TRIANGLES, " +
                            "TRIANGLE_STRIP and TRIANGLE_FAN are read");
  const int position = Attribute(prim.attributes, "POSITION");
  if (position < 0) return ParseError(what + ": no POSITION attribute");
  PrimitiveGeometry g;
  AccessorSpec position_spec{
      what + " POSITION", {TINYGLTF_TYPE_VEC3}, kPositionComponents, budget.vertices};
  FAMC_ASSIGN_OR_RETURN(FloatAccessor base, ReadFloatAccessor(model, position, position_spec));
  g.vertex_count = static_cast<int32_t>(base.count);
  g.positions = std::move(base.values);
  position_spec.max_count = g.vertex_count;
  for (size_t t = 0; t < prim.targets.size(); ++t) {
    const int target = Attribute(prim.targets[t], "POSITION");
    if (target < 0) {
      g.targets.emplace_back();  // moves no vertex (e.g. a normals-only target)
      continue;
    }
    position_spec.what = what + " morph target " + std::to_string(t) + " POSITION";
    FAMC_ASSIGN_OR_RETURN(FloatAccessor d, ReadFloatAccessor(model, target, position_spec));
    if (d.count != g.vertex_count)
      return ParseError(position_spec.what + ": " + std::to_string(d.count) + " elements for " +
                        std::to_string(g.vertex_count) + " vertices");
    g.targets.push_back(std::move(d.values));
  }
  if (skin_joints > 0) FAMC_RETURN_IF_ERROR(ReadSkinAttributes(model, prim, what, skin_joints, g));

  std::vector<uint32_t> indices;
  if (prim.indices >= 0) {
    const AccessorSpec index_spec{
        what + " indices", {TINYGLTF_TYPE_SCALAR}, kUnsignedComponents, 3 * budget.triangles + 2};
    FAMC_ASSIGN_OR_RETURN(IndexAccessor read, ReadIndexAccessor(model, prim.indices, index_spec));
    indices = std::move(read.values);
    for (size_t i = 0; i < indices.size(); ++i)
      if (indices[i] >= static_cast<uint32_t>(g.vertex_count))
        return ParseError(what + ": index " + std::to_string(i) + " is " +
                          std::to_string(indices[i]) + ", but there are " +
                          std::to_string(g.vertex_count) + " vertices");
  } else {
    if (g.vertex_count > 3 * budget.triangles + 2)
      return ResourceExhaustedError(what + ": " + std::to_string(g.vertex_count) +
                                    " unindexed vertices exceed the triangle limit");
    indices.resize(static_cast<size_t>(g.vertex_count));
    std::iota(indices.begin(), indices.end(), 0u);
  }
  if (prim.mode == TINYGLTF_MODE_TRIANGLES && indices.size() % 3 != 0)
    return ParseError(what + ": " + std::to_string(indices.size()) +
                      " indices are not a whole number of triangles");
  g.triangles.reserve(prim.mode == TINYGLTF_MODE_TRIANGLES ? indices.size() / 3 : indices.size());
  Triangulate(prim.mode, indices, g.triangles);
  if (static_cast<int64_t>(g.triangles.size()) > budget.triangles)
    return ResourceExhaustedError(what + ": " + std::to_string(g.triangles.size()) +
                                  " triangles exceed the limit");
  return g;
}

}  // namespace famc::io::gltf
