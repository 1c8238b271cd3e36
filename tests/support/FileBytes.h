#pragma once
// Whole files as bytes, for the tests that compare, corrupt or plant files.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace cndt::test {

/// The bytes of `path`; empty when it cannot be read.
inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Replaces `path` with `bytes` (a failed write fails the test).
inline void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

}  // namespace cndt::test
