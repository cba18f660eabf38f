#include "bench_point.h"

#include <utility>

#include "famc/metrics.h"

namespace famc::bench {

Status FinishPoint(const Animation& original, std::vector<float> decoded_positions, uint64_t bytes,
                   BenchPoint& point) {
  Animation decoded;
  decoded.vertex_count = original.vertex_count;
  decoded.frame_count = original.frame_count;
  decoded.triangles = original.triangles;
  decoded.frame_rate = original.frame_rate;
  decoded.positions = std::move(decoded_positions);
  auto measured = MeasureError(original, decoded);
  if (!measured.ok()) return measured.status();
  point.vertices = original.vertex_count;
  point.frames = original.frame_count;
  point.bytes = bytes;
  point.bpfv = BitsPerFrameVertex(bytes, original.vertex_count, original.frame_count);
  point.kg = measured->kg;
  point.sted = measured->sted;
  point.sted_s = measured->sted_s;
  point.sted_t = measured->sted_t;
  return Status::Ok();
}

}  // namespace famc::bench
