#include "FileAccess.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "cndt_octomap/Errors.h"

namespace cndt::io::detail {

std::string lastSystemError() { return errno != 0 ? std::strerror(errno) : "unknown reason"; }

std::uintmax_t regularFileSize(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, "does not exist");
  if (!fs::is_regular_file(status)) throw InputError(path, "is not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "cannot determine its size (" + ec.message() + ")");
  openForReading(path);  // permissions: fail here rather than halfway through a log
  return size;
}

std::ifstream openForReading(const std::string& path) {
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) throw InputError(path, "cannot be opened for reading (" + lastSystemError() + ")");
  return in;
}

void readExactly(std::istream& in, void* destination, size_t n, const std::string& path,
                 const std::string& what) {
  in.read(static_cast<char*>(destination), static_cast<std::streamsize>(n));
  if (static_cast<size_t>(in.gcount()) != n)
    throw InputError(path, "truncated: the file ends inside " + what);
}

}  // namespace cndt::io::detail
