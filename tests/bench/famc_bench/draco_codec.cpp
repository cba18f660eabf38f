#include "draco_codec.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/encoder_buffer.h"
#include "draco/mesh/mesh.h"
#include "famc/metrics.h"

namespace famc::bench {
namespace {

// Any bit count works for learning the map: the traversal depends only on the connectivity.
constexpr int kMapBits = 16;

// Point i = vertex i with identity attribute mappings and no deduplication, so Draco sees exactly
// one point per input vertex (coincident vertices stay distinct). `with_ids` adds a GENERIC
// int32 attribute holding i.
std::unique_ptr<draco::Mesh> BuildMesh(const Animation& animation, int32_t frame, bool with_ids) {
  const int32_t v_count = animation.vertex_count;
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(static_cast<uint32_t>(v_count));
  mesh->SetNumFaces(animation.triangles.size());
  for (size_t t = 0; t < animation.triangles.size(); ++t) {
    draco::Mesh::Face face;
    for (int k = 0; k < 3; ++k) face[k] = draco::PointIndex(uint32_t(animation.triangles[t][k]));
    mesh->SetFace(draco::FaceIndex(uint32_t(t)), face);
  }
  draco::GeometryAttribute pos;
  pos.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
           sizeof(float) * 3, 0);
  draco::PointAttribute* pos_att =
      mesh->attribute(mesh->AddAttribute(pos, true, static_cast<uint32_t>(v_count)));
  const float* xyz = animation.position(frame, 0);
  for (int32_t v = 0; v < v_count; ++v)
    pos_att->SetAttributeValue(draco::AttributeValueIndex(uint32_t(v)), xyz + size_t(v) * 3);
  if (with_ids) {
    draco::GeometryAttribute id;
    id.Init(draco::GeometryAttribute::GENERIC, nullptr, 1, draco::DT_INT32, false, sizeof(int32_t),
            0);
    draco::PointAttribute* id_att =
        mesh->attribute(mesh->AddAttribute(id, true, static_cast<uint32_t>(v_count)));
    for (int32_t v = 0; v < v_count; ++v)
      id_att->SetAttributeValue(draco::AttributeValueIndex(uint32_t(v)), &v);
  }
  return mesh;
}

StatusOr<std::vector<uint8_t>> EncodeMesh(const draco::Mesh& mesh, DracoMethod method, int bits) {
  draco::Encoder encoder;
  encoder.SetSpeedOptions(0, 0);  // draco_encoder -cl 10
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, bits);
  encoder.SetEncodingMethod(method == DracoMethod::kSequential ? draco::MESH_SEQUENTIAL_ENCODING
                                                               : draco::MESH_EDGEBREAKER_ENCODING);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  if (!status.ok()) return InternalError(std::string("draco: ") + status.error_msg());
  const auto* data = reinterpret_cast<const uint8_t*>(buffer.data());
  return std::vector<uint8_t>(data, data + buffer.size());
}

StatusOr<std::unique_ptr<draco::Mesh>> DecodeMesh(const std::vector<uint8_t>& bytes) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) return InternalError(std::string("draco: ") + decoded.status().error_msg());
  return std::move(decoded).value();
}

std::vector<uint32_t> PointTriangles(const draco::Mesh& mesh) {
  std::vector<uint32_t> out;
  out.reserve(size_t(mesh.num_faces()) * 3);
  for (uint32_t f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) out.push_back(mesh.face(draco::FaceIndex(f))[k].value());
  return out;
}

// A triangle rotated so that its smallest index comes first (orientation kept).
std::array<int32_t, 3> Canonical(int32_t a, int32_t b, int32_t c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

}  // namespace

