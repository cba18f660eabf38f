// byte_io.h: little-endian byte serialisation with bounds-checked reading (internal header).
//
// ByteWriter appends to a growable buffer it owns. ByteReader reads a span it does not own (the
// bytes must outlive it); every read checks the bytes left first and fails with CorruptData
// "truncated: needed N bytes at offset X, have Y" (prefixed by the reader's name, if any)
// without moving. Floats are IEEE-754 bit patterns. Varints are unsigned LEB128 (at most 10
// bytes for a uint64_t, the 10th holding bit 63 only) in their shortest form: the reader refuses
// an overlong encoding (a last byte 0x00 after a continuation byte), so each value has exactly
// one encoding. Neither class is synchronised.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "famc/status.h"

namespace famc {

class ByteWriter {
 public:
  void PutU8(uint8_t v) { bytes_.push_back(v); }
  void PutU16(uint16_t v) { PutLittleEndian(v, 2); }
  void PutU32(uint32_t v) { PutLittleEndian(v, 4); }
  void PutU64(uint64_t v) { PutLittleEndian(v, 8); }
  void PutF32(float v);
  void PutF64(double v);
  void PutVarint(uint64_t v);
  void PutBytes(std::span<const uint8_t> bytes);
  // Varint byte length, then the bytes of `s`.
  void PutString(std::string_view s);
  // Overwrites 4 bytes at `offset` (e.g. a length written before its payload was known).
  // Precondition: offset + 4 <= size().
  void PatchU32(size_t offset, uint32_t v);

  size_t size() const { return bytes_.size(); }
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  // Moves the buffer out; the writer is empty afterwards.
  std::vector<uint8_t> Take() { return std::move(bytes_); }

 private:
  void PutLittleEndian(uint64_t v, int count);
  std::vector<uint8_t> bytes_;
};

class ByteReader {
 public:
  // `name` (e.g. "header", "chunk PART") prefixes every error message.
  explicit ByteReader(std::span<const uint8_t> bytes, std::string name = "");

  StatusOr<uint8_t> GetU8();
  StatusOr<uint16_t> GetU16();
  StatusOr<uint32_t> GetU32();
  StatusOr<uint64_t> GetU64();
  StatusOr<float> GetF32();
  StatusOr<double> GetF64();
  // Fails on truncation, on a varint longer than 10 bytes or above 2^64 - 1, and on an overlong
  // one (not the shortest encoding of its value).
  StatusOr<uint64_t> GetVarint();
  // A view of the next `count` bytes (into the reader's span).
  StatusOr<std::span<const uint8_t>> GetBytes(uint64_t count);
  // A string written by PutString; fails when its length exceeds `max_length` (before reading).
  StatusOr<std::string> GetString(uint64_t max_length = 1 << 20);
  Status Skip(uint64_t count);

  size_t remaining() const { return bytes_.size() - offset_; }
  size_t offset() const { return offset_; }
  bool at_end() const { return remaining() == 0; }
  // CorruptData error prefixed by the reader's name and naming the current offset.
  Status Error(const std::string& what) const;

 private:
  Status Need(uint64_t count) const;
  uint64_t GetLittleEndian(int count);

  std::span<const uint8_t> bytes_;
  std::string name_;
  size_t offset_ = 0;
};

}  // namespace famc
