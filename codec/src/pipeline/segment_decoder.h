// Decoding one segment of a .famc stream block by block (internal header).
//
// Format 1: the cluster transforms and the residual levels (entropy decoding, sequential: the two
// run side by side on two threads, they read different chunks), then per block of frames the
// skinning prediction and the reconstruction (spread over the threads). Memory: one block of
// prediction, and the levels of the segment (kDct: its coded coefficients only) or of one block
// (kTemporal).
//
// Format 2: the cluster transforms (frame-to-frame DPCM or trajectory coding), then per block of
// frames the skinning prediction (plus the barycentres), the residual block in whichever mode the
// block was coded (its entropy decoding and reconstruction are one closed loop: the LD modes
// predict from decoded neighbours), and the reconstruction. Every mode decodes block by block
// (ResidualSegmentDecoder keeps the previous block's last frame, the only earlier frame a block
// reads). Memory: one block of prediction and residuals, plus one frame.
#pragma once

#include <cstdint>
#include <functional>
#include <span>

#include "bitstream/container.h"
#include "bitstream/stream_format.h"
#include "famc/decoder.h"
#include "famc/progress.h"
#include "famc/status.h"
#include "residuals/residual_segment.h"
#include "transforms/cluster_transforms.h"
#include "transforms/trajectory_coder.h"
#include "weights/skinning_prediction.h"

namespace famc {

// What every segment's decoding reads (shared, read-only).
struct SegmentDecodeModel {
  const StreamHeader& header;
  const ContainerView& container;
  const ClusterGeometry& geometry;
  const SkinningPredictor& predictor;  // over the fitted key frame (centred: barycentre removal)
  int64_t max_transforms_per_byte;     // Limits::max_transforms_per_byte
  // Format 2: the LD tools when the stream's residual mode may use them (else null, and a block
  // in an LD-ordered mode is an error), the trajectory tools when header.transform_ld, and the
  // decoded barycentres (F x 3) when header.barycentre_removal (else empty).
  const ResidualTools* residual_tools = nullptr;
  const TrajectoryTools* trajectory_tools = nullptr;
  std::span<const double> barycentres = {};
};

// Blocks per coded mode of one segment (format 2).
struct SegmentBlockCounts {
  ResidualBlockCounts residual{};
  ResidualBlockCounts transform{};
};

// Frames of segment s: [first, first + count).
struct SegmentRange {
  int32_t first = 0;
  int32_t count = 0;
};
SegmentRange SegmentFrames(const StreamHeader& header, int32_t segment);

// Where a block's frames go: `buffer(first, frames)` gives the frames * V * 3 floats to write
// frames [first, first + frames) into; `done(first, frames, transforms, prediction)` is called
// once they are written (transforms[f * K + c] and prediction, frames * V * 3, of those frames),
// on the calling thread, in frame order. An error from `done` stops the decoding.
struct BlockTarget {
  std::function<std::span<float>(int32_t first, int32_t frames)> buffer;
  std::function<Status(int32_t first, int32_t frames, std::span<const Affine> transforms,
                       std::span<const double> prediction)>
      done;
};

// Errors: kCorruptData naming the chunk (TRNS / RESI of the segment, missing or corrupt; format 2:
// the block and its mode), kResourceExhausted for a TRNS too small for the transforms it would
// allocate (CheckTransformSegmentSize), kCancelled (progress.cancelled(), checked between
// blocks), or the error of target.done. Progress is not reported here (the caller knows the whole
// decode). `counts` (may be null) is incremented by the segment's blocks per mode.
Status DecodeSegment(const SegmentDecodeModel& model, int32_t segment, const BlockTarget& target,
                     int threads, const ProgressContext& progress,
                     SegmentBlockCounts* counts = nullptr);

}  // namespace famc
