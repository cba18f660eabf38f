// famc/options.h: the encoder's typed options.
//
// Units: `threshold` is a relative RMS error (see SegmentationThreshold below); quantisation bit
// counts set steps relative to the key frame's bounding-box diagonal d:
//   control points  step_T = d / 2^qt
//   weights         step_W = 1 / 2^qw         (weights are dimensionless)
//   residuals       step_R = d / 2^(qr + qr_quarters / 4)   (qr == 0: no residuals at all)
// Plain value types; copying is cheap; no thread-safety concerns.
#pragma once

#include <cstdint>
#include <string>

#include "famc/status.h"

namespace famc {

// The five improvements of Petřík & Váša (paper section 3), each switchable. Each has one name
// everywhere: the field, the JSON key, the command-line flag (with '-' for '_'), the GUI label
// and docs/options.md (famc/option_table.h).
struct Improvements {
  bool virtual_edges = true;        // 3.1: component pairs joined at the closest average pair
  bool neighbour_inclusion = true;  // 3.2: neighbours join small virtual clusters (cost only)
  bool renormalise = true;          // 3.3: sum-to-one constrained LS, renormalised in the decoder
  bool one_minus_w0 = true;         // 3.4: store 1 - w0 instead of w0
  bool cross_product = true;        // 3.5: predict the 4th control point by a cross product

  static Improvements None() { return {false, false, false, false, false}; }
  static Improvements All() { return {}; }
  bool operator==(const Improvements&) const = default;
};

// Parses "original" (none), "improved" / "all" (all five), or a comma-separated subset of
// virtual-edges, neighbour-inclusion, renormalise, one-minus-w0, cross-product ("none" = empty;
// '_' for '-' and the older spellings neighbor-inclusion, renormalize, sum-to-one are accepted).
// ImprovementsToString gives "original", "improved" or the list.
StatusOr<Improvements> ParseImprovements(const std::string& text);
std::string ImprovementsToString(const Improvements& improvements);

// The names of an enum's values, indexed by the value: `name` is what JSON, the command line and
// docs/options.md use, `label` what the GUI shows. Adding a value to an enum below is one line in
// its array (the option table, the CLI, the inspector and the docs follow).
struct OptionChoice {
  const char* name;
  const char* label;
  const char* help;
  const char* alias = nullptr;  // an older spelling still accepted on input, or null
};

// Where the four control points of a cluster transform sit in the key frame (docs/DESIGN.md 4.3).
enum class ControlPointBasis : uint8_t {
  kCentroidRadius = 0,  // M1 = cluster centroid, M(1+k) = M1 + r e_k, r = RMS radius (default)
  kOriginAxes = 1,      // the paper's: origin and the unit axes
};
inline constexpr OptionChoice kControlPointBasisChoices[] = {
    {"centroid", "Centroid + RMS radius", "M1 = cluster centroid, M(1+k) = M1 + r e_k"},
    {"origin", "Origin + unit axes (paper)", "the paper's: the origin and the unit axes"},
};

// How the cross-product prediction of M4 is normalised (improvement 3.5).
enum class CrossProductScale : uint8_t {
  kRadius = 0,         // (M2-M1) x (M3-M1) / r: exact for rigid motion
  kGeometricMean = 1,  // divided by sqrt(|M2-M1| |M3-M1|): exact for uniform scale too
};
inline constexpr OptionChoice kCrossProductScaleChoices[] = {
    {"radius", "Radius r", "(M2-M1) x (M3-M1) / r: exact for rigid motion"},
    {"geometric", "Geometric mean", "divided by sqrt(|M2-M1| |M3-M1|): exact for uniform scale"},
};

// How residuals are coded (DESIGN.md 4.5). Every mode uses the dead-zone quantiser of step_R.
// Format version 1 knows kDct and kTemporal only; the others need version 2.
enum class ResidualMode : uint8_t {
  kDct = 0,       // DCT-II along time over blocks of frames
  kTemporal = 1,  // closed-loop previous-frame (DPCM) prediction
  kLift = 2,      // 5/3 lifting wavelet along time (the MPEG reference's alternative to the DCT)
  kLd = 3,        // Layered Decomposition: spatial + previous-frame prediction from decoded
                  // coarser-layer neighbours, closed loop, context-adaptive levels
  kDctLd = 4,     // DCT along time, LD spatial prediction of the coefficients
  kLiftLd = 5,    // lifting along time, LD spatial prediction of the coefficients
  kAuto = 6,      // per block of frames the mode above of least rate-distortion cost
};
inline constexpr int kCodedResidualModeCount = 6;  // kDct .. kLiftLd (what a block can use)

inline constexpr OptionChoice kResidualModeChoices[] = {
    {"dct", "DCT along time", "DCT-II along time over blocks of frames, dead-zone quantiser"},
    {"temporal", "Temporal DPCM", "closed-loop previous-frame prediction, dead-zone quantiser",
     "dpcm"},
    {"lift", "Lifting along time", "5/3 lifting wavelet along time (the MPEG reference's)"},
    {"ld", "Layered decomposition", "spatial + previous-frame prediction from coarser layers"},
    {"dct-ld", "DCT + LD", "DCT along time, coefficients predicted from coarser layers"},
    {"lift-ld", "Lifting + LD", "lifting along time, coefficients predicted from coarser layers"},
    {"auto", "Auto (per block)", "per block of frames the mode above of least RD cost"},
};

// The spatial weights of the LD modes over a vertex's context.
enum class LdWeights : uint8_t {
  kUniform = 0,       // the context mean (MPEG reference)
  kLeastSquares = 1,  // key-frame least-squares weights with linear precision (Bici & Akar 2010)
};
inline constexpr OptionChoice kLdWeightsChoices[] = {
    {"uniform", "Uniform", "the context mean (MPEG reference)"},
    {"least-squares", "Least squares", "key-frame least-squares weights (Bici & Akar 2010)"},
};

// The key frame's vertex and triangle order (issue 18).
enum class VertexOrder : uint8_t {
  kKeep = 0,  // the decoder returns the input's vertex order (triangles: TriangleOrder)
  // the codec's (Draco edgebreaker's) order, no side information; see famc/vertex_order.h
  kCodec = 1,
};
inline constexpr OptionChoice kVertexOrderChoices[] = {
    {"keep", "Keep the input's order",
     "the decoder returns the input's vertex order (the triangle list: triangle_order)"},
    {"codec", "Codec's order (smaller)",
     "the decoded animation comes in Draco edgebreaker's vertex and triangle order (no side "
     "information); famc eval maps it back"},
};

// The triangle order when the vertex order is kept. Per-vertex attributes (UVs, skins, normals)
// only need the vertex order; the triangle list's order and each triangle's first corner matter
// to per-face or per-corner data.
enum class TriangleOrder : uint8_t {
  kKeep = 0,   // the decoder returns the input's triangle list exactly (order and first corners)
  kCodec = 1,  // the same triangles and orientations in Draco's order (smaller key frame)
};
inline constexpr OptionChoice kTriangleOrderChoices[] = {
    {"keep", "Keep the input's list", "the decoder returns the input's triangle list exactly"},
    {"codec", "Codec's order (smaller)",
     "the same triangles and orientations in Draco edgebreaker's order and rotation"},
};

// The name of kResidualModeChoices ("dct", "temporal", ..., "auto"; "unknown" outside the array)
// and its inverse (the alias "dpcm" too); InvalidArgument listing the names for any other text.
StatusOr<ResidualMode> ParseResidualMode(const std::string& text);
const char* ResidualModeName(ResidualMode mode);

// Every field has one row in famc/option_table.h: its JSON key, flag, label, help, range and
// whether it changes the stream; docs/options.md is generated from that table.
struct EncoderOptions {
  // Quantisation bit counts (see the units above); the valid ranges are the option table's
  // (docs/options.md).
  int qt = 12;
  int qw = 8;
  int qr = 8;
  // Quarter bits added to qr (0..3; a format-2 stream when not 0): residual steps between those
  // of qr and qr + 1, for rates between theirs.
  int qr_quarters = 0;
  int key_position_bits = 14;
  // kCodec applies where edgebreaker applies and splits no vertex (else the order is kept).
  VertexOrder vertex_order = VertexOrder::kKeep;
  // With the vertex order kept: whether the triangle list is kept too (vertex_order kCodec
  // reorders both).
  TriangleOrder triangle_order = TriangleOrder::kCodec;

