// famc/widgets/core/encode_outcome.h: everything one finished re-encode of the inspector produced.
//
// Produced by EncodeController (famc/widgets/encode_controller.h) on a worker thread, then
// shared read-only between the InspectionSession and every view and dock: immutable once
// delivered, so any thread may read it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "famc/animation.h"
#include "famc/encoder.h"
#include "famc/metrics.h"
#include "famc/options.h"

namespace famc::widgets {

struct EncodeOutcome {
  EncoderOptions options;                    // as requested (threads as run)
  EncodeStats stats;                         // bytes, bpfv with/without key frame, chunks, clusters
  std::vector<uint8_t> bytes;                // the .famc stream
  std::shared_ptr<const Animation> decoded;  // Decode(bytes).animation
  std::vector<int32_t> partition;            // cluster id per vertex
  std::vector<float> own_weight;             // w0: the weight of each vertex's own cluster
  ErrorMeasures measures;                    // KG, STED (s, t), RMS/max vs the original
  VertexErrorMaps maps;                      // per-frame, per-vertex displacement / sigma / ted
  double decode_seconds = 0;                 // wall time of Decode(bytes)
  double measure_seconds = 0;                // wall time of AnalyzeError
  int64_t request_id = 0;                    // the requestEncode() call this answers
  double target_bpfv = 0;   // the rate-control target (whole file), 0 when options were fixed
  int rate_candidates = 0;  // encodes the rate control evaluated (0 without rate control)
};

}  // namespace famc::widgets
