// `famc decode IN.famc -o OUT [--format obj|off|ply|pc2|glb|gltf] [--morph dense|sparse]`
#include <cstdio>
#include <filesystem>

#include "cli_util.h"
#include "command.h"
#include "famc/file_util.h"
#include "famc/io.h"

namespace famc::cli {
namespace {

struct DecodeArgs {
  std::string input, output, format = "obj", morph = "dense";
  bool quiet = false;
};

int RunDecode(DecodeArgs& a) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a.output, ec) && fs::equivalent(a.input, a.output, ec))
    return Fail(
        InvalidArgumentError("refusing to write the decoded animation over its input " + a.input));
  auto bytes = ReadFileBytes(a.input);
  if (!bytes.ok()) return Fail(bytes.status());
  ProgressBar bar(!a.quiet);
  DecoderOptions options;
  options.progress = bar.context();
  auto dec = Decode(*bytes, options);
  bar.Finish();
  if (!dec.ok()) return Fail(dec.status().WithContext(a.input));
  Status s;
  fs::path written = a.output;
  if (a.format == "glb" || a.format == "gltf") {
    GltfWriteOptions go;
    go.binary = a.format == "glb";
    go.morph_storage = a.morph == "sparse" ? GltfMorphStorage::kSparse : GltfMorphStorage::kDense;
    if (written.extension() != "." + a.format) written += "." + a.format;
    s = WriteGltf(dec->animation, written, go);
  } else if (a.format == "pc2") {
    if (written.extension() != ".pc2") written += ".pc2";
    s = WriteAnimation(dec->animation, written);
  } else {
    auto format = ParseFrameFormat(a.format);
    if (!format.ok()) return Fail(format.status());
    WriteOptions wo;
    wo.base_name = fs::path(a.input).stem().string();
    s = WriteFrames(dec->animation, a.output, *format, wo);
  }
  if (!s.ok()) return Fail(s);
  std::printf("%s: %d frames x %d vertices -> %s\n", a.input.c_str(), dec->animation.frame_count,
              dec->animation.vertex_count, written.c_str());
  return 0;
}

Registrar kRegistrar(
    "decode", "decode a .famc stream to mesh frames, a point cache or glTF", [](CLI::App* sub) {
      auto a = std::make_shared<DecodeArgs>();
      sub->add_option("input", a->input, ".famc file")->required();
      sub->add_option("-o,--output", a->output,
                      "output folder (obj/off/ply), or .pc2, .glb or .gltf file")
          ->required();
      sub->add_option("--format", a->format, "obj | off | ply | pc2 | glb | gltf")
          ->capture_default_str();
      sub->add_option("--morph", a->morph,
                      "glb/gltf: morph targets as dense accessors or sparse ones (only the "
                      "vertices that differ from the key frame)")
          ->check(CLI::IsMember({"dense", "sparse"}))
          ->capture_default_str();
      sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
      return [a] { return RunDecode(*a); };
    });

}  // namespace
}  // namespace famc::cli
