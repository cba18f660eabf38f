// glTF scenes sampled into one Animation: mesh instances in the documented order, posed at
// each frame time, morphed, then skinned or moved with their node (glTF 2.0 section 3.7.3).
#include "io/gltf_reader.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "io/gltf_accessor.h"
#include "io/gltf_animation_sampler.h"
#include "io/gltf_document.h"
#include "io/gltf_pose.h"
#include "io/gltf_primitive.h"
#include "io/io_mesh.h"

namespace famc::io::gltf {
namespace fs = std::filesystem;
namespace {

constexpr double kDefaultRate = 30;

struct Skin {
  std::vector<int> joints;         // node per joint
  std::vector<Mat4> inverse_bind;  // per joint
};

// One primitive of one mesh node, placed at vertices [first_vertex, + geometry.vertex_count).
struct Instance {
  int node = -1;
  int skin = -1;
  int32_t first_vertex = 0;
  PrimitiveGeometry geometry;
};

struct Scene {
  std::vector<Skin> skins;
  std::vector<Instance> instances;
  int64_t vertex_count = 0;
  std::vector<Triangle> triangles;
};

StatusOr<Skin> ReadSkin(const tinygltf::Model& model, int index) {
  const tinygltf::Skin& in = model.skins[static_cast<size_t>(index)];
  const std::string what = "skin " + std::to_string(index);
  if (in.joints.empty()) return ParseError(what + " has no joints");
  Skin skin;
  for (int joint : in.joints) {
    if (joint < 0 || static_cast<size_t>(joint) >= model.nodes.size())
      return ParseError(what + ": joint node " + std::to_string(joint) + " does not exist");
    skin.joints.push_back(joint);
  }
  skin.inverse_bind.assign(skin.joints.size(), Identity());
  if (in.inverseBindMatrices < 0) return skin;
  // The spec allows more matrices than joints; more than there are nodes is absurd.
  const AccessorSpec spec{what + " inverseBindMatrices",
                          {TINYGLTF_TYPE_MAT4},
                          {TINYGLTF_COMPONENT_TYPE_FLOAT},
                          static_cast<int64_t>(std::max(in.joints.size(), model.nodes.size()))};
  FAMC_ASSIGN_OR_RETURN(const FloatAccessor m,
                        ReadFloatAccessor(model, in.inverseBindMatrices, spec));
  if (m.count < static_cast<int64_t>(skin.joints.size()))
    return ParseError(spec.what + ": " + std::to_string(m.count) + " matrices for " +
                      std::to_string(skin.joints.size()) + " joints");
  for (size_t j = 0; j < skin.joints.size(); ++j)
    skin.inverse_bind[j] = MatrixFromColumnMajor(m.values.data() + j * 16);
  return skin;
}

StatusOr<std::vector<int>> SceneRoots(const tinygltf::Model& model, const PoseEvaluator& pose) {
  if (model.scenes.empty()) return pose.Roots();
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (static_cast<size_t>(scene) >= model.scenes.size())
    return ParseError("scene " + std::to_string(scene) + " does not exist");
  for (int node : model.scenes[static_cast<size_t>(scene)].nodes)
    if (node < 0 || static_cast<size_t>(node) >= model.nodes.size())
      return ParseError("scene " + std::to_string(scene) + ": node " + std::to_string(node) +
                        " does not exist");
  return model.scenes[static_cast<size_t>(scene)].nodes;
}

// Every primitive of every mesh node of the scene, in depth-first pre-order of the nodes.
StatusOr<Scene> CollectScene(const tinygltf::Model& model, const PoseEvaluator& pose,
                             const Limits& limits) {
  Scene scene;
  for (size_t s = 0; s < model.skins.size(); ++s) {
    FAMC_ASSIGN_OR_RETURN(Skin skin, ReadSkin(model, static_cast<int>(s)));
    scene.skins.push_back(std::move(skin));
  }
  FAMC_ASSIGN_OR_RETURN(const std::vector<int> roots, SceneRoots(model, pose));
  for (const int n : pose.PreOrder(roots)) {
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(n)];
    if (node.mesh < 0) continue;
    if (node.skin >= 0 && static_cast<size_t>(node.skin) >= scene.skins.size())
      return ParseError("node " + std::to_string(n) + ": skin " + std::to_string(node.skin) +
                        " does not exist");
    const int joints =
        node.skin < 0 ? 0
                      : static_cast<int>(scene.skins[static_cast<size_t>(node.skin)].joints.size());
    const auto& primitives = model.meshes[static_cast<size_t>(node.mesh)].primitives;
    for (size_t p = 0; p < primitives.size(); ++p) {
      if (primitives[p].targets.size() != primitives.front().targets.size())
        return ParseError("mesh " + std::to_string(node.mesh) +
                          ": its primitives have different numbers of morph targets");
      const PrimitiveBudget budget{
          limits.max_vertices - scene.vertex_count,
          limits.max_triangles - static_cast<int64_t>(scene.triangles.size())};
      Instance instance;
      instance.node = n;
      instance.skin = node.skin;
      instance.first_vertex = static_cast<int32_t>(scene.vertex_count);
      auto geometry = ReadPrimitive(model, node.mesh, static_cast<int>(p), joints, budget);
      if (!geometry.ok()) return geometry.status().WithContext("node " + std::to_string(n));
      instance.geometry = std::move(*geometry);
      for (const Triangle& t : instance.geometry.triangles)
        scene.triangles.push_back({t[0] + instance.first_vertex, t[1] + instance.first_vertex,
                                   t[2] + instance.first_vertex});
      scene.vertex_count += instance.geometry.vertex_count;
      scene.instances.push_back(std::move(instance));
    }
  }
  if (scene.instances.empty()) return NotFoundError("the scene has no triangle mesh");
  return scene;
}

// World positions of one instance at `pose`: morph targets, then linear blend skinning with the
// joint matrices world(joint) * inverseBind (the skinned node's own transform is ignored, as the
// spec requires), or the node's world matrix for an unskinned mesh.
void PlaceInstance(const Instance& in, const Scene& scene, const Pose& pose, float* out) {
  const PrimitiveGeometry& g = in.geometry;
  const std::vector<double>& weights = pose.weights[static_cast<size_t>(in.node)];
  std::vector<Mat4> joint_matrices;
  if (in.skin >= 0) {
    const Skin& skin = scene.skins[static_cast<size_t>(in.skin)];
    for (size_t j = 0; j < skin.joints.size(); ++j)
      joint_matrices.push_back(
          Multiply(pose.world[static_cast<size_t>(skin.joints[j])], skin.inverse_bind[j]));
  }
  const Mat4& node_world = pose.world[static_cast<size_t>(in.node)];
  for (int32_t v = 0; v < g.vertex_count; ++v) {
    const size_t at = static_cast<size_t>(v) * 3;
    double p[3] = {g.positions[at], g.positions[at + 1], g.positions[at + 2]};
    for (size_t t = 0; t < g.targets.size(); ++t) {
      if (g.targets[t].empty() || weights[t] == 0) continue;
      for (int c = 0; c < 3; ++c) p[c] += weights[t] * g.targets[t][at + c];
    }
    Vec3 q{0, 0, 0};
    if (in.skin < 0) {
      q = TransformPoint(node_world, p);
    } else {
      for (int k = 0; k < g.influences; ++k) {
        const size_t i = static_cast<size_t>(v) * g.influences + k;
        if (g.weights[i] == 0) continue;
        const Vec3 moved = TransformPoint(joint_matrices[g.joints[i]], p);
        for (int c = 0; c < 3; ++c) q[c] += g.weights[i] * moved[c];
      }
    }
    for (int c = 0; c < 3; ++c) out[at + c] = static_cast<float>(q[c]);
  }
}

}  // namespace

