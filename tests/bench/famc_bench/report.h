// report.h: the outputs of famc-bench: CSV of every point, a Markdown note, one RD plot per
// sequence (gnuplot, PNG).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench_point.h"
#include "decode_race.h"
#include "famc/status.h"

namespace famc::bench {

// The points of one codec on one sequence that no other beats in (bpfv, KG), by rising bpfv.
std::vector<BenchPoint> KgFront(const std::vector<BenchPoint>& points, const std::string& sequence,
                                const std::string& codec);

// bpfv needed to reach `kg` on a front sorted by bpfv, interpolated linearly between the two
// neighbouring points in (bpfv, log KG); nullopt when the front does not reach that KG or starts
// below it (the value would be an extrapolation).
std::optional<double> BpfvAtKg(const std::vector<BenchPoint>& front, double kg);

Status WriteCsv(const std::filesystem::path& file, const std::vector<BenchPoint>& points);

// `environment`: date, machine and command, printed at the top of the note; `races`: the
// interleaved FAMC / Draco decode timings, one table row each.
Status WriteMarkdown(const std::filesystem::path& file, const std::vector<BenchPoint>& points,
                     const std::vector<DecodeRace>& races, const std::string& environment);

// Writes NAME.dat / NAME.gp per sequence into `folder` and runs gnuplot on them to make
// rd-NAME.png. Without gnuplot the scripts stay and the status says so.
Status WritePlots(const std::filesystem::path& folder, const std::vector<BenchPoint>& points);

}  // namespace famc::bench
