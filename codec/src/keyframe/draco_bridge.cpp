#include "keyframe/draco_bridge.h"

#include <memory>
#include <string>
#include <utility>

#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/compression/entropy/symbol_decoding.h"
#include "draco/compression/entropy/symbol_encoding.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/encoder_buffer.h"
#include "draco/mesh/mesh.h"

namespace famc {
namespace {

std::string DracoMessage(const draco::Status& status) {
  return std::string(status.error_msg_string());
}

std::unique_ptr<draco::Mesh> BuildDracoMesh(int32_t vertex_count,
                                            std::span<const Triangle> triangles,
                                            std::span<const float> positions, bool with_tags) {
  auto mesh = std::make_unique<draco::Mesh>();
  mesh->set_num_points(static_cast<uint32_t>(vertex_count));
  mesh->SetNumFaces(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    draco::Mesh::Face face;
    for (int k = 0; k < 3; ++k) face[k] = draco::PointIndex(static_cast<uint32_t>(triangles[t][k]));
    mesh->SetFace(draco::FaceIndex(static_cast<uint32_t>(t)), face);
  }
  draco::GeometryAttribute pos;
  pos.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
           sizeof(float) * 3, 0);
  const int pos_id = mesh->AddAttribute(pos, true, static_cast<uint32_t>(vertex_count));
  draco::PointAttribute* pos_att = mesh->attribute(pos_id);
  for (int32_t v = 0; v < vertex_count; ++v) {
    pos_att->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(v)),
                               positions.data() + static_cast<size_t>(v) * 3);
  }
  if (with_tags) {
    draco::GeometryAttribute tag;
    tag.Init(draco::GeometryAttribute::GENERIC, nullptr, 1, draco::DT_INT32, false, sizeof(int32_t),
             0);
    const int tag_id = mesh->AddAttribute(tag, true, static_cast<uint32_t>(vertex_count));
    draco::PointAttribute* tag_att = mesh->attribute(tag_id);
    for (int32_t v = 0; v < vertex_count; ++v) {
      tag_att->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(v)), &v);
    }
  }
  return mesh;
}

StatusOr<std::vector<uint8_t>> DracoEncode(const draco::Mesh& mesh, int method,
                                           const KeyFrameOptions& options) {
  draco::Encoder encoder;
  const int speed = 10 - options.compression_level;
  encoder.SetSpeedOptions(speed, speed);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, options.position_bits);
  draco::EncoderBuffer buffer;
  draco::Status status;
  if (mesh.num_faces() == 0) {
    encoder.SetEncodingMethod(draco::POINT_CLOUD_SEQUENTIAL_ENCODING);
    status = encoder.EncodePointCloudToBuffer(mesh, &buffer);
  } else {
    encoder.SetEncodingMethod(method);
    status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  }
  if (!status.ok())
    return InternalError("key frame: Draco encoding failed: " + DracoMessage(status));
  const auto* data = reinterpret_cast<const uint8_t*>(buffer.data());
  return std::vector<uint8_t>(data, data + buffer.size());
}

}  // namespace

StatusOr<std::vector<uint8_t>> EncodeDracoMesh(int32_t vertex_count,
                                               std::span<const Triangle> triangles,
                                               std::span<const float> positions, bool with_tags,
                                               DracoMethod method, const KeyFrameOptions& options) {
  const auto mesh = BuildDracoMesh(vertex_count, triangles, positions, with_tags);
  return DracoEncode(*mesh,
                     method == DracoMethod::kEdgebreaker ? draco::MESH_EDGEBREAKER_ENCODING
                                                         : draco::MESH_SEQUENTIAL_ENCODING,
                     options);
}

