#pragma once
// Helpers for the fuzz targets: readers that take paths get the input as a
// file (in /dev/shm when it exists, so runs stay fast); only the library's
// typed exceptions are expected, anything else (a crash, a sanitizer report,
// another exception type) is a finding.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace cndt::fuzz {

inline std::string scratchFile(const char* suffix) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return dir + "/cndt-fuzz-" + std::to_string(getpid()) + suffix;
}

inline void writeInput(const std::string& path, const uint8_t* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
}

}  // namespace cndt::fuzz
