#include "png_io.h"

#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "famc/file_util.h"

namespace famc::player {
namespace {

constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr int kMaxSide = 16384;

void PutU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}

uint32_t GetU32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

void PutChunk(std::vector<uint8_t>& out, const char type[4], const std::vector<uint8_t>& data) {
  PutU32(out, static_cast<uint32_t>(data.size()));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  PutU32(out, static_cast<uint32_t>(
                  crc32(0, out.data() + start, static_cast<uInt>(out.size() - start))));
}

uint8_t Paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<uint8_t>(a);
  return static_cast<uint8_t>(pb <= pc ? b : c);
}

// Undoes the per-row filters of `raw` (height rows of 1 + row bytes) into `out`.
Status Unfilter(const std::vector<uint8_t>& raw, int height, size_t row, std::vector<uint8_t>& out,
                const std::string& name) {
  out.assign(row * height, 0);
  for (int y = 0; y < height; ++y) {
    const uint8_t filter = raw[y * (row + 1)];
    const uint8_t* src = raw.data() + y * (row + 1) + 1;
    uint8_t* dst = out.data() + y * row;
    const uint8_t* up = y > 0 ? dst - row : nullptr;
    for (size_t i = 0; i < row; ++i) {
      const int a = i >= 3 ? dst[i - 3] : 0, b = up ? up[i] : 0, c = (up && i >= 3) ? up[i - 3] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          predictor = 0;
          break;
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4:
          predictor = Paeth(a, b, c);
          break;
        default:
          return CorruptDataError(name + ": IDAT row " + std::to_string(y) + " has filter type " +
                                  std::to_string(filter));
      }
      dst[i] = static_cast<uint8_t>(src[i] + predictor);
    }
  }
  return Status::Ok();
}

}  // namespace

Status WritePng(const std::filesystem::path& file, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3)
    return InvalidArgumentError("PNG " + file.string() + ": " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " image with " +
                                std::to_string(image.rgb.size()) + " bytes");
  const size_t row = static_cast<size_t>(image.width) * 3;
  std::vector<uint8_t> raw;
  raw.reserve((row + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);  // filter: none
    raw.insert(raw.end(), image.rgb.begin() + y * row, image.rgb.begin() + (y + 1) * row);
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()), 9) != Z_OK)
    return InternalError("PNG " + file.string() + ": zlib compression failed");
  packed.resize(packed_size);

  std::vector<uint8_t> out(kSignature, kSignature + 8);
  std::vector<uint8_t> header;
  PutU32(header, static_cast<uint32_t>(image.width));
  PutU32(header, static_cast<uint32_t>(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, adaptive, no interlace
  PutChunk(out, "IHDR", header);
  PutChunk(out, "IDAT", packed);
  PutChunk(out, "IEND", {});
  return WriteFileAtomically(file, out);
}

StatusOr<RgbImage> ReadPng(const std::filesystem::path& file) {
  const std::string name = "PNG " + file.string();
  FAMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> bytes, ReadFileBytes(file, int64_t{1} << 30));
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0)
    return CorruptDataError(name + ": not a PNG file (bad signature)");
  RgbImage image;
  std::vector<uint8_t> packed;
  bool have_header = false, have_end = false;
  for (size_t at = 8; at < bytes.size() && !have_end;) {
    if (bytes.size() - at < 12)
      return CorruptDataError(name + ": truncated chunk at byte " + std::to_string(at));
    const uint32_t length = GetU32(bytes.data() + at);
    const std::string type(reinterpret_cast<const char*>(bytes.data() + at + 4), 4);
    if (length > bytes.size() - at - 12)
      return CorruptDataError(name + ": chunk " + type + " is truncated");
    const uint8_t* data = bytes.data() + at + 8;
    const uint32_t stored_crc = GetU32(data + length);
    if (crc32(0, bytes.data() + at + 4, length + 4) != stored_crc)
      return CorruptDataError(name + ": chunk " + type + " fails its CRC");
    if (type == "IHDR") {
      if (length != 13)
        return CorruptDataError(name + ": IHDR has " + std::to_string(length) + " bytes");
      const uint32_t w = GetU32(data), h = GetU32(data + 4);
      if (w == 0 || h == 0 || w > kMaxSide || h > kMaxSide)
        return ResourceExhaustedError(name + ": size " + std::to_string(w) + "x" +
                                      std::to_string(h));
      if (data[8] != 8 || data[9] != 2 || data[12] != 0)
        return UnsupportedError(name + ": only 8-bit RGB non-interlaced PNGs are read");
      image.width = static_cast<int>(w);
      image.height = static_cast<int>(h);
      have_header = true;
    } else if (type == "IDAT") {
      packed.insert(packed.end(), data, data + length);
    } else if (type == "IEND") {
      have_end = true;
    }
    at += 12 + length;
  }
  if (!have_header) return CorruptDataError(name + ": no IHDR chunk");
  if (!have_end) return CorruptDataError(name + ": no IEND chunk (truncated?)");
  const size_t row = static_cast<size_t>(image.width) * 3;
  std::vector<uint8_t> raw((row + 1) * image.height);
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_size, packed.data(), static_cast<uLong>(packed.size())) != Z_OK ||
      raw_size != raw.size())
    return CorruptDataError(name + ": IDAT does not inflate to " + std::to_string(raw.size()) +
                            " bytes");
  FAMC_RETURN_IF_ERROR(Unfilter(raw, image.height, row, image.rgb, name));
  return image;
}

}  // namespace famc::player
