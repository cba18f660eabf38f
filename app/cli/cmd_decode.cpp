// `famc decode IN.famc -o OUT [--format obj|off|ply|pc2|glb|gltf] [--morph dense|sparse]` and
// `famc decode IN.famc --benchmark [--json]`
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "cli_util.h"
#include "command.h"
#include "famc/file_util.h"
#include "famc/io.h"

namespace famc::cli {
namespace {

struct DecodeArgs {
  std::string input, output, format = "obj", morph = "dense";
  bool quiet = false, benchmark = false, json = false;
  double benchmark_seconds = 1.0;
  int threads = 0;
};

// Best wall time of repeated in-memory decodes: at least 3 runs, then more until
// `min_seconds` have passed (at most 1000 runs).
struct BestOf {
  double seconds = 0;
  int runs = 0;
};
StatusOr<BestOf> TimeDecodes(std::span<const uint8_t> bytes, int threads, double min_seconds) {
  DecoderOptions options;
  options.threads = threads;
  BestOf best;
  double total = 0;
  while (best.runs < 3 || (total < min_seconds && best.runs < 1000)) {
    const auto start = std::chrono::steady_clock::now();
    auto dec = Decode(bytes, options);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!dec.ok()) return dec.status();
    total += s;
    best.seconds = best.runs == 0 ? s : std::min(best.seconds, s);
    ++best.runs;
  }
  return best;
}

int RunBenchmark(const DecodeArgs& a, std::span<const uint8_t> bytes) {
  auto info = ProbeStream(bytes);
  if (!info.ok()) return Fail(info.status().WithContext(a.input));
  const int all = a.threads > 0
                      ? a.threads
                      : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  auto many = TimeDecodes(bytes, all, a.benchmark_seconds);
  if (!many.ok()) return Fail(many.status().WithContext(a.input));
  auto one = TimeDecodes(bytes, 1, a.benchmark_seconds);
  if (!one.ok()) return Fail(one.status().WithContext(a.input));
  const double frames = info->frame_count;
  const double vertex_frames = frames * info->vertex_count;
  if (a.json) {
    nlohmann::json j;
    j["input"] = a.input;
    j["frames"] = info->frame_count;
    j["vertices"] = info->vertex_count;
    j["threads"] = all;
    j["runs"] = many->runs;
    j["best_s"] = many->seconds;
    j["frames_per_s"] = frames / many->seconds;
    j["vertex_frames_per_s"] = vertex_frames / many->seconds;
    j["runs_one_thread"] = one->runs;
    j["best_s_one_thread"] = one->seconds;
    j["frames_per_s_one_thread"] = frames / one->seconds;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %d frames x %d vertices, decoded to memory\n", a.input.c_str(),
                info->frame_count, info->vertex_count);
    std::printf("  %d threads: best of %d %.2f ms = %.0f frames/s (%.1f M vertex-frames/s)\n", all,
                many->runs, 1e3 * many->seconds, frames / many->seconds,
                vertex_frames / many->seconds / 1e6);
    std::printf("  1 thread:  best of %d %.2f ms = %.0f frames/s (%.1f M vertex-frames/s)\n",
                one->runs, 1e3 * one->seconds, frames / one->seconds,
                vertex_frames / one->seconds / 1e6);
  }
  return 0;
}

// Decodes frame by frame into OUT.pc2 (never holding the whole animation) and writes the
// connectivity with frame 0 as OUT.obj beside it, as WriteAnimation does.
Status DecodeToPc2(std::span<const uint8_t> bytes, const DecoderOptions& options,
                   const std::filesystem::path& out, int32_t* frames, int32_t* vertices) {
  FAMC_ASSIGN_OR_RETURN(const StreamInfo info, ProbeStream(bytes, options.limits));
  Animation mesh;  // frame 0 and the connectivity
  FAMC_RETURN_IF_ERROR(WritePc2Frames(
      out, info.vertex_count, info.frame_count, [&](const Pc2FrameWriter& write) -> Status {
        FAMC_ASSIGN_OR_RETURN(
            DecodedAnimation decoded,
            DecodeToSink(bytes, options, [&](int32_t first, std::span<const float> block) {
              if (first == 0) mesh.positions.assign(block.begin(), block.end());
              return write(block);
            }));
        mesh.vertex_count = decoded.animation.vertex_count;
        mesh.frame_count = 1;
        mesh.frame_rate = decoded.animation.frame_rate;
        mesh.triangles = std::move(decoded.animation.triangles);
        return Status::Ok();
      }));
  *frames = info.frame_count;
  *vertices = info.vertex_count;
  std::filesystem::path obj = out;
  return WriteMeshFrame(mesh, 0, obj.replace_extension(".obj"));
}

