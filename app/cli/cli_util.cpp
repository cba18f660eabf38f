#include "cli_util.h"

#include <unistd.h>

#include <cstdio>

#include "famc/io.h"

namespace famc::cli {

int Fail(const Status& status) {
  std::fprintf(stderr, "famc: %s\n", status.ToString().c_str());
  return 1;
}

ProgressBar::ProgressBar(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}
ProgressBar::~ProgressBar() { Finish(); }

ProgressContext ProgressBar::context() {
  ProgressContext p;
  if (!enabled_) return p;
  p.progress = [this](double fraction, std::string_view stage) {
    const int permille = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000);
    if (permille == last_permille_) return;
    last_permille_ = permille;
    constexpr int kWidth = 40;
    const int filled = permille * kWidth / 1000;
    std::fprintf(stderr, "\r[%.*s%*s] %5.1f%% %-16.*s", filled,
                 "########################################", kWidth - filled, "", permille / 10.0,
                 static_cast<int>(std::min<size_t>(stage.size(), 16)), stage.data());
    std::fflush(stderr);
    drawn_ = true;
  };
  return p;
}

void ProgressBar::Finish() {
  if (drawn_) std::fprintf(stderr, "\r%*s\r", 70, "");
  drawn_ = false;
}

void ReadFlags::Add(CLI::App* app) {
  app->add_option("--mesh", mesh, "connectivity for .pc2/.mdd input (default: same stem beside it)");
  app->add_option("--fps", fps,
                  "glTF: sample at this frame rate (default: the key times when uniform, else "
                  "30); other inputs: the frame rate to record")
      ->check(CLI::PositiveNumber);
  app->add_option("--animation", animation,
                  "glTF: the animation to sample, by name or index (default: the first)");
}

ReadOptions ReadFlags::Options() const {
  ReadOptions ro;
  ro.mesh_path = mesh;
  ro.frame_rate = fps;
  ro.animation = animation;
  return ro;
}

StatusOr<Animation> ReadInput(const std::string& path, const ReadFlags& flags,
                              bool show_progress) {
  ReadOptions ro = flags.Options();
  ProgressBar bar(show_progress);
  ro.progress = bar.context();
  return ReadAnimation(path, ro);
}

void EncoderFlags::Add(CLI::App* app) {
  auto& o = options;
  app->add_option("--qt", o.qt, "control-point bits: step = key-frame bbox diagonal / 2^qt (1..24)")
      ->capture_default_str();
  app->add_option("--qw", o.qw, "weight bits: step = 2^-qw (1..20)")->capture_default_str();
  app->add_option("--qr", o.qr, "residual bits: step = bbox diagonal / 2^qr; 0 = no residuals")
      ->capture_default_str();
  app->add_option("--threshold", o.threshold,
                  "segmentation stops when the cheapest collapse's relative RMS cost exceeds this")
      ->capture_default_str();
  app->add_option("--clusters", o.target_clusters, "target cluster count (overrides --threshold)");
  app->add_option("--segment", o.segment_frames,
                  "frames per independently decodable segment (0 = all)");
  app->add_option("--key-bits", o.key_position_bits, "Draco position bits of the key frame")
      ->capture_default_str();
  app->add_option("--mode", mode, "original | improved (the five improvements)")
      ->capture_default_str();
  app->add_option(
      "--improvements", improvements,
      "subset: virtual-edges,neighbour-inclusion,renormalise,one-minus-w0,cross-product");
  app->add_option("--residual-mode", residual_mode,
                  "dct | temporal | lift | ld | dct-ld | lift-ld | auto (per block, least RD cost)")
      ->capture_default_str();
  app->add_option("--dct-block", o.dct_block, "frames per block of the residual coders")
      ->capture_default_str();
  app->add_option("--ld-layers", o.ld_layers, "layers of the LD decomposition (1..16)")
      ->capture_default_str();
  app->add_option("--ld-weights", ld_weights,
                  "LD spatial weights: uniform (context mean) | least-squares")
      ->capture_default_str();
  app->add_flag("--transform-ld,!--no-transform-ld", o.transform_ld,
                "code control-point trajectories with the residual block coders (auto per block)");
  app->add_flag("--barycentre-removal,!--no-barycentre-removal", o.barycentre_removal,
                "fit transforms and weights around each frame's barycentre (MPEG reference)");
  app->add_flag("--neighbour-contexts,!--no-neighbour-contexts", o.neighbour_contexts,
                "residual context models from the decoded LD neighbours' levels and the layer");
  app->add_option("--basis", basis,
                  "control points: centroid (centroid + RMS radius) | origin (paper)")
      ->capture_default_str();
  app->add_option("--cross-scale", cross_scale, "cross-product normalisation: radius | geometric")
      ->capture_default_str();
  app->add_option("--seed", o.seed, "seed of random virtual edges and tie-breaking")
      ->capture_default_str();
  app->add_option("--threads", o.threads, "worker threads (0 = all cores)")->capture_default_str();
}

