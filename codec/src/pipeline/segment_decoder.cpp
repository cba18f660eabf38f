#include "pipeline/segment_decoder.h"

#include <algorithm>
#include <string>
#include <vector>

#include "bitstream/byte_io.h"
#include "core/thread_pool.h"
#include "entropy/cabac.h"
#include "residuals/residual_coder.h"
#include "transforms/barycentres.h"

namespace famc {

namespace {

constexpr int32_t kBlockFramesWithoutResiduals = 32;

// Payload of the TRNS/RESI chunk of segment `s` (after its segment-index varint).
StatusOr<std::span<const uint8_t>> SegmentChunk(const ContainerView& c, uint32_t tag, int32_t s) {
  for (const ChunkView& chunk : c.chunks) {
    if (chunk.tag != tag) continue;
    ByteReader r(chunk.payload, FourCCName(tag));
    FAMC_ASSIGN_OR_RETURN(const uint64_t index, r.GetVarint());
    if (index == static_cast<uint64_t>(s)) return chunk.payload.subspan(r.offset());
  }
  return CorruptDataError("missing chunk " + FourCCName(tag) + " of segment " + std::to_string(s));
}

Status Corrupt(uint32_t tag, int32_t s) {
  return CorruptDataError("chunk " + FourCCName(tag) + " of segment " + std::to_string(s) +
                          " is corrupt");
}

// a() on the calling thread and b() on a worker when threads allow, else one after the other.
template <typename A, typename B>
void RunBoth(int threads, A&& a, B&& b) {
  if (ResolveThreadCount(threads) < 2) {
    a();
    b();
    return;
  }
  ParallelFor(2, 2, [&](int64_t begin, int64_t end) {
    for (int64_t i = begin; i < end; ++i) i == 0 ? a() : b();
  });
}

// The transforms of the segment (frames x K): frame-to-frame DPCM or, format 2 with
// transform_ld, trajectory coding. Call CheckTransformSegmentSize first.
StatusOr<std::vector<Affine>> DecodeTransforms(const SegmentDecodeModel& model, int32_t s,
                                               std::span<const uint8_t> trns, int32_t frames,
                                               SegmentBlockCounts* counts) {
  const StreamHeader& h = model.header;
  TransformCodingParams tp{h.transform_step(), h.improvements.cross_product, h.cross_product_scale};
  if (h.transform_ld) {
    if (!model.trajectory_tools) return InternalError("trajectory coding without its tools");
    tp.block_frames = h.dct_block;
    tp.neighbour_contexts = h.neighbour_contexts;
    auto decoded =
        DecodeTrajectorySegment(trns, model.geometry, frames, tp, *model.trajectory_tools,
                                counts ? &counts->transform : nullptr);
    if (!decoded.ok())
      return CorruptDataError("chunk TRNS of segment " + std::to_string(s) + ": " +
                              decoded.status().message());
    return std::move(decoded).value();
  }
  BinDecoder decoder(trns);
  std::vector<Affine> transforms = DecodeTransformSegment(decoder, model.geometry, frames, tp);
  if (decoder.failed()) return Corrupt(kTagTransforms, s);
  return transforms;
}

// The skinning prediction of frames [first, first + frames) from their transforms, plus the
// frames' barycentres (barycentre removal).
void PredictBlock(const SegmentDecodeModel& model, std::span<const Affine> transforms,
                  int32_t first, int32_t frames, std::vector<double>& prediction, int threads) {
  prediction.resize(static_cast<size_t>(frames) * model.header.vertex_count * 3);
  model.predictor.Predict(transforms, frames, prediction, threads);
  if (model.header.barycentre_removal)
    AddBarycentres(prediction, model.header.vertex_count, first, frames, model.barycentres);
}

// Format 2. Every residual mode decodes block by block here: a block reads, besides its own
// frames, only the decoded residuals and the prediction of the frame before it, which
// ResidualSegmentDecoder keeps. The residual decoding is a closed loop with the reconstruction (the
// LD modes predict from decoded neighbours, kTemporal from the previous frame), so it cannot run
// ahead beside the transforms as format 1's levels do.
Status DecodeSegmentV2(const SegmentDecodeModel& model, int32_t s, std::span<const uint8_t> trns,
                       std::span<const uint8_t> resi, const BlockTarget& target, int threads,
                       const ProgressContext& progress, SegmentBlockCounts* counts) {
  const StreamHeader& h = model.header;
  const SegmentRange range = SegmentFrames(h, s);
  const int32_t k_count = h.cluster_count;
  const bool with_residuals = h.qr > 0;
  FAMC_ASSIGN_OR_RETURN(const std::vector<Affine> transforms,
                        DecodeTransforms(model, s, trns, range.count, counts));
  ResidualSegmentParams sp;
  sp.step = h.residual_step();
  sp.rounding = h.residual_rounding;
  sp.block_frames = with_residuals ? h.dct_block : kBlockFramesWithoutResiduals;
  sp.mode = h.residual_mode;
  sp.neighbour_contexts = h.neighbour_contexts;
  ResidualSegmentDecoder residuals(resi, h.vertex_count, range.count, sp, model.residual_tools);
  auto segment_error = [&](const Status& st) {
    return CorruptDataError("segment " + std::to_string(s) + ": " + st.message());
  };
  std::vector<double> prediction, decoded;
  for (int32_t b = 0; b < residuals.block_count(); ++b) {
    if (progress.cancelled()) return CancelledError("decoding cancelled");
    const int32_t first = range.first + b * sp.block_frames, n = residuals.block_frames(b);
    const std::span<const Affine> block_transforms =
        std::span<const Affine>(transforms)
            .subspan(static_cast<size_t>(b) * sp.block_frames * k_count,
                     static_cast<size_t>(n) * k_count);
    PredictBlock(model, block_transforms, first, n, prediction, threads);
    const std::span<float> dst = target.buffer(first, n);
    if (with_residuals) {
      decoded.resize(prediction.size());
      if (const Status st =
              residuals.DecodeBlock(prediction, decoded, counts ? &counts->residual : nullptr);
          !st.ok())
        return segment_error(st);
      ReconstructWithResiduals(prediction, decoded, dst);
    } else {
      ReconstructWithoutResiduals(prediction, dst);
    }
    FAMC_RETURN_IF_ERROR(target.done(first, n, block_transforms, prediction));
  }
  if (with_residuals)
    if (const Status st = residuals.Finish(); !st.ok()) return segment_error(st);
  return Status::Ok();
}

}  // namespace

SegmentRange SegmentFrames(const StreamHeader& h, int32_t segment) {
  const int32_t first = 1 + segment * h.segment_frames;
  return {first, std::min(h.segment_frames, h.frame_count - first)};
}

Status DecodeSegment(const SegmentDecodeModel& model, int32_t s, const BlockTarget& target,
                     int threads, const ProgressContext& progress, SegmentBlockCounts* counts) {
  const StreamHeader& h = model.header;
  const SegmentRange range = SegmentFrames(h, s);
  const int32_t k_count = h.cluster_count;
  const bool with_residuals = h.qr > 0;
  FAMC_ASSIGN_OR_RETURN(const auto trns, SegmentChunk(model.container, kTagTransforms, s));
  FAMC_RETURN_IF_ERROR(CheckTransformSegmentSize(s, range.count, k_count, trns.size(),
                                                 model.max_transforms_per_byte));
  std::span<const uint8_t> resi;
  if (with_residuals) {
    FAMC_ASSIGN_OR_RETURN(resi, SegmentChunk(model.container, kTagResiduals, s));
  }
  if (model.container.version >= 2)
    return DecodeSegmentV2(model, s, trns, resi, target, threads, progress, counts);
  // Format 1 (kDct or kTemporal, no format-2 tool). Its blocks are counted as the encoder
  // counts them: dct_block frames each, for both modes.
  if (with_residuals && counts)
    counts->residual[static_cast<int>(h.residual_mode)] +=
        (range.count + h.dct_block - 1) / h.dct_block;
  const TransformCodingParams tp{h.transform_step(), h.improvements.cross_product,
                                 h.cross_product_scale};
  const ResidualCodingParams rp{h.residual_step(), h.residual_mode, h.dct_block,
                                h.residual_rounding};
  const int32_t block_frames =
      with_residuals ? ResidualBlockFrames(rp) : kBlockFramesWithoutResiduals;
  const int32_t blocks = (range.count + block_frames - 1) / block_frames;
  auto frames_of = [&](int32_t b) {
    return std::min(block_frames, range.count - b * block_frames);
  };
  // Blocks whose levels are entropy-decoded together, beside the transforms (first window) and
  // before their prediction and reconstruction: all of them for kDct (its levels are compact:
  // only the coefficients up to each vector's last non-zero one), one for kTemporal (a level per
  // value).
  const int32_t window = rp.mode == ResidualMode::kDct ? blocks : 1;

  BinDecoder transform_decoder(trns);
  BinDecoder residual_decoder(resi);
  ResidualDecoder residuals(h.vertex_count, rp);
  std::vector<Affine> transforms;
  std::vector<double> prediction;
  std::vector<ResidualLevels> levels(with_residuals ? window : 0);
  for (int32_t w0 = 0; w0 < blocks; w0 += window) {
    const int32_t w1 = std::min(blocks, w0 + window);
    RunBoth(
        threads,
        [&] {
          if (w0 == 0)
            transforms = DecodeTransformSegment(transform_decoder, model.geometry, range.count, tp);
        },
        [&] {
          for (int32_t b = w0; with_residuals && b < w1; ++b)
            residuals.DecodeBlock(residual_decoder, frames_of(b), levels[b - w0]);
        });
    if (transform_decoder.failed()) return Corrupt(kTagTransforms, s);
    if (with_residuals && residual_decoder.failed()) return Corrupt(kTagResiduals, s);
    for (int32_t b = w0; b < w1; ++b) {
      if (progress.cancelled()) return CancelledError("decoding cancelled");
      const int32_t first = range.first + b * block_frames, n = frames_of(b);
      const std::span<const Affine> block_transforms =
          std::span<const Affine>(transforms)
              .subspan(static_cast<size_t>(b) * block_frames * k_count,
                       static_cast<size_t>(n) * k_count);
      PredictBlock(model, block_transforms, first, n, prediction, threads);
      const std::span<float> dst = target.buffer(first, n);
      if (with_residuals)
        residuals.Reconstruct(levels[b - w0], prediction, dst, threads);
      else
        ReconstructWithoutResiduals(prediction, dst);
      FAMC_RETURN_IF_ERROR(target.done(first, n, block_transforms, prediction));
    }
  }
  return Status::Ok();
}

}  // namespace famc
