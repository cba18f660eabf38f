// Internal: one glTF animation, read and checked, and its samplers evaluated at any time
// (glTF 2.0 section 3.11 "Animations" and appendix C "Interpolation").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "famc/io.h"
#include "famc/status.h"
#include "io/gltf_tinygltf.h"

namespace famc::io::gltf {

enum class Interpolation { kStep, kLinear, kCubicSpline };
enum class TargetPath { kTranslation, kRotation, kScale, kWeights };

struct Sampler {
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<float> times;   // strictly increasing, finite
  std::vector<float> values;  // keys x width; CUBICSPLINE: keys x (in-tangent, value, out-tangent)
  int width = 0;              // floats per key value: 3, 4 or the morph target count
};

// The sampler's value at time `t` into out[0, width): the first value before the first key, the
// last after the last. `rotation`: LINEAR uses the shorter-arc slerp and CUBICSPLINE results are
// normalized, as the spec requires for quaternions.
void EvaluateSampler(const Sampler& sampler, double t, bool rotation, double* out);

struct Channel {
  int node = -1;
  TargetPath path = TargetPath::kTranslation;
  int sampler = -1;
};

struct AnimationClip {
  std::string name;
  std::vector<Sampler> samplers;
  std::vector<Channel> channels;  // only those whose target node exists and path is known
};

// Finds the animation `choice` names (an exact name first, else a decimal index; empty: the
// first). kNotFound lists the animations there are.
StatusOr<int> ChooseAnimation(const tinygltf::Model& model, const std::string& choice);

// Reads animation `index`: every sampler's keys (at most limits.max_frames) and values, checked
// against its channel (VEC3 / VEC4 / one weight per morph target of the node's mesh).
StatusOr<AnimationClip> ReadAnimationClip(const tinygltf::Model& model, int index,
                                          const Limits& limits);

// The sorted union of all key times of the clip's samplers that drive a channel.
std::vector<double> ClipKeyTimes(const AnimationClip& clip);

// The number of morph targets of node `node`'s mesh (0 without a mesh).
int MorphTargetCount(const tinygltf::Model& model, int node);

}  // namespace famc::io::gltf
