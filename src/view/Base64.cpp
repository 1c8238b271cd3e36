#include "Base64.h"

#include <ostream>
#include <sstream>

namespace cndt::view::detail {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
constexpr size_t kFlushAt = 1 << 16;

}  // namespace

void Base64Writer::emit(const uint8_t* g) {
  const uint32_t v = static_cast<uint32_t>(g[0]) << 16 | static_cast<uint32_t>(g[1]) << 8 | g[2];
  buffer_ += kAlphabet[(v >> 18) & 63];
  buffer_ += kAlphabet[(v >> 12) & 63];
  buffer_ += kAlphabet[(v >> 6) & 63];
  buffer_ += kAlphabet[v & 63];
}

void Base64Writer::write(const uint8_t* data, size_t size) {
  while (size > 0 && carried_ > 0 && carried_ < 3) {
    carry_[carried_++] = *data++;
    --size;
    if (carried_ == 3) {
      emit(carry_);
      carried_ = 0;
    }
  }
  for (; size >= 3; data += 3, size -= 3) {
    emit(data);
    if (buffer_.size() >= kFlushAt) {
      out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
      written_ += buffer_.size();
      buffer_.clear();
    }
  }
  for (; size > 0; --size) carry_[carried_++] = *data++;
}

void Base64Writer::finish() {
  if (carried_ > 0) {
    uint8_t g[3] = {carry_[0], carried_ > 1 ? carry_[1] : uint8_t{0}, 0};
    emit(g);
    buffer_[buffer_.size() - 1] = '=';
    if (carried_ == 1) buffer_[buffer_.size() - 2] = '=';
    carried_ = 0;
  }
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  written_ += buffer_.size();
  buffer_.clear();
}

std::string base64(const uint8_t* data, size_t size) {
  std::ostringstream out;
  Base64Writer writer(out);
  writer.write(data, size);
  writer.finish();
  return out.str();
}

}  // namespace cndt::view::detail
