#include "famc/encoder.h"

#include <chrono>
#include <optional>

#include "famc/vertex_order.h"
#include "pipeline/encoder_stages.h"

namespace famc {

namespace {

template <class Key, class Result>
struct Cached {
  Key key;
  Result result;
};

// The cached stages in pipeline order (the container stage always runs).
enum class Stage { kKeyFrame, kSegmentation, kTransforms, kWeights, kResiduals };

struct StageFields {
  bool StageRuns::*ran;
  double StageSeconds::*seconds;
};
constexpr StageFields kStageFields[] = {
    {&StageRuns::key_frame, &StageSeconds::key_frame},
    {&StageRuns::segmentation, &StageSeconds::segmentation},
    {&StageRuns::transforms, &StageSeconds::transforms},
    {&StageRuns::weights, &StageSeconds::weights},
    {&StageRuns::residuals, &StageSeconds::residuals},
};

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Progress of one stage mapped onto [lo, hi] of the whole encode.
ProgressContext SubProgress(const ProgressContext& progress, double lo, double hi) {
  ProgressContext p;
  p.cancel = progress.cancel;
  if (progress.progress)
    p.progress = [&progress, lo, hi](double f, std::string_view stage) {
      progress.Report(lo + (hi - lo) * f, stage);
    };
  return p;
}

}  // namespace

struct Encoder::Cache {
  std::shared_ptr<const Animation> animation;
  EncoderCaching caching = EncoderCaching::kInteractive;
  bool validated = false;
  StageRuns runs;
  StageSeconds seconds;

  std::optional<Cached<KeyFrameKey, KeyFrameStage>> key_frame;
  std::optional<Cached<SegmentationKey, SegmentationStage>> segmentation;
  std::optional<Cached<TransformsKey, TransformsStage>> transforms;
  std::optional<Cached<WeightsKey, WeightsStage>> weights;
  std::optional<Cached<ResidualsKey, ResidualsStage>> residuals;
  // Built from the key frame when an LD-ordered residual mode first needs them.
  std::optional<Cached<ResidualToolsKey, ResidualTools>> residual_tools;

  // Drops `first` and every stage after it (their inputs are about to change).
  void DropFrom(Stage first) {
    switch (first) {
      case Stage::kKeyFrame:
        key_frame.reset();
        residual_tools.reset();
        [[fallthrough]];
      case Stage::kSegmentation:
        segmentation.reset();
        [[fallthrough]];
      case Stage::kTransforms:
        transforms.reset();
        [[fallthrough]];
      case Stage::kWeights:
        weights.reset();
        [[fallthrough]];
      case Stage::kResiduals:
        residuals.reset();
    }
  }

  // Keeps `slot` when it holds the result for `key`; otherwise drops this stage and the later
  // ones and runs `run`. The result is stored only when the stage succeeds, so a failed or
  // cancelled run leaves no partial result behind.
  template <class Key, class Result, class Run>
  Status Refresh(Stage stage, std::optional<Cached<Key, Result>>& slot, const Key& key, Run run) {
    if (slot && slot->key == key) return Status::Ok();
    DropFrom(stage);
    const auto start = Clock::now();
    StatusOr<Result> result = run();
    if (!result.ok()) return result.status();
    slot.emplace(Cached<Key, Result>{key, std::move(result).value()});
    const StageFields& fields = kStageFields[static_cast<int>(stage)];
    runs.*fields.ran = true;
    seconds.*fields.seconds = SecondsSince(start);
    return Status::Ok();
  }

