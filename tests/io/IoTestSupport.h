#pragma once
// Helpers shared by the io suites: writing fixture files into a TempDir and
// checking that a call fails with an InputError that names the right file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "FileBytes.h"
#include "cndt_octomap/Errors.h"

namespace cndt::test {

/// Copies `from` to `to` keeping only its first `bytes` bytes (all if npos).
inline void copyPrefix(const std::string& from, const std::string& to, size_t bytes = std::string::npos) {
  const std::string all = readFile(from);
  writeFile(to, all.substr(0, std::min(bytes, all.size())));
}

template <typename T>
void appendRaw(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

/// Passes when `f` throws cndt::InputError whose path contains `path_part`
/// and whose message contains `message_part`.
template <typename F>
::testing::AssertionResult throwsInputError(F&& f, const std::string& path_part, const std::string& message_part) {
  try {
    f();
  } catch (const InputError& e) {
    if (e.path().find(path_part) == std::string::npos)
      return ::testing::AssertionFailure() << "error names " << e.path() << ", expected " << path_part
                                           << " (message: " << e.what() << ")";
    if (std::string(e.what()).find(message_part) == std::string::npos)
      return ::testing::AssertionFailure() << "message \"" << e.what() << "\" lacks \"" << message_part << "\"";
    return ::testing::AssertionSuccess() << e.what();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw another exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace cndt::test
