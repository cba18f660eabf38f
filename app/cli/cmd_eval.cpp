// `famc eval ORIGINAL DECODED [--mesh PATH] [--fps N] [--animation A] [--json]
// [--per-frame FILE.csv]`: distortion of a
// decoded animation against its original (KG, STED with its spatial and temporal parts, max and
// RMS vertex error relative to the original's bounding-box diagonal). A decoded animation in the
// codec's vertex order (`famc encode --vertex-order codec`) is mapped back to the original's
// order first (famc/vertex_order.h: AlignToOriginal).
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "cli_util.h"
#include "command.h"
#include "famc/file_util.h"
#include "famc/io.h"
#include "famc/metrics.h"
#include "famc/vertex_order.h"

namespace famc::cli {
namespace {

struct EvalArgs {
  std::string original;
  std::string decoded;
  ReadFlags read;  // --fps and --animation sample the original only
  std::string per_frame_csv;
  bool json = false;
};

StatusOr<Animation> ReadNamed(const std::string& path, const ReadOptions& options,
                              const char* role) {
  StatusOr<Animation> animation = ReadAnimation(path, options);
  if (!animation.ok()) return animation.status().WithContext(std::string(role) + " " + path);
  return animation;
}

Status WritePerFrameCsv(const std::string& file, const std::vector<FrameError>& frames) {
  return WriteFileAtomically(file, [&](std::ostream& out) {
    out << "frame,kg,rms,max,sted_s\n";
    char line[160];
    for (size_t f = 0; f < frames.size(); ++f) {
      const FrameError& e = frames[f];
      std::snprintf(line, sizeof(line), "%zu,%.9g,%.9g,%.9g,%.9g\n", f, e.kg, e.rms, e.max,
                    e.sted_s);
      out << line;
    }
    return static_cast<bool>(out);
  });
}

void PrintHuman(const ErrorMeasures& m) {
  std::printf("KG       %.9g %%\n", m.kg);
  std::printf("STED     %.9g\n", m.sted);
  std::printf("STED_s   %.9g\n", m.sted_s);
  std::printf("STED_t   %.9g\n", m.sted_t);
  std::printf("max      %.9g (of bbox diagonal %.6g)\n", m.max, m.bbox_diagonal);
  std::printf("RMS      %.9g (of bbox diagonal)\n", m.rms);
}

void PrintJson(const ErrorMeasures& m) {
  nlohmann::json j;
  j["kg"] = m.kg;
  j["sted"] = m.sted;
  j["sted_s"] = m.sted_s;
  j["sted_t"] = m.sted_t;
  j["rms"] = m.rms;
  j["max"] = m.max;
  std::cout << j.dump(2) << "\n";
}

int FailEval(const Status& status) {
  std::fprintf(stderr, "famc eval: %s\n", status.ToString().c_str());
  return 1;
}

int RunEval(const EvalArgs& args) {
  StatusOr<Animation> original = ReadNamed(args.original, args.read.Options(), "original");
  if (!original.ok()) return FailEval(original.status());
  ReadOptions decoded_options;
  decoded_options.mesh_path = args.read.mesh;
  StatusOr<Animation> decoded = ReadNamed(args.decoded, decoded_options, "decoded");
  if (!decoded.ok()) return FailEval(decoded.status());
  // A decode of a `--vertex-order codec` stream comes in the codec's vertex order.
  StatusOr<Animation> aligned = AlignToOriginal(*original, *decoded);
  if (!aligned.ok()) return FailEval(aligned.status().WithContext("decoded " + args.decoded));
  const bool with_frames = !args.per_frame_csv.empty();
  StatusOr<ErrorAnalysis> analysis = AnalyzeError(*original, *aligned, {}, with_frames, false);
  if (!analysis.ok()) return FailEval(analysis.status());
  if (with_frames) {
    if (Status s = WritePerFrameCsv(args.per_frame_csv, analysis->frames); !s.ok())
      return FailEval(s.WithContext("--per-frame " + args.per_frame_csv));
  }
  if (args.json)
    PrintJson(analysis->measures);
  else
    PrintHuman(analysis->measures);
  return 0;
}

const Registrar kEval(
    "eval", "distortion of DECODED against ORIGINAL: KG, STED (s, t), max and RMS error",
    [](CLI::App* sub) -> std::function<int()> {
      auto args = std::make_shared<EvalArgs>();
      sub->add_option("original", args->original, "the original animation")->required();
      sub->add_option("decoded", args->decoded, "the decoded animation")->required();
      args->read.Add(sub);  // --mesh for both inputs, --fps/--animation for the original
      sub->add_flag("--json", args->json, "print {kg, sted, sted_s, sted_t, rms, max} as JSON");
      sub->add_option("--per-frame", args->per_frame_csv,
                      "write frame,kg,rms,max,sted_s per frame to this CSV file");
      return [args] { return RunEval(*args); };
    });

}  // namespace
}  // namespace famc::cli
