#pragma once
// Line-by-line reading of a text log, plain or bzip2-compressed, with the
// line numbers and byte offsets that error messages and random access need.

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace cndt::io::detail {

class Bzip2Reader;

class LineReader {
 public:
  /// A line longer than this is not text a scan log would hold (binary data
  /// read as text, say); it is an InputError rather than unbounded memory.
  static constexpr size_t kMaxLineBytes = 1u << 20;

  /// Reads `path`, decompressing it when its name ends in ".bz2". A plain
  /// file may be entered at `start_offset` (a value offset() returned), with
  /// lines counted on from `start_line`.
  explicit LineReader(const std::string& path, uint64_t start_offset = 0, size_t start_line = 0);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// The next line without its "\n" or "\r\n"; false at the end of the file.
  /// The view is valid until the next call.
  bool next(std::string_view& line);

  /// 1-based number of the line next() returned last.
  size_t lineNumber() const { return line_number_; }
  /// Byte offset (in the decompressed text) where the line after the last
  /// one returned begins.
  uint64_t offset() const { return offset_; }
  const std::string& path() const { return path_; }

 private:
  size_t fill(char* buffer, size_t capacity);

  std::string path_;
  std::ifstream plain_;
  std::unique_ptr<Bzip2Reader> bz2_;
  std::vector<char> chunk_;
  size_t chunk_pos_ = 0, chunk_end_ = 0;
  std::string line_;
  bool eof_ = false;
  size_t line_number_ = 0;
  uint64_t offset_ = 0;
};

/// True when `path` ends in ".bz2" (any case).
bool isBzip2Name(const std::string& path);

}  // namespace cndt::io::detail
