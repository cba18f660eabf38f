// Node hierarchy and posing.
#include "io/gltf_pose.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace famc::io::gltf {
namespace {

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// The node's own transform and default morph weights (node.weights, else the mesh's, else 0).
StatusOr<std::vector<double>> RestWeights(const tinygltf::Model& model, int n) {
  const tinygltf::Node& node = model.nodes[static_cast<size_t>(n)];
  const auto count = static_cast<size_t>(MorphTargetCount(model, n));
  std::vector<double> weights = node.weights;
  if (weights.empty() && node.mesh >= 0)
    weights = model.meshes[static_cast<size_t>(node.mesh)].weights;
  if (weights.empty()) weights.assign(count, 0.0);
  if (weights.size() != count || !AllFinite(weights))
    return ParseError("node " + std::to_string(n) + ": " + std::to_string(weights.size()) +
                      " default morph weights for " + std::to_string(count) +
                      " targets, or a non-finite weight");
  return weights;
}

}  // namespace

StatusOr<PoseEvaluator> PoseEvaluator::Create(const tinygltf::Model& model,
                                              const AnimationClip* clip) {
  PoseEvaluator e;
  e.model_ = &model;
  e.clip_ = clip;
  const size_t count = model.nodes.size();
  e.parent_.assign(count, -1);
  e.rest_.resize(count);
  for (size_t n = 0; n < count; ++n) {
    const tinygltf::Node& node = model.nodes[n];
    const std::string what = "node " + std::to_string(n);
    if (node.mesh >= 0 && static_cast<size_t>(node.mesh) >= model.meshes.size())
      return ParseError(what + ": mesh " + std::to_string(node.mesh) + " does not exist");
    for (int child : node.children) {
      if (child < 0 || static_cast<size_t>(child) >= count)
        return ParseError(what + ": child " + std::to_string(child) + " does not exist");
      if (e.parent_[static_cast<size_t>(child)] != -1 || static_cast<size_t>(child) == n)
        return ParseError(what + ": node " + std::to_string(child) +
                          " has more than one parent (the hierarchy must be a forest)");
      e.parent_[static_cast<size_t>(child)] = static_cast<int>(n);
    }
    Rest& r = e.rest_[n];
    if (!AllFinite(node.matrix) || !AllFinite(node.translation) || !AllFinite(node.rotation) ||
        !AllFinite(node.scale))
      return ParseError(what + ": a non-finite transform value");
    if (!node.matrix.empty()) {
      if (node.matrix.size() != 16) return ParseError(what + ": matrix has not 16 values");
      r.has_matrix = true;
      r.matrix = MatrixFromColumnMajor(node.matrix.data());
    }
    if (!node.translation.empty() && node.translation.size() != 3)
      return ParseError(what + ": translation has not 3 values");
    if (!node.scale.empty() && node.scale.size() != 3)
      return ParseError(what + ": scale has not 3 values");
    if (!node.rotation.empty() && node.rotation.size() != 4)
      return ParseError(what + ": rotation has not 4 values");
    if (!node.translation.empty()) std::copy_n(node.translation.begin(), 3, r.translation.begin());
    if (!node.scale.empty()) std::copy_n(node.scale.begin(), 3, r.scale.begin());
    if (!node.rotation.empty()) std::copy_n(node.rotation.begin(), 4, r.rotation.begin());
    if (!Normalize(r.rotation)) return ParseError(what + ": rotation is a zero quaternion");
    FAMC_ASSIGN_OR_RETURN(r.weights, RestWeights(model, static_cast<int>(n)));
  }
  if (clip != nullptr) {
    for (const Channel& c : clip->channels)
      if (c.path != TargetPath::kWeights && e.rest_[static_cast<size_t>(c.node)].has_matrix)
        return ParseError("node " + std::to_string(c.node) +
                          " has a matrix and is animated (glTF requires TRS for animated nodes)");
  }
  e.order_ = e.PreOrder(e.Roots());
  // Every node has at most one parent, so a node missing from the walk lies on a cycle.
  if (e.order_.size() != count) return ParseError("the node hierarchy has a cycle");
  return e;
}

std::vector<int> PoseEvaluator::Roots() const {
  std::vector<int> roots;
  for (size_t n = 0; n < parent_.size(); ++n)
    if (parent_[n] < 0) roots.push_back(static_cast<int>(n));
  return roots;
}

std::vector<int> PoseEvaluator::PreOrder(const std::vector<int>& roots) const {
  std::vector<int> order;
  std::vector<char> seen(parent_.size(), 0);
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (n < 0 || static_cast<size_t>(n) >= parent_.size() || seen[static_cast<size_t>(n)]) continue;
    seen[static_cast<size_t>(n)] = 1;
    order.push_back(n);
    const auto& children = model_->nodes[static_cast<size_t>(n)].children;
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  return order;
}

void PoseEvaluator::Evaluate(double t, Pose& pose) const {
  const size_t count = rest_.size();
  std::vector<Vec3> translation(count), scale(count);
  std::vector<Quat> rotation(count);
  std::vector<char> animated(count, 0);
  pose.world.resize(count);
  pose.weights.resize(count);
  for (size_t n = 0; n < count; ++n) {
    translation[n] = rest_[n].translation;
    rotation[n] = rest_[n].rotation;
    scale[n] = rest_[n].scale;
    pose.weights[n] = rest_[n].weights;
  }
  if (clip_ != nullptr) {
    for (const Channel& c : clip_->channels) {
      const auto n = static_cast<size_t>(c.node);
      const Sampler& sampler = clip_->samplers[static_cast<size_t>(c.sampler)];
      switch (c.path) {
        case TargetPath::kTranslation:
          EvaluateSampler(sampler, t, false, translation[n].data());
          break;
        case TargetPath::kScale:
          EvaluateSampler(sampler, t, false, scale[n].data());
          break;
        case TargetPath::kRotation:
          EvaluateSampler(sampler, t, true, rotation[n].data());
          if (!Normalize(rotation[n])) rotation[n] = {0, 0, 0, 1};
          break;
        case TargetPath::kWeights:
          EvaluateSampler(sampler, t, false, pose.weights[n].data());
          break;
      }
      if (c.path != TargetPath::kWeights) animated[n] = 1;
    }
  }
  for (const int node : order_) {
    const auto n = static_cast<size_t>(node);
    const Mat4 local = rest_[n].has_matrix && !animated[n]
                           ? rest_[n].matrix
                           : ComposeTrs(translation[n], rotation[n], scale[n]);
    const int parent = parent_[n];
    pose.world[n] = parent < 0 ? local : Multiply(pose.world[static_cast<size_t>(parent)], local);
  }
}

}  // namespace famc::io::gltf
