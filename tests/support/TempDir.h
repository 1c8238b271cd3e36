#pragma once
// A fresh temporary folder per test, removed afterwards: tests never write
// into the working directory.

#include <filesystem>
#include <random>
#include <string>

namespace cndt::test {

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    const auto base = std::filesystem::temp_directory_path();
    for (;;) {
      path_ = base / ("cndt-test-" + std::to_string(rd()));
      if (std::filesystem::create_directory(path_)) break;
    }
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// The shared real data folder (../shared/data), set by CMake.
inline std::string dataPath(const std::string& relative) {
  return std::string(CNDT_DATA_DIR) + "/" + relative;
}

}  // namespace cndt::test