StatusOr<FrameTimes> ChooseFrameTimes(const fs::path& file, const std::vector<double>& keys,
                                      double requested_rate, const Limits& limits) {
  FrameTimes frames;
  const double t0 = keys.empty() ? 0.0 : keys.front();
  const double duration = keys.empty() ? 0.0 : keys.back() - t0;
  if (requested_rate <= 0 && keys.size() >= 2) {
    const double interval = duration / static_cast<double>(keys.size() - 1);
    // 0.1% of an interval, plus the rounding of float key times (long animations at high rates).
    bool uniform = interval > 0;
    for (size_t k = 0; k < keys.size() && uniform; ++k)
      uniform = std::abs(keys[k] - (t0 + static_cast<double>(k) * interval)) <=
                1e-3 * interval + 4e-7 * std::abs(keys[k]);
    if (uniform) {
      if (static_cast<int64_t>(keys.size()) > limits.max_frames)
        return ResourceExhaustedError(file.string() + ": " + std::to_string(keys.size()) +
                                      " key times exceed the limit of " +
                                      std::to_string(limits.max_frames) + " frames");
      frames.times = keys;
      frames.rate = 1.0 / interval;
      const double snapped = std::round(frames.rate * 1000) / 1000;
      if (std::abs(snapped - frames.rate) <= 1e-4 * frames.rate) frames.rate = snapped;
      return frames;
    }
  }
  frames.rate = requested_rate > 0 ? requested_rate : kDefaultRate;
  // The tolerance (0.1% of a frame, as for uniform keys) keeps the last key when the duration is
  // a whole number of frames up to float key times; later times clamp to that key anyway.
  const double count = std::floor(duration * frames.rate + 1e-3) + 1;
  if (!(count <= static_cast<double>(limits.max_frames)))
    return ResourceExhaustedError(file.string() + ": " + std::to_string(duration) + " s at " +
                                  std::to_string(frames.rate) + " fps exceed the limit of " +
                                  std::to_string(limits.max_frames) + " frames");
  frames.times.resize(static_cast<size_t>(count));
  for (size_t k = 0; k < frames.times.size(); ++k)
    frames.times[k] = t0 + static_cast<double>(k) / frames.rate;
  return frames;
}

