#include "OutputPath.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "Console.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"

namespace cndt::cli {

namespace fs = std::filesystem;

std::string extensionOf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void checkOutputWritable(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw FileError(path, "is a folder, not a file name");
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  const auto status = fs::status(folder, ec);
  if (!fs::exists(status))
    throw FileError(path, "cannot write the output: folder " + folder.string() + " does not exist");
  if (!fs::is_directory(status))
    throw FileError(path, "cannot write the output: " + folder.string() + " is not a folder");
  // access() would say yes to root on a read-only mount or in /sys; creating
  // a file is the only test that cannot be wrong.
  const std::string probe = (folder / (".cndt-write-test." + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0)
    throw FileError(path, "cannot write the output: folder " + folder.string() + " is not writable (" +
                              std::strerror(errno) + ")");
  ::close(fd);
  ::unlink(probe.c_str());
  removeStaleTemporaries(path);
}

void removeStaleTemporaries(const std::string& path) {
  std::vector<std::string> removed;
  for (const std::string& stale : staleTemporaryPaths(path)) {
    std::error_code ec;
    if (fs::is_directory(fs::symlink_status(stale, ec))) {
      // Only a folder cndt sim marked as its own: never a user's folder that
      // happens to have such a name.
      if (!fs::exists(fs::path(stale) / kStagingMarker, ec)) continue;
      fs::remove_all(stale, ec);
    } else {
      fs::remove(stale, ec);
    }
    if (!ec) removed.push_back(stale);
  }
  if (removed.empty()) return;
  std::string names;
  for (const std::string& r : removed) names += (names.empty() ? "" : ", ") + r;
  printWarning("removed what a run killed before it finished left beside " + path + ": " + names);
}

void checkOutputFolder(const std::string& folder) {
  std::error_code ec;
  const auto status = fs::status(folder, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) throw FileError(folder, "cannot write the output: it is a file, not a folder");
    return;
  }
  fs::path normal = fs::path(folder).lexically_normal();
  if (!normal.has_filename()) normal = normal.parent_path();  // "DIR/": the folder is DIR
  fs::path parent = normal.parent_path();
  if (parent.empty()) parent = ".";
  const auto parent_status = fs::status(parent, ec);
  if (!fs::exists(parent_status))
    throw FileError(folder, "cannot write the output: folder " + parent.string() + " does not exist");
  if (!fs::is_directory(parent_status))
    throw FileError(folder, "cannot write the output: " + parent.string() + " is not a folder");
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

}  // namespace cndt::cli
