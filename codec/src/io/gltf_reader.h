// Internal: a glTF scene sampled into an Animation (the behaviour is documented in famc/io.h).
#pragma once

#include <filesystem>
#include <vector>

#include "famc/animation.h"
#include "famc/io.h"
#include "famc/status.h"
#include "io/gltf_tinygltf.h"

namespace famc::io::gltf {

// The sampling times: the animation's own key times when they are uniform (every key within
// 0.1% of an interval of t0 + k * interval), else t0 + k / rate for rate = `requested_rate`
// (when > 0) or 30, up to the last key (within 0.1% of a frame). `rate` is the frame rate to report
// (uniform keys: the key rate, snapped to a multiple of 0.001 fps when within 1e-4 of it).
struct FrameTimes {
  std::vector<double> times;
  double rate = 0;
};
StatusOr<FrameTimes> ChooseFrameTimes(const std::filesystem::path& file,
                                      const std::vector<double>& key_times, double requested_rate,
                                      const Limits& limits);

// Samples the scene of `model` (already parsed from `file`, which names it in messages).
StatusOr<Animation> AnimationFromModel(const std::filesystem::path& file,
                                       const tinygltf::Model& model, const ReadOptions& options);

// Reads a .gltf or .glb file (external buffers beside it).
StatusOr<Animation> ReadGltf(const std::filesystem::path& file, const ReadOptions& options);

}  // namespace famc::io::gltf
