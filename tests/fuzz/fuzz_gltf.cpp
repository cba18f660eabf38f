// Fuzzes the glTF reader on .glb or .gltf bytes: the container and JSON checks, tinygltf's
// parser, the accessors and the sampling. External files are refused (no base folder). The
// limits are tighter than the defaults so that accepted sizes stay below libFuzzer's malloc
// limit; the checks themselves are the same.
#include <cstddef>
#include <cstdint>
#include <span>

#include "famc/io.h"
#include "fuzz_support.h"
#include "io/gltf_document.h"
#include "io/gltf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  famc::ReadOptions options;
  options.limits.max_vertices = 1 << 18;
  options.limits.max_triangles = 1 << 19;
  options.limits.max_frames = 1 << 12;
  options.limits.max_position_floats = 1 << 22;
  options.limits.max_file_bytes = 1 << 24;
  const auto model =
      famc::io::gltf::ParseDocument("fuzz.glb", std::span(data, size), {}, options.limits);
  if (!model.ok()) {
    FAMC_FUZZ_CHECK(!model.status().message().empty());
    return 0;
  }
  const auto anim = famc::io::gltf::AnimationFromModel("fuzz.glb", *model, options);
  if (!anim.ok()) {
    FAMC_FUZZ_CHECK(!anim.status().message().empty());
    return 0;
  }
  famc::fuzz::CheckAnimationShape(*anim);
  FAMC_FUZZ_CHECK(anim->frame_count >= 1);
  FAMC_FUZZ_CHECK(anim->Validate().ok());
  return 0;
}
