// The encoder's stage cache against fresh encodes, one row per encoder option: change the option
// alone and the cached encode must give the bytes of a fresh encode, rerunning exactly the stage
// that uses the option and the stages after it. A stage key that forgets an option reuses a stale
// result, so its row fails (each row's change is checked to alter the fresh bytes).
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "famc/encoder.h"
#include "synthetic.h"

namespace famc {
namespace {

// The number of fields of an aggregate: the most initialisers T{...} accepts (each AnyField
// converts to any field type; it is only named in unevaluated requires-expressions).
struct AnyField {
  template <class T>
  operator T() const;
};
template <class T, class... Fields>
constexpr int AggregateFieldCount() {
  if constexpr (requires { T{Fields{}..., AnyField{}}; })
    return AggregateFieldCount<T, Fields..., AnyField>();
  else
    return sizeof...(Fields);
}

enum class FirstStage { kKeyFrame, kSegmentation, kTransforms, kWeights, kResiduals, kNone };

struct OptionRow {
  const char* name;                 // the field
  void (*change)(EncoderOptions&);  // sets a value other than Base()'s
  FirstStage first_rerun;           // the stage that uses it; kNone: no stage (bytes unchanged)
};

// Every field of EncoderOptions and of Improvements, in declaration order.
constexpr OptionRow kOptionRows[] = {
    {"qt", [](EncoderOptions& o) { o.qt = 9; }, FirstStage::kTransforms},
    {"qw", [](EncoderOptions& o) { o.qw = 5; }, FirstStage::kWeights},
    {"qr", [](EncoderOptions& o) { o.qr = 5; }, FirstStage::kResiduals},
    {"qr_quarters", [](EncoderOptions& o) { o.qr_quarters = 2; }, FirstStage::kResiduals},
    {"key_position_bits", [](EncoderOptions& o) { o.key_position_bits = 10; },
     FirstStage::kKeyFrame},
    {"vertex_order", [](EncoderOptions& o) { o.vertex_order = VertexOrder::kCodec; },
     FirstStage::kKeyFrame},
    {"triangle_order", [](EncoderOptions& o) { o.triangle_order = TriangleOrder::kKeep; },
     FirstStage::kKeyFrame},
    {"threshold", [](EncoderOptions& o) { o.threshold *= 4; }, FirstStage::kSegmentation},
    {"target_clusters", [](EncoderOptions& o) { o.target_clusters = 6; },
     FirstStage::kSegmentation},
    {"segment_frames", [](EncoderOptions& o) { o.segment_frames = 7; }, FirstStage::kTransforms},
    {"residual_mode", [](EncoderOptions& o) { o.residual_mode = ResidualMode::kTemporal; },
     FirstStage::kResiduals},
    {"dct_block", [](EncoderOptions& o) { o.dct_block = 2; }, FirstStage::kResiduals},
    {"ld_layers", [](EncoderOptions& o) { o.ld_layers = 2; }, FirstStage::kResiduals},
    {"ld_weights", [](EncoderOptions& o) { o.ld_weights = LdWeights::kUniform; },
     FirstStage::kResiduals},
    {"transform_ld", [](EncoderOptions& o) { o.transform_ld = true; }, FirstStage::kTransforms},
    {"barycentre_removal", [](EncoderOptions& o) { o.barycentre_removal = true; },
     FirstStage::kTransforms},
    {"neighbour_contexts", [](EncoderOptions& o) { o.neighbour_contexts = false; },
     FirstStage::kResiduals},
    {"improvements.virtual_edges", [](EncoderOptions& o) { o.improvements.virtual_edges ^= true; },
     FirstStage::kSegmentation},
    {"improvements.neighbour_inclusion",
     [](EncoderOptions& o) { o.improvements.neighbour_inclusion ^= true; },
     FirstStage::kSegmentation},
    {"improvements.renormalise", [](EncoderOptions& o) { o.improvements.renormalise ^= true; },
     FirstStage::kWeights},
    {"improvements.one_minus_w0", [](EncoderOptions& o) { o.improvements.one_minus_w0 ^= true; },
     FirstStage::kWeights},
    {"improvements.cross_product", [](EncoderOptions& o) { o.improvements.cross_product ^= true; },
     FirstStage::kTransforms},
    {"basis", [](EncoderOptions& o) { o.basis = ControlPointBasis::kOriginAxes; },
     FirstStage::kTransforms},
    {"cross_product_scale",
     [](EncoderOptions& o) { o.cross_product_scale = CrossProductScale::kRadius; },
     FirstStage::kTransforms},
    {"seed", [](EncoderOptions& o) { o.seed = 7; }, FirstStage::kSegmentation},
    {"threads", [](EncoderOptions& o) { o.threads = 1; }, FirstStage::kNone},
};

// Options under which every row's change alters the stream: the threshold decides (no cluster
// target), random virtual edges (so the seed matters), several segments and DCT blocks.
EncoderOptions Base() {
  EncoderOptions o;
  o.target_clusters = 0;
  o.threshold = 0.01;
  o.segment_frames = 5;
  o.dct_block = 4;
  o.residual_mode = ResidualMode::kAuto;  // so that the LD layers and weights matter
  o.improvements.virtual_edges = false;
  o.threads = 2;
  return o;
}

constexpr const char* kStageNames[] = {"key frame", "segmentation", "transforms", "weights",
                                       "residuals"};

bool Ran(const StageRuns& runs, int stage) {
  const bool StageRuns::*fields[] = {&StageRuns::key_frame, &StageRuns::segmentation,
                                     &StageRuns::transforms, &StageRuns::weights,
                                     &StageRuns::residuals};
  return runs.*fields[stage];
}

TEST(EncoderCacheTable, HasARowForEveryOption) {
  // EncoderOptions holds Improvements as one field; each improvement has its own row.
  constexpr int fields =
      AggregateFieldCount<EncoderOptions>() - 1 + AggregateFieldCount<Improvements>();
  EXPECT_EQ(std::size(kOptionRows), static_cast<size_t>(fields))
      << "a field was added to EncoderOptions or Improvements: give it a row in kOptionRows";
}

TEST(EncoderCacheTable, ChangingOneOptionGivesTheBytesOfAFreshEncode) {
  const auto animation = std::make_shared<const Animation>(testing::WavySheet());
  const auto base = EncodeAnimation(*animation, Base());
  ASSERT_TRUE(base.ok()) << base.status().ToString();
  for (const OptionRow& row : kOptionRows) {
    SCOPED_TRACE(row.name);
    EncoderOptions changed = Base();
    row.change(changed);
    const auto fresh = EncodeAnimation(*animation, changed);
    ASSERT_TRUE(fresh.ok()) << fresh.status().ToString();
    // A change that left the bytes alone could not reveal a key that forgot it.
    EXPECT_EQ(fresh->bytes == base->bytes, row.first_rerun == FirstStage::kNone);

    Encoder encoder(animation);
    ASSERT_TRUE(encoder.Encode(Base()).ok());
    const auto cached = encoder.Encode(changed);
    ASSERT_TRUE(cached.ok()) << cached.status().ToString();
    EXPECT_TRUE(cached->bytes == fresh->bytes)
        << "the cached encode (" << cached->bytes.size() << " bytes) is not the fresh one ("
        << fresh->bytes.size() << " bytes): a stage key misses " << row.name;
    for (int stage = 0; stage < static_cast<int>(FirstStage::kNone); ++stage)
      EXPECT_EQ(Ran(encoder.last_runs(), stage), stage >= static_cast<int>(row.first_rerun))
          << "stage " << kStageNames[stage];

    const auto back = encoder.Encode(Base());  // and back: the base bytes again
    ASSERT_TRUE(back.ok()) << back.status().ToString();
    EXPECT_TRUE(back->bytes == base->bytes) << "returning to the base options";
  }
}

}  // namespace
}  // namespace famc