namespace {

StatusOr<Animation> Sample(const fs::path& file, const tinygltf::Model& model,
                           const ReadOptions& options) {
  const Limits& limits = options.limits;
  AnimationClip clip;
  const bool animated = !model.animations.empty() || !options.animation.empty();
  if (animated) {
    FAMC_ASSIGN_OR_RETURN(const int index, ChooseAnimation(model, options.animation));
    FAMC_ASSIGN_OR_RETURN(clip, ReadAnimationClip(model, index, limits));
  }
  FAMC_ASSIGN_OR_RETURN(const PoseEvaluator evaluator,
                        PoseEvaluator::Create(model, animated ? &clip : nullptr));
  FAMC_ASSIGN_OR_RETURN(Scene scene, CollectScene(model, evaluator, limits));
  FAMC_ASSIGN_OR_RETURN(const FrameTimes frames,
                        ChooseFrameTimes(file, ClipKeyTimes(clip), options.frame_rate, limits));
  const auto frame_count = static_cast<int64_t>(frames.times.size());
  FAMC_RETURN_IF_ERROR(CheckAnimationSize(file, frame_count, scene.vertex_count, limits));

  Animation anim;
  anim.vertex_count = static_cast<int32_t>(scene.vertex_count);
  anim.frame_count = static_cast<int32_t>(frame_count);
  anim.frame_rate = frames.rate;
  anim.triangles = std::move(scene.triangles);
  anim.positions.resize(static_cast<size_t>(frame_count * scene.vertex_count * 3));
  Pose pose;
  for (int32_t f = 0; f < anim.frame_count; ++f) {
    if (options.progress.cancelled()) return CancelledError("sampling the frames was cancelled");
    evaluator.Evaluate(frames.times[static_cast<size_t>(f)], pose);
    for (const Instance& instance : scene.instances)
      PlaceInstance(instance, scene, pose, anim.position(f, instance.first_vertex));
    for (const float x : anim.frame(f))
      if (!std::isfinite(x))
        return ParseError("frame " + std::to_string(f) +
                          " has a non-finite position (the transforms overflow float)");
    options.progress.Report(static_cast<double>(f + 1) / anim.frame_count, "sampling frames");
  }
  return anim;
}

}  // namespace

StatusOr<Animation> AnimationFromModel(const fs::path& file, const tinygltf::Model& model,
                                       const ReadOptions& options) {
  StatusOr<Animation> anim = Sample(file, model, options);
  if (anim.ok() || anim.status().message().rfind(file.string(), 0) == 0) return anim;
  return anim.status().WithContext(file.string());
}

StatusOr<Animation> ReadGltf(const fs::path& file, const ReadOptions& options) {
  FAMC_ASSIGN_OR_RETURN(const tinygltf::Model model, LoadDocument(file, options.limits));
  return AnimationFromModel(file, model, options);
}

}  // namespace famc::io::gltf
