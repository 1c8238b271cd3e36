#include "LineReader.h"

#include <cstring>

#include "Bzip2Reader.h"
#include "FileAccess.h"
#include "FolderListing.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io::detail {

bool isBzip2Name(const std::string& path) {
  const std::string lower = toLowerAscii(path);
  return lower.size() > 4 && lower.compare(lower.size() - 4, 4, ".bz2") == 0;
}

LineReader::LineReader(const std::string& path, uint64_t start_offset, size_t start_line)
    : path_(path), chunk_(64 * 1024), line_number_(start_line), offset_(start_offset) {
  if (isBzip2Name(path)) {
    if (start_offset != 0) throw InputError(path, "a compressed log cannot be entered in the middle");
    bz2_ = std::make_unique<Bzip2Reader>(path);
  } else {
    plain_ = openForReading(path);
    if (start_offset != 0 && !plain_.seekg(static_cast<std::streamoff>(start_offset)))
      throw InputError(path, "truncated: cannot seek to byte " + std::to_string(start_offset));
  }
}

LineReader::~LineReader() = default;

size_t LineReader::fill(char* buffer, size_t capacity) {
  if (bz2_) return bz2_->read(buffer, capacity);
  plain_.read(buffer, static_cast<std::streamsize>(capacity));
  if (plain_.bad()) throw InputError(path_, "read error");
  return static_cast<size_t>(plain_.gcount());
}

bool LineReader::next(std::string_view& line) {
  line_.clear();
  bool any = false;
  for (;;) {
    if (chunk_pos_ == chunk_end_) {
      if (eof_) break;
      chunk_end_ = fill(chunk_.data(), chunk_.size());
      chunk_pos_ = 0;
      if (chunk_end_ == 0) {
        eof_ = true;
        break;
      }
    }
    any = true;
    const char* begin = chunk_.data() + chunk_pos_;
    const size_t available = chunk_end_ - chunk_pos_;
    const void* newline = std::memchr(begin, '\n', available);
    const size_t take = newline ? static_cast<size_t>(static_cast<const char*>(newline) - begin) : available;
    if (line_.size() + take > kMaxLineBytes)
      throw InputError(path_, "line " + std::to_string(line_number_ + 1) + " is longer than " +
                                  std::to_string(kMaxLineBytes) + " bytes: this is not a text log");
    line_.append(begin, take);
    chunk_pos_ += take;
    offset_ += take;
    if (newline) {
      ++chunk_pos_;
      ++offset_;
      break;
    }
  }
  if (!any) return false;
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  ++line_number_;
  line = line_;
  return true;
}

}  // namespace cndt::io::detail
