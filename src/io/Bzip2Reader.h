#pragma once
// Streaming decompression of a .bz2 file with libbz2's high-level API
// (BZ2_bzRead), so a compressed scan is never held whole in memory.

#include <cstddef>
#include <cstdio>
#include <string>

namespace cndt::io::detail {

class Bzip2Reader {
 public:
  /// InputError if the file cannot be opened.
  explicit Bzip2Reader(const std::string& path);
  ~Bzip2Reader();
  Bzip2Reader(const Bzip2Reader&) = delete;
  Bzip2Reader& operator=(const Bzip2Reader&) = delete;

  /// Up to `capacity` decompressed bytes into `buffer`; 0 at the end of the
  /// last stream. InputError when the data is not bzip2, corrupt, or ends
  /// inside a stream (a truncated download).
  size_t read(char* buffer, size_t capacity);

 private:
  void openStream(void* unused, int n_unused);
  void closeStream();

  std::string path_;
  std::FILE* file_ = nullptr;
  void* bz_ = nullptr;  // BZFILE*, kept opaque so bzlib.h stays in the .cpp
  bool finished_ = false;
  bool any_stream_ = false;
};

}  // namespace cndt::io::detail
