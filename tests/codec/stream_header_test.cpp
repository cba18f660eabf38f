// The stream header's coding parameters: a header round-trips (format versions 1 and 2), and a
// crafted header whose qt, qw, qr, key-frame bits, DCT block or (version 2) LD layer count lies
// outside the option table's range is refused as corrupt, naming the option (the decoder and
// EncoderOptions::Validate share the table's ranges).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bitstream/stream_format.h"
#include "famc/decoder.h"
#include "famc/option_table.h"

namespace famc {
namespace {

StreamHeader ValidHeader() {
  StreamHeader h;
  h.vertex_count = 100;
  h.frame_count = 10;
  h.triangle_count = 150;
  h.cluster_count = 4;
  h.segment_frames = 9;
  h.frame_rate = 25;
  h.bbox_diagonal = 2.5;
  h.qt = 12;
  h.qw = 8;
  h.qr = 8;
  h.key_position_bits = 14;
  h.dct_block = 16;
  h.ld_layers = 6;
  h.ld_weights = LdWeights::kLeastSquares;
  h.barycentre_removal = true;
  h.neighbour_contexts = false;
  return h;
}

StatusOr<StreamHeader> RoundTrip(const StreamHeader& h, uint16_t version = kFormatVersion) {
  return ParseHeader(SerializeHeader(h, version), version, {});
}

TEST(StreamHeader, RoundTripsTheCodingParameters) {
  const StatusOr<StreamHeader> parsed = RoundTrip(ValidHeader());
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  EXPECT_EQ(parsed->qt, 12);
  EXPECT_EQ(parsed->qw, 8);
  EXPECT_EQ(parsed->qr, 8);
  EXPECT_EQ(parsed->key_position_bits, 14);
  EXPECT_EQ(parsed->dct_block, 16);
  EXPECT_EQ(parsed->ld_layers, 6);
  EXPECT_EQ(parsed->ld_weights, LdWeights::kLeastSquares);
  EXPECT_TRUE(parsed->barycentre_removal);
  EXPECT_FALSE(parsed->transform_ld);
  EXPECT_FALSE(parsed->neighbour_contexts);
}

TEST(StreamHeader, QuarterBitsRoundTripAndRefineTheResidualStep) {
  StreamHeader h = ValidHeader();
  const double whole = h.residual_step();
  for (uint8_t quarters : {1, 2, 3}) {
    h.qr_quarters = quarters;
    const StatusOr<StreamHeader> parsed = RoundTrip(h);
    ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
    EXPECT_EQ(parsed->qr_quarters, quarters);
    EXPECT_TRUE(parsed->barycentre_removal);  // the other flags keep their bits
    EXPECT_FALSE(parsed->neighbour_contexts);
    EXPECT_DOUBLE_EQ(parsed->residual_step(), whole / std::exp2(quarters / 4.0));
  }
}

TEST(StreamHeader, RejectsQuarterBitsWithoutResidualsAndUnknownFlags) {
  StreamHeader h = ValidHeader();
  h.qr = 0;
  h.qr_quarters = 2;
  const StatusOr<StreamHeader> no_residuals = RoundTrip(h);
  ASSERT_FALSE(no_residuals.ok());
  EXPECT_EQ(no_residuals.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(no_residuals.status().message().find("quarter"), std::string::npos);
  // A flag bit above the quarter bits is refused, naming the flags.
  std::vector<uint8_t> bytes = SerializeHeader(ValidHeader(), 2);
  bytes.back() |= 32;
  const StatusOr<StreamHeader> unknown = ParseHeader(bytes, 2, {});
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("flags"), std::string::npos);
}

TEST(StreamHeader, Version1DropsTheVersion2Fields) {
  const StatusOr<StreamHeader> parsed = RoundTrip(ValidHeader(), 1);
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  EXPECT_EQ(parsed->dct_block, 16);
  EXPECT_EQ(parsed->ld_layers, StreamHeader{}.ld_layers);
  EXPECT_FALSE(parsed->barycentre_removal);
  EXPECT_TRUE(parsed->neighbour_contexts);
}

TEST(StreamHeader, AcceptsTheEndsOfTheTableRanges) {
  for (const char* key : {"qt", "qw", "qr", "key_position_bits", "dct_block", "ld_layers"}) {
    const OptionSpec& spec = *FindOption(key);
    for (const double end : {spec.minimum, spec.maximum}) {
      StreamHeader h = ValidHeader();
      const auto value = static_cast<int>(end);
      if (std::string(key) == "qt") h.qt = static_cast<uint8_t>(value);
      if (std::string(key) == "qw") h.qw = static_cast<uint8_t>(value);
      if (std::string(key) == "qr") h.qr = static_cast<uint8_t>(value);
      if (std::string(key) == "key_position_bits")
        h.key_position_bits = static_cast<uint8_t>(value);
      if (std::string(key) == "dct_block") h.dct_block = value;
      if (std::string(key) == "ld_layers") h.ld_layers = value;
      EXPECT_TRUE(RoundTrip(h).ok()) << key << " = " << value;
    }
  }
}

struct BadField {
  const char* key;
  void (*corrupt)(StreamHeader&);
};

TEST(StreamHeader, RejectsCodingParametersOutsideTheOptionTable) {
  const BadField cases[] = {
      {"qt", [](StreamHeader& h) { h.qt = 0; }},
      {"qt", [](StreamHeader& h) { h.qt = 25; }},
      {"qw", [](StreamHeader& h) { h.qw = 21; }},
      {"qr", [](StreamHeader& h) { h.qr = 200; }},
      {"key_position_bits", [](StreamHeader& h) { h.key_position_bits = 3; }},
      {"dct_block", [](StreamHeader& h) { h.dct_block = 1; }},
      {"dct_block", [](StreamHeader& h) { h.dct_block = 257; }},
      {"ld_layers", [](StreamHeader& h) { h.ld_layers = 0; }},
      {"ld_layers", [](StreamHeader& h) { h.ld_layers = 17; }},
  };
  for (const BadField& bad : cases) {
    StreamHeader h = ValidHeader();
    bad.corrupt(h);
    const StatusOr<StreamHeader> parsed = RoundTrip(h);
    ASSERT_FALSE(parsed.ok()) << bad.key;
    EXPECT_EQ(parsed.status().code(), StatusCode::kCorruptData) << bad.key;
    EXPECT_NE(parsed.status().message().find(std::string("option ") + bad.key), std::string::npos)
        << parsed.status().message();
    EXPECT_NE(parsed.status().message().find("header"), std::string::npos);
  }
}

}  // namespace
}  // namespace famc
