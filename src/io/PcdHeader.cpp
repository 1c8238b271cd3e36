#include "PcdHeader.h"

#include <algorithm>
#include <cstring>
#include <fstream>

#include "FileAccess.h"
#include "LineReader.h"
#include "TextNumbers.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io::detail {
namespace {

// Real headers are a few hundred bytes; this much without a DATA line means
// the file is not a PCD.
constexpr size_t kMaxHeaderBytes = 64 * 1024;
constexpr uint64_t kMaxLzfRatio = 100;

bool parseCount(std::string_view token, uint64_t& value) {
  double v;
  if (!parseDouble(token, v) || !(v >= 0) || v > 1e15 || v != static_cast<double>(static_cast<uint64_t>(v)))
    return false;
  value = static_cast<uint64_t>(v);
  return true;
}

}  // namespace

bool PcdHeader::hasField(const std::string& name) const {
  for (const auto& f : fields)
    if (f == name) return true;
  return false;
}

uint64_t PcdHeader::bytesPerPoint() const {
  uint64_t total = 0;
  for (size_t i = 0; i < fields.size(); ++i) total += sizes[i] * counts[i];
  return total;
}

uint64_t PcdHeader::valuesPerPoint() const {
  uint64_t total = 0;
  for (uint64_t c : counts) total += c;
  return total;
}