  // Runs the five cached stages as needed for `keys`.
  Status RefreshStages(const EncoderKeys& keys, int threads, const ProgressContext& progress);
};

Status Encoder::Cache::RefreshStages(const EncoderKeys& keys, int threads,
                                     const ProgressContext& progress) {
  const Animation& anim = *animation;
  auto context = [&](double lo, double hi) {
    return StageContext{threads, SubProgress(progress, lo, hi)};
  };
  auto cancelled = [&] {
    return progress.cancelled() ? CancelledError("encoding cancelled") : Status::Ok();
  };
  FAMC_RETURN_IF_ERROR(Refresh(Stage::kKeyFrame, key_frame, keys.key_frame, [&] {
    return RunKeyFrameStage(anim, keys.key_frame, context(0.0, 0.05));
  }));
  FAMC_RETURN_IF_ERROR(cancelled());
  // Later stages code the animation in the stream's vertex order.
  const Animation& coded = key_frame->result.coded ? *key_frame->result.coded : *animation;
  FAMC_RETURN_IF_ERROR(Refresh(Stage::kSegmentation, segmentation, keys.segmentation, [&] {
    return RunSegmentationStage(coded, key_frame->result, keys.segmentation, context(0.05, 0.6));
  }));
  FAMC_RETURN_IF_ERROR(cancelled());
  FAMC_RETURN_IF_ERROR(Refresh(Stage::kTransforms, transforms, keys.transforms, [&] {
    return RunTransformsStage(coded, key_frame->result, segmentation->result, keys.transforms,
                              context(0.6, 0.7));
  }));
  FAMC_RETURN_IF_ERROR(cancelled());
  FAMC_RETURN_IF_ERROR(Refresh(Stage::kWeights, weights, keys.weights, [&] {
    const double prediction_bytes = 8.0 * 3 * anim.vertex_count * (anim.frame_count - 1.0);
    const bool keep_prediction = caching == EncoderCaching::kInteractive &&
                                 prediction_bytes <= static_cast<double>(kPredictionCacheBytes);
    return RunWeightsStage(coded, key_frame->result, segmentation->result, transforms->result,
                           keys.weights, keep_prediction, context(0.7, 0.8));
  }));
  FAMC_RETURN_IF_ERROR(cancelled());
  const bool needs_tools = ResidualsNeedTools(keys.residuals);
  const ResidualToolsKey tools_key = MakeResidualToolsKey(keys.residuals);
  FAMC_RETURN_IF_ERROR(Refresh(Stage::kResiduals, residuals, keys.residuals, [&] {
    if (needs_tools && !(residual_tools && residual_tools->key == tools_key))
      residual_tools.emplace(Cached<ResidualToolsKey, ResidualTools>{
          tools_key, RunResidualToolsStage(coded, key_frame->result, tools_key)});
    return RunResidualsStage(coded, key_frame->result, transforms->result, weights->result,
                             keys.residuals, needs_tools ? &residual_tools->result : nullptr,
                             context(0.8, 1.0));
  }));
  return cancelled();
}

Encoder::Encoder(std::shared_ptr<const Animation> animation, EncoderCaching caching)
    : cache_(std::make_unique<Cache>()) {
  cache_->animation = std::move(animation);
  cache_->caching = caching;
}
Encoder::~Encoder() = default;
const StageRuns& Encoder::last_runs() const { return cache_->runs; }
const Animation& Encoder::animation() const { return *cache_->animation; }

StatusOr<EncodeResult> Encoder::Encode(const EncoderOptions& o, const ProgressContext& progress) {
  const auto start = Clock::now();
  FAMC_RETURN_IF_ERROR(o.Validate());
  Cache& c = *cache_;
  const Animation& anim = *c.animation;
  if (anim.vertex_count < 1 || anim.frame_count < 1)
    return InvalidArgumentError("cannot encode an empty animation");
  if (!c.validated) {
    FAMC_RETURN_IF_ERROR(anim.Validate());
    c.validated = true;
  }
  c.runs = {};
  c.seconds = {};
  const EncoderKeys keys = MakeEncoderKeys(o, anim.frame_count);
  FAMC_RETURN_IF_ERROR(c.RefreshStages(keys, o.threads, progress));

  const auto container_start = Clock::now();
  const StageResults stages{c.key_frame->result, c.segmentation->result, c.transforms->result,
                            c.weights->result, c.residuals->result};
  FAMC_ASSIGN_OR_RETURN(ContainerStage container, RunContainerStage(anim, keys, stages));
  c.seconds.container = SecondsSince(container_start);

  EncodeResult result;
  result.bytes = std::move(container.bytes);
  Animation& recon = result.reconstruction;
  recon.vertex_count = anim.vertex_count;
  recon.frame_count = anim.frame_count;
  recon.frame_rate = anim.frame_rate;
  recon.triangles = anim.triangles;  // in every order setting: the input's list
  recon.name = anim.name;

  result.partition = stages.segmentation.segmentation.cluster_of_vertex;
  result.weights = stages.weights.weights;

  EncodeStats& st = result.stats;
  st.bytes = result.bytes.size();
  st.chunk_bytes = container.chunk_bytes;
  st.key_frame = container.key_frame;
  const double vf = static_cast<double>(anim.vertex_count) * anim.frame_count;
  st.bpfv = 8.0 * st.bytes / vf;
  st.bpfv_no_key = 8.0 * (st.bytes - st.chunk_bytes.key_frame) / vf;
  st.clusters = stages.segmentation.segmentation.cluster_count;
  st.residual_blocks = stages.residuals.blocks;
  st.transform_blocks = stages.transforms.blocks;
  st.stage_seconds = c.seconds;
  const std::vector<int32_t>& map = stages.key_frame.encoding.input_of_coded;
  // Last, as `stages` refers to it: a one-shot encoder hands its residual stage's frames over.
  if (c.caching == EncoderCaching::kOneShot) {
    recon.positions = std::move(c.residuals->result.reconstruction);
    c.residuals.reset();
  } else {
    recon.positions = stages.residuals.reconstruction;
  }
  if (!map.empty()) {  // coded in the codec's vertex order: results in the input's
    recon = ToInputOrder(recon, map, anim.triangles);
    result.partition = ToInputOrder(result.partition, map);
    result.weights = ToInputOrder(result.weights, map);
    result.input_of_coded = map;
  }
  st.seconds = SecondsSince(start);
  progress.Report(1.0, "done");
  return result;
}

StatusOr<EncodeResult> EncodeAnimation(const Animation& animation, const EncoderOptions& options,
                                       const ProgressContext& progress) {
  // The encoder lives only in this call, so it may borrow the caller's animation.
  Encoder encoder(std::shared_ptr<const Animation>(&animation, [](const Animation*) {}),
                  EncoderCaching::kOneShot);
  return encoder.Encode(options, progress);
}

}  // namespace famc