Status EncoderFlags::Resolve() {
  if (mode != "original" && mode != "improved")
    return InvalidArgumentError("--mode must be original or improved, not '" + mode + "'");
  FAMC_ASSIGN_OR_RETURN(options.improvements,
                        ParseImprovements(improvements.empty() ? mode : improvements));
  FAMC_ASSIGN_OR_RETURN(options.residual_mode, ParseResidualMode(residual_mode));
  if (ld_weights == "uniform")
    options.ld_weights = LdWeights::kUniform;
  else if (ld_weights == "least-squares")
    options.ld_weights = LdWeights::kLeastSquares;
  else
    return InvalidArgumentError("--ld-weights must be uniform or least-squares");
  if (basis == "centroid")
    options.basis = ControlPointBasis::kCentroidRadius;
  else if (basis == "origin")
    options.basis = ControlPointBasis::kOriginAxes;
  else
    return InvalidArgumentError("--basis must be centroid or origin");
  if (cross_scale == "radius")
    options.cross_product_scale = CrossProductScale::kRadius;
  else if (cross_scale == "geometric")
    options.cross_product_scale = CrossProductScale::kGeometricMean;
  else
    return InvalidArgumentError("--cross-scale must be radius or geometric");
  return options.Validate();
}

nlohmann::json ChunkBytesJson(const ChunkBytes& b) {
  return {{"header", b.header},         {"key_frame", b.key_frame},
          {"partition", b.partition},   {"virtual_edges", b.virtual_edges},
          {"transforms", b.transforms}, {"weights", b.weights},
          {"residuals", b.residuals}};
}