  // Segmentation: stop when the cheapest collapse's relative RMS cost exceeds `threshold`, or,
  // when target_clusters > 0, when that many clusters remain.
  double threshold = 0.002;
  int32_t target_clusters = 0;

  // Frames per independently decodable segment (0 = one segment with every frame).
  int32_t segment_frames = 0;
  ResidualMode residual_mode = ResidualMode::kDct;
  int32_t dct_block = 32;  // frames per block of the residual coders (and of transform_ld)
  // Layers of the LD modes (1 = no decimation, only the base layer's traversal order), 1..16.
  int32_t ld_layers = 8;
  // kLeastSquares measured 5-8 % fewer residual bytes than kUniform (dct-ld, cow).
  LdWeights ld_weights = LdWeights::kLeastSquares;
  // Control-point trajectories coded by the residual block coders (DCT/lifting along time, LD
  // prediction across neighbouring clusters, auto per block) instead of frame-to-frame DPCM.
  bool transform_ld = false;
  // Transforms and weights fitted around each frame's barycentre (coded, chunk CENT) instead of
  // the origin, as the MPEG reference does.
  bool barycentre_removal = false;
  // Context models of the format-2 residual coders that use the levels of the decoded LD
  // neighbours and the layer (off: coefficient band and previous frame only).
  bool neighbour_contexts = true;

  Improvements improvements;
  ControlPointBasis basis = ControlPointBasis::kCentroidRadius;
  // kGeometricMean measured 0.6-0.7% better (Table 2, KG) than kRadius on dance and cow.
  CrossProductScale cross_product_scale = CrossProductScale::kGeometricMean;

  uint64_t seed = 1;  // random virtual edges and tie-breaking; same seed -> same bytes
  int threads = 0;    // 0 = hardware concurrency; the output never depends on it

  // Original FAMC (the paper's baseline): every improvement off.
  static EncoderOptions Original();
  // InvalidArgument naming the first option outside its range in the option table (the message
  // names the JSON key and the range), or an enum value with no name.
  Status Validate() const;
};

}  // namespace famc
