// glTF output: the key frame as a mesh, later frames as morph targets played by a weights
// animation (the layout is documented at WriteGltf in famc/io.h).
#include <algorithm>
#include <cstring>
#include <limits>
#include <ostream>
#include <string>

#include "famc/file_util.h"
#include "famc/io.h"
#include "io/gltf_tinygltf.h"

namespace famc {
namespace fs = std::filesystem;
namespace {

constexpr double kDefaultRate = 25;  // Animation's default, for a rate of 0 (unknown)
constexpr uint64_t kMaxGlbBytes = std::numeric_limits<uint32_t>::max();
// The weights accessor has frames x targets elements; glTF counts and our reader stay below 2^31.
constexpr int64_t kMaxWeightElements = std::numeric_limits<int32_t>::max();

// Builds the one buffer and its views and accessors.
class ModelBuilder {
 public:
  explicit ModelBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.resize(1); }

  // A view over `bytes` appended to the buffer (4-byte aligned); returns its index.
  int AddView(const void* bytes, size_t size, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    data.resize((data.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  // An accessor of `count` elements of `type`; `view` -1 means zeros (for sparse accessors).
  int AddAccessor(int view, int component_type, int type, size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = component_type;
    a.type = type;
    a.count = count;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  tinygltf::Accessor& accessor(int index) { return model_.accessors[static_cast<size_t>(index)]; }

 private:
  tinygltf::Model& model_;
};

// Sets min and max of a float VEC3 or SCALAR accessor (required for POSITION and animation
// inputs by the spec) from its full, zero-filled content `values`.
void SetBounds(tinygltf::Accessor& a, const std::vector<float>& values, int components) {
  a.minValues.assign(components, std::numeric_limits<double>::infinity());
  a.maxValues.assign(components, -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < values.size(); ++i) {
    const auto c = i % static_cast<size_t>(components);
    a.minValues[c] = std::min<double>(a.minValues[c], values[i]);
    a.maxValues[c] = std::max<double>(a.maxValues[c], values[i]);
  }
}

// Makes accessor `a` sparse over zeros: `indices` (increasing) and their VEC3/SCALAR `values`.
void MakeSparse(ModelBuilder& b, int a, const std::vector<uint32_t>& indices,
                const std::vector<float>& values) {
  if (indices.empty()) return;  // all zeros: an accessor without a bufferView
  const int index_view = b.AddView(indices.data(), indices.size() * 4, 0);
  const int value_view = b.AddView(values.data(), values.size() * 4, 0);
  auto& sparse = b.accessor(a).sparse;
  sparse.isSparse = true;
  sparse.count = static_cast<int>(indices.size());
  sparse.indices = {0, index_view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT};
  sparse.values = {value_view, 0};
}

template <typename Index>
int AddIndicesAs(ModelBuilder& b, const Animation& anim, int component_type) {
  std::vector<Index> idx;
  idx.reserve(anim.triangles.size() * 3);
  for (const Triangle& t : anim.triangles)
    for (int32_t v : t) idx.push_back(static_cast<Index>(v));
  const int view =
      b.AddView(idx.data(), idx.size() * sizeof(Index), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  return b.AddAccessor(view, component_type, TINYGLTF_TYPE_SCALAR, idx.size());
}

int AddIndices(ModelBuilder& b, const Animation& anim) {
  if (anim.vertex_count < 65536)
    return AddIndicesAs<uint16_t>(b, anim, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  return AddIndicesAs<uint32_t>(b, anim, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
}

// The morph target of frame f: frame f - frame 0, dense or sparse.
int AddTarget(ModelBuilder& b, const Animation& anim, int32_t f, GltfMorphStorage storage) {
  const std::span<const float> base = anim.frame(0), frame = anim.frame(f);
  std::vector<float> delta(base.size());
  for (size_t i = 0; i < base.size(); ++i) delta[i] = frame[i] - base[i];
  const auto v_count = static_cast<size_t>(anim.vertex_count);
  int a = -1;
  if (storage == GltfMorphStorage::kDense) {
    const int view = b.AddView(delta.data(), delta.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    a = b.AddAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v_count);
  } else {
    a = b.AddAccessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v_count);
    std::vector<uint32_t> moved;
    std::vector<float> values;
    for (size_t v = 0; v < v_count; ++v) {
      if (std::memcmp(&base[v * 3], &frame[v * 3], 3 * sizeof(float)) == 0) continue;
      moved.push_back(static_cast<uint32_t>(v));
      values.insert(values.end(), delta.begin() + v * 3, delta.begin() + v * 3 + 3);
    }
    MakeSparse(b, a, moved, values);
  }
  SetBounds(b.accessor(a), delta, 3);
  return a;
}

// The weights animation: key k at k / rate, weights e_(k-1) (all 0 at key 0), LINEAR.
void AddWeightsAnimation(ModelBuilder& b, tinygltf::Model& model, const Animation& anim,
                         GltfMorphStorage storage) {
  const double rate = anim.frame_rate > 0 ? anim.frame_rate : kDefaultRate;
  const auto frames = static_cast<size_t>(anim.frame_count);
  const size_t targets = frames - 1;
  std::vector<float> times(frames);
  for (size_t k = 0; k < frames; ++k) times[k] = static_cast<float>(static_cast<double>(k) / rate);
  const int time_view = b.AddView(times.data(), frames * 4, 0);
  const int input =
      b.AddAccessor(time_view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, frames);
  SetBounds(b.accessor(input), times, 1);
  int output = -1;
  if (storage == GltfMorphStorage::kDense) {
    std::vector<float> weights(frames * targets, 0.0f);
    for (size_t k = 1; k < frames; ++k) weights[k * targets + (k - 1)] = 1.0f;
    const int view = b.AddView(weights.data(), weights.size() * 4, 0);
    output =
        b.AddAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, weights.size());
  } else {
    output =
        b.AddAccessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, frames * targets);
    std::vector<uint32_t> ones;
    for (size_t k = 1; k < frames; ++k) ones.push_back(static_cast<uint32_t>(k * targets + k - 1));
    MakeSparse(b, output, ones, std::vector<float>(ones.size(), 1.0f));
  }
  tinygltf::Animation animation;
  animation.name = anim.name.empty() ? "famc" : anim.name;
  tinygltf::AnimationSampler sampler;
  sampler.input = input;
  sampler.output = output;
  sampler.interpolation = "LINEAR";
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  animation.channels.push_back(channel);
  model.animations.push_back(animation);
}

Status CheckSize(const Animation& anim, const GltfWriteOptions& options) {
  const auto frames = static_cast<int64_t>(anim.frame_count);
  const int64_t weights = frames * (frames - 1);
  if (weights > kMaxWeightElements)
    return ResourceExhaustedError(std::to_string(frames) +
                                  " frames need more than 2^31 morph weights (one target per "
                                  "frame); glTF output holds at most 46341 frames");
  const int64_t v = anim.vertex_count;
  const int64_t dense =
      12 * v * frames + 12 * static_cast<int64_t>(anim.triangles.size()) + 4 * frames + 4 * weights;
  if (options.morph_storage == GltfMorphStorage::kDense &&
      static_cast<uint64_t>(dense) > kMaxGlbBytes)
    return ResourceExhaustedError("the glTF buffer would need " + std::to_string(dense) +
                                  " bytes, more than a GLB's 4 GiB; use sparse morph targets");
  return Status::Ok();
}

}  // namespace

Status WriteGltf(const Animation& animation, const fs::path& file,
                 const GltfWriteOptions& options) {
  if (Status st = animation.Validate(); !st.ok())
    return st.WithContext("cannot write the animation");
  FAMC_RETURN_IF_ERROR(CheckSize(animation, options));
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "famc";
  ModelBuilder b(model);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.indices = AddIndices(b, animation);
  std::vector<float> base(animation.frame(0).begin(), animation.frame(0).end());
  const int position_view = b.AddView(base.data(), base.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
  const int position =
      b.AddAccessor(position_view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                    static_cast<size_t>(animation.vertex_count));
  SetBounds(b.accessor(position), base, 3);
  primitive.attributes["POSITION"] = position;
  tinygltf::Mesh mesh;
  mesh.name = animation.name;
  std::vector<tinygltf::Value> names;
  for (int32_t f = 1; f < animation.frame_count; ++f) {
    if (options.progress.cancelled())
      return CancelledError("writing " + file.string() + " was cancelled");
    primitive.targets.push_back({{"POSITION", AddTarget(b, animation, f, options.morph_storage)}});
    names.emplace_back("frame_" + std::to_string(f));
    options.progress.Report(static_cast<double>(f) / animation.frame_count, "writing glTF");
  }
  mesh.primitives.push_back(primitive);
  if (animation.frame_count > 1) {
    mesh.weights.assign(static_cast<size_t>(animation.frame_count - 1), 0.0);
    mesh.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(names)}});
    AddWeightsAnimation(b, model, animation, options.morph_storage);
  }
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = animation.name;
  model.nodes.push_back(node);
  model.scenes.push_back({});
  model.scenes[0].nodes = {0};
  model.defaultScene = 0;
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);
  if (model.buffers[0].data.size() > kMaxGlbBytes - (1u << 20))
    return ResourceExhaustedError(file.string() + ": the glTF buffer has " +
                                  std::to_string(model.buffers[0].data.size()) +
                                  " bytes, more than a GLB's 4 GiB");
  Status st = WriteFileAtomically(file, [&](std::ostream& out) {
    tinygltf::TinyGLTF writer;
    return writer.WriteGltfSceneToStream(&model, out, !options.binary, options.binary) &&
           static_cast<bool>(out);
  });
  if (st.ok()) options.progress.Report(1.0, "writing glTF");
  return st;
}

}  // namespace famc
