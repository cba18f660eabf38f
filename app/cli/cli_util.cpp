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
  app->add_option("--mesh", mesh,
                  "connectivity for .pc2/.mdd input (default: same stem beside it)");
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

StatusOr<Animation> ReadInput(const std::string& path, const ReadFlags& flags, bool show_progress) {
  ReadOptions ro = flags.Options();
  ProgressBar bar(show_progress);
  ro.progress = bar.context();
  return ReadAnimation(path, ro);
}

nlohmann::json ChunkBytesJson(const ChunkBytes& b) {
  return {{"header", b.header},         {"key_frame", b.key_frame},
          {"partition", b.partition},   {"virtual_edges", b.virtual_edges},
          {"transforms", b.transforms}, {"weights", b.weights},
          {"residuals", b.residuals}};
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

namespace {
// The rows the stream header records (in_stream_header), from the StreamInfo fields that hold them.
nlohmann::json StreamOptionsJson(const StreamInfo& i) {
  EncoderOptions o;
  o.qt = i.qt;
  o.qw = i.qw;
  o.qr = i.qr;
  o.key_position_bits = i.key_position_bits;
  o.residual_mode = i.residual_mode;
  o.dct_block = i.dct_block;
  o.basis = i.basis;
  o.cross_product_scale = i.cross_product_scale;
  o.improvements = i.improvements;
  o.ld_layers = i.ld_layers;
  o.ld_weights = i.ld_weights;
  o.neighbour_contexts = i.neighbour_contexts;
  o.qr_quarters = i.qr_quarters;
  o.transform_ld = i.transform_ld;
  o.barycentre_removal = i.barycentre_removal;
  nlohmann::json out = nlohmann::json::object();
  for (const OptionSpec& spec : OptionTable())
    if (spec.in_stream_header && spec.header_version <= i.version)
      out[spec.key] = OptionValueJson(spec.get(o));
  return out;
}
const char* KeyFrameVariantName(int variant) {
  switch (variant) {
    case 0:
      return "sequential";
    case 1:
      return "edgebreaker+symbol-order";
    case 2:
      return "edgebreaker+context-order";
    case 3:
      return "edgebreaker, codec order";
    case 4:
      return "edgebreaker+vertex-order";
    case 5:
      return "edgebreaker+vertex-order, leftovers";
    default:
      return "unknown";
  }
}

nlohmann::json KeyFrameJson(const StreamInfo& i) {
  const KeyFrameInfo& k = i.key_frame;
  const double v = i.vertex_count;
  auto bpv = [v](uint64_t bytes) { return 8.0 * bytes / v; };
  return {{"variant", k.variant},
          {"variant_name", KeyFrameVariantName(k.variant)},
          {"vertex_order", k.vertex_order == VertexOrder::kCodec ? "codec" : "keep"},
          {"triangle_order", k.triangle_order == TriangleOrder::kCodec ? "codec" : "keep"},
          {"bytes", i.chunk_bytes.key_frame},
          {"draco_bytes", k.draco_bytes},
          {"order_bytes", k.order_bytes},
          {"order_vertex_bytes", k.order_vertex_bytes},
          {"order_triangle_bytes", k.order_triangle_bytes},
          {"bpv", bpv(i.chunk_bytes.key_frame)},
          {"draco_bpv", bpv(k.draco_bytes)},
          {"order_bpv", bpv(k.order_bytes)}};
}
}  // namespace

static std::string KeyFrameText(const StreamInfo& i) {
  const KeyFrameInfo& k = i.key_frame;
  const double v = i.vertex_count;
  auto bpv = [v](uint64_t bytes) { return 8.0 * bytes / v; };
  char head[256], split[96] = "";
  std::snprintf(
      head, sizeof head,
      "key frame    %s, vertex order %s, triangle order %s: %.2f bits/vertex\n"
      "  draco (connectivity + positions) %8llu  %6.2f bpv\n",
      KeyFrameVariantName(k.variant), k.vertex_order == VertexOrder::kCodec ? "codec" : "keep",
      k.triangle_order == TriangleOrder::kCodec ? "codec" : "keep", bpv(i.chunk_bytes.key_frame),
      (unsigned long long)k.draco_bytes, bpv(k.draco_bytes));
  if (k.order_vertex_bytes + k.order_triangle_bytes > 0) {  // variants 2, 4, 5 record the split
    if (k.triangle_order == TriangleOrder::kCodec)
      std::snprintf(split, sizeof split, " (vertices %.2f bpv; triangles in the codec's order)",
                    bpv(k.order_vertex_bytes));
    else
      std::snprintf(split, sizeof split, " (vertices %.2f, triangles %.2f bpv)",
                    bpv(k.order_vertex_bytes), bpv(k.order_triangle_bytes));
  }
  char order[192];
  std::snprintf(order, sizeof order, "  order side information           %8llu  %6.2f bpv%s\n",
                (unsigned long long)k.order_bytes, bpv(k.order_bytes), split);
  return std::string(head) + order;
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
          {"stream_options", StreamOptionsJson(i)},
          {"improvements", ImprovementsToString(i.improvements)},
          {"bytes", i.total_bytes},
          {"bpfv", 8.0 * i.total_bytes / (double(i.vertex_count) * i.frame_count)},
          {"bytes_per_chunk", ChunkBytesJson(i.chunk_bytes)},
          {"key_frame", KeyFrameJson(i)}};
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
  std::string text = buf;
  if (i.version >= 2) {  // the format-2 tools, after the residual mode's line
    auto on = [](bool b) { return b ? "on" : "off"; };
    std::snprintf(buf, sizeof buf,
                  "format 2     ld layers %d (%s weights), neighbour contexts %s, "
                  "trajectories %s, barycentre removal %s\n",
                  i.ld_layers, kLdWeightsChoices[static_cast<int>(i.ld_weights)].name,
                  on(i.neighbour_contexts), on(i.transform_ld), on(i.barycentre_removal));
    text.insert(text.find("improvements "), buf);
  }
  return text + KeyFrameText(i);
}

}  // namespace famc::cli
