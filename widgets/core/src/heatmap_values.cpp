#include "famc/widgets/core/heatmap_values.h"

#include <QObject>
#include <algorithm>
#include <cmath>
#include <future>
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

int SummaryIndex(HeatmapQuantity quantity) {
  switch (quantity) {
    case HeatmapQuantity::kDisplacement:
      return 0;
    case HeatmapQuantity::kLocalSted:
      return 1;
    case HeatmapQuantity::kTemporalError:
      return 2;
    default:
      return -1;
  }
}

ScalarRange NonEmpty(ScalarRange range) {
  if (range.min < range.max) return range;
  const double pad = std::max(1e-12, std::abs(range.min) * 1e-6);
  return {range.min - pad, range.max + pad};
}

// The smallest positive finite value of [begin, end) at or above `floor`; `fallback` when none.
double SmallestPositive(const float* begin, const float* end, double floor, double fallback) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const float* p = begin; p != end; ++p) {
    if (std::isfinite(*p) && *p >= floor) smallest = std::min(smallest, static_cast<double>(*p));
  }
  return std::isfinite(smallest) ? smallest : fallback;
}

// For a log scale: min > 0 (the smallest value in range above max / 10^4), max > min.
ScalarRange LogRange(ScalarRange range, const float* begin, const float* end) {
  const double top = range.max > 0 ? range.max : 1.0;
  const double floor = top * 1e-4;
  if (range.min < floor) range.min = std::min(SmallestPositive(begin, end, floor, floor), top);
  range.max = top;
  if (!(range.min < range.max)) range.min = range.max * 1e-4;
  return range;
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

namespace {

// The finite values' min and max, and the q-quantile (Quantile below), in three passes.
struct QuantileAndRange {
  size_t finite = 0;
  double lo = 0, hi = 0, quantile = 0;
};

QuantileAndRange FindQuantile(std::span<const float> values, double q) {
  // Exact selection without sorting a copy of every value: a histogram pass finds the bin that
  // holds the value of the wanted rank, and nth_element runs on that bin's values only.
  QuantileAndRange out;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (float v : values) {
    if (!std::isfinite(v)) continue;
    ++out.finite;
    lo = std::min(lo, static_cast<double>(v));
    hi = std::max(hi, static_cast<double>(v));
  }
  if (out.finite == 0) return out;
  out.lo = lo;
  out.hi = hi;
  out.quantile = lo;
  if (lo == hi) return out;
  size_t rank =
      static_cast<size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(out.finite - 1) + 0.5);
  constexpr int kBins = 4096;
  const double scale = kBins / (hi - lo);
  // Monotone in v, so each bin holds a contiguous run of the sorted values.
  auto bin = [&](float v) {
    return std::min(kBins - 1, static_cast<int>((static_cast<double>(v) - lo) * scale));
  };
  std::vector<size_t> counts(kBins, 0);
  for (float v : values) {
    if (std::isfinite(v)) ++counts[bin(v)];
  }
  int chosen = 0;
  while (rank >= counts[chosen]) rank -= counts[chosen++];
  std::vector<float> candidates;
  candidates.reserve(counts[chosen]);
  for (float v : values) {
    if (std::isfinite(v) && bin(v) == chosen) candidates.push_back(v);
  }
  std::nth_element(candidates.begin(), candidates.begin() + static_cast<ptrdiff_t>(rank),
                   candidates.end());
  out.quantile = candidates[rank];
  return out;
}

}  // namespace

void SummariseMaps(EncodeOutcome& outcome) {
  // The three maps side by side (a new outcome waits for this on the worker).
  auto summarise = [&outcome](HeatmapQuantity quantity) {
    const QuantileAndRange found = FindQuantile(*FrameMajorMap(outcome, quantity), 0.99);
    // MinMax's range: {0, 1} without a finite value.
    const ScalarRange range =
        found.finite > 0 ? ScalarRange{found.lo, found.hi} : ScalarRange{0, 1};
    outcome.map_summaries[SummaryIndex(quantity)] = {true, range.min, range.max, found.quantile};
  };
  auto sted = std::async(std::launch::async, summarise, HeatmapQuantity::kLocalSted);
  auto temporal = std::async(std::launch::async, summarise, HeatmapQuantity::kTemporalError);
  summarise(HeatmapQuantity::kDisplacement);
  sted.get();
  temporal.get();
}

