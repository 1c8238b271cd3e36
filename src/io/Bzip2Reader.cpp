#include "Bzip2Reader.h"

#include <bzlib.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "FileAccess.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io::detail {

Bzip2Reader::Bzip2Reader(const std::string& path) : path_(path) {
  errno = 0;
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) throw InputError(path, "cannot be opened for reading (" + lastSystemError() + ")");
  try {
    openStream(nullptr, 0);
  } catch (...) {
    std::fclose(file_);
    throw;
  }
}

Bzip2Reader::~Bzip2Reader() {
  closeStream();
  if (file_ != nullptr) std::fclose(file_);
}

void Bzip2Reader::openStream(void* unused, int n_unused) {
  int error = BZ_OK;
  bz_ = BZ2_bzReadOpen(&error, file_, /*verbosity=*/0, /*small=*/0, unused, n_unused);
  if (error != BZ_OK) {
    closeStream();
    throw InputError(path_, "cannot start bzip2 decompression (libbz2 error " + std::to_string(error) + ")");
  }
}

void Bzip2Reader::closeStream() {
  if (bz_ == nullptr) return;
  int error = BZ_OK;
  BZ2_bzReadClose(&error, static_cast<BZFILE*>(bz_));
  bz_ = nullptr;
}

size_t Bzip2Reader::read(char* buffer, size_t capacity) {
  while (!finished_) {
    int error = BZ_OK;
    const int cap = static_cast<int>(capacity > (1u << 30) ? (1u << 30) : capacity);
    const int n = BZ2_bzRead(&error, static_cast<BZFILE*>(bz_), buffer, cap);
    if (error == BZ_OK) return static_cast<size_t>(n);
    if (error == BZ_STREAM_END) {
      any_stream_ = true;
      // pbzip2 and `cat a.bz2 b.bz2` give several streams back to back: go on
      // with the bytes libbz2 read past this stream's end, if there are any.
      void* unused = nullptr;
      int n_unused = 0;
      BZ2_bzReadGetUnused(&error, static_cast<BZFILE*>(bz_), &unused, &n_unused);
      if (error != BZ_OK) throw InputError(path_, "bzip2 decompression failed");
      std::vector<char> rest(static_cast<const char*>(unused), static_cast<const char*>(unused) + n_unused);
      closeStream();
      if (rest.empty()) {
        const int c = std::fgetc(file_);
        if (c == EOF) {
          finished_ = true;
        } else {
          rest.push_back(static_cast<char>(c));
        }
      }
      if (!finished_) openStream(rest.data(), static_cast<int>(rest.size()));
      if (n > 0) return static_cast<size_t>(n);
      continue;
    }
    switch (error) {
      case BZ_UNEXPECTED_EOF:
        throw InputError(path_, "truncated: the bzip2 data ends before the end of its stream");
      case BZ_DATA_ERROR_MAGIC:
        // Bytes after a complete stream that are not another stream: the
        // bzip2 tool ignores such trailing garbage, and so does this reader.
        if (any_stream_) {
          closeStream();
          finished_ = true;
          return 0;
        }
        throw InputError(path_, "is not bzip2 data (bad magic number)");
      case BZ_DATA_ERROR:
        throw InputError(path_, "corrupt bzip2 data (checksum or format error)");
      case BZ_MEM_ERROR:
        throw InputError(path_, "out of memory while decompressing");
      case BZ_IO_ERROR:
        throw InputError(path_, "read error (" + std::string(std::strerror(errno)) + ")");
      default:
        throw InputError(path_, "bzip2 decompression failed (libbz2 error " + std::to_string(error) + ")");
    }
  }
  return 0;
}

}  // namespace cndt::io::detail
