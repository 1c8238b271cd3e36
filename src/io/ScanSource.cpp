// openScanSource: picks the reader by what the path is.

#include <filesystem>

#include "FileAccess.h"
#include "FolderListing.h"
#include "LineReader.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/KittiSequence.h"
#include "cndt_octomap/io/Log2GraphSource.h"
#include "cndt_octomap/io/PcdSource.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/io/ScanGraphSource.h"
#include "cndt_octomap/io/XyzSource.h"

namespace cndt::io {
namespace {

namespace fs = std::filesystem;

const char* const kAccepted =
    "accepted: a SemanticKITTI/KITTI sequence folder (with velodyne/), a folder of .pcd files (or with pcd/), "
    "a .pcd file, an OctoMap .graph file, a log2graph text log (first line NODE ...), "
    "or an x y z scan (.dat, .txt, .xyz, optionally .bz2)";

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool isXyzName(std::string name) {
  if (endsWith(name, ".bz2")) name.resize(name.size() - 4);
  return endsWith(name, ".dat") || endsWith(name, ".txt") || endsWith(name, ".xyz");
}

std::unique_ptr<ScanSource> openFolder(const std::string& path, const SourceOptions& options) {
  std::error_code ec;
  const fs::path dir(path);
  if (fs::is_directory(dir / "velodyne", ec)) return std::make_unique<KittiSequence>(path, options);
  bool has_pcd_files = false;
  try {
    has_pcd_files = !detail::listFilesWithSuffix(dir, ".pcd").empty();
  } catch (const InputError& e) {
    throw InputError(path, e.problem() + "; " + kAccepted);
  }
  if (fs::is_directory(dir / "pcd", ec) || has_pcd_files) return std::make_unique<PcdSource>(path, options);
  if (fs::is_directory(dir / "sequences", ec))
    throw InputError(path, "is a KITTI data set folder: give one sequence folder, e.g. " +
                               (dir / "sequences" / "00").string() + "; " + kAccepted);
  throw InputError(path, std::string("folder holds no velodyne/, no pcd/ and no .pcd files; ") + kAccepted);
}

}  // namespace

std::unique_ptr<ScanSource> openScanSource(const std::string& path, const SourceOptions& options) {
  std::error_code ec;
  if (!options.mask_folder.empty() && !fs::is_directory(fs::path(path) / "velodyne", ec))
    throw InputError(path, "per-point masks (" + options.mask_folder +
                               ") are read for SemanticKITTI sequence folders only (with velodyne/)");
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, std::string("does not exist; ") + kAccepted);
  if (fs::is_directory(status)) return openFolder(path, options);
  if (!fs::is_regular_file(status)) throw InputError(path, std::string("is not a file or folder; ") + kAccepted);
  try {
    detail::regularFileSize(path);  // unreadable: say so before guessing its kind
  } catch (const InputError& e) {
    throw InputError(path, e.problem() + "; " + kAccepted);
  }

  const std::string name = detail::toLowerAscii(fs::path(path).filename().string());
  if (endsWith(name, ".pcd")) return std::make_unique<PcdSource>(path, options);
  if (endsWith(name, ".graph")) return std::make_unique<ScanGraphSource>(path, options);
  if (looksLikeLog2Graph(path)) return std::make_unique<Log2GraphSource>(path, options);
  if (isXyzName(name)) return std::make_unique<XyzSource>(path);
  if (endsWith(name, ".ot") || endsWith(name, ".bt"))
    throw InputError(path, "is an OctoMap map, not a scan log; to continue a map, give it with --update");
  throw InputError(path, std::string("unknown kind of scan log; ") + kAccepted);
}

}  // namespace cndt::io
