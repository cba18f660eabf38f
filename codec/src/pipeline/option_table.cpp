// The rows of the option table (famc/option_table.h) and the lookups over them. The parsing and
// checking of values is in option_values.cpp.
#include "famc/option_table.h"

#include <algorithm>
#include <type_traits>

namespace famc {

namespace {

template <auto Field>
OptionValue GetInt(const EncoderOptions& o) {
  return static_cast<int64_t>(o.*Field);
}
template <auto Field>
void SetInt(EncoderOptions& o, const OptionValue& v) {
  o.*Field = static_cast<std::remove_reference_t<decltype(o.*Field)>>(std::get<int64_t>(v));
}
template <auto Field>
OptionValue GetDouble(const EncoderOptions& o) {
  return o.*Field;
}
template <auto Field>
void SetDouble(EncoderOptions& o, const OptionValue& v) {
  o.*Field = std::get<double>(v);
}
template <auto Field>
OptionValue GetUint64(const EncoderOptions& o) {
  return static_cast<uint64_t>(o.*Field);
}
template <auto Field>
void SetUint64(EncoderOptions& o, const OptionValue& v) {
  o.*Field = std::get<uint64_t>(v);
}
template <bool EncoderOptions::*Field>
OptionValue GetBool(const EncoderOptions& o) {
  return o.*Field;
}
template <bool EncoderOptions::*Field>
void SetBool(EncoderOptions& o, const OptionValue& v) {
  o.*Field = std::get<bool>(v);
}
template <bool Improvements::*Field>
OptionValue GetImprovement(const EncoderOptions& o) {
  return o.improvements.*Field;
}
template <bool Improvements::*Field>
void SetImprovement(EncoderOptions& o, const OptionValue& v) {
  o.improvements.*Field = std::get<bool>(v);
}
// An enum's value is the index of its name in `Choices`; "" for a value outside the array.
template <auto Field, const auto& Choices>
OptionValue GetEnum(const EncoderOptions& o) {
  const auto index = static_cast<size_t>(o.*Field);
  return std::string(index < std::size(Choices) ? Choices[index].name : "");
}
template <auto Field, const auto& Choices>
void SetEnum(EncoderOptions& o, const OptionValue& v) {
  for (size_t i = 0; i < std::size(Choices); ++i)
    if (std::get<std::string>(v) == Choices[i].name)
      o.*Field = static_cast<std::remove_reference_t<decltype(o.*Field)>>(i);
}

constexpr char kQuantisation[] = "Quantisation";
constexpr char kSegmentation[] = "Segmentation";
constexpr char kResiduals[] = "Residuals";
constexpr char kImprovements[] = "Improvements";
constexpr char kControlPoints[] = "Control points";
constexpr char kRun[] = "Stream and run";

using O = EncoderOptions;
using I = Improvements;
using K = OptionKind;

constexpr OptionSpec kTable[] = {
    {.key = "qt",
     .flag = "qt",
     .label = "Transforms qt",
     .help = "control-point bits: step = key-frame bbox diagonal / 2^qt",
     .section = kQuantisation,
     .kind = K::kInt,
     .minimum = 1,
     .maximum = 24,
     .example = "10",
     .get = GetInt<&O::qt>,
     .set = SetInt<&O::qt>},
    {.key = "qw",
     .flag = "qw",
     .label = "Weights qw",
     .help = "skinning-weight bits: step = 2^-qw (weights are dimensionless)",
     .section = kQuantisation,
     .kind = K::kInt,
     .minimum = 1,
     .maximum = 20,
     .example = "6",
     .get = GetInt<&O::qw>,
     .set = SetInt<&O::qw>},
    {.key = "qr",
     .flag = "qr",
     .label = "Residuals qr",
     .help = "residual bits: step = bbox diagonal / 2^qr; 0 = no residuals",
     .section = kQuantisation,
     .kind = K::kInt,
     .minimum = 0,
     .maximum = 24,
     .zero_label = "off",
     .example = "5",
     .get = GetInt<&O::qr>,
     .set = SetInt<&O::qr>},
    {.key = "qr_quarters",
     .flag = "qr-quarters",
     .label = "Residual quarter bits",
     .help = "quarter bits added to qr: step = bbox diagonal / 2^(qr + qr_quarters / 4) (not 0: "
             "format 2)",
     .section = kQuantisation,
     .kind = K::kInt,
     .minimum = 0,
     .maximum = 3,
     .example = "2",
     .get = GetInt<&O::qr_quarters>,
     .set = SetInt<&O::qr_quarters>,
     .header_version = 2},
    {.key = "key_position_bits",
     .flag = "key-bits",
     .label = "Key-frame bits",
     .help = "Draco position bits of the key frame (floats carry 24 significant bits)",
     .section = kQuantisation,
     .kind = K::kInt,
     .minimum = 4,
     .maximum = 24,
     .example = "12",
     .get = GetInt<&O::key_position_bits>,
     .set = SetInt<&O::key_position_bits>},
    {.key = "vertex_order",
     .flag = "vertex-order",
     .label = "Vertex order",
     .help = "keep: decode in the input's vertex order; codec: vertices and triangles in the "
             "codec's order (smaller key frame; where Draco splits no vertex, else kept)",
     .section = kQuantisation,
     .kind = K::kEnum,
     .choices = kVertexOrderChoices,
     .in_stream_header = false,
     .example = "codec",
     .get = GetEnum<&O::vertex_order, kVertexOrderChoices>,
     .set = SetEnum<&O::vertex_order, kVertexOrderChoices>},
    {.key = "triangle_order",
     .flag = "triangle-order",
     .label = "Triangle order",
     .help = "with the vertex order kept: keep the input's triangle list exactly (for per-face or "
             "per-corner data), or codec: the same triangles in Draco's order (smaller key frame)",
     .section = kQuantisation,
     .kind = K::kEnum,
     .choices = kTriangleOrderChoices,
     .in_stream_header = false,
     .example = "keep",
     .get = GetEnum<&O::triangle_order, kTriangleOrderChoices>,
     .set = SetEnum<&O::triangle_order, kTriangleOrderChoices>},
    {.key = "threshold",
     .flag = "threshold",
     .label = "Threshold",
     .help = "segmentation stops when the cheapest collapse's RMS error exceeds this fraction of "
             "the bbox diagonal (while target_clusters is 0)",
     .section = kSegmentation,
     .kind = K::kDouble,
     .minimum = 0,
     .maximum = 1,
     .in_stream_header = false,
     .example = "0.01",
     .get = GetDouble<&O::threshold>,
     .set = SetDouble<&O::threshold>},
    {.key = "target_clusters",
     .flag = "clusters",
     .label = "Clusters",
     .help = "stop the segmentation at this many clusters; 0 = by the threshold",
     .section = kSegmentation,
     .kind = K::kInt,
     .minimum = 0,
     .maximum = 1e9,
     .in_stream_header = false,
     .zero_label = "auto (threshold)",
     .example = "40",
     .get = GetInt<&O::target_clusters>,
     .set = SetInt<&O::target_clusters>},
    {.key = "residual_mode",
     .flag = "residual-mode",
     .label = "Residual mode",
     .help = "how the residuals are predicted and coded",
     .section = kResiduals,
     .kind = K::kEnum,
     .choices = kResidualModeChoices,
     .example = "temporal",
     .get = GetEnum<&O::residual_mode, kResidualModeChoices>,
     .set = SetEnum<&O::residual_mode, kResidualModeChoices>},
    {.key = "dct_block",
     .flag = "dct-block",
     .label = "Block frames",
     .help = "frames per block of the residual coders (every mode; auto chooses per block) and "
             "of the trajectory coding (transform_ld)",
     .section = kResiduals,
     .kind = K::kInt,
     .minimum = 2,
     .maximum = 256,
     .example = "8",
     .get = GetInt<&O::dct_block>,
     .set = SetInt<&O::dct_block>},
    {.key = "ld_layers",
     .flag = "ld-layers",
     .label = "LD layers",
     .help = "layers of the layered decomposition (ld, dct-ld, lift-ld, auto); 1 = no decimation",
     .section = kResiduals,
     .kind = K::kInt,
     .minimum = 1,
     .maximum = 16,
     .example = "4",
     .get = GetInt<&O::ld_layers>,
     .set = SetInt<&O::ld_layers>,
     .header_version = 2},
    {.key = "ld_weights",
     .flag = "ld-weights",
     .label = "LD weights",
     .help = "spatial weights of the LD predictions over a vertex's decoded neighbours",
     .section = kResiduals,
     .kind = K::kEnum,
     .choices = kLdWeightsChoices,
     .example = "uniform",
     .get = GetEnum<&O::ld_weights, kLdWeightsChoices>,
     .set = SetEnum<&O::ld_weights, kLdWeightsChoices>,
     .header_version = 2},
    {.key = "neighbour_contexts",
     .flag = "neighbour-contexts",
     .label = "Neighbour contexts",
     .help = "residual context models from the decoded LD neighbours' levels and the layer "
             "(format-2 streams: residual modes other than dct and temporal)",
     .section = kResiduals,
     .kind = K::kBool,
     .example = "off",
     .get = GetBool<&O::neighbour_contexts>,
     .set = SetBool<&O::neighbour_contexts>,
     .header_version = 2},
    {.key = "virtual_edges",
     .flag = "virtual-edges",
     .label = "3.1 Virtual edges",
     .help = "3.1: join connected components at their closest average pair (off: random pairs)",
     .section = kImprovements,
     .kind = K::kBool,
     .example = "off",
     .get = GetImprovement<&I::virtual_edges>,
     .set = SetImprovement<&I::virtual_edges>},
    {.key = "neighbour_inclusion",
     .flag = "neighbour-inclusion",
     .label = "3.2 Neighbour inclusion",
     .help = "3.2: a small virtual cluster's cost includes its neighbours (encoder only)",
     .section = kImprovements,
     .kind = K::kBool,
     .example = "off",
     .get = GetImprovement<&I::neighbour_inclusion>,
     .set = SetImprovement<&I::neighbour_inclusion>},
    {.key = "renormalise",
     .flag = "renormalise",
     .label = "3.3 Renormalise",
     .help = "3.3: sum-to-one constrained weights, renormalised by the decoder",
     .section = kImprovements,
     .kind = K::kBool,
     .example = "off",
     .get = GetImprovement<&I::renormalise>,
     .set = SetImprovement<&I::renormalise>},
    {.key = "one_minus_w0",
     .flag = "one-minus-w0",
     .label = "3.4 One minus w0",
     .help = "3.4: store 1 - w0 instead of a vertex's own weight w0",
     .section = kImprovements,
     .kind = K::kBool,
     .example = "off",
     .get = GetImprovement<&I::one_minus_w0>,
     .set = SetImprovement<&I::one_minus_w0>},
    {.key = "cross_product",
     .flag = "cross-product",
     .label = "3.5 Cross product",
     .help = "3.5: predict the 4th control point by the cross product of the other two edges",
     .section = kImprovements,
     .kind = K::kBool,
     .example = "off",
     .get = GetImprovement<&I::cross_product>,
     .set = SetImprovement<&I::cross_product>},
    {.key = "basis",
     .flag = "basis",
     .label = "Control points",
     .help = "where a cluster transform's four control points sit in the key frame",
     .section = kControlPoints,
     .kind = K::kEnum,
     .choices = kControlPointBasisChoices,
     .example = "origin",
     .get = GetEnum<&O::basis, kControlPointBasisChoices>,
     .set = SetEnum<&O::basis, kControlPointBasisChoices>},
    {.key = "cross_product_scale",
     .flag = "cross-scale",
     .label = "Cross-product scale",
     .help = "how the 3.5 prediction of the 4th control point is normalised",
     .section = kControlPoints,
     .kind = K::kEnum,
     .choices = kCrossProductScaleChoices,
     .example = "radius",
     .get = GetEnum<&O::cross_product_scale, kCrossProductScaleChoices>,
     .set = SetEnum<&O::cross_product_scale, kCrossProductScaleChoices>},
    {.key = "transform_ld",
     .flag = "transform-ld",
     .label = "Trajectory coding",
     .help = "code the control-point trajectories with the residual block coders (auto per "
             "block) instead of frame-to-frame DPCM",
     .section = kControlPoints,
     .kind = K::kBool,
     .example = "on",
     .get = GetBool<&O::transform_ld>,
     .set = SetBool<&O::transform_ld>,
     .header_version = 2},
    {.key = "barycentre_removal",
     .flag = "barycentre-removal",
     .label = "Barycentre removal",
     .help = "fit transforms and weights around each frame's coded barycentre (MPEG reference)",
     .section = kControlPoints,
     .kind = K::kBool,
     .example = "on",
     .get = GetBool<&O::barycentre_removal>,
     .set = SetBool<&O::barycentre_removal>,
     .header_version = 2},
    {.key = "segment_frames",
     .flag = "segment",
     .label = "Segment frames",
     .help = "frames per independently decodable segment; 0 = one segment with every frame",
     .section = kRun,
     .kind = K::kInt,
     .minimum = 0,
     .maximum = 1e9,
     .in_stream_header = false,
     .zero_label = "one segment",
     .example = "10",
     .get = GetInt<&O::segment_frames>,
     .set = SetInt<&O::segment_frames>},
    {.key = "seed",
     .flag = "seed",
     .label = "Seed",
     .help =
         "seed of the random virtual edges (3.1 off) and of tie-breaking; same seed, same bytes",
     .section = kRun,
     .kind = K::kUint64,
     .minimum = 0,
     .maximum = 9007199254740991,  // 2^53 - 1: every JSON reader keeps it exact
     .in_stream_header = false,
     .example = "7",
     .get = GetUint64<&O::seed>,
     .set = SetUint64<&O::seed>},
    {.key = "threads",
     .flag = "threads",
     .label = "Threads",
     .help = "worker threads; 0 = all cores; the stream never depends on it",
     .section = kRun,
     .kind = K::kInt,
     .minimum = 0,
     .maximum = 1024,
     .changes_stream = false,
     .in_stream_header = false,
     .zero_label = "all cores",
     .example = "1",
     .get = GetInt<&O::threads>,
     .set = SetInt<&O::threads>},
};

constexpr OptionShorthand kShorthands[] = {
    {"mode", "MODE", "original | improved: every improvement off (the paper's baseline) or on"},
    {"improvements", "LIST",
     "a list of improvements that are on, e.g. virtual-edges,renormalise (the others are off)"},
};

}  // namespace

std::span<const OptionSpec> OptionTable() { return kTable; }
std::span<const OptionShorthand> OptionShorthands() { return kShorthands; }

bool IsImprovement(const OptionSpec& spec) {
  return std::string_view(spec.section) == kImprovements;
}

const OptionSpec* FindOption(std::string_view name) {
  if (name.starts_with("--")) name.remove_prefix(2);
  for (const OptionSpec& spec : kTable)
    if (name == spec.key || name == spec.flag) return &spec;
  return nullptr;
}

int32_t ClampToOptionRange(std::string_view key, int64_t value) {
  const OptionSpec* spec = FindOption(key);
  if (spec == nullptr || spec->kind != OptionKind::kInt || key != spec->key)
    return static_cast<int32_t>(value);
  return static_cast<int32_t>(
      std::clamp(value, static_cast<int64_t>(spec->minimum), static_cast<int64_t>(spec->maximum)));
}

Status EncoderOptions::Validate() const {
  for (const OptionSpec& spec : kTable) FAMC_RETURN_IF_ERROR(CheckOption(*this, spec));
  return Status::Ok();
}

}  // namespace famc
