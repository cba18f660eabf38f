// encode_decode_kg: the smallest complete use of the codec library.
//
//   encode_decode_kg INPUT [OUT.famc]
//
// Reads an animation (a folder of OBJ/OFF/PLY frames, a .wrl, a .pc2/.mdd beside its mesh, a
// .gltf/.glb), encodes it with the default options, writes the stream (atomically) when OUT is
// given, decodes the bytes again and prints the rate and the Karni-Gotsman error. Exit status 1
// with the error message on any failure.
#include <cstdio>
#include <string>

#include "famc/famc.h"

namespace {

int Fail(const famc::Status& status) {
  std::fprintf(stderr, "encode_decode_kg: %s\n", status.ToString().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: encode_decode_kg INPUT [OUT.famc]\n");
    return 2;
  }
  famc::StatusOr<famc::Animation> animation = famc::ReadAnimation(argv[1]);
  if (!animation.ok()) return Fail(animation.status());

  famc::StatusOr<famc::EncodeResult> encoded =
      famc::EncodeAnimation(*animation, famc::EncoderOptions{});
  if (!encoded.ok()) return Fail(encoded.status());
  if (argc == 3) {
    if (famc::Status s = famc::WriteFileAtomically(argv[2], encoded->bytes); !s.ok()) return Fail(s);
  }

  famc::StatusOr<famc::DecodedAnimation> decoded = famc::Decode(encoded->bytes);
  if (!decoded.ok()) return Fail(decoded.status());
  famc::StatusOr<double> kg = famc::KarniGotsmanError(*animation, decoded->animation);
  if (!kg.ok()) return Fail(kg.status());

  std::printf("%d vertices x %d frames: %llu bytes, %.4f bpfv, KG %.4f\n", animation->vertex_count,
              animation->frame_count, static_cast<unsigned long long>(encoded->stats.bytes),
              encoded->stats.bpfv, *kg);
  return 0;
}
