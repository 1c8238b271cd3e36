#include "FolderListing.h"

#include <algorithm>

#include "cndt_octomap/Errors.h"

namespace cndt::io::detail {

std::string toLowerAscii(std::string text) {
  for (char& c : text)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return text;
}

std::vector<std::filesystem::path> listFilesWithSuffix(const std::filesystem::path& folder,
                                                       const std::string& suffix) {
  namespace fs = std::filesystem;
  const std::string wanted = toLowerAscii(suffix);
  std::vector<fs::path> files;
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) throw InputError(folder.string(), "cannot list the folder (" + ec.message() + ")");
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) throw InputError(folder.string(), "cannot list the folder (" + ec.message() + ")");
    std::error_code type_ec;
    if (!it->is_regular_file(type_ec)) continue;
    const std::string name = toLowerAscii(it->path().filename().string());
    if (name.size() > wanted.size() && name.compare(name.size() - wanted.size(), wanted.size(), wanted) == 0)
      files.push_back(it->path());
  }
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  return files;
}

std::optional<size_t> frameNumberFromStem(const std::string& stem) {
  // 18 digits always fit size_t; longer names are not frame numbers.
  if (stem.empty() || stem.size() > 18) return std::nullopt;
  size_t number = 0;
  for (char c : stem) {
    if (c < '0' || c > '9') return std::nullopt;
    number = number * 10 + static_cast<size_t>(c - '0');
  }
  return number;
}

}  // namespace cndt::io::detail
