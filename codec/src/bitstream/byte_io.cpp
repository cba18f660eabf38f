#include "bitstream/byte_io.h"

#include <bit>

namespace famc {

void ByteWriter::PutLittleEndian(uint64_t v, int count) {
  for (int i = 0; i < count; ++i) bytes_.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

void ByteWriter::PutF32(float v) { PutU32(std::bit_cast<uint32_t>(v)); }
void ByteWriter::PutF64(double v) { PutU64(std::bit_cast<uint64_t>(v)); }

void ByteWriter::PutVarint(uint64_t v) {
  while (v >= 0x80) {
    bytes_.push_back(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  bytes_.push_back(static_cast<uint8_t>(v));
}

void ByteWriter::PutBytes(std::span<const uint8_t> bytes) {
  bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
}

void ByteWriter::PutString(std::string_view s) {
  PutVarint(s.size());
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void ByteWriter::PatchU32(size_t offset, uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes_[offset + i] = static_cast<uint8_t>(v >> (8 * i));
}

ByteReader::ByteReader(std::span<const uint8_t> bytes, std::string name)
    : bytes_(bytes), name_(std::move(name)) {}

Status ByteReader::Error(const std::string& what) const {
  std::string message = name_.empty() ? what : name_ + ": " + what;
  return CorruptDataError(std::move(message));
}

Status ByteReader::Need(uint64_t count) const {
  if (count <= remaining()) return Status::Ok();
  return Error("truncated: needed " + std::to_string(count) + " bytes at offset " +
               std::to_string(offset_) + ", have " + std::to_string(remaining()));
}

uint64_t ByteReader::GetLittleEndian(int count) {
  uint64_t v = 0;
  for (int i = 0; i < count; ++i) v |= static_cast<uint64_t>(bytes_[offset_ + i]) << (8 * i);
  offset_ += static_cast<size_t>(count);
  return v;
}

StatusOr<uint8_t> ByteReader::GetU8() {
  FAMC_RETURN_IF_ERROR(Need(1));
  return static_cast<uint8_t>(GetLittleEndian(1));
}

StatusOr<uint16_t> ByteReader::GetU16() {
  FAMC_RETURN_IF_ERROR(Need(2));
  return static_cast<uint16_t>(GetLittleEndian(2));
}

StatusOr<uint32_t> ByteReader::GetU32() {
  FAMC_RETURN_IF_ERROR(Need(4));
  return static_cast<uint32_t>(GetLittleEndian(4));
}

StatusOr<uint64_t> ByteReader::GetU64() {
  FAMC_RETURN_IF_ERROR(Need(8));
  return GetLittleEndian(8);
}

StatusOr<float> ByteReader::GetF32() {
  FAMC_RETURN_IF_ERROR(Need(4));
  return std::bit_cast<float>(static_cast<uint32_t>(GetLittleEndian(4)));
}

StatusOr<double> ByteReader::GetF64() {
  FAMC_RETURN_IF_ERROR(Need(8));
  return std::bit_cast<double>(GetLittleEndian(8));
}

StatusOr<uint64_t> ByteReader::GetVarint() {
  uint64_t v = 0;
  for (size_t i = 0; i < 10; ++i) {
    if (offset_ + i >= bytes_.size()) {
      return Error("truncated: varint at offset " + std::to_string(offset_) + " needs more than " +
                   std::to_string(i) + " bytes, have " + std::to_string(remaining()));
    }
    const uint8_t byte = bytes_[offset_ + i];
    // Nine bytes carry 63 bits, so the 10th may only carry bit 63 and cannot continue.
    if (i == 9 && (byte & 0x80))
      return Error("varint at offset " + std::to_string(offset_) + " is longer than 10 bytes");
    if (i == 9 && byte > 1)
      return Error("varint at offset " + std::to_string(offset_) + " exceeds 64 bits");
    v |= static_cast<uint64_t>(byte & 0x7F) << (7 * i);
    if ((byte & 0x80) == 0) {
      // One encoding per value: a last byte of zero after a continuation is overlong.
      if (byte == 0 && i > 0)
        return Error("varint at offset " + std::to_string(offset_) +
                     " is overlong (a shorter encoding exists)");
      offset_ += i + 1;
      return v;
    }
  }
  return Error("varint at offset " + std::to_string(offset_) + " is longer than 10 bytes");
}

StatusOr<std::span<const uint8_t>> ByteReader::GetBytes(uint64_t count) {
  FAMC_RETURN_IF_ERROR(Need(count));
  const auto view = bytes_.subspan(offset_, static_cast<size_t>(count));
  offset_ += static_cast<size_t>(count);
  return view;
}

StatusOr<std::string> ByteReader::GetString(uint64_t max_length) {
  const size_t start = offset_;
  FAMC_ASSIGN_OR_RETURN(const uint64_t length, GetVarint());
  if (length > max_length) {
    offset_ = start;
    return Error("string at offset " + std::to_string(start) + " has length " +
                 std::to_string(length) + ", limit " + std::to_string(max_length));
  }
  if (Status s = Need(length); !s.ok()) {
    offset_ = start;
    return s;
  }
  std::string s(reinterpret_cast<const char*>(bytes_.data() + offset_),
                static_cast<size_t>(length));
  offset_ += static_cast<size_t>(length);
  return s;
}

Status ByteReader::Skip(uint64_t count) {
  FAMC_RETURN_IF_ERROR(Need(count));
  offset_ += static_cast<size_t>(count);
  return Status::Ok();
}

}  // namespace famc
