#include "famc/widgets/core/heatmap_values.h"

#include <QObject>
#include <algorithm>
#include <cmath>
#include <limits>

#include "famc/metrics.h"
#include "famc/widgets/core/encode_outcome.h"

namespace famc::widgets {

namespace {

const std::vector<float>* FrameMajorMap(const EncodeOutcome& outcome, HeatmapQuantity quantity) {
  switch (quantity) {
    case HeatmapQuantity::kDisplacement:
      return &outcome.maps.displacement;
    case HeatmapQuantity::kLocalSted:
      return &outcome.maps.local_sted;
    case HeatmapQuantity::kTemporalError:
      return &outcome.maps.temporal_ted;
    default:
      return nullptr;
  }
}

ScalarRange MinMax(const float* begin, const float* end) {
  ScalarRange range{std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity()};
  for (const float* p = begin; p != end; ++p) {
    if (!std::isfinite(*p)) continue;
    range.min = std::min(range.min, static_cast<double>(*p));
    range.max = std::max(range.max, static_cast<double>(*p));
  }
  if (range.min > range.max) return {0, 1};
  return range;
}

ScalarRange NonEmpty(ScalarRange range) {
  if (range.min < range.max) return range;
  const double pad = std::max(1e-12, std::abs(range.min) * 1e-6);
  return {range.min - pad, range.max + pad};
}

}  // namespace

bool IsPerFrame(HeatmapQuantity quantity) {
  return quantity == HeatmapQuantity::kDisplacement || quantity == HeatmapQuantity::kLocalSted ||
         quantity == HeatmapQuantity::kTemporalError;
}

HeatmapQuantity InspectedQuantity(const HeatmapSettings& settings) {
  return settings.quantity == HeatmapQuantity::kNone ? HeatmapQuantity::kDisplacement
                                                     : settings.quantity;
}

bool RangeFollowsFrame(const HeatmapSettings& settings) {
  return settings.range == RangePolicy::kPerFrame && IsPerFrame(settings.quantity);
}

std::vector<float> HeatmapValues(const EncodeOutcome& outcome, HeatmapQuantity quantity,
                                 int frame) {
  const int32_t vertices = outcome.maps.vertex_count;
  if (quantity == HeatmapQuantity::kClusterId) {
    return std::vector<float>(outcome.partition.begin(), outcome.partition.end());
  }
  if (quantity == HeatmapQuantity::kOwnWeight) return outcome.own_weight;
  const std::vector<float>* map = FrameMajorMap(outcome, quantity);
  if (map == nullptr || vertices <= 0 || outcome.maps.frame_count <= 0) return {};
  const int f = std::clamp(frame, 0, outcome.maps.frame_count - 1);
  const auto begin = map->begin() + static_cast<ptrdiff_t>(f) * vertices;
  if (map->end() - begin < vertices) return {};
  return std::vector<float>(begin, begin + vertices);
}

ScalarRange HeatmapRange(const EncodeOutcome& outcome, const HeatmapSettings& settings, int frame) {
  if (settings.quantity == HeatmapQuantity::kClusterId) {
    const int32_t clusters = std::max<int32_t>(1, outcome.stats.clusters);
    return {-0.5, clusters - 0.5};
  }
  if (settings.range == RangePolicy::kFixed) {
    return NonEmpty({std::min(settings.fixed_min, settings.fixed_max),
                     std::max(settings.fixed_min, settings.fixed_max)});
  }
  ScalarRange range;
  if (settings.range == RangePolicy::kPerFrame || !IsPerFrame(settings.quantity)) {
    const std::vector<float> values = HeatmapValues(outcome, settings.quantity, frame);
    range = MinMax(values.data(), values.data() + values.size());
  } else {
    const std::vector<float>& map = *FrameMajorMap(outcome, settings.quantity);
    range = MinMax(map.data(), map.data() + map.size());
  }
  if (settings.range == RangePolicy::kSymmetric) {
    const double m = std::max(std::abs(range.min), std::abs(range.max));
    range = {-m, m};
  }
  return NonEmpty(range);
}

QString HeatmapTitle(HeatmapQuantity quantity) {
  switch (quantity) {
    case HeatmapQuantity::kDisplacement:
      return QObject::tr("Displacement |p - p\u0302| / bbox diagonal");
    case HeatmapQuantity::kLocalSted:
      return QObject::tr("Local STED \u03c3 (relative edge length)");
    case HeatmapQuantity::kTemporalError:
      return QObject::tr("Temporal error ted (relative to speed)");
    case HeatmapQuantity::kClusterId:
      return QObject::tr("Cluster id");
    case HeatmapQuantity::kOwnWeight:
      return QObject::tr("Weight w0 (own cluster)");
    case HeatmapQuantity::kNone:
      break;
  }
  return {};
}

const char* HeatmapQuantityName(HeatmapQuantity quantity) {
  switch (quantity) {
    case HeatmapQuantity::kDisplacement:
      return "displacement";
    case HeatmapQuantity::kLocalSted:
      return "local_sted";
    case HeatmapQuantity::kTemporalError:
      return "temporal_error";
    case HeatmapQuantity::kClusterId:
      return "cluster_id";
    case HeatmapQuantity::kOwnWeight:
      return "weight_w0";
    case HeatmapQuantity::kNone:
      break;
  }
  return "none";
}

const char* RangePolicyName(RangePolicy policy) {
  switch (policy) {
    case RangePolicy::kPerFrame:
      return "per_frame";
    case RangePolicy::kFixed:
      return "fixed";
    case RangePolicy::kSymmetric:
      return "symmetric";
    case RangePolicy::kGlobal:
      break;
  }
  return "global";
}

std::vector<double> PerFrameRmsDisplacement(const VertexErrorMaps& maps) {
  std::vector<double> rms;
  const size_t needed = static_cast<size_t>(maps.frame_count) * maps.vertex_count;
  if (maps.frame_count <= 0 || maps.vertex_count <= 0 || maps.displacement.size() < needed) {
    return rms;
  }
  rms.reserve(maps.frame_count);
  for (int32_t f = 0; f < maps.frame_count; ++f) {
    double sum = 0;
    for (int32_t v = 0; v < maps.vertex_count; ++v) {
      const double d = maps.At(maps.displacement, f, v);
      sum += d * d;
    }
    rms.push_back(std::sqrt(sum / maps.vertex_count));
  }
  return rms;
}

}  // namespace famc::widgets
