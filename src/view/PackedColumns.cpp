#include "PackedColumns.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <ostream>
#include <stdexcept>

#include "Base64.h"

namespace cndt::view::detail {
namespace {

const char* filterName(ColumnFilter f) {
  switch (f) {
    case ColumnFilter::None: return "none";
    case ColumnFilter::Shuffle: return "shuffle";
    case ColumnFilter::DeltaShuffle: return "delta-shuffle";
  }
  return "none";
}

// Little-endian element i, byte b: this code assumes a little-endian host,
// as every platform the library builds on is.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the page's typed arrays are little-endian");

}  // namespace

std::vector<uint8_t> filterColumn(const uint8_t* data, size_t element_size, size_t count, unsigned components,
                                  ColumnFilter filter) {
  if (count == 0) return {};  // (an empty vector's data() may be null, which memcpy must not see)
  std::vector<uint8_t> bytes(data, data + element_size * count);
  if (filter == ColumnFilter::DeltaShuffle) {
    if (element_size != 2) throw std::logic_error("delta filter only for 16-bit columns");
    std::vector<uint16_t> v(count);
    std::memcpy(v.data(), data, 2 * count);
    for (size_t i = count; i-- > components;) v[i] = static_cast<uint16_t>(v[i] - v[i - components]);
    std::memcpy(bytes.data(), v.data(), 2 * count);
  }
  if (filter == ColumnFilter::None || element_size == 1) return bytes;
  std::vector<uint8_t> shuffled(bytes.size());
  for (size_t i = 0; i < count; ++i)
    for (size_t b = 0; b < element_size; ++b) shuffled[b * count + i] = bytes[i * element_size + b];
  return shuffled;
}

void PackedColumns::addRaw(const std::string& name, const char* type, size_t element_size, size_t count,
                           unsigned components, ColumnFilter filter, const void* data) {
  if (components == 0 || count % components != 0)
    throw std::logic_error("column " + name + ": " + std::to_string(count) + " values are not a multiple of " +
                           std::to_string(components) + " components");
  columns_.push_back({name, type, element_size, count, components, filter, static_cast<const uint8_t*>(data),
                      raw_bytes_});
  raw_bytes_ += element_size * count;
}

void PackedColumns::writeDirectory(JsonWriter& json) const {
  json.beginArray();
  for (const Column& c : columns_) {
    json.beginObject()
        .field("name", c.name)
        .field("type", c.type)
        .field("components", c.components)
        .field("count", c.count)
        .field("offset", c.offset)
        .field("filter", filterName(c.filter))
        .endObject();
  }
  json.endArray();
}

size_t PackedColumns::writeData(std::ostream& out, int level) const {
  z_stream z{};
  if (deflateInit(&z, level) != Z_OK) throw std::runtime_error("zlib: deflateInit failed");
  Base64Writer base64(out);
  std::vector<uint8_t> buffer(1 << 16);
  size_t deflated = 0;
  auto pump = [&](const uint8_t* data, size_t size, int flush) {
    z.next_in = const_cast<Bytef*>(data);
    z.avail_in = static_cast<uInt>(size);
    do {
      z.next_out = buffer.data();
      z.avail_out = static_cast<uInt>(buffer.size());
      const int rc = deflate(&z, flush);
      if (rc == Z_STREAM_ERROR) {
        deflateEnd(&z);
        throw std::runtime_error("zlib: deflate failed");
      }
      const size_t produced = buffer.size() - z.avail_out;
      base64.write(buffer.data(), produced);
      deflated += produced;
    } while (z.avail_out == 0 || (flush == Z_FINISH && z.avail_in > 0));
  };
  constexpr size_t kChunk = 1 << 24;  // zlib counts in 32-bit uInt
  for (const Column& c : columns_) {
    const std::vector<uint8_t> bytes = filterColumn(c.data, c.element_size, c.count, c.components, c.filter);
    for (size_t at = 0; at < bytes.size(); at += kChunk)
      pump(bytes.data() + at, std::min(kChunk, bytes.size() - at), Z_NO_FLUSH);
  }
  pump(nullptr, 0, Z_FINISH);
  deflateEnd(&z);
  base64.finish();
  return deflated;
}

}  // namespace cndt::view::detail
