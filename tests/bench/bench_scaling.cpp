// The scaling benchmark: how encode and decode cost grow with the animation's size. For cow
// (FAMC_UNPACKED_DATA or the shared data; skipped when absent) and refined samples of given sizes
// (famc-make-sample: the bundled tube's motion at N vertices x F frames), runs `famc encode` and
// `famc decode --format pc2` as child processes and prints, per input, the wall seconds and the
// peak resident memory of each (getrusage of the child), per vertex-frame, and the ratio of the
// encode seconds per vertex-frame to the first input's.
//
//   bench_scaling [--sizes 15830x222,100000x300] [--no-cow] [--work DIR] [--json PATH]
//                 [--threads N] [--smoke]
//
// --smoke: the bundled sample and a 3000 x 40 sample only (CTest). The encode seconds are also
// taken from `famc encode --json` (the encoder alone, without reading the input).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_data.h"

namespace {

namespace fs = std::filesystem;

struct ChildRun {
  int exit_code = -1;
  double seconds = 0;
  double peak_mb = 0;  // maximum resident set size of the child
  std::string out;     // its stdout
};

// Runs argv (argv[0] a path) with stdout captured to a file, stderr to /dev/null.
ChildRun Run(const std::vector<std::string>& args, const fs::path& out_file) {
  ChildRun run;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!freopen(out_file.c_str(), "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (pid < 0) return run;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.peak_mb = usage.ru_maxrss / 1024.0;  // Linux: kilobytes
  std::ifstream in(out_file);
  std::stringstream text;
  text << in.rdbuf();
  run.out = text.str();
  return run;
}

struct Input {
  std::string name;
  fs::path path;
  int64_t vertices = 0, frames = 0;  // filled from famc encode --json
};

struct Result {
  Input input;
  ChildRun encode, decode;
  double encoder_s = 0;  // famc encode --json "encode_s"
  uint64_t bytes = 0;
};

bool ParseSize(const std::string& text, int64_t* v, int64_t* f) {
  return std::sscanf(text.c_str(), "%ldx%ld", v, f) == 2 && *v > 0 && *f > 0;
}

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

}  // namespace

int main(int argc, char** argv) {
  std::string sizes = "15830x222,100000x300", json_path;
  fs::path work = fs::temp_directory_path() / ("famc_bench_scaling_" + std::to_string(getpid()));
  bool cow = true, smoke = false;
  std::string threads = "0";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_scaling: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--sizes")
      sizes = value();
    else if (a == "--work")
      work = value();
    else if (a == "--json")
      json_path = value();
    else if (a == "--threads")
      threads = value();
    else if (a == "--no-cow")
      cow = false;
    else if (a == "--smoke")
      smoke = true;
    else {
      std::fprintf(stderr, "bench_scaling: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (smoke) {
    sizes = "3000x40";
    cow = false;
  }
  fs::create_directories(work);
  const std::string famc = famc::testing::paths::FamcCli(),
                    make_sample = famc::testing::paths::MakeSample();

  std::vector<Input> inputs;
  if (smoke) inputs.push_back({"sample", famc::testing::SampleInput()});
  if (cow) {
    if (auto path = famc::testing::SharedSequence("cow"))
      inputs.push_back({"cow", *path});
    else
      std::fprintf(stderr, "bench_scaling: cow is not available; skipped\n");
  }
  for (const std::string& size : Split(sizes)) {
    int64_t v = 0, f = 0;
    if (!ParseSize(size, &v, &f)) {
      std::fprintf(stderr, "bench_scaling: bad size '%s' (expected VERTICESxFRAMES)\n",
                   size.c_str());
      return 2;
    }
    const fs::path path = work / ("sample_" + size + ".pc2");
    const ChildRun made = Run({make_sample, "--vertices", std::to_string(v), "--frames",
                               std::to_string(f), "-o", path.string()},
                              work / "make.out");
    if (made.exit_code != 0) {
      std::fprintf(stderr, "bench_scaling: famc-make-sample %s failed\n", size.c_str());
      return 1;
    }
    inputs.push_back({"sample " + size, path});
  }

  std::vector<Result> results;
  for (const Input& input : inputs) {
    Result r{input};
    const fs::path stream = work / "out.famc", decoded = work / "out.pc2";
    r.encode = Run({famc, "encode", input.path.string(), "-o", stream.string(), "--json", "-q",
                    "--threads", threads},
                   work / "encode.out");
    const auto j = nlohmann::json::parse(r.encode.out, nullptr, false);
    if (r.encode.exit_code != 0 || !j.is_object()) {
      std::fprintf(stderr, "bench_scaling: famc encode %s failed\n", input.path.c_str());
      return 1;
    }
    r.encoder_s = j.value("encode_s", 0.0);
    r.bytes = j.value("bytes", uint64_t{0});
    const ChildRun info = Run({famc, "info", stream.string(), "--json"}, work / "info.out");
    const auto ij = nlohmann::json::parse(info.out, nullptr, false);
    if (info.exit_code != 0 || !ij.is_object()) {
      std::fprintf(stderr, "bench_scaling: famc info failed\n");
      return 1;
    }
    r.input.vertices = ij.value("vertices", 0);
    r.input.frames = ij.value("frames", 0);
    r.decode = Run({famc, "decode", stream.string(), "-o", decoded.string(), "--format", "pc2",
                    "-q", "--threads", threads},
                   work / "decode.out");
    if (r.decode.exit_code != 0) {
      std::fprintf(stderr, "bench_scaling: famc decode failed on %s\n", input.name.c_str());
      return 1;
    }
    results.push_back(r);
  }

  std::printf("%-20s %8s %6s %10s | %8s %8s %9s %8s %9s | %8s %8s %9s\n", "input", "vertices",
              "frames", "vf", "enc s", "encoder", "us/vf", "ratio", "peak MB", "dec s", "peak MB",
              "enc B/vf");
  nlohmann::json out = nlohmann::json::array();
  const double reference = results.empty()
                               ? 0
                               : results[0].encode.seconds /
                                     (double(results[0].input.vertices) * results[0].input.frames);
  for (const Result& r : results) {
    const double vf = double(r.input.vertices) * r.input.frames;
    const double per_vf = r.encode.seconds / vf;
    std::printf("%-20s %8ld %6ld %10.0f | %8.2f %8.2f %9.3f %8.2f %9.1f | %8.2f %8.1f %9.1f\n",
                r.input.name.c_str(), r.input.vertices, r.input.frames, vf, r.encode.seconds,
                r.encoder_s, 1e6 * per_vf, per_vf / reference, r.encode.peak_mb, r.decode.seconds,
                r.decode.peak_mb, r.encode.peak_mb * 1048576.0 / vf);
    out.push_back({{"input", r.input.name},
                   {"vertices", r.input.vertices},
                   {"frames", r.input.frames},
                   {"encode_wall_s", r.encode.seconds},
                   {"encoder_s", r.encoder_s},
                   {"encode_us_per_vertex_frame", 1e6 * per_vf},
                   {"encode_ratio_to_first", per_vf / reference},
                   {"encode_peak_mb", r.encode.peak_mb},
                   {"encode_peak_bytes_per_vertex_frame", r.encode.peak_mb * 1048576.0 / vf},
                   {"decode_wall_s", r.decode.seconds},
                   {"decode_peak_mb", r.decode.peak_mb},
                   {"bytes", r.bytes}});
  }
  std::printf(
      "(wall seconds of the child processes, reading and writing included; encoder: "
      "famc encode --json's encode_s; ratio: encode s per vertex-frame / the first "
      "input's)\n");
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(2) << "\n";
  fs::remove_all(work);
  return results.empty() ? 1 : 0;
}
