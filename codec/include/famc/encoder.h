// famc/encoder.h: encoding animations to .famc streams.
//
// Encoder is staged (docs/DESIGN.md 4.8): key frame -> segmentation -> transforms -> weights ->
// residuals -> container. Each stage's result is cached by the options it depends on, so a call
// that changes only `qr` re-runs only the residual stage and the container. An Encoder is not
// thread-safe: make one Encode call at a time (cancel through the ProgressContext's token from
// any thread). The output is deterministic: same animation and options give the same bytes,
// whatever the thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/decoder.h"
#include "famc/options.h"
#include "famc/progress.h"
#include "famc/status.h"

namespace famc {

// Wall time of each stage of one Encode call, in seconds; 0 for a stage taken from the cache.
struct StageSeconds {
  double key_frame = 0, segmentation = 0, transforms = 0, weights = 0, residuals = 0, container = 0;
};

struct EncodeStats {
  uint64_t bytes = 0;
  double bpfv = 0;         // 8 * bytes / (V * F), whole file
  double bpfv_no_key = 0;  // the same without the key-frame chunk
  ChunkBytes chunk_bytes;
  KeyFrameInfo key_frame;  // the key-frame chunk's coding and parts (as famc info reads them)
  int32_t clusters = 0;
  ResidualBlockCounts residual_blocks{};   // residual blocks coded by each mode
  ResidualBlockCounts transform_blocks{};  // control-point blocks by mode (transform_ld)
  double seconds = 0;                      // wall time of this Encode call
  StageSeconds stage_seconds;
};

// Which stages the last Encode call ran (false: taken from the cache).
struct StageRuns {
  bool key_frame = false, segmentation = false, transforms = false, weights = false,
       residuals = false;
};

struct EncodeResult {
  std::vector<uint8_t> bytes;  // the .famc stream
  EncodeStats stats;
  // The encoder's own reconstruction (closed loop): bit-identical to Decode(bytes).animation,
  // always in the input's vertex order and with its triangle list (in codec order, Decode
  // returns the same vertices renumbered: decoded vertex d is input vertex input_of_coded[d];
  // with triangle_order = kCodec it returns the same triangles in Draco's order).
  Animation reconstruction;
  // What Decode(bytes) gives too (in the input's vertex order as above): the cluster id per
  // vertex and the decoded skinning weights.
  std::vector<int32_t> partition;
  VertexWeights weights;
  // Codec order only (EncoderOptions::vertex_order = kCodec and the codec could apply it): the
  // input vertex of each decoded vertex; empty when the stream keeps the input's order.
  std::vector<int32_t> input_of_coded;
};

// What an Encoder keeps between two encodes. It always keeps each stage's result (a change of an
// option re-runs only the stage that uses it and the ones after it).
enum class EncoderCaching {
  // Also the skinning prediction of every frame (8 bytes per vertex coordinate and frame) when it
  // needs at most kPredictionCacheBytes, so that a change of qr alone codes the residuals without
  // predicting again.
  kInteractive,
  // The least memory: the prediction is computed a block of frames at a time, and Encode moves
  // the reconstruction into its result instead of copying it (the next Encode codes the
  // residuals again). For one encode of a large animation.
  kOneShot,
};
inline constexpr int64_t kPredictionCacheBytes = int64_t{256} << 20;

class Encoder {
 public:
  // Takes shared ownership of the animation (it must not change while the Encoder lives).
  explicit Encoder(std::shared_ptr<const Animation> animation,
                   EncoderCaching caching = EncoderCaching::kInteractive);
  ~Encoder();
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;

  StatusOr<EncodeResult> Encode(const EncoderOptions& options,
                                const ProgressContext& progress = {});
  const StageRuns& last_runs() const;
  const Animation& animation() const;

 private:
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

// One-shot convenience: validates the animation, encodes, returns the stream and stats. Uses
// EncoderCaching::kOneShot and does not copy `animation`: peak memory is about the animation, its
// reconstruction (4 bytes per coordinate each) and one block of frames of prediction.
StatusOr<EncodeResult> EncodeAnimation(const Animation& animation, const EncoderOptions& options,
                                       const ProgressContext& progress = {});

}  // namespace famc
