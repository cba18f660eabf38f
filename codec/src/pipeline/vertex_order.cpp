#include "famc/vertex_order.h"

#include <algorithm>
#include <cstring>

#include "keyframe/keyframe_codec.h"

namespace famc {

Animation ToCodecOrder(const Animation& input, std::span<const int32_t> input_of_coded,
                       std::span<const Triangle> coded_triangles) {
  Animation out = input;
  out.triangles.assign(coded_triangles.begin(), coded_triangles.end());
  const size_t v = static_cast<size_t>(input.vertex_count);
  for (int32_t f = 0; f < input.frame_count; ++f) {
    const float* from = input.positions.data() + f * v * 3;
    float* to = out.positions.data() + f * v * 3;
    for (size_t d = 0; d < v; ++d)
      std::memcpy(to + d * 3, from + static_cast<size_t>(input_of_coded[d]) * 3, sizeof(float) * 3);
  }
  return out;
}

Animation ToInputOrder(const Animation& coded, std::span<const int32_t> input_of_coded,
                       std::span<const Triangle> input_triangles) {
  Animation out = coded;
  out.triangles.assign(input_triangles.begin(), input_triangles.end());
  const size_t v = static_cast<size_t>(coded.vertex_count);
  for (int32_t f = 0; f < coded.frame_count; ++f) {
    const float* from = coded.positions.data() + f * v * 3;
    float* to = out.positions.data() + f * v * 3;
    for (size_t d = 0; d < v; ++d)
      std::memcpy(to + static_cast<size_t>(input_of_coded[d]) * 3, from + d * 3, sizeof(float) * 3);
  }
  return out;
}

std::vector<int32_t> ToInputOrder(std::span<const int32_t> per_coded_vertex,
                                  std::span<const int32_t> input_of_coded) {
  std::vector<int32_t> out(per_coded_vertex.size());
  for (size_t d = 0; d < per_coded_vertex.size(); ++d) out[input_of_coded[d]] = per_coded_vertex[d];
  return out;
}

VertexWeights ToInputOrder(const VertexWeights& weights, std::span<const int32_t> input_of_coded) {
  const size_t v = input_of_coded.size();
  std::vector<int32_t> coded_of_input(v);
  for (size_t d = 0; d < v; ++d) coded_of_input[input_of_coded[d]] = static_cast<int32_t>(d);
  VertexWeights out;
  out.offset.assign(v + 1, 0);
  for (size_t i = 0; i < v; ++i) {
    const int32_t d = coded_of_input[i];
    const int32_t begin = weights.offset[d], end = weights.offset[d + 1];
    out.cluster.insert(out.cluster.end(), weights.cluster.begin() + begin,
                       weights.cluster.begin() + end);
    out.weight.insert(out.weight.end(), weights.weight.begin() + begin,
                      weights.weight.begin() + end);
    out.offset[i + 1] = static_cast<int32_t>(out.cluster.size());
  }
  return out;
}

StatusOr<CodecOrder> ComputeCodecOrder(const Animation& original) {
  if (original.frame_count < 1) return InvalidArgumentError("codec order: no frame");
  KeyFrameOptions options;
  options.codec_order = true;
  FAMC_ASSIGN_OR_RETURN(
      KeyFrameEncoding key,
      EncodeKeyFrame(original.vertex_count, original.triangles, original.frame(0), options));
  if (key.variant != KeyFrameVariant::kCodecOrder)
    return UnsupportedError("codec order: the codec keeps the input's order for this mesh");
  return CodecOrder{std::move(key.input_of_coded), std::move(key.coded_triangles)};
}

namespace {

// Each triangle rotated to start at its smallest index (orientation kept), the list sorted.
std::vector<Triangle> CanonicalTriangleSet(std::span<const Triangle> triangles) {
  std::vector<Triangle> out(triangles.begin(), triangles.end());
  for (Triangle& t : out) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

bool SameTriangleSet(std::span<const Triangle> a, std::span<const Triangle> b) {
  return a.size() == b.size() && CanonicalTriangleSet(a) == CanonicalTriangleSet(b);
}

StatusOr<Animation> AlignToOriginal(const Animation& original, const Animation& decoded) {
  if (decoded.vertex_count != original.vertex_count)
    return InvalidArgumentError("the decoded animation has " +
                                std::to_string(decoded.vertex_count) + " vertices, the original " +
                                std::to_string(original.vertex_count));
  if (decoded.triangles == original.triangles) return decoded;
  if (SameTriangleSet(decoded.triangles, original.triangles)) {  // `--triangle-order codec`
    Animation aligned = decoded;
    aligned.triangles = original.triangles;
    return aligned;
  }
  auto order = ComputeCodecOrder(original);
  if (!order.ok() || order->triangles != decoded.triangles) {
    return InvalidArgumentError(
        "the decoded connectivity is neither the original's nor the codec's order of it");
  }
  return ToInputOrder(decoded, order->input_of_coded, original.triangles);
}

}  // namespace famc
