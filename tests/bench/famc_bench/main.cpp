// famc-bench: FAMC against Draco, meshoptimizer and zstd on real sequences (see README).
//
//   famc-bench [--sequences dance,cow,...|PATH] [--codecs famc-improved,...] [--out DIR]
//              [--quick] [--max-frames N] [--famc-clusters 8,24] [--famc-qr 0,6,8]
//              [--bits 8,10,12] [--threads N] [--machine TEXT]
// Writes DIR/results.csv, DIR/results.md and DIR/rd-SEQUENCE.png.
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "adapters.h"
#include "decode_race.h"
#include "famc/io.h"
#include "report.h"
#include "test_data.h"

namespace {

using famc::bench::BenchPoint;

constexpr const char* kUsage =
    "usage: famc-bench [--sequences NAME|PATH,...] [--codecs CODEC,...] [--out DIR] [--quick]\n"
    "         [--max-frames N] [--bits B,...] [--zstd-level L] [--threads N] [--machine TEXT]\n"
    "         [--race-rounds N]\n"
    "         [--famc-clusters K,...] [--famc-qr Q,...] [--famc-qt-offsets O,...] [--famc-qw "
    "W,...]\n"
    "codecs: famc-improved famc-original draco-sequential draco-edgebreaker meshopt-frame\n"
    "        meshopt-delta zstd-delta (default: all). Sequences: names of ../shared/data\n"
    "        (FAMC_UNPACKED_DATA), 'sample', or paths. Writes DIR/results.{csv,md}, rd-*.png.\n";

struct Args {
  std::vector<std::string> sequences = {"dance", "chicken-crossing", "cow", "horse-gallop",
                                        "crane"};
  std::vector<std::string> codecs = {"famc-improved",     "famc-original", "draco-sequential",
                                     "draco-edgebreaker", "meshopt-frame", "meshopt-delta",
                                     "zstd-delta"};
  std::filesystem::path out = "famc-bench-out";
  int max_frames = 0;
  int race_rounds = 5;  // FAMC / Draco decode races: alternating rounds of each
  std::string machine;
  famc::bench::SweepConfig sweep;
};

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

bool ParseInts(const std::string& text, std::vector<int>& out) {
  out.clear();
  for (const auto& item : Split(text)) {
    try {
      out.push_back(std::stoi(item));
    } catch (const std::exception&) {
      return false;
    }
  }
  return !out.empty();
}

bool Parse(int argc, char** argv, Args& args) {
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const bool has_value = i + 1 < argc;
    const std::string value = has_value ? argv[i + 1] : "";
    std::vector<int> ints;
    if (flag == "--help" || flag == "-h") {
      std::cerr << kUsage;
      return false;
    }
    if (flag == "--quick") {
      args.sweep.draco_bits = args.sweep.meshopt_bits = args.sweep.zstd_bits = {8, 12};
      args.sweep.famc_clusters = {8};
      args.sweep.famc_qr = {0, 8};
      args.sweep.zstd_level = 3;
      args.sweep.min_timing_seconds = 0;
      args.sweep.max_timing_repeats = 1;
      args.race_rounds = 1;
      continue;
    }
    if (!has_value) {
      std::cerr << "famc-bench: " << flag << " needs a value (or is unknown)\n";
      return false;
    }
    ++i;
    if (flag == "--sequences")
      args.sequences = Split(value);
    else if (flag == "--codecs")
      args.codecs = Split(value);
    else if (flag == "--out")
      args.out = value;
    else if (flag == "--machine")
      args.machine = value;
    else if (flag == "--max-frames" && ParseInts(value, ints))
      args.max_frames = ints[0];
    else if (flag == "--race-rounds" && ParseInts(value, ints))
      args.race_rounds = ints[0];
    else if (flag == "--threads" && ParseInts(value, ints))
      args.sweep.famc_threads = ints[0];
    else if (flag == "--zstd-level" && ParseInts(value, ints))
      args.sweep.zstd_level = ints[0];
    else if (flag == "--famc-qr" && ParseInts(value, ints))
      args.sweep.famc_qr = ints;
    else if (flag == "--famc-qt-offsets" && ParseInts(value, ints))
      args.sweep.famc_qt_offsets = ints;
    else if (flag == "--famc-qw" && ParseInts(value, ints))
      args.sweep.famc_qw = ints;
    else if (flag == "--famc-clusters" && ParseInts(value, ints))
      args.sweep.famc_clusters.assign(ints.begin(), ints.end());
    else if (flag == "--bits" && ParseInts(value, ints))
      args.sweep.draco_bits = args.sweep.meshopt_bits = args.sweep.zstd_bits = ints;
    else {
      std::cerr << "famc-bench: bad option " << flag << " " << value << "\n";
      return false;
    }
  }
  return true;
}

// A name of ../shared/data (unpacked copy preferred), "sample", or a path.
std::optional<std::filesystem::path> Locate(const std::string& name) {
  if (name == "sample") return famc::testing::SampleInput();
  if (std::filesystem::exists(name)) return std::filesystem::path(name);
  return famc::testing::SharedSequence(name);
}

