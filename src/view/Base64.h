#pragma once
// Streaming base64 (RFC 4648, with padding) onto an ostream: the page's cell
// data goes through it once, without holding the encoded text in memory.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace cndt::view::detail {

class Base64Writer {
 public:
  explicit Base64Writer(std::ostream& out) : out_(out) {}
  void write(const uint8_t* data, size_t size);
  /// Writes the last group with padding; further writes are an error.
  void finish();
  size_t charactersWritten() const { return written_; }

 private:
  void emit(const uint8_t* group3);
  std::ostream& out_;
  uint8_t carry_[3] = {0, 0, 0};
  size_t carried_ = 0;
  size_t written_ = 0;
  std::string buffer_;
};

/// The whole of `data` in base64 (for small payloads and tests).
std::string base64(const uint8_t* data, size_t size);

}  // namespace cndt::view::detail
