// The key-frame benchmark: for each input (a sequence folder or mesh file), frame 0's key-frame
// chunk in bits per vertex, split into Draco (connectivity + positions) and order side
// information (vertex order, triangle order), for the old symbol-coded order at compression
// level 7 (the codec before issue 18), the version-1 context coder (variant 2), the chosen chunk
// with both orders kept
// (`--triangle-order keep`) and with the vertex order only (the default), and Draco's own
// edgebreaker at level 10 without side information (what `draco_encoder -qp BITS -cl 10` writes
// for a positions-only mesh), and the ratios to it.
//
//   bench_keyframe [--bits N] INPUT...
#include <cstdio>
#include <cstring>
#include <string>

#include "famc/io.h"
#include "keyframe/draco_bridge.h"
#include "keyframe/keyframe_codec.h"

namespace {

void PrintRow(const char* label, const famc::KeyFrameEncoding& e, double v) {
  const auto bpv = [v](int64_t bytes) { return bytes * 8.0 / v; };
  std::printf(
      "  %-22s variant %d  total %7.2f  draco %6.2f  order %6.2f (vertices %5.2f, "
      "triangles %5.2f)\n",
      label, static_cast<int>(e.variant), bpv(e.sizes.total_bytes), bpv(e.sizes.draco_bytes),
      bpv(e.sizes.permutation_bytes), bpv(e.sizes.order_vertex_bytes),
      bpv(e.sizes.order_triangle_bytes));
}

}  // namespace

int main(int argc, char** argv) {
  int bits = 14;
  int first = 1;
  if (argc > 2 && std::strcmp(argv[1], "--bits") == 0) {
    bits = std::atoi(argv[2]);
    first = 3;
  }
  if (first >= argc) {
    std::fprintf(stderr, "usage: bench_keyframe [--bits N] INPUT...\n");
    return 2;
  }
  for (int i = first; i < argc; ++i) {
    auto anim = famc::ReadAnimation(argv[i]);
    if (!anim.ok()) {
      std::fprintf(stderr, "%s: %s\n", argv[i], anim.status().ToString().c_str());
      return 1;
    }
    const auto frame = anim->frame(0);
    const double v = anim->vertex_count;
    std::printf("%s: V=%d T=%zu, bits per vertex\n", argv[i], anim->vertex_count,
                anim->triangles.size());
    famc::KeyFrameOptions before;
    before.position_bits = bits;
    before.compression_level = 7;
    before.try_context_order = false;
    before.try_vertex_order = false;
    famc::KeyFrameOptions after;  // the vertex and triangle order kept (--triangle-order keep)
    after.position_bits = bits;
    famc::KeyFrameOptions vertices = after;  // the vertex order kept (the default)
    vertices.keep_triangle_order = false;
    famc::KeyFrameOptions context = after;  // variant 2: version 1 of the context coder
    context.try_symbol_order = false;
    context.try_vertex_order = false;
    auto old_enc = famc::EncodeKeyFrame(anim->vertex_count, anim->triangles, frame, before);
    auto new_enc = famc::EncodeKeyFrame(anim->vertex_count, anim->triangles, frame, after);
    auto vertex_enc = famc::EncodeKeyFrame(anim->vertex_count, anim->triangles, frame, vertices);
    auto context_enc = famc::EncodeKeyFrame(anim->vertex_count, anim->triangles, frame, context);
    auto draco = famc::EncodeDracoMesh(anim->vertex_count, anim->triangles, frame, false,
                                       famc::DracoMethod::kEdgebreaker, after);
    if (!old_enc.ok() || !new_enc.ok() || !vertex_enc.ok() || !context_enc.ok() || !draco.ok()) {
      std::fprintf(stderr, "%s: encoding failed\n", argv[i]);
      return 1;
    }
    PrintRow("before (cl 7, symbols)", *old_enc, v);
    PrintRow("context coder v1", *context_enc, v);
    PrintRow("keep both orders", *new_enc, v);
    PrintRow("keep the vertex order", *vertex_enc, v);
    std::printf("  %-22s total %7.2f\n", "sequential (variant 0)",
                new_enc->sizes.sequential_total_bytes * 8.0 / v);
    std::printf("  %-22s total %7.2f\n", "draco cl 10 (no order)", draco->size() * 8.0 / v);
    // Draco does not report its connectivity and position parts; positions at 1 bit cost next
    // to nothing, so that stream's size estimates the connectivity (the rest is positions).
    famc::KeyFrameOptions one_bit = after;
    one_bit.position_bits = 1;
    auto connectivity = famc::EncodeDracoMesh(anim->vertex_count, anim->triangles, frame, false,
                                              famc::DracoMethod::kEdgebreaker, one_bit);
    if (connectivity.ok()) {
      std::printf("  %-22s connectivity ~%5.2f, positions ~%5.2f (1-bit estimate)\n", "draco cl 10",
                  connectivity->size() * 8.0 / v,
                  (double(draco->size()) - double(connectivity->size())) * 8.0 / v);
    }
    std::printf("  ratio to draco: before %.3f, both orders %.3f, vertex order %.3f\n",
                double(old_enc->sizes.total_bytes) / draco->size(),
                double(new_enc->sizes.total_bytes) / draco->size(),
                double(vertex_enc->sizes.total_bytes) / draco->size());
  }
  return 0;
}