std::string Environment(const Args& args, const std::string& command) {
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  std::ostringstream out;
  out << "Date: " << date << ". Machine: " << cpu << ", " << std::thread::hardware_concurrency()
      << " hardware threads" << (args.machine.empty() ? "" : ", " + args.machine)
      << ". Build: RelWithDebInfo.\n\nCommand: `" << command << "`\n";
  return out.str();
}

std::string Failures(const std::vector<std::string>& failures) {
  std::string out;
  for (const auto& f : failures) out += "\nFAILED: " + f + "\n";
  return out;
}

famc::StatusOr<std::vector<BenchPoint>> RunCodec(const std::string& codec,
                                                 const famc::Animation& animation,
                                                 const famc::bench::SweepConfig& sweep) {
  using namespace famc::bench;
  if (codec == "famc-improved") return RunFamc(animation, true, sweep);
  if (codec == "famc-original") return RunFamc(animation, false, sweep);
  if (codec == "draco-sequential") return RunDraco(animation, DracoMethod::kSequential, sweep);
  if (codec == "draco-edgebreaker") return RunDraco(animation, DracoMethod::kEdgebreaker, sweep);
  if (codec == "meshopt-frame") return RunMeshopt(animation, MeshoptMode::kPerFrame, sweep);
  if (codec == "meshopt-delta") return RunMeshopt(animation, MeshoptMode::kDelta, sweep);
  if (codec == "zstd-delta") return RunZstdDelta(animation, sweep);
  return famc::InvalidArgumentError("unknown codec '" + codec + "'");
}

// Races famc-improved's decoder against each Draco method that ran, at the points that first
// reach KG 0.5.
void RaceFamcAgainstDraco(const famc::Animation& animation, const std::vector<BenchPoint>& points,
                          int rounds, std::vector<famc::bench::DecodeRace>& races,
                          std::vector<std::string>& failures) {
  using namespace famc::bench;
  const auto famc = KgFront(points, animation.name, "famc-improved");
  const BenchPoint* famc_point = FirstPointReachingKg(famc, 0.5);
  if (!famc_point) return;
  for (const auto& [codec, method] : {std::pair{"draco-edgebreaker", DracoMethod::kEdgebreaker},
                                      std::pair{"draco-sequential", DracoMethod::kSequential}}) {
    const auto draco = KgFront(points, animation.name, codec);
    const BenchPoint* draco_point = FirstPointReachingKg(draco, 0.5);
    if (!draco_point) continue;
    auto race = RaceDecoders(animation, *famc_point, *draco_point, method, rounds);
    if (!race.ok()) {
      failures.push_back(animation.name + " decode race " + codec + ": " +
                         race.status().ToString());
      std::cerr << "famc-bench: " << failures.back() << "\n";
      continue;
    }
    std::cerr << "  race against " << codec << ": FAMC / Draco decode throughput "
              << race->FamcOverDraco() << "\n";
    races.push_back(*race);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!Parse(argc, argv, args)) return 2;
  std::string command = "famc-bench";
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--machine")
      ++i;  // printed as the machine description
    else
      command += std::string(" ") + argv[i];
  }
  std::vector<BenchPoint> points;
  std::vector<std::string> failures;
  std::vector<famc::bench::DecodeRace> races;
  for (const std::string& name : args.sequences) {
    const auto path = Locate(name);
    if (!path) {
      std::cerr << "famc-bench: sequence '" << name << "' not found (set FAMC_UNPACKED_DATA)\n";
      return 1;
    }
    auto read = famc::ReadAnimation(*path);
    if (!read.ok()) {
      std::cerr << "famc-bench: " << path->string() << ": " << read.status().ToString() << "\n";
      return 1;
    }
    famc::Animation animation = std::move(read).value();
    if (args.max_frames > 0 && animation.frame_count > args.max_frames)
      animation = famc::SubAnimation(animation, 0, args.max_frames);
    animation.name = std::filesystem::path(name).stem().string();
    std::cerr << animation.name << ": " << animation.frame_count << " frames, "
              << animation.vertex_count << " vertices\n";
    for (const std::string& codec : args.codecs) {
      famc::bench::Stopwatch watch;
      auto run = RunCodec(codec, animation, args.sweep);
      if (!run.ok()) {
        // One codec failing on one sequence is reported, and the others still run.
        const std::string message = animation.name + " " + codec + ": " + run.status().ToString();
        std::cerr << "famc-bench: " << message << "\n";
        failures.push_back(message);
        continue;
      }
      std::cerr << "  " << codec << ": " << run->size() << " points, " << watch.Seconds() << " s\n";
      points.insert(points.end(), run->begin(), run->end());
    }
    RaceFamcAgainstDraco(animation, points, args.race_rounds, races, failures);
  }
  std::error_code error;
  std::filesystem::create_directories(args.out, error);
  famc::Status status = famc::bench::WriteCsv(args.out / "results.csv", points);
  if (status.ok())
    status = famc::bench::WriteMarkdown(args.out / "results.md", points, races,
                                        Environment(args, command) + Failures(failures));
  if (status.ok()) status = famc::bench::WritePlots(args.out, points);
  if (!status.ok()) {
    std::cerr << "famc-bench: " << status.ToString() << "\n";
    return 1;
  }
  std::cerr << "wrote " << (args.out / "results.md").string() << "\n";
  return failures.empty() ? 0 : 1;
}
