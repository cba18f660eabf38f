#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "adapters.h"
#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/encoder_buffer.h"
#include "draco/mesh/mesh.h"

namespace famc::bench {
namespace {

// Point i = vertex i, identity attribute mapping, no deduplication.
std::unique_ptr<draco::Mesh> BuildMesh(const Animation& animation, int32_t frame) {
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

// Decoded points in Draco's order: positions, 3 per point.
Status DecodeMesh(const std::vector<uint8_t>& bytes, std::vector<float>& positions) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) return InternalError(std::string("draco: ") + decoded.status().error_msg());
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  const draco::PointAttribute* pos = mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (!pos) return InternalError("draco: decoded mesh has no positions");
  positions.resize(size_t(mesh->num_points()) * 3);
  for (uint32_t p = 0; p < mesh->num_points(); ++p)
    pos->ConvertValue<float, 3>(pos->mapped_index(draco::PointIndex(p)), &positions[p * 3]);
  return Status::Ok();
}

// Edgebreaker's point order depends only on the connectivity, not on the positions or their
// quantisation. Learn the map decoded point -> input vertex once: decode frames 0 and F/2 at
// kMapBits and match each point to the input vertex nearest in (frame 0, frame F/2) positions
// (two frames so that vertices that coincide in one frame are told apart). An extra index
// attribute would be simpler but changes Draco's traversal.
constexpr int kMapBits = 20;

StatusOr<std::vector<int32_t>> LearnPointMap(const Animation& animation) {
  const int32_t mid = animation.frame_count / 2;
  std::vector<float> first, second;
  for (int32_t f : {0, mid}) {
    FAMC_ASSIGN_OR_RETURN(const auto bytes, EncodeMesh(*BuildMesh(animation, f),
                                                       DracoMethod::kEdgebreaker, kMapBits));
    FAMC_RETURN_IF_ERROR(DecodeMesh(bytes, f == 0 ? first : second));
  }
  if (first.size() != second.size())
    return InternalError("draco: edgebreaker point count differs between frames");
  const size_t points = first.size() / 3;
  // Input vertices sorted by x of frame 0: candidates for a point lie in a narrow x window.
  std::vector<int32_t> by_x(animation.vertex_count);
  for (int32_t v = 0; v < animation.vertex_count; ++v) by_x[v] = v;
  std::sort(by_x.begin(), by_x.end(), [&](int32_t a, int32_t b) {
    return animation.position(0, a)[0] < animation.position(0, b)[0];
  });
  const double tolerance =
      2.0 *
      std::max(FrameBoundingBoxDiagonal(animation, 0), FrameBoundingBoxDiagonal(animation, mid)) /
      double((1 << kMapBits) - 1);
  std::vector<int32_t> map(points, -1);
  for (size_t p = 0; p < points; ++p) {
    const float x = first[p * 3];
    auto it = std::lower_bound(by_x.begin(), by_x.end(), x - tolerance, [&](int32_t v, double t) {
      return animation.position(0, v)[0] < t;
    });
    double best = tolerance * tolerance * 6;
    for (; it != by_x.end() && animation.position(0, *it)[0] <= x + tolerance; ++it) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double d0 = first[p * 3 + a] - animation.position(0, *it)[a];
        const double d1 = second[p * 3 + a] - animation.position(mid, *it)[a];
        d2 += d0 * d0 + d1 * d1;
      }
      if (d2 < best) best = d2, map[p] = *it;
    }
    if (map[p] < 0)
      return InternalError("draco: edgebreaker point " + std::to_string(p) +
                           " matches no input vertex");
  }
  return map;
}

// Checks the map on the stream actually used (frame 0 at `bits`).
Status CheckPointMap(const Animation& animation, const std::vector<int32_t>& map, int bits) {
  FAMC_ASSIGN_OR_RETURN(const auto bytes,
                        EncodeMesh(*BuildMesh(animation, 0), DracoMethod::kEdgebreaker, bits));
  std::vector<float> positions;
  FAMC_RETURN_IF_ERROR(DecodeMesh(bytes, positions));
  if (positions.size() != map.size() * 3)
    return InternalError("draco: edgebreaker point count depends on the quantisation");
  const double tolerance =
      2.0 * FrameBoundingBoxDiagonal(animation, 0) / double((uint64_t{1} << bits) - 1);
  for (size_t p = 0; p < map.size(); ++p)
    for (int a = 0; a < 3; ++a)
      if (std::abs(positions[p * 3 + a] - animation.position(0, map[p])[a]) > tolerance)
        return InternalError("draco: edgebreaker order depends on the quantisation (point " +
                             std::to_string(p) + ", " + std::to_string(bits) + " bits)");
  return Status::Ok();
}

}  // namespace

StatusOr<std::vector<BenchPoint>> RunDraco(const Animation& animation, DracoMethod method,
                                           const SweepConfig& config) {
  const std::string codec =
      method == DracoMethod::kSequential ? "draco-sequential" : "draco-edgebreaker";
  const size_t n = size_t(animation.vertex_count) * 3;
  std::vector<int32_t> map;
  if (method == DracoMethod::kEdgebreaker) {
    FAMC_ASSIGN_OR_RETURN(map, LearnPointMap(animation));
  }
  std::vector<BenchPoint> points;
  for (int bits : config.draco_bits) {
    if (bits < 1 || bits > 24) return InvalidArgumentError(codec + ": bits must be 1..24");
    if (method == DracoMethod::kEdgebreaker) {
      FAMC_RETURN_IF_ERROR(CheckPointMap(animation, map, bits));
    }
    BenchPoint point;
    std::vector<std::vector<uint8_t>> frames(animation.frame_count);
    Status status;
    point.encode_seconds = FastestOf(
        [&] {
          Stopwatch watch;
          for (int32_t f = 0; f < animation.frame_count && status.ok(); ++f) {
            auto encoded = EncodeMesh(*BuildMesh(animation, f), method, bits);
            if (!encoded.ok())
              status = encoded.status();
            else
              frames[f] = std::move(encoded).value();
          }
          return watch.Seconds();
        },
        config.min_timing_seconds, config.max_timing_repeats);
    FAMC_RETURN_IF_ERROR(status);
    std::vector<float> decoded(n * animation.frame_count), points_xyz;
    point.decode_seconds = FastestOf(
        [&] {
          Stopwatch watch;
          for (int32_t f = 0; f < animation.frame_count && status.ok(); ++f) {
            status = DecodeMesh(frames[f], points_xyz);
            float* out = decoded.data() + f * n;
            if (method == DracoMethod::kSequential) {
              if (points_xyz.size() != n)
                status = InternalError("draco: point count changed");
              else
                std::copy(points_xyz.begin(), points_xyz.end(), out);
            } else {
              if (points_xyz.size() != map.size() * 3)
                status = InternalError("draco: point count changed");
              else
                for (size_t p = 0; p < map.size(); ++p)
                  for (int a = 0; a < 3; ++a) out[map[p] * 3 + a] = points_xyz[p * 3 + a];
            }
          }
          return watch.Seconds();
        },
        config.min_timing_seconds, config.max_timing_repeats);
    FAMC_RETURN_IF_ERROR(status.WithContext(codec + " bits=" + std::to_string(bits)));
    uint64_t bytes = 0;
    for (const auto& f : frames) bytes += f.size() + 4;  // + a length per frame file
    point.sequence = animation.name;
    point.codec = codec;
    point.setting = "bits=" + std::to_string(bits);
    FAMC_RETURN_IF_ERROR(FinishPoint(animation, std::move(decoded), bytes, point));
    points.push_back(point);
  }
  return points;
}

}  // namespace famc::bench