StatusOr<DracoArrays> DecodeDracoMesh(std::span<const uint8_t> bytes, int64_t expected_points,
                                      int64_t expected_triangles) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::Decoder decoder;
  std::unique_ptr<draco::PointCloud> cloud;
  const draco::Mesh* mesh = nullptr;
  if (expected_triangles == 0) {
    auto decoded = decoder.DecodePointCloudFromBuffer(&buffer);
    if (!decoded.ok()) {
      return CorruptDataError("key frame: Draco decoding failed: " +
                              DracoMessage(decoded.status()));
    }
    cloud = std::move(decoded).value();
  } else {
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) {
      return CorruptDataError("key frame: Draco decoding failed: " +
                              DracoMessage(decoded.status()));
    }
    cloud = std::move(decoded).value();
    mesh = static_cast<const draco::Mesh*>(cloud.get());
  }
  if (!cloud) return CorruptDataError("key frame: Draco returned no geometry");
  const uint32_t face_count = mesh ? mesh->num_faces() : 0;
  if ((expected_points >= 0 && cloud->num_points() != expected_points) ||
      face_count != expected_triangles) {
    return CorruptDataError("key frame: Draco stream has " + std::to_string(cloud->num_points()) +
                            " points and " + std::to_string(face_count) +
                            " triangles, the chunk header says " + std::to_string(expected_points) +
                            " and " + std::to_string(expected_triangles));
  }
  const draco::PointAttribute* pos = cloud->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (!pos || pos->num_components() != 3) {
    return CorruptDataError("key frame: Draco stream has no 3-component position attribute");
  }
  DracoArrays out;
  out.point_count = cloud->num_points();
  out.triangles.resize(face_count);
  for (uint32_t f = 0; f < face_count; ++f) {
    const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) {
      const uint32_t p = face[k].value();
      if (p >= out.point_count) {
        return CorruptDataError("key frame: Draco triangle " + std::to_string(f) +
                                " has point index " + std::to_string(p) + " out of range");
      }
      out.triangles[f][k] = static_cast<int32_t>(p);
    }
  }
  out.positions.resize(static_cast<size_t>(out.point_count) * 3);
  for (uint32_t p = 0; p < out.point_count; ++p) {
    const draco::AttributeValueIndex index = pos->mapped_index(draco::PointIndex(p));
    if (index.value() >= pos->size() ||
        !pos->ConvertValue<float, 3>(index, &out.positions[p * 3])) {
      return CorruptDataError("key frame: Draco position of point " + std::to_string(p) +
                              " is missing");
    }
  }
  const draco::PointAttribute* tag = cloud->GetNamedAttribute(draco::GeometryAttribute::GENERIC);
  if (tag && tag->num_components() == 1) {
    out.tags.resize(out.point_count);
    for (uint32_t p = 0; p < out.point_count; ++p) {
      const draco::AttributeValueIndex index = tag->mapped_index(draco::PointIndex(p));
      if (index.value() >= tag->size() || !tag->ConvertValue<int32_t, 1>(index, &out.tags[p])) {
        return CorruptDataError("key frame: Draco tag of point " + std::to_string(p) +
                                " is missing");
      }
    }
  }
  return out;
}

bool AppendDracoSymbols(std::span<const uint32_t> symbols, std::vector<uint8_t>& out) {
  if (symbols.empty()) return true;
  draco::EncoderBuffer buffer;
  if (!draco::EncodeSymbols(symbols.data(), static_cast<int>(symbols.size()), 1, nullptr,
                            &buffer)) {
    return false;
  }
  const auto* data = reinterpret_cast<const uint8_t*>(buffer.data());
  out.insert(out.end(), data, data + buffer.size());
  return true;
}

Status ReadDracoSymbolStreams(std::span<const uint8_t> bytes,
                              std::span<const DracoSymbolStream> streams) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size(),
              draco::kDracoMeshBitstreamVersion);
  for (const DracoSymbolStream& stream : streams) {
    stream.symbols->assign(stream.count, 0);
    if (stream.count == 0) continue;
    if (!draco::DecodeSymbols(static_cast<uint32_t>(stream.count), 1, &buffer,
                              stream.symbols->data())) {
      return CorruptDataError(std::string("key frame: cannot decode the ") + stream.name +
                              " stream");
    }
  }
  return Status::Ok();
}

}  // namespace famc