PcdHeader readPcdHeader(const std::string& path, uint64_t file_size, bool allow_empty) {
  auto in = openForReading(path);
  std::string head(static_cast<size_t>(std::min<uint64_t>(file_size, kMaxHeaderBytes)), '\0');
  readExactly(in, head.data(), head.size(), path, "the header");

  PcdHeader h;
  bool have_fields = false, have_size = false, have_type = false, have_width = false, have_data = false;
  bool have_points = false, have_height = false;
  size_t pos = 0, line_number = 0;
  while (!have_data) {
    const size_t newline = head.find('\n', pos);
    if (newline == std::string::npos)
      throw InputError(path, "is not a PCD file (no DATA line in the first " + std::to_string(head.size()) +
                                 " bytes)");
    const std::string_view line(head.data() + pos, newline - pos);
    pos = newline + 1;
    ++line_number;
    const auto tokens = splitWhitespace(line);
    if (tokens.empty() || tokens[0].front() == '#') continue;
    const std::string key(tokens[0]);
    const std::vector<std::string_view> values(tokens.begin() + 1, tokens.end());
    const std::string where = "PCD header line " + std::to_string(line_number) + ": ";
    auto counts = [&](std::vector<uint64_t>& out) {
      out.clear();
      for (auto v : values) {
        uint64_t c;
        if (!parseCount(v, c)) throw InputError(path, where + key + " value " + quoteToken(v) + " is not a count");
        out.push_back(c);
      }
    };
    auto single = [&](uint64_t& out) {
      if (values.size() != 1 || !parseCount(values[0], out))
        throw InputError(path, where + key + " expects one count");
    };
    if (key == "VERSION") {
      continue;
    } else if (key == "VIEWPOINT") {
      // PCL reads the pose; checked here so that PCL has nothing to complain about.
      if (values.size() != 7) throw InputError(path, where + "VIEWPOINT expects 7 numbers (tx ty tz qw qx qy qz)");
      for (auto v : values) {
        double ignored;
        if (!parseDouble(v, ignored))
          throw InputError(path, where + "VIEWPOINT value " + quoteToken(v) + " is not a number");
      }
    } else if (key == "FIELDS" || key == "COLUMNS") {
      h.fields.assign(values.begin(), values.end());
      have_fields = true;
    } else if (key == "SIZE") {
      counts(h.sizes);
      for (uint64_t s : h.sizes)
        if (s != 1 && s != 2 && s != 4 && s != 8) throw InputError(path, where + "SIZE must be 1, 2, 4 or 8");
      have_size = true;
    } else if (key == "TYPE") {
      h.types.clear();
      for (auto v : values) {
        if (v.size() != 1 || std::strchr("IUF", v[0]) == nullptr)
          throw InputError(path, where + "TYPE " + quoteToken(v) + " is not I, U or F");
        h.types.push_back(v[0]);
      }
      have_type = true;
    } else if (key == "COUNT") {
      counts(h.counts);
    } else if (key == "WIDTH") {
      single(h.width);
      have_width = true;
    } else if (key == "HEIGHT") {
      single(h.height);
      have_height = true;
    } else if (key == "POINTS") {
      single(h.points);
      have_points = true;
    } else if (key == "DATA") {
      const std::string kind = values.size() == 1 ? std::string(values[0]) : std::string();
      if (kind == "ascii") {
        h.data = PcdHeader::Data::Ascii;
      } else if (kind == "binary") {
        h.data = PcdHeader::Data::Binary;
      } else if (kind == "binary_compressed") {
        h.data = PcdHeader::Data::BinaryCompressed;
      } else {
        throw InputError(path, where + "DATA must be ascii, binary or binary_compressed");
      }
      have_data = true;
    } else {
      throw InputError(path, line_number == 1 ? "is not a PCD file (it starts with " + quoteToken(line) + ")"
                                              : where + "unknown keyword " + quoteToken(key));
    }
  }
  h.data_offset = pos;
  h.header_lines = line_number;

  if (!have_fields || h.fields.empty()) throw InputError(path, "PCD header has no FIELDS line");
  if (!have_size || !have_type) throw InputError(path, "PCD header lacks SIZE or TYPE");
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1);
  if (h.sizes.size() != h.fields.size() || h.types.size() != h.fields.size() ||
      h.counts.size() != h.fields.size())
    throw InputError(path, "PCD header: FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  for (size_t i = 0; i < h.fields.size(); ++i)
    if (h.types[i] == 'F' && h.sizes[i] != 4 && h.sizes[i] != 8)
      throw InputError(path, "PCD header: field " + quoteToken(h.fields[i]) + " is a float of " +
                                 std::to_string(h.sizes[i]) + " bytes (4 or 8 are readable)");
  if (!have_width) throw InputError(path, "PCD header has no WIDTH");
  if (!have_height) h.height = 1;
  if (!have_points) h.points = h.width * h.height;
  if (h.width > 0 && h.height != h.points / h.width)
    throw InputError(path, "PCD header: WIDTH x HEIGHT is not POINTS");
  if (h.width * h.height != h.points) throw InputError(path, "PCD header: WIDTH x HEIGHT is not POINTS");
  if (h.points == 0) {
    if (allow_empty) return h;
    throw InputError(path, "contains no points");
  }
  const uint64_t point_bytes = h.bytesPerPoint();
  if (point_bytes == 0) throw InputError(path, "PCD header describes points of 0 bytes");

  const uint64_t available = file_size - h.data_offset;
  const std::string promised = "the header promises " + std::to_string(h.points) + " points";
  switch (h.data) {
    case PcdHeader::Data::Binary:
      if (h.points > available / point_bytes)
        throw InputError(path, "truncated: " + promised + " (" + std::to_string(h.points * point_bytes) +
                                   " bytes of data) but only " + std::to_string(available) + " bytes follow it");
      break;
    case PcdHeader::Data::BinaryCompressed: {
      uint32_t sizes[2] = {0, 0};  // compressed, uncompressed
      if (available < sizeof(sizes)) throw InputError(path, "truncated: no compressed data after the header");
      in.clear();
      in.seekg(static_cast<std::streamoff>(h.data_offset));
      readExactly(in, sizes, sizeof(sizes), path, "the compressed data sizes");
      if (sizes[0] > available - sizeof(sizes))
        throw InputError(path, "truncated: the compressed data has " + std::to_string(available - sizeof(sizes)) +
                                   " of its " + std::to_string(sizes[0]) + " bytes");
      if (h.points > uint64_t{sizes[1]} / point_bytes || uint64_t{sizes[1]} != h.points * point_bytes)
        throw InputError(path, "corrupt: " + promised + " but the compressed data holds " +
                                   std::to_string(sizes[1]) + " bytes");
      if (uint64_t{sizes[1]} > kMaxLzfRatio * sizes[0] + 1024)
        throw InputError(path, "corrupt: " + std::to_string(sizes[0]) + " compressed bytes cannot hold " +
                                   std::to_string(sizes[1]) + " bytes of points");
      break;
    }
    case PcdHeader::Data::Ascii:
      if (h.points > (available + 1) / 2 / h.valuesPerPoint())
        throw InputError(path, "truncated: " + promised + " but the " + std::to_string(available) +
                                   " bytes of text after the header cannot hold them");
      break;
  }
  return h;
}

void checkPcdAsciiRows(const std::string& path, const PcdHeader& header) {
  LineReader lines(path, header.data_offset, header.header_lines);
  const uint64_t expected = header.valuesPerPoint();
  uint64_t rows = 0;
  std::string_view line;
  while (lines.next(line)) {
    const auto values = splitWhitespace(line);
    if (values.empty()) continue;
    // PCL turns a token it cannot parse into 0 without a word.
    for (auto v : values) {
      double ignored;
      if (!parseDouble(v, ignored))
        throw InputError(path, "line " + std::to_string(lines.lineNumber()) + ": value " + quoteToken(v) +
                                   " is not a number");
    }
    if (values.size() != expected)
      throw InputError(path, "line " + std::to_string(lines.lineNumber()) + ": a point row with " +
                                 std::to_string(values.size()) + " values, the header's fields need " +
                                 std::to_string(expected));
    ++rows;
  }
  if (rows != header.points)
    throw InputError(path, (rows < header.points ? "truncated: " : "") + std::to_string(rows) +
                               " point rows, the header promises " + std::to_string(header.points));
}

}  // namespace cndt::io::detail
