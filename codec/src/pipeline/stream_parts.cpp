#include "famc/stream_parts.h"

#include <string>

#include "core/out_of_memory.h"
#include "pipeline/decoder_segments.h"
#include "transforms/cluster_transforms.h"
#include "weights/skinning_prediction.h"

namespace famc {
namespace {

void StoreTransform(const Affine& a, float* dst) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) dst[r * 4 + c] = static_cast<float>(a.l[r * 3 + c]);
    dst[r * 4 + 3] = static_cast<float>(a.t[r]);
  }
}

Affine LoadTransform(const float* src) {
  Affine a;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.l[r * 3 + c] = src[r * 4 + c];
    a.t[r] = src[r * 4 + 3];
  }
  return a;
}

void StoreTransforms(std::span<const Affine> transforms, int32_t first, DecodedParts& parts) {
  float* dst =
      parts.transforms.data() + static_cast<size_t>(first) * parts.cluster_count * kTransformFloats;
  for (const Affine& a : transforms) {
    StoreTransform(a, dst);
    dst += kTransformFloats;
  }
}

// residual = decoded - prediction over frames [first, first + frames).
void StoreResiduals(const Animation& anim, int32_t first, int32_t frames,
                    std::span<const double> prediction, DecodedParts& parts) {
  const size_t offset = static_cast<size_t>(first) * anim.vertex_count * 3;
  const size_t count = static_cast<size_t>(frames) * anim.vertex_count * 3;
  for (size_t i = 0; i < count; ++i)
    parts.residuals[offset + i] = static_cast<float>(anim.positions[offset + i] - prediction[i]);
}

// Barycentre removal (format 2): the decoder applies A = [L | t] around the barycentres,
// y = L (x - ĝ_0) + t + ĝ_f. The parts hold the same map on the key frame itself,
// [L | t - L ĝ_0 + ĝ_f], rounded to the stored floats, and residuals against the prediction from
// those (a weight sum other than 1 scales ĝ_f too), so that prediction + residual is the decoded
// frame up to float rounding.
void StoreCentredBlock(const DecodedAnimation& partial, int32_t first, int32_t frames,
                       std::span<const Affine> transforms, DecodedParts& parts) {
  const int32_t k_count = parts.cluster_count;
  const std::vector<double>& g = partial.barycentres;
  std::vector<Affine> moved(transforms.size());
  float stored[kTransformFloats];
  for (int32_t f = 0; f < frames; ++f)
    for (int32_t c = 0; c < k_count; ++c) {
      const size_t i = static_cast<size_t>(f) * k_count + c;
      Affine a = transforms[i];
      for (int r = 0; r < 3; ++r) {
        const double l_g0 = (a.l[r * 3] * g[0] + a.l[r * 3 + 1] * g[1]) + a.l[r * 3 + 2] * g[2];
        a.t[r] = a.t[r] - l_g0 + g[static_cast<size_t>(first + f) * 3 + r];
      }
      StoreTransform(a, stored);
      moved[i] = LoadTransform(stored);
    }
  StoreTransforms(moved, first, parts);
  std::vector<double> prediction(static_cast<size_t>(frames) * parts.vertex_count * 3);
  PredictFrames(partial.animation.frame(0), partial.weights, moved, k_count, frames, prediction, 1);
  StoreResiduals(partial.animation, first, frames, prediction, parts);
}

void AllocateParts(const DecodedAnimation& partial, DecodedParts& parts) {
  parts.vertex_count = partial.animation.vertex_count;
  parts.frame_count = partial.animation.frame_count;
  parts.cluster_count = partial.info.cluster_count;
  parts.transforms.assign(
      static_cast<size_t>(parts.frame_count) * parts.cluster_count * kTransformFloats, 0.0f);
  parts.residuals.assign(static_cast<size_t>(parts.frame_count) * parts.vertex_count * 3, 0.0f);
}

StatusOr<DecodedParts> DecodePartsUnguarded(std::span<const uint8_t> bytes,
                                            const DecoderOptions& options) {
  DecodedParts parts;
  bool allocated = false;
  // Runs only after the header and counts were validated against the limits.
  auto observer = [&](const DecodedAnimation& partial, int32_t first, int32_t frames,
                      std::span<const Affine> transforms, std::span<const double> prediction) {
    if (!allocated) {
      AllocateParts(partial, parts);
      allocated = true;
    }
    if (!partial.barycentres.empty()) {
      StoreCentredBlock(partial, first, frames, transforms, parts);
      return;
    }
    StoreTransforms(transforms, first, parts);
    StoreResiduals(partial.animation, first, frames, prediction, parts);
  };
  FAMC_ASSIGN_OR_RETURN(DecodedAnimation decoded,
                        DecodeObservingSegments(bytes, options, observer));
  if (!allocated) AllocateParts(decoded, parts);
  Animation& anim = decoded.animation;
  parts.info = decoded.info;
  parts.frame_rate = anim.frame_rate;
  parts.key_frame.assign(anim.positions.begin(),
                         anim.positions.begin() + static_cast<ptrdiff_t>(anim.vertex_count) * 3);
  parts.triangles = std::move(anim.triangles);
  parts.partition = std::move(decoded.partition);
  parts.weights = std::move(decoded.weights);

  // Frame 0: identity transforms; its residual corrects weights that do not sum to one.
  const std::vector<Affine> identities(parts.cluster_count);
  if (parts.frame_count > 0) {
    StoreTransforms(identities, 0, parts);
    std::vector<double> prediction(static_cast<size_t>(parts.vertex_count) * 3);
    PredictFrames(parts.key_frame, parts.weights, identities, parts.cluster_count, 1, prediction,
                  1);
    StoreResiduals(anim, 0, 1, prediction, parts);
  }
  return parts;
}

}  // namespace

StatusOr<DecodedParts> DecodeParts(std::span<const uint8_t> bytes, const DecoderOptions& options) {
  return ReturnOutOfMemoryAsError("decoding the stream's parts",
                                  [&] { return DecodePartsUnguarded(bytes, options); });
}

Status ReconstructFrameOnCpu(const DecodedParts& parts, int32_t frame, std::span<float> out,
                             std::vector<double>& scratch) {
  if (frame < 0 || frame >= parts.frame_count)
    return InvalidArgumentError("frame " + std::to_string(frame) + " is outside 0.." +
                                std::to_string(parts.frame_count - 1));
  const size_t n = static_cast<size_t>(parts.vertex_count) * 3;
  if (out.size() != n)
    return InvalidArgumentError("output has " + std::to_string(out.size()) + " floats, expected " +
                                std::to_string(n));
  std::vector<Affine> transforms(parts.cluster_count);
  const std::span<const float> stored = parts.frame_transforms(frame);
  for (int32_t c = 0; c < parts.cluster_count; ++c)
    transforms[c] = LoadTransform(stored.data() + static_cast<size_t>(c) * kTransformFloats);
  scratch.resize(n);
  PredictFrames(parts.key_frame, parts.weights, transforms, parts.cluster_count, 1, scratch, 1);
  const std::span<const float> residual = parts.frame_residuals(frame);
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(scratch[i] + residual[i]);
  return Status::Ok();
}

}  // namespace famc
