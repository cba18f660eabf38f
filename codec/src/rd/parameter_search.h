// rd/parameter_search.h: the local search shared by the rate and the quality control
// (DESIGN.md 4.9): from a starting point, try the neighbouring parameter sets one step away and
// keep any that the caller's objective prefers, until none does.
#pragma once

#include <cstdint>
#include <functional>
#include <set>
#include <tuple>
#include <vector>

#include "famc/encoder.h"
#include "famc/progress.h"
#include "famc/rd_sweep.h"

namespace famc::rd_internal {

// (clusters, qt, qw, qr, residual mode): what tells two candidates apart.
using ParamKey = std::tuple<int32_t, int, int, int, int>;
ParamKey KeyOf(const EncoderOptions& options);

// The parameter sets one step from `o`: qr, qt, qw by +-1, the cluster count by x1.4 / x0.7,
// pairs of opposite steps of two of them (trading rate between two parameters), qr and qt up
// together, and (from dct or temporal) the other of those two residual modes. Values stay in
// their valid ranges.
std::vector<EncoderOptions> NeighbourOptions(const EncoderOptions& o, int32_t vertex_count);

// Accepts `candidate` over `current` (both measured).
using Prefers = std::function<bool(const RdPoint& candidate, const RdPoint& current)>;

// Moves from `start` to any untried neighbour that `prefers` over the current point, for at most
// `max_steps` rounds (stops early when a round accepts nothing). `tried` holds the keys already
// evaluated and gains the new ones; `candidates` counts the encodes. Progress is reported from
// `progress_begin` to 1. KG always, STED when `measure_sted`.
StatusOr<RdPoint> RefineLocally(Encoder& encoder, RdPoint start, const Prefers& prefers,
                                bool measure_sted, int max_steps, std::set<ParamKey>& tried,
                                int& candidates, const ProgressContext& progress,
                                double progress_begin);

}  // namespace famc::rd_internal
