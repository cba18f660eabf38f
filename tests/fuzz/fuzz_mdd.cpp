// Fuzzes the MDD point-cache reader. The connectivity is a fixed point cloud whose size follows
// the header's point count (big-endian point count at offset 4) when that is small, so that
// inputs get past the count check to the frame data.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "famc/io.h"
#include "fuzz_support.h"
#include "io_mesh.h"

namespace {

int32_t HeaderPoints(const uint8_t* data, size_t size) {
  if (size < 4 + 4) return 3;
  const uint8_t* p = data + 4;
  const uint32_t n = true
                         ? uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3]
                         : uint32_t{p[3]} << 24 | uint32_t{p[2]} << 16 | uint32_t{p[1]} << 8 | p[0];
  return n <= 4096 ? static_cast<int32_t>(n) : 3;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path file = famc::fuzz::ScratchFile(".mdd");
  famc::fuzz::WriteScratch(file, data, size);
  famc::io::MeshData mesh;
  mesh.vertex_count = HeaderPoints(data, size);
  mesh.positions.assign(static_cast<size_t>(mesh.vertex_count) * 3, 0.0f);
  const auto anim = famc::io::ReadMdd(file, mesh, "fuzz.obj", famc::ReadOptions{});
  if (!anim.ok()) {
    FAMC_FUZZ_CHECK(!anim.status().message().empty());
    return 0;
  }
  famc::fuzz::CheckAnimationShape(*anim);
  FAMC_FUZZ_CHECK(anim->vertex_count == mesh.vertex_count);
  return 0;
}
