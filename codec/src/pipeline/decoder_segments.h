// Decoding with access to each segment's intermediate results (the decoded cluster transforms and
// the skinning prediction), shared by famc::Decode and famc::DecodeParts (famc/stream_parts.h).
#pragma once

#include <cstdint>
#include <functional>
#include <span>

#include "famc/decoder.h"
#include "transforms/cluster_transforms.h"

namespace famc {

// Called once per block of frames (in frame order, on the calling thread) after they were written
// into `partial` (the result being built: info, partition, weights and the frames decoded so far
// are final): `first` is the block's first frame (>= 1), `transforms[f * K + c]` and
// `prediction` (frames * V * 3) cover frames [first, first + frames).
using SegmentObserver =
    std::function<void(const DecodedAnimation& partial, int32_t first, int32_t frames,
                       std::span<const Affine> transforms, std::span<const double> prediction)>;

// famc::Decode, calling `observer` (may be empty) for every block (segments then decode one
// after the other).
StatusOr<DecodedAnimation> DecodeObservingSegments(std::span<const uint8_t> bytes,
                                                   const DecoderOptions& options,
                                                   const SegmentObserver& observer);

}  // namespace famc