int RunDecode(DecodeArgs& a) {
  namespace fs = std::filesystem;
  if (!a.benchmark && a.output.empty())
    return Fail(InvalidArgumentError("decode needs -o OUT (or --benchmark)"));
  std::error_code ec;
  if (!a.output.empty() && fs::exists(a.output, ec) && fs::equivalent(a.input, a.output, ec))
    return Fail(
        InvalidArgumentError("refusing to write the decoded animation over its input " + a.input));
  auto bytes = ReadFileBytes(a.input);
  if (!bytes.ok()) return Fail(bytes.status());
  if (a.benchmark) return RunBenchmark(a, *bytes);
  ProgressBar bar(!a.quiet);
  DecoderOptions options;
  options.progress = bar.context();
  options.threads = a.threads;
  Status s;
  int32_t frames = 0, vertices = 0;
  fs::path written = a.output;
  if (a.format == "pc2") {
    if (written.extension() != ".pc2") written += ".pc2";
    s = DecodeToPc2(*bytes, options, written, &frames, &vertices);
    bar.Finish();
    if (!s.ok()) return Fail(s.WithContext(a.input));
  } else {
    auto dec = Decode(*bytes, options);
    bar.Finish();
    if (!dec.ok()) return Fail(dec.status().WithContext(a.input));
    frames = dec->animation.frame_count;
    vertices = dec->animation.vertex_count;
    if (a.format == "glb" || a.format == "gltf") {
      GltfWriteOptions go;
      go.binary = a.format == "glb";
      go.morph_storage = a.morph == "sparse" ? GltfMorphStorage::kSparse : GltfMorphStorage::kDense;
      if (written.extension() != "." + a.format) written += "." + a.format;
      s = WriteGltf(dec->animation, written, go);
    } else {
      auto format = ParseFrameFormat(a.format);
      if (!format.ok()) return Fail(format.status());
      WriteOptions wo;
      wo.base_name = fs::path(a.input).stem().string();
      s = WriteFrames(dec->animation, a.output, *format, wo);
    }
  }
  if (!s.ok()) return Fail(s);
  std::printf("%s: %d frames x %d vertices -> %s\n", a.input.c_str(), frames, vertices,
              written.c_str());
  return 0;
}

Registrar kRegistrar(
    "decode", "decode a .famc stream to mesh frames, a point cache or glTF", [](CLI::App* sub) {
      auto a = std::make_shared<DecodeArgs>();
      sub->add_option("input", a->input, ".famc file")->required();
      sub->add_option("-o,--output", a->output,
                      "output folder (obj/off/ply), or .pc2, .glb or .gltf file");
      sub->add_option("--format", a->format, "obj | off | ply | pc2 | glb | gltf")
          ->capture_default_str();
      sub->add_option("--morph", a->morph,
                      "glb/gltf: morph targets as dense accessors or sparse ones (only the "
                      "vertices that differ from the key frame)")
          ->check(CLI::IsMember({"dense", "sparse"}))
          ->capture_default_str();
      sub->add_flag("--benchmark", a->benchmark,
                    "decode to memory repeatedly and print the best frames per second with all "
                    "threads and with one (writes nothing)");
      sub->add_option("--benchmark-seconds", a->benchmark_seconds,
                      "minimum time per benchmark measurement (at least 3 runs each)")
          ->check(CLI::Range(0.0, 600.0))
          ->capture_default_str();
      sub->add_flag("--json", a->json, "with --benchmark: print the result as JSON");
      sub->add_option("--threads", a->threads, "worker threads (0 = all cores)")
          ->check(CLI::Range(0, 64))
          ->capture_default_str();
      sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
      return [a] { return RunDecode(*a); };
    });

}  // namespace
}  // namespace famc::cli
