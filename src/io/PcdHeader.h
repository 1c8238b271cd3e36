#pragma once
// The header of a PCD file, parsed here before PCL reads the file: PCL sizes
// its buffers from the header's counts, so a corrupt POINTS line would make
// it allocate whatever the header says. This check bounds every count by
// the bytes actually in the file and turns garbage into a clear InputError.

#include <cstdint>
#include <string>
#include <vector>

namespace cndt::io::detail {

struct PcdHeader {
  enum class Data { Ascii, Binary, BinaryCompressed };
  std::vector<std::string> fields;
  std::vector<uint64_t> sizes;   ///< bytes per value, per field
  std::vector<char> types;       ///< 'I', 'U' or 'F', per field
  std::vector<uint64_t> counts;  ///< values per field (COUNT, default 1)
  uint64_t width = 0, height = 0, points = 0;
  Data data = Data::Ascii;
  uint64_t data_offset = 0;      ///< first byte after the DATA line
  size_t header_lines = 0;       ///< lines up to and including DATA

  bool hasField(const std::string& name) const;
  uint64_t bytesPerPoint() const;
  uint64_t valuesPerPoint() const;
};

/// Parses the header of the PCD file `path` (of `file_size` bytes) and checks
/// that the data it promises can be in the file:
///   binary:            data_offset + points * bytesPerPoint() <= file_size
///   binary_compressed: the LZF block fits, its uncompressed size matches the
///                      header, and is at most 100x the compressed size (LZF
///                      cannot do better than about 88:1)
///   ascii:             at least 2 bytes (a digit and a separator) per value
/// Throws InputError for anything else, and for a header with no points
/// unless `allow_empty` (a cleaned cloud may hold none).
PcdHeader readPcdHeader(const std::string& path, uint64_t file_size, bool allow_empty = false);

/// For DATA ascii: every non-blank row holds exactly valuesPerPoint()
/// numbers and there are exactly `points` rows. PCL accepts a last row with
/// values missing and reads a non-number as 0, so a file cut inside its last
/// row, or with garbage in it, would otherwise read as whole.
/// (A cut inside the very last number still reads as a shorter number:
/// text cannot tell.) Throws InputError naming the row's line.
void checkPcdAsciiRows(const std::string& path, const PcdHeader& header);

}  // namespace cndt::io::detail