ScalarRange HeatmapRange(const EncodeOutcome& outcome, const HeatmapSettings& settings, int frame) {
  if (settings.quantity == HeatmapQuantity::kClusterId) {
    const int32_t clusters = std::max<int32_t>(1, outcome.stats.clusters);
    return {-0.5, clusters - 0.5};
  }
  // The values the policy looks at: every frame, or the frame shown.
  std::vector<float> frame_values;
  const ErrorMapSummary* summary = nullptr;  // for every frame's values, when computed
  const float* begin = nullptr;
  const float* end = nullptr;
  if (settings.range == RangePolicy::kPerFrame || !IsPerFrame(settings.quantity)) {
    frame_values = HeatmapValues(outcome, settings.quantity, frame);
    begin = frame_values.data();
    end = begin + frame_values.size();
  } else {
    const std::vector<float>& map = *FrameMajorMap(outcome, settings.quantity);
    begin = map.data();
    end = begin + map.size();
    summary = &outcome.map_summaries[SummaryIndex(settings.quantity)];
    if (!summary->valid) summary = nullptr;
  }
  ScalarRange range;
  if (settings.range == RangePolicy::kFixed) {
    range = {std::min(settings.fixed_min, settings.fixed_max),
             std::max(settings.fixed_min, settings.fixed_max)};
  } else {
    range = summary ? ScalarRange{summary->min, summary->max} : MinMax(begin, end);
    if (settings.range == RangePolicy::kRobust) {
      const double upper =
          summary ? summary->p99 : Quantile(std::span<const float>(begin, end), 0.99);
      if (upper > range.min) range.max = upper;
    } else if (settings.range == RangePolicy::kSymmetric) {
      const double m = std::max(std::abs(range.min), std::abs(range.max));
      range = {-m, m};
    }
  }
  if (settings.log_scale) return LogRange(range, begin, end);
  return NonEmpty(range);
}

StatusOr<HeatmapQuantity> ParseHeatmapQuantity(const QString& text) {
  const std::pair<const char*, HeatmapQuantity> names[] = {
      {"none", HeatmapQuantity::kNone},         {"displacement", HeatmapQuantity::kDisplacement},
      {"sted", HeatmapQuantity::kLocalSted},    {"temporal", HeatmapQuantity::kTemporalError},
      {"cluster", HeatmapQuantity::kClusterId}, {"w0", HeatmapQuantity::kOwnWeight}};
  for (const auto& [name, quantity] : names) {
    if (text == name || text == HeatmapQuantityName(quantity)) return quantity;
  }
  return InvalidArgumentError("heat map '" + text.toStdString() +
                              "' is none of none, displacement, sted, temporal, cluster, w0");
}

StatusOr<RangePolicy> ParseRangePolicy(const QString& text) {
  const std::pair<const char*, RangePolicy> names[] = {
      {"robust", RangePolicy::kRobust},  {"global", RangePolicy::kGlobal},
      {"frame", RangePolicy::kPerFrame}, {"per_frame", RangePolicy::kPerFrame},
      {"fixed", RangePolicy::kFixed},    {"symmetric", RangePolicy::kSymmetric}};
  for (const auto& [name, policy] : names) {
    if (text == name) return policy;
  }
  return InvalidArgumentError("range '" + text.toStdString() +
                              "' is none of robust, global, frame, fixed, symmetric");
}

ColourMap ColourMapFor(const HeatmapSettings& settings) {
  if (settings.quantity == HeatmapQuantity::kClusterId) return ColourMap::kCategorical;
  return settings.range == RangePolicy::kSymmetric ? ColourMap::kDiverging : ColourMap::kSequential;
}

double ColourMapPosition(double value, const ScalarRange& range, bool log_scale, bool reversed) {
  if (!std::isfinite(value) || value < range.min || value > range.max) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double t = 0;
  if (log_scale) {
    if (!(range.min > 0) || !(value > 0)) return std::numeric_limits<double>::quiet_NaN();
    t = std::log10(value / range.min) / std::log10(range.max / range.min);
  } else {
    t = (value - range.min) / (range.max - range.min);
  }
  t = std::clamp(t, 0.0, 1.0);
  return reversed ? 1.0 - t : t;
}

int64_t CountOutOfRange(std::span<const float> values, const ScalarRange& range) {
  int64_t count = 0;
  for (float v : values) {
    if (!std::isfinite(v) || v < range.min || v > range.max) ++count;
  }
  return count;
}

double Quantile(std::span<const float> values, double q) {
  return FindQuantile(values, q).quantile;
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
    case RangePolicy::kGlobal:
      return "global";
    case RangePolicy::kPerFrame:
      return "per_frame";
    case RangePolicy::kFixed:
      return "fixed";
    case RangePolicy::kSymmetric:
      return "symmetric";
    case RangePolicy::kRobust:
      break;
  }
  return "robust";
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

std::vector<double> PerFrameKg(const EncodeOutcome& outcome) {
  std::vector<double> kg;
  kg.reserve(outcome.frames.size());
  for (const FrameError& frame : outcome.frames) kg.push_back(frame.kg);
  return kg;
}

int WorstFrame(std::span<const double> values) {
  int worst = -1;
  for (size_t f = 0; f < values.size(); ++f) {
    if (std::isfinite(values[f]) && (worst < 0 || values[f] > values[worst])) {
      worst = static_cast<int>(f);
    }
  }
  return worst;
}

int MedianFrame(std::span<const double> values) {
  std::vector<int> frames;
  for (size_t f = 0; f < values.size(); ++f) {
    if (std::isfinite(values[f])) frames.push_back(static_cast<int>(f));
  }
  if (frames.empty()) return -1;
  const auto middle = frames.begin() + static_cast<ptrdiff_t>((frames.size() - 1) / 2);
  std::nth_element(frames.begin(), middle, frames.end(),
                   [&](int a, int b) { return values[a] < values[b]; });
  return *middle;
}

}  // namespace famc::widgets
