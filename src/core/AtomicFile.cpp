#include "cndt_octomap/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "cndt_octomap/Errors.h"

namespace cndt {
namespace {

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

// Flushes a file's (or folder's) data to the device; rename is only durable
// once both the file and its folder entry are on disk.
bool syncPath(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

std::string temporaryNameFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

}  // namespace

void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write) {
  const std::string tmp = temporaryNameFor(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out.is_open())
      throw FileError(path, std::string("cannot create a file in its folder (") +
                                std::strerror(errno) + ")");
    try {
      write(out);
      out.flush();
    } catch (...) {
      out.close();
      std::remove(tmp.c_str());
      throw;
    }
    if (!out.good()) {
      out.close();
      std::remove(tmp.c_str());
      throw FileError(path, "writing failed (disk full or device error?)");
    }
  }
  if (!syncPath(tmp, false)) {
    std::remove(tmp.c_str());
    throw FileError(path, "could not flush the written data to disk");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw FileError(path, "could not move the finished file into place (" + why + ")");
  }
  syncPath(folderOf(path), true);  // best effort: some file systems refuse it
}

}  // namespace cndt
