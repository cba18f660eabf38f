// `famc info INPUT [--mesh PATH] [--fps N] [--animation A] [--json]`: frames, vertices,
// triangles, connected components, bounding-box diagonal and frame rate of an animation input.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.h"
#include "command.h"
#include "famc/animation.h"
#include "famc/io.h"

namespace famc::cli {
namespace {

struct InfoArgs {
  std::string input;
  ReadFlags read;
  bool json = false;
};

struct AnimationSummary {
  int32_t frames = 0;
  int32_t vertices = 0;
  int64_t triangles = 0;
  int32_t components = 0;
  double bbox_diagonal = 0;
  double frame_rate = 0;
};

AnimationSummary Summarize(const Animation& anim) {
  AnimationSummary s;
  s.frames = anim.frame_count;
  s.vertices = anim.vertex_count;
  s.triangles = static_cast<int64_t>(anim.triangles.size());
  ConnectedComponents(anim.vertex_count, anim.triangles, &s.components);
  s.bbox_diagonal = BoundingBoxDiagonal(anim);
  s.frame_rate = anim.frame_rate;
  return s;
}

void PrintHuman(const std::string& input, const AnimationSummary& s) {
  std::printf("input        %s\n", input.c_str());
  std::printf("frames       %d\n", s.frames);
  std::printf("vertices     %d\n", s.vertices);
  std::printf("triangles    %lld\n", static_cast<long long>(s.triangles));
  std::printf("components   %d\n", s.components);
  std::printf("bbox diag    %.6g\n", s.bbox_diagonal);
  if (s.frame_rate > 0)
    std::printf("frame rate   %.6g fps\n", s.frame_rate);
  else
    std::printf("frame rate   unknown\n");
}

void PrintJson(const std::string& input, const AnimationSummary& s) {
  nlohmann::json j;
  j["input"] = input;
  j["frames"] = s.frames;
  j["vertices"] = s.vertices;
  j["triangles"] = s.triangles;
  j["components"] = s.components;
  j["bbox_diagonal"] = s.bbox_diagonal;
  j["frame_rate"] = s.frame_rate;
  std::cout << j.dump(2) << "\n";
}

}  // namespace

// Reads an animation input (folder, mesh, .wrl, .pc2/.mdd, glTF) and prints its summary.
// Returns the exit code: 0, or 1 with the error on stderr.
int RunInfoOnAnimation(const std::filesystem::path& input, const ReadOptions& options,
                       bool json) {
  StatusOr<Animation> anim = ReadAnimation(input, options);
  if (!anim.ok()) {
    std::fprintf(stderr, "famc info: %s\n", anim.status().ToString().c_str());
    return 1;
  }
  const AnimationSummary summary = Summarize(*anim);
  if (json)
    PrintJson(input.string(), summary);
  else
    PrintHuman(input.string(), summary);
  return 0;
}

namespace {

int RunInfo(const InfoArgs& args) {
  const std::filesystem::path input(args.input);
  if (IsFamcStream(input)) return RunInfoOnStream(input, args.json);
  return RunInfoOnAnimation(input, args.read.Options(), args.json);
}

const Registrar kInfo(
    "info", "Describe an animation (frames, vertices, triangles, components) or a .famc stream",
    [](CLI::App* sub) -> std::function<int()> {
      auto args = std::make_shared<InfoArgs>();
      sub->add_option("input", args->input,
                      "Animation: frame folder, .obj/.off/.ply, .wrl, .pc2, .mdd, .gltf, .glb")
          ->required();
      args->read.Add(sub);
      sub->add_flag("--json", args->json, "Print JSON instead of text");
      return [args] { return RunInfo(*args); };
    });

}  // namespace
}  // namespace famc::cli