Status ApplyOptionAssignment(const std::string& key, const std::string& value, EncoderOptions& o) {
  auto integer = [&](int64_t lo, int64_t hi) -> StatusOr<int64_t> {
    size_t used = 0;
    int64_t v = 0;
    try {
      v = std::stoll(value, &used);
    } catch (...) {
      used = 0;
    }
    if (used != value.size() || value.empty() || v < lo || v > hi)
      return InvalidArgumentError(key + "=" + value + ": expected an integer in [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  };
  auto boolean = [&]() -> StatusOr<bool> {
    if (value == "1" || value == "true" || value == "on") return true;
    if (value == "0" || value == "false" || value == "off") return false;
    return InvalidArgumentError(key + "=" + value + ": expected true or false");
  };
  if (key == "residual-mode") {
    FAMC_ASSIGN_OR_RETURN(o.residual_mode, ParseResidualMode(value));
  } else if (key == "ld-weights") {
    if (value != "uniform" && value != "least-squares")
      return InvalidArgumentError("ld-weights=" + value + ": expected uniform or least-squares");
    o.ld_weights = value == "uniform" ? LdWeights::kUniform : LdWeights::kLeastSquares;
  } else if (key == "ld-layers") {
    FAMC_ASSIGN_OR_RETURN(const int64_t v, integer(1, 16));
    o.ld_layers = static_cast<int32_t>(v);
  } else if (key == "transform-ld") {
    FAMC_ASSIGN_OR_RETURN(o.transform_ld, boolean());
  } else if (key == "barycentre-removal") {
    FAMC_ASSIGN_OR_RETURN(o.barycentre_removal, boolean());
  } else if (key == "neighbour-contexts") {
    FAMC_ASSIGN_OR_RETURN(o.neighbour_contexts, boolean());
  } else if (key == "qt" || key == "qw" || key == "qr") {
    FAMC_ASSIGN_OR_RETURN(const int64_t v, integer(key == "qr" ? 0 : 1, key == "qw" ? 20 : 24));
    (key == "qt" ? o.qt : key == "qw" ? o.qw : o.qr) = static_cast<int>(v);
  } else if (key == "clusters") {
    FAMC_ASSIGN_OR_RETURN(const int64_t v, integer(0, 1'000'000'000));
    o.target_clusters = static_cast<int32_t>(v);
  } else if (key == "dct-block") {
    FAMC_ASSIGN_OR_RETURN(const int64_t v, integer(2, 256));
    o.dct_block = static_cast<int32_t>(v);
  } else if (key == "seed") {
    FAMC_ASSIGN_OR_RETURN(const int64_t v, integer(0, INT64_MAX));
    o.seed = static_cast<uint64_t>(v);
  } else {
    return InvalidArgumentError("unknown option '" + key +
                                "' (expected residual-mode, ld-layers, ld-weights, transform-ld, "
                                "barycentre-removal, neighbour-contexts, qt, qw, qr, clusters, "
                                "dct-block or seed)");
  }
  return Status::Ok();
}

nlohmann::json BlockCountsJson(const ResidualBlockCounts& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (int m = 0; m < kCodedResidualModeCount; ++m)
    if (counts[m] > 0) j[ResidualModeName(static_cast<ResidualMode>(m))] = counts[m];
  return j;
}

nlohmann::json StatsJson(const EncodeStats& s) {
  return {{"bytes", s.bytes},
          {"residual_blocks", BlockCountsJson(s.residual_blocks)},
          {"transform_blocks", BlockCountsJson(s.transform_blocks)},
          {"bpfv", s.bpfv},
          {"bpfv_no_key", s.bpfv_no_key},
          {"bytes_per_chunk", ChunkBytesJson(s.chunk_bytes)},
          {"clusters", s.clusters},
          {"encode_s", s.seconds},
          {"stage_seconds",
           {{"key_frame", s.stage_seconds.key_frame},
            {"segmentation", s.stage_seconds.segmentation},
            {"transforms", s.stage_seconds.transforms},
            {"weights", s.stage_seconds.weights},
            {"residuals", s.stage_seconds.residuals},
            {"container", s.stage_seconds.container}}}};
}

nlohmann::json OptionsJson(const EncoderOptions& o) {
  return {{"qt", o.qt},
          {"qw", o.qw},
          {"qr", o.qr},
          {"key_bits", o.key_position_bits},
          {"threshold", o.threshold},
          {"clusters", o.target_clusters},
          {"segment", o.segment_frames},
          {"residual_mode", ResidualModeName(o.residual_mode)},
          {"ld_layers", o.ld_layers},
          {"ld_weights", o.ld_weights == LdWeights::kLeastSquares ? "least-squares" : "uniform"},
          {"transform_ld", o.transform_ld},
          {"barycentre_removal", o.barycentre_removal},
          {"neighbour_contexts", o.neighbour_contexts},
          {"improvements", ImprovementsToString(o.improvements)}};
}

nlohmann::json RdPointJson(const RdPoint& p) {
  nlohmann::json j = {{"bpfv", p.bpfv},
                      {"bpfv_no_key", p.bpfv_no_key},
                      {"kg", p.kg},
                      {"bytes", p.bytes},
                      {"clusters", p.clusters},
                      {"encode_s", p.encode_seconds},
                      {"params", OptionsJson(p.options)}};
  if (p.sted >= 0) {
    j["sted"] = p.sted;
    j["sted_s"] = p.sted_s;
    j["sted_t"] = p.sted_t;
  }
  return j;
}

nlohmann::json StreamInfoJson(const StreamInfo& i) {
  return {{"version", i.version},
          {"frames", i.frame_count},
          {"vertices", i.vertex_count},
          {"triangles", i.triangle_count},
          {"clusters", i.cluster_count},
          {"segments", i.segment_count},
          {"segment_frames", i.segment_frames},
          {"frame_rate", i.frame_rate},
          {"bbox_diagonal", i.bbox_diagonal},
          {"qt", i.qt},
          {"qw", i.qw},
          {"qr", i.qr},
          {"key_bits", i.key_position_bits},
          {"residual_mode", ResidualModeName(i.residual_mode)},
          {"improvements", ImprovementsToString(i.improvements)},
          {"bytes", i.total_bytes},
          {"bpfv", 8.0 * i.total_bytes / (double(i.vertex_count) * i.frame_count)},
          {"bytes_per_chunk", ChunkBytesJson(i.chunk_bytes)}};
}

std::string StreamInfoText(const StreamInfo& i) {
  char buf[2048];
  const ChunkBytes& b = i.chunk_bytes;
  auto pct = [&](uint64_t n) { return i.total_bytes ? 100.0 * n / i.total_bytes : 0.0; };
  std::snprintf(buf, sizeof buf,
                "format       famc version %u\n"
                "frames       %d (%.6g fps)\nvertices     %d\ntriangles    %d\nclusters     %d\n"
                "segments     %d x %d frames\nquantisation qt %d, qw %d, qr %d, key %d bits\n"
                "residuals    %s\nimprovements %s\nbytes        %llu (%.4f bpfv)\n"
                "  header        %10llu  %5.1f%%\n  key frame     %10llu  %5.1f%%\n"
                "  partition     %10llu  %5.1f%%\n  virtual edges %10llu  %5.1f%%\n"
                "  transforms    %10llu  %5.1f%%\n  weights       %10llu  %5.1f%%\n"
                "  residuals     %10llu  %5.1f%%\n",
                i.version, i.frame_count, i.frame_rate, i.vertex_count, i.triangle_count,
                i.cluster_count, i.segment_count, i.segment_frames, i.qt, i.qw, i.qr,
                i.key_position_bits, ResidualModeName(i.residual_mode),
                ImprovementsToString(i.improvements).c_str(),
                static_cast<unsigned long long>(i.total_bytes),
                8.0 * i.total_bytes / (double(i.vertex_count) * i.frame_count),
                (unsigned long long)b.header, pct(b.header), (unsigned long long)b.key_frame,
                pct(b.key_frame), (unsigned long long)b.partition, pct(b.partition),
                (unsigned long long)b.virtual_edges, pct(b.virtual_edges),
                (unsigned long long)b.transforms, pct(b.transforms), (unsigned long long)b.weights,
                pct(b.weights), (unsigned long long)b.residuals, pct(b.residuals));
  return buf;
}

}  // namespace famc::cli
