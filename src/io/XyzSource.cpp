#include "cndt_octomap/io/XyzSource.h"

#include <stdexcept>

#include "FileAccess.h"
#include "LineReader.h"
#include "ScanAssembly.h"
#include "TextNumbers.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {

XyzSource::XyzSource(const std::string& path) : path_(path) { detail::regularFileSize(path); }

Scan XyzSource::read(size_t i) const {
  if (i != 0) throw std::out_of_range("XyzSource::read: index " + std::to_string(i) + " of 1 scan");
  // Points grow with the lines actually read: nothing is sized from a count.
  Scan scan = detail::beginScan(path_, 0, Eigen::Isometry3d::Identity(), 0, false);
  detail::LineReader lines(path_);
  std::string_view line;
  while (lines.next(line)) {
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    const auto fields = detail::splitFields(line);
    if (fields.empty()) continue;
    const std::string where = "line " + std::to_string(lines.lineNumber()) + ": ";
    if (fields[0] == "NODE")
      throw InputError(path_, where + "a log2graph NODE line; log2graph logs are read uncompressed, "
                                      "as files whose first line is NODE");
    if (fields.size() < 3)
      throw InputError(path_, where + "expected \"x y z\", got " + std::to_string(fields.size()) + " value(s)");
    double v[3];
    for (int k = 0; k < 3; ++k)
      if (!detail::parseDouble(fields[k], v[k]))
        throw InputError(path_, where + "value " + detail::quoteToken(fields[k]) + " is not a number");
    detail::addSensorPoint(scan, v[0], v[1], v[2]);
  }
  if (scan.points.size() == 0 && scan.skipped_nonfinite == 0) throw InputError(path_, "contains no points");
  return scan;
}

std::string XyzSource::describe() const {
  return std::string("x y z scan ") + path_ + (detail::isBzip2Name(path_) ? " (bzip2)" : "") +
         " (1 scan, sensor at the origin)";
}

}  // namespace cndt::io
