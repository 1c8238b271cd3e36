#pragma once
// The binary cell data of the page: typed arrays (uint8/16/32, int16, float32,
// little-endian) one after another, each through a filter that makes it
// compress well, the whole deflated (zlib format, which the browser's
// DecompressionStream("deflate") reads) and base64-encoded into the page.
//
// Filters, undone by the page in reverse order:
//   shuffle        bytes transposed: all first bytes of the elements, then all
//                  second bytes, ... (the exponents of floats, the high bytes
//                  of ids, compress to almost nothing);
//   delta-shuffle  per component, the difference to the previous element
//                  modulo 2^16 (keys in Morton order differ little), then
//                  shuffled.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "JsonWriter.h"

namespace cndt::view::detail {

enum class ColumnFilter : uint8_t { None, Shuffle, DeltaShuffle };

class PackedColumns {
 public:
  template <typename T>
  void add(const std::string& name, const std::vector<T>& values, unsigned components = 1,
           ColumnFilter filter = ColumnFilter::Shuffle);

  /// Bytes of the columns before compression.
  size_t rawBytes() const { return raw_bytes_; }
  /// The column directory: [{name, type, components, count, offset, filter}].
  void writeDirectory(JsonWriter& json) const;
  /// Deflates (zlib `level`, 0-9) and base64-encodes every column onto `out`;
  /// returns the number of deflated bytes.
  size_t writeData(std::ostream& out, int level) const;

 private:
  struct Column {
    std::string name;
    const char* type;
    size_t element_size;
    size_t count;  // elements (cells x components)
    unsigned components;
    ColumnFilter filter;
    const uint8_t* data;
    size_t offset;
  };
  void addRaw(const std::string& name, const char* type, size_t element_size, size_t count, unsigned components,
              ColumnFilter filter, const void* data);
  std::vector<Column> columns_;
  size_t raw_bytes_ = 0;
};

template <typename T> constexpr const char* columnType();
template <> constexpr const char* columnType<uint8_t>() { return "u8"; }
template <> constexpr const char* columnType<uint16_t>() { return "u16"; }
template <> constexpr const char* columnType<int16_t>() { return "i16"; }
template <> constexpr const char* columnType<uint32_t>() { return "u32"; }
template <> constexpr const char* columnType<float>() { return "f32"; }

template <typename T>
void PackedColumns::add(const std::string& name, const std::vector<T>& values, unsigned components,
                        ColumnFilter filter) {
  addRaw(name, columnType<T>(), sizeof(T), values.size(), components, filter, values.data());
}

/// The bytes of a column after its filter (exposed for tests).
std::vector<uint8_t> filterColumn(const uint8_t* data, size_t element_size, size_t count, unsigned components,
                                  ColumnFilter filter);

}  // namespace cndt::view::detail
