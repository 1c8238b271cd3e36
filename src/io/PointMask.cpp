#include "cndt_octomap/io/PointMask.h"

#include <filesystem>

#include "FileAccess.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {

std::vector<uint8_t> readPointMask(const std::string& path, long long expected_count) {
  const auto size = detail::regularFileSize(path);
  if (expected_count >= 0 && size != static_cast<std::uintmax_t>(expected_count))
    throw InputError(path, "holds " + std::to_string(size) + " mask values but the scan has " +
                               std::to_string(expected_count) +
                               " points (one uint8 per point, in the order of velodyne/*.bin)");
  std::vector<uint8_t> mask(static_cast<size_t>(size));
  if (!mask.empty()) {
    auto in = detail::openForReading(path);
    detail::readExactly(in, mask.data(), mask.size(), path, "the mask");
  }
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i] > 1)
      throw InputError(path, "value " + std::to_string(mask[i]) + " at point " + std::to_string(i) +
                                 " is not 0 or 1: not a point mask");
  return mask;
}

std::string findDefaultMaskFolder(const std::string& sequence) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir(sequence);
  if (!fs::is_directory(dir / "velodyne", ec)) return "";
  const fs::path masks = dir / kDefaultMaskFolder;
  return fs::is_directory(masks, ec) ? masks.string() : "";
}

}  // namespace cndt::io
