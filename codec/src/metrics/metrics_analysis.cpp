#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/thread_pool.h"
#include "famc/metrics.h"
#include "famc/vertex_order.h"
#include "metrics/metrics_internal.h"

namespace famc {

namespace {
Status CheckOptions(const MeasureOptions& options) {
  if (!(options.sted_dt > 0) || !std::isfinite(options.sted_dt))
    return InvalidArgumentError("MeasureOptions.sted_dt must be a finite value > 0, got " +
                                std::to_string(options.sted_dt));
  if (!(options.sted_c >= 0) || !std::isfinite(options.sted_c))
    return InvalidArgumentError("MeasureOptions.sted_c must be a finite value >= 0, got " +
                                std::to_string(options.sted_c));
  if (options.sted_speed_window < 1)
    return InvalidArgumentError("MeasureOptions.sted_speed_window must be >= 1, got " +
                                std::to_string(options.sted_speed_window));
  return Status::Ok();
}

// Frames per work item of AnalyzeError; each item restarts the temporal window (about
// sted_speed_window frames of extra work).
constexpr int32_t kFramesPerChunk = 32;

struct FrameSums {
  metrics_internal::FrameDisplacementSums displacement;
  double sigma = 0;  // sum of sigma_v
  double ted = 0;    // sum of ted(f, v); 0 at frame 0
};

double RelativeFrameKg(double squared_error, double centred_squared) {
  if (centred_squared > 0) return 100.0 * std::sqrt(squared_error / centred_squared);
  return squared_error > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}
}  // namespace

Status CheckComparable(const Animation& original, const Animation& decoded) {
  if (Status s = original.Validate(); !s.ok()) return s.WithContext("original animation");
  if (Status s = decoded.Validate(); !s.ok()) return s.WithContext("decoded animation");
  if (original.vertex_count != decoded.vertex_count)
    return InvalidArgumentError("vertex count differs: original has " +
                                std::to_string(original.vertex_count) + ", decoded has " +
                                std::to_string(decoded.vertex_count));
  if (original.frame_count != decoded.frame_count)
    return InvalidArgumentError("frame count differs: original has " +
                                std::to_string(original.frame_count) + ", decoded has " +
                                std::to_string(decoded.frame_count));
  if (original.triangles.size() != decoded.triangles.size())
    return InvalidArgumentError(
        "connectivity differs: original has " + std::to_string(original.triangles.size()) +
        " triangles, decoded has " + std::to_string(decoded.triangles.size()));
  // A decode with `--triangle-order codec` lists the same triangles in another order.
  if (original.triangles != decoded.triangles &&
      !SameTriangleSet(original.triangles, decoded.triangles)) {
    for (size_t t = 0; t < original.triangles.size(); ++t) {
      if (original.triangles[t] != decoded.triangles[t])
        return InvalidArgumentError("connectivity differs at triangle " + std::to_string(t));
    }
  }
  return Status::Ok();
}

StatusOr<ErrorAnalysis> AnalyzeError(const Animation& original, const Animation& decoded,
                                     const MeasureOptions& options, bool with_frames,
                                     bool with_maps) {
  FAMC_RETURN_IF_ERROR(CheckOptions(options));
  FAMC_RETURN_IF_ERROR(CheckComparable(original, decoded));
  const int32_t frames = original.frame_count;
  const int32_t vertices = original.vertex_count;
  if (frames == 0 || vertices == 0)
    return InvalidArgumentError("the original animation has no frames or no vertices");

  ErrorAnalysis result;
  ErrorMeasures& m = result.measures;
  m.bbox_diagonal = BoundingBoxDiagonal(original);
  if (!(m.bbox_diagonal > 0))
    return InvalidArgumentError("the original animation's bounding box is a single point");
  m.d_max = PointSetDiameter(original.frame(0));
  if (!(m.d_max > 0))
    return InvalidArgumentError(
        "all vertices of the original's frame 0 coincide (STED's d_max is 0)");

  const size_t per_frame = static_cast<size_t>(vertices);
  if (with_frames) result.frames.resize(frames);
  VertexErrorMaps& maps = result.maps;
  if (with_maps) {
    maps.frame_count = frames;
    maps.vertex_count = vertices;
    maps.displacement.assign(per_frame * frames, 0.0f);
    maps.local_sted.assign(per_frame * frames, 0.0f);
    maps.temporal_ted.assign(per_frame * frames, 0.0f);
  }

  const double inv_diagonal = 1.0 / m.bbox_diagonal;
  // Frames are measured in fixed chunks (each with its own temporal window, started afresh), the
  // chunks spread over the threads; the per-frame sums are then added in frame order, so the
  // result does not depend on the thread count.
  std::vector<FrameSums> sums(static_cast<size_t>(frames));
  const int64_t chunks = (frames + kFramesPerChunk - 1) / kFramesPerChunk;
  ParallelFor(chunks, options.threads, [&](int64_t c0, int64_t c1) {
    metrics_internal::SpatialSted spatial(vertices, original.triangles);
    for (int64_t c = c0; c < c1; ++c) {
      metrics_internal::TemporalSted temporal(original, decoded, m.d_max, options);
      const int32_t first = static_cast<int32_t>(c * kFramesPerChunk);
      const int32_t last = std::min<int32_t>(frames, first + kFramesPerChunk);
      for (int32_t f = first; f < last; ++f) {
        const size_t offset = per_frame * f;
        FrameSums& s = sums[f];
        s.displacement = metrics_internal::SumFrameDisplacement(
            original.position(f, 0), decoded.position(f, 0), vertices, inv_diagonal,
            with_maps ? &maps.displacement[offset] : nullptr);
        s.sigma = spatial.Frame(original.position(f, 0), decoded.position(f, 0),
                                with_maps ? &maps.local_sted[offset] : nullptr);
        if (f >= 1) s.ted = temporal.Frame(f, with_maps ? &maps.temporal_ted[offset] : nullptr);
      }
    }
  });
  double squared_error = 0, centred_squared = 0, max_squared = 0;
  double sigma_sum = 0, ted_sum = 0;
  for (int32_t f = 0; f < frames; ++f) {
    const FrameSums& s = sums[f];
    squared_error += s.displacement.squared_error;
    centred_squared += s.displacement.centred_squared;
    max_squared = std::max(max_squared, s.displacement.max_squared_distance);
    sigma_sum += s.sigma;
    ted_sum += s.ted;
    if (with_frames) {
      FrameError& fe = result.frames[f];
      fe.kg = RelativeFrameKg(s.displacement.squared_error, s.displacement.centred_squared);
      fe.rms = std::sqrt(s.displacement.squared_error / vertices) * inv_diagonal;
      fe.max = std::sqrt(s.displacement.max_squared_distance) * inv_diagonal;
      fe.sted_s = s.sigma / vertices;
    }
  }
  if (!(centred_squared > 0))
    return InvalidArgumentError(
        "every frame of the original collapses to its centroid (KG is undefined)");
  m.kg = 100.0 * std::sqrt(squared_error / centred_squared);
  m.rms = std::sqrt(squared_error / (static_cast<double>(vertices) * frames)) * inv_diagonal;
  m.max = std::sqrt(max_squared) * inv_diagonal;
  m.sted_s = sigma_sum / (static_cast<double>(vertices) * frames);
  m.sted_t = frames > 1 ? ted_sum / (static_cast<double>(vertices) * (frames - 1)) : 0.0;
  m.sted = std::sqrt(m.sted_s * m.sted_s + options.sted_c * options.sted_c * m.sted_t * m.sted_t);
  return result;
}

StatusOr<ErrorMeasures> MeasureError(const Animation& original, const Animation& decoded,
                                     const MeasureOptions& options) {
  FAMC_ASSIGN_OR_RETURN(ErrorAnalysis analysis,
                        AnalyzeError(original, decoded, options, false, false));
  return analysis.measures;
}

StatusOr<std::vector<FrameError>> ComputeFrameErrors(const Animation& original,
                                                     const Animation& decoded,
                                                     const MeasureOptions& options) {
  FAMC_ASSIGN_OR_RETURN(ErrorAnalysis analysis,
                        AnalyzeError(original, decoded, options, true, false));
  return std::move(analysis.frames);
}

StatusOr<VertexErrorMaps> ComputeVertexErrorMaps(const Animation& original,
                                                 const Animation& decoded,
                                                 const MeasureOptions& options) {
  FAMC_ASSIGN_OR_RETURN(ErrorAnalysis analysis,
                        AnalyzeError(original, decoded, options, false, true));
  return std::move(analysis.maps);
}

double BitsPerFrameVertex(uint64_t bytes, int32_t vertices, int32_t frames) {
  if (vertices <= 0 || frames <= 0) return 0.0;
  return 8.0 * static_cast<double>(bytes) /
         (static_cast<double>(vertices) * static_cast<double>(frames));
}

}  // namespace famc
