#pragma once
// Little helpers for the native .ot payload: typed reads and writes that
// keep a running CRC-32 (so corruption anywhere in the map is detected, not
// only where it breaks the structure) and reads that never trust the stream.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>

#include "cndt_octomap/Errors.h"

namespace cndt::detail {

uint32_t crc32Update(uint32_t crc, const void* data, size_t n);

class BinaryWriter {
 public:
  explicit BinaryWriter(std::ostream& s) : s_(s) {}
  void bytes(const void* p, size_t n) {
    s_.write(static_cast<const char*>(p), static_cast<std::streamsize>(n));
    crc_ = crc32Update(crc_, p, n);
  }
  template <typename T>
  void put(const T& v) {
    bytes(&v, sizeof(T));
  }
  uint32_t crc() const { return ~crc_; }
  std::ostream& stream() { return s_; }

 private:
  std::ostream& s_;
  uint32_t crc_ = 0xFFFFFFFFu;
};

class BinaryReader {
 public:
  explicit BinaryReader(std::istream& s) : s_(s) {}
  /// Throws MapFormatError("truncated ...") when the stream ends early.
  void bytes(void* p, size_t n, const char* what) {
    s_.read(static_cast<char*>(p), static_cast<std::streamsize>(n));
    if (static_cast<size_t>(s_.gcount()) != n)
      throw MapFormatError(std::string("truncated map data (while reading ") + what + ")");
    crc_ = crc32Update(crc_, p, n);
  }
  template <typename T>
  T get(const char* what) {
    T v;
    bytes(&v, sizeof(T), what);
    return v;
  }
  uint32_t crc() const { return ~crc_; }

 private:
  std::istream& s_;
  uint32_t crc_ = 0xFFFFFFFFu;
};

}  // namespace cndt::detail
