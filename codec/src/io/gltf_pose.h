// Internal: the node hierarchy of a glTF model posed at a time: every node's world matrix and
// every node's morph weights, with an animation clip's channels applied (glTF 2.0 sections 3.5
// "Nodes and Hierarchy" and 3.11 "Animations").
#pragma once

#include <vector>

#include "famc/status.h"
#include "io/gltf_animation_sampler.h"
#include "io/gltf_math.h"
#include "io/gltf_tinygltf.h"

namespace famc::io::gltf {

struct Pose {
  std::vector<Mat4> world;                   // per node
  std::vector<std::vector<double>> weights;  // per node: its mesh's morph weights (may be empty)
};

class PoseEvaluator {
 public:
  // Checks the hierarchy (child indices exist, at most one parent, no cycles) and the nodes'
  // own transforms (finite; matrix or TRS of the right lengths; a node with a matrix is not
  // animated). `clip` may be null (the rest pose); it must outlive the evaluator.
  static StatusOr<PoseEvaluator> Create(const tinygltf::Model& model, const AnimationClip* clip);

  // The pose at time `t` (seconds); `pose` is resized as needed, so it can be reused.
  void Evaluate(double t, Pose& pose) const;

  // Nodes in depth-first pre-order from `roots` (each root's children in order).
  std::vector<int> PreOrder(const std::vector<int>& roots) const;
  // The nodes without a parent, in index order.
  std::vector<int> Roots() const;

 private:
  struct Rest {
    bool has_matrix = false;
    Mat4 matrix = Identity();
    Vec3 translation{0, 0, 0};
    Quat rotation{0, 0, 0, 1};
    Vec3 scale{1, 1, 1};
    std::vector<double> weights;
  };
  const tinygltf::Model* model_ = nullptr;
  const AnimationClip* clip_ = nullptr;
  std::vector<int> parent_;
  std::vector<int> order_;  // parents before children
  std::vector<Rest> rest_;
};

}  // namespace famc::io::gltf
