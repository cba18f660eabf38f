// The player's PNG writer and reader.
#include "png_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "famc/file_util.h"

namespace famc::player {
namespace {

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / name;
}

RgbImage Gradient(int width, int height) {
  RgbImage image{width, height, std::vector<uint8_t>(static_cast<size_t>(width) * height * 3)};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      uint8_t* p = image.rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
      p[0] = static_cast<uint8_t>(x * 7);
      p[1] = static_cast<uint8_t>(y * 13);
      p[2] = static_cast<uint8_t>(x * y);
    }
  return image;
}

TEST(PngIoTest, RoundTripKeepsPixels) {
  const RgbImage image = Gradient(37, 21);
  const auto file = TempFile("famc_png_round_trip.png");
  ASSERT_TRUE(WritePng(file, image).ok());
  auto read = ReadPng(file);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read->width, 37);
  EXPECT_EQ(read->height, 21);
  EXPECT_EQ(read->rgb, image.rgb);
}

TEST(PngIoTest, WriteRejectsSizeMismatch) {
  RgbImage image = Gradient(4, 4);
  image.rgb.pop_back();
  EXPECT_EQ(WritePng(TempFile("famc_png_bad.png"), image).code(), StatusCode::kInvalidArgument);
}

TEST(PngIoTest, ReadRejectsBadSignature) {
  const auto file = TempFile("famc_png_not.png");
  std::ofstream(file) << "definitely not a png file";
  auto read = ReadPng(file);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("signature"), std::string::npos);
}

TEST(PngIoTest, ReadRejectsTruncatedFile) {
  const auto file = TempFile("famc_png_truncated.png");
  ASSERT_TRUE(WritePng(file, Gradient(16, 16)).ok());
  auto bytes = ReadFileBytes(file);
  ASSERT_TRUE(bytes.ok());
  bytes->resize(bytes->size() - 20);
  ASSERT_TRUE(WriteFileAtomically(file, *bytes).ok());
  auto read = ReadPng(file);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.status().code(), StatusCode::kCorruptData);
}

TEST(PngIoTest, ReadRejectsCrcMismatch) {
  const auto file = TempFile("famc_png_crc.png");
  ASSERT_TRUE(WritePng(file, Gradient(16, 16)).ok());
  auto bytes = ReadFileBytes(file);
  ASSERT_TRUE(bytes.ok());
  (*bytes)[20] ^= 0x01;  // inside IHDR's data
  ASSERT_TRUE(WriteFileAtomically(file, *bytes).ok());
  auto read = ReadPng(file);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("CRC"), std::string::npos);
}

TEST(PngIoTest, MissingFileIsAnError) {
  EXPECT_FALSE(ReadPng(TempFile("famc_png_does_not_exist.png")).ok());
}

}  // namespace
}  // namespace famc::player