StatusOr<DracoPointMap> LearnDracoPointMap(const Animation& animation) {
  // The id attribute changes the order in which Draco numbers the decoded points, but not the
  // connectivity coding: both streams decode the same triangles in the same order. So corner c
  // of the measured stream (no ids) is the input vertex id read at corner c of the id stream.
  FAMC_ASSIGN_OR_RETURN(const auto id_bytes, EncodeMesh(*BuildMesh(animation, 0, /*with_ids=*/true),
                                                        DracoMethod::kEdgebreaker, kMapBits));
  FAMC_ASSIGN_OR_RETURN(const auto id_mesh, DecodeMesh(id_bytes));
  FAMC_ASSIGN_OR_RETURN(const auto bytes, EncodeMesh(*BuildMesh(animation, 0, false),
                                                     DracoMethod::kEdgebreaker, kMapBits));
  FAMC_ASSIGN_OR_RETURN(const auto mesh, DecodeMesh(bytes));
  const draco::PointAttribute* ids = id_mesh->GetNamedAttribute(draco::GeometryAttribute::GENERIC);
  if (!ids) return InternalError("draco: the vertex-id attribute was not decoded");
  DracoPointMap map;
  map.point_triangles = PointTriangles(*mesh);
  const std::vector<uint32_t> id_triangles = PointTriangles(*id_mesh);
  if (map.point_triangles.size() != animation.triangles.size() * 3 ||
      id_triangles.size() != map.point_triangles.size())
    return InternalError("draco: decoded " + std::to_string(map.point_triangles.size() / 3) +
                         " triangles (" + std::to_string(id_triangles.size() / 3) +
                         " with the id attribute), the input has " +
                         std::to_string(animation.triangles.size()));
  map.vertex_of_point.assign(mesh->num_points(), -1);
  for (size_t c = 0; c < id_triangles.size(); ++c) {
    int32_t id = -1;
    ids->ConvertValue<int32_t, 1>(ids->mapped_index(draco::PointIndex(id_triangles[c])), &id);
    if (id < 0 || id >= animation.vertex_count)
      return InternalError("draco: decoded corner " + std::to_string(c) + " has vertex id " +
                           std::to_string(id) + ", outside 0.." +
                           std::to_string(animation.vertex_count - 1));
    int32_t& mapped = map.vertex_of_point[map.point_triangles[c]];
    if (mapped >= 0 && mapped != id)
      return InternalError("draco: decoded point " + std::to_string(map.point_triangles[c]) +
                           " is input vertex " + std::to_string(mapped) + " at one corner and " +
                           std::to_string(id) + " at corner " + std::to_string(c));
    mapped = id;
  }
  std::vector<bool> covered(animation.vertex_count, false);
  for (size_t p = 0; p < map.vertex_of_point.size(); ++p) {
    if (map.vertex_of_point[p] < 0)
      return InternalError("draco: decoded point " + std::to_string(p) + " is in no triangle");
    covered[map.vertex_of_point[p]] = true;
  }
  const auto missing = std::find(covered.begin(), covered.end(), false);
  if (missing != covered.end())
    return InternalError("draco: input vertex " + std::to_string(missing - covered.begin()) +
                         " is not among the decoded points");
  std::vector<std::array<int32_t, 3>> input, decoded;
  for (const auto& t : animation.triangles) input.push_back(Canonical(t[0], t[1], t[2]));
  const auto& pt = map.point_triangles;
  for (size_t i = 0; i < pt.size(); i += 3)
    decoded.push_back(Canonical(map.vertex_of_point[pt[i]], map.vertex_of_point[pt[i + 1]],
                                map.vertex_of_point[pt[i + 2]]));
  std::sort(input.begin(), input.end());
  std::sort(decoded.begin(), decoded.end());
  const auto differ = std::mismatch(input.begin(), input.end(), decoded.begin());
  if (differ.first != input.end()) {
    const auto& t = *differ.first;
    return InternalError("draco: input triangle (" + std::to_string(t[0]) + ", " +
                         std::to_string(t[1]) + ", " + std::to_string(t[2]) +
                         ") does not map back exactly from the decoded triangles");
  }
  return map;
}

Status CheckDracoPointMap(const Animation& animation, const DracoPointMap& map, int bits) {
  FAMC_ASSIGN_OR_RETURN(const auto bytes, EncodeMesh(*BuildMesh(animation, 0, false),
                                                     DracoMethod::kEdgebreaker, bits));
  FAMC_ASSIGN_OR_RETURN(const auto mesh, DecodeMesh(bytes));
  const std::string where = " (frame 0, " + std::to_string(bits) + " bits)";
  if (mesh->num_points() != map.vertex_of_point.size())
    return InternalError("draco: " + std::to_string(mesh->num_points()) +
                         " points without the id attribute, " +
                         std::to_string(map.vertex_of_point.size()) + " with it" + where);
  if (PointTriangles(*mesh) != map.point_triangles)
    return InternalError("draco: the triangles differ without the id attribute" + where);
  const draco::PointAttribute* pos = mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  const double tolerance =
      2.0 * FrameBoundingBoxDiagonal(animation, 0) / double((uint64_t{1} << bits) - 1);
  for (uint32_t p = 0; p < mesh->num_points(); ++p) {
    float xyz[3];
    pos->ConvertValue<float, 3>(pos->mapped_index(draco::PointIndex(p)), xyz);
    const float* expected = animation.position(0, map.vertex_of_point[p]);
    for (int a = 0; a < 3; ++a)
      if (std::abs(xyz[a] - expected[a]) > tolerance)
        return InternalError("draco: point " + std::to_string(p) + " is not at input vertex " +
                             std::to_string(map.vertex_of_point[p]) + where);
  }
  return Status::Ok();
}

StatusOr<std::vector<std::vector<uint8_t>>> EncodeDracoFrames(const Animation& animation,
                                                              DracoMethod method, int bits) {
  std::vector<std::vector<uint8_t>> frames(animation.frame_count);
  for (int32_t f = 0; f < animation.frame_count; ++f) {
    auto encoded = EncodeMesh(*BuildMesh(animation, f, false), method, bits);
    if (!encoded.ok()) return encoded.status().WithContext("frame " + std::to_string(f));
    frames[f] = std::move(encoded).value();
  }
  return frames;
}

Status DecodeDracoFrames(const std::vector<std::vector<uint8_t>>& frames, int32_t vertex_count,
                         const DracoPointMap* map, std::vector<float>& positions) {
  const size_t n = size_t(vertex_count) * 3;
  positions.resize(n * frames.size());
  for (size_t f = 0; f < frames.size(); ++f) {
    FAMC_ASSIGN_OR_RETURN(const auto mesh, DecodeMesh(frames[f]));
    const draco::PointAttribute* pos = mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    if (!pos) return InternalError("draco: frame " + std::to_string(f) + " has no positions");
    const size_t expected = map ? map->vertex_of_point.size() : size_t(vertex_count);
    if (mesh->num_points() != expected)
      return InternalError("draco: frame " + std::to_string(f) + " decodes " +
                           std::to_string(mesh->num_points()) + " points, expected " +
                           std::to_string(expected));
    float* out = positions.data() + f * n;
    for (uint32_t p = 0; p < mesh->num_points(); ++p) {
      const size_t v = map ? size_t(map->vertex_of_point[p]) : p;
      pos->ConvertValue<float, 3>(pos->mapped_index(draco::PointIndex(p)), out + v * 3);
    }
  }
  return Status::Ok();
}

}  // namespace famc::bench
