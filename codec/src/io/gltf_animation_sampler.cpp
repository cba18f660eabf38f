// Animation samplers: reading them with their channels' shapes checked, and interpolating them.
#include "io/gltf_animation_sampler.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "io/gltf_accessor.h"
#include "io/gltf_math.h"

namespace famc::io::gltf {
namespace {

const std::vector<int> kFloatOrNormalized = {
    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
    TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};

bool ParsePath(const std::string& path, TargetPath& out) {
  if (path == "translation")
    out = TargetPath::kTranslation;
  else if (path == "rotation")
    out = TargetPath::kRotation;
  else if (path == "scale")
    out = TargetPath::kScale;
  else if (path == "weights")
    out = TargetPath::kWeights;
  else
    return false;
  return true;
}

StatusOr<Interpolation> ParseInterpolation(const std::string& name, const std::string& what) {
  if (name.empty() || name == "LINEAR") return Interpolation::kLinear;
  if (name == "STEP") return Interpolation::kStep;
  if (name == "CUBICSPLINE") return Interpolation::kCubicSpline;
  return ParseError(what + ": unknown interpolation '" + name + "'");
}

// Reads sampler `s` of `anim` for a channel whose values have `width` floats.
StatusOr<Sampler> ReadSampler(const tinygltf::Model& model, const tinygltf::Animation& anim, int s,
                              int width, int value_type, const std::string& what,
                              const Limits& limits) {
  const tinygltf::AnimationSampler& in = anim.samplers[static_cast<size_t>(s)];
  Sampler out;
  out.width = width;
  FAMC_ASSIGN_OR_RETURN(out.interpolation, ParseInterpolation(in.interpolation, what));
  AccessorSpec time_spec{
      what + " input", {TINYGLTF_TYPE_SCALAR}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, limits.max_frames};
  FAMC_ASSIGN_OR_RETURN(FloatAccessor times, ReadFloatAccessor(model, in.input, time_spec));
  if (times.count == 0) return ParseError(what + ": the sampler has no keys");
  for (int64_t k = 1; k < times.count; ++k)
    if (!(times.values[k] > times.values[k - 1]))
      return ParseError(what + ": key times are not strictly increasing (key " + std::to_string(k) +
                        ": " + std::to_string(times.values[k]) + " after " +
                        std::to_string(times.values[k - 1]) + ")");
  const int64_t per_key =
      (out.interpolation == Interpolation::kCubicSpline ? 3 : 1) * static_cast<int64_t>(width);
  const int value_components = value_type == TINYGLTF_TYPE_SCALAR ? 1 : width;
  const int64_t expected = times.count * per_key / value_components;
  if (in.output < 0 || static_cast<size_t>(in.output) >= model.accessors.size() ||
      model.accessors[static_cast<size_t>(in.output)].count != static_cast<uint64_t>(expected))
    return ParseError(what + ": the output accessor does not hold " + std::to_string(expected) +
                      " elements (" + std::to_string(times.count) + " keys x " +
                      std::to_string(per_key) + " floats)");
  if (expected > limits.max_position_floats / value_components)
    return ResourceExhaustedError(what + ": " + std::to_string(expected) +
                                  " output elements exceed the limit of " +
                                  std::to_string(limits.max_position_floats) + " floats");
  AccessorSpec value_spec{what + " output", {value_type}, kFloatOrNormalized, expected};
  FAMC_ASSIGN_OR_RETURN(FloatAccessor values, ReadFloatAccessor(model, in.output, value_spec));
  out.times = std::move(times.values);
  out.values = std::move(values.values);
  return out;
}

}  // namespace

void EvaluateSampler(const Sampler& sampler, double t, bool rotation, double* out) {
  const auto& times = sampler.times;
  const int w = sampler.width;
  const bool cubic = sampler.interpolation == Interpolation::kCubicSpline;
  // The value of key k (CUBICSPLINE stores in-tangent, value, out-tangent per key).
  auto value = [&](size_t k, int part) {
    return sampler.values.data() + (cubic ? (3 * k + part) * w : k * w);
  };
  const size_t keys = times.size();
  const size_t next =
      static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  if (next == 0 || next == keys || sampler.interpolation == Interpolation::kStep) {
    const size_t k = next == 0 ? 0 : next - 1;
    std::copy(value(k, 1), value(k, 1) + w, out);
    return;
  }
  const size_t k = next - 1;
  const double dt = static_cast<double>(times[next]) - times[k];
  const double s = (t - times[k]) / dt;
  if (!cubic) {
    const float* a = value(k, 1);
    const float* b = value(next, 1);
    if (rotation) {
      const Quat q = Slerp({a[0], a[1], a[2], a[3]}, {b[0], b[1], b[2], b[3]}, s);
      std::copy(q.begin(), q.end(), out);
      return;
    }
    for (int c = 0; c < w; ++c) out[c] = a[c] + s * (static_cast<double>(b[c]) - a[c]);
    return;
  }
  // Cubic Hermite spline with the tangents scaled by the key interval (appendix C).
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  const float* v0 = value(k, 1);
  const float* b0 = value(k, 2);
  const float* v1 = value(next, 1);
  const float* a1 = value(next, 0);
  for (int c = 0; c < w; ++c)
    out[c] = h00 * v0[c] + h10 * dt * b0[c] + h01 * v1[c] + h11 * dt * a1[c];
  if (rotation) {
    Quat q = {out[0], out[1], out[2], out[3]};
    if (Normalize(q)) std::copy(q.begin(), q.end(), out);
  }
}

StatusOr<int> ChooseAnimation(const tinygltf::Model& model, const std::string& choice) {
  const auto count = static_cast<int>(model.animations.size());
  if (choice.empty()) {
    if (count == 0) return NotFoundError("the file has no animations");
    return 0;
  }
  for (int i = 0; i < count; ++i)
    if (model.animations[static_cast<size_t>(i)].name == choice) return i;
  int index = -1;
  const auto [end, ec] = std::from_chars(choice.data(), choice.data() + choice.size(), index);
  if (ec == std::errc() && end == choice.data() + choice.size() && index >= 0 && index < count)
    return index;
  std::string names;
  for (int i = 0; i < count; ++i) {
    const std::string& name = model.animations[static_cast<size_t>(i)].name;
    names += (i ? ", " : "") + std::to_string(i) + (name.empty() ? "" : " '" + name + "'");
  }
  return NotFoundError("no animation '" + choice + "'; the file has " +
                       (count == 0 ? std::string("none") : names));
}

int MorphTargetCount(const tinygltf::Model& model, int node) {
  const int mesh = model.nodes[static_cast<size_t>(node)].mesh;
  if (mesh < 0 || static_cast<size_t>(mesh) >= model.meshes.size()) return 0;
  const auto& primitives = model.meshes[static_cast<size_t>(mesh)].primitives;
  return primitives.empty() ? 0 : static_cast<int>(primitives.front().targets.size());
}

StatusOr<AnimationClip> ReadAnimationClip(const tinygltf::Model& model, int index,
                                          const Limits& limits) {
  const tinygltf::Animation& anim = model.animations[static_cast<size_t>(index)];
  AnimationClip clip;
  clip.name = anim.name;
  clip.samplers.resize(anim.samplers.size());
  std::vector<int> sampler_width(anim.samplers.size(), 0);
  for (size_t c = 0; c < anim.channels.size(); ++c) {
    const tinygltf::AnimationChannel& in = anim.channels[c];
    const std::string what = "animation " + std::to_string(index) + " channel " + std::to_string(c);
    Channel channel;
    // Channels without a node (e.g. for extensions) or with unknown paths are ignored.
    if (in.target_node < 0 || static_cast<size_t>(in.target_node) >= model.nodes.size() ||
        !ParsePath(in.target_path, channel.path))
      continue;
    channel.node = in.target_node;
    channel.sampler = in.sampler;
    if (in.sampler < 0 || static_cast<size_t>(in.sampler) >= anim.samplers.size())
      return ParseError(what + ": sampler " + std::to_string(in.sampler) + " does not exist");
    int width = 3, value_type = TINYGLTF_TYPE_VEC3;
    if (channel.path == TargetPath::kRotation) width = 4, value_type = TINYGLTF_TYPE_VEC4;
    if (channel.path == TargetPath::kWeights) {
      width = MorphTargetCount(model, channel.node);
      value_type = TINYGLTF_TYPE_SCALAR;
      if (width == 0)
        return ParseError(what + ": animates the weights of node " + std::to_string(channel.node) +
                          ", whose mesh has no morph targets");
    }
    int& used = sampler_width[static_cast<size_t>(in.sampler)];
    if (used == 0) {
      used = width;
      FAMC_ASSIGN_OR_RETURN(clip.samplers[static_cast<size_t>(in.sampler)],
                            ReadSampler(model, anim, in.sampler, width, value_type, what, limits));
    } else if (used != width) {
      return ParseError(what + ": sampler " + std::to_string(in.sampler) +
                        " is shared by channels of different widths");
    }
    clip.channels.push_back(channel);
  }
  return clip;
}

std::vector<double> ClipKeyTimes(const AnimationClip& clip) {
  std::vector<double> times;
  for (const Channel& channel : clip.channels) {
    const auto& keys = clip.samplers[static_cast<size_t>(channel.sampler)].times;
    times.insert(times.end(), keys.begin(), keys.end());
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace famc::io::gltf
