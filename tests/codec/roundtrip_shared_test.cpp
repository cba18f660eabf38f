// Round trip of every shared sequence at high bit counts (qt = qw = qr = 16): KG under 0.01, the
// same vertex order and the same connectivity (the same triangles in Draco's order by default,
// the input's list with the triangle order kept). Each sequence skips when ../shared/data lacks
// it.
#include <gtest/gtest.h>

#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/io.h"
#include "famc/metrics.h"
#include "famc/vertex_order.h"
#include "keyframe/keyframe_codec.h"
#include "test_data.h"

namespace famc {
namespace {

class SharedRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedRoundTrip, HighBitCountsGiveKgUnder001WithTheSameOrderAndConnectivity) {
  FAMC_REQUIRE_SHARED_SEQUENCE(path, GetParam());
  std::filesystem::path input = path;
  if (std::string(GetParam()) == "eagle") input = path / "eagle.wrl";
  auto anim = ReadAnimation(input);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EncoderOptions o;
  o.qt = 16;
  o.qw = 16;
  o.qr = 16;
  o.target_clusters = 32;
  auto enc = EncodeAnimation(*anim, o);
  ASSERT_TRUE(enc.ok()) << enc.status().ToString();
  auto dec = Decode(enc->bytes);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  // The default keeps the vertex order and lets Draco order the triangles.
  EXPECT_TRUE(SameTriangleSet(dec->animation.triangles, anim->triangles));
  EXPECT_EQ(dec->animation.vertex_count, anim->vertex_count);
  // With the triangle order kept, the key frame gives back the input's list exactly.
  KeyFrameOptions keep;
  keep.position_bits = o.key_position_bits;
  auto key = EncodeKeyFrame(anim->vertex_count, anim->triangles, anim->frame(0), keep);
  ASSERT_TRUE(key.ok()) << key.status().ToString();
  auto key_decoded = DecodeKeyFrame(key->bytes);
  ASSERT_TRUE(key_decoded.ok()) << key_decoded.status().ToString();
  EXPECT_EQ(key_decoded->triangles, anim->triangles);
  auto kg = KarniGotsmanError(*anim, dec->animation);
  ASSERT_TRUE(kg.ok()) << kg.status().ToString();
  EXPECT_LT(*kg, 0.01) << GetParam();
  // Vertex order: every decoded vertex is nearest to the same original vertex in frame 0's
  // neighbourhood sense; here simply its own original position within the residual step.
  const double tolerance = 4 * BoundingBoxDiagonal(*anim) / 65536.0 + 1e-6;
  for (int32_t v = 0; v < anim->vertex_count; ++v)
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(dec->animation.position(anim->frame_count / 2, v)[k],
                  anim->position(anim->frame_count / 2, v)[k], tolerance)
          << "vertex " << v;
  std::printf("[ %s ] %.4f bpfv, KG %.5f\n", GetParam(), enc->stats.bpfv, *kg);
}

INSTANTIATE_TEST_SUITE_P(Sequences, SharedRoundTrip,
                         ::testing::Values("cow", "dance", "chicken-crossing", "horse-gallop",
                                           "crane", "face-poses", "eagle", "openfamc-dance",
                                           "openfamc-dog", "openfamc-handstand", "walking-cat"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace famc
