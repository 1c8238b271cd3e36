#include "cndt_octomap/io/XyzSource.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "FileAccess.h"
#include "LineReader.h"
#include "ScanAssembly.h"
#include "TextNumbers.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {
namespace {

// A pose file handed over as a scan reads as points (its first three
// numbers), so the mistake would only show as an empty or absurd map. Its
// lines have a signature no scan has: 12 numbers whose 3x3 part is a
// rotation (KITTI poses.txt), or 8 numbers whose last four are a unit
// quaternion (TUM trajectory: time tx ty tz qx qy qz qw).
enum class PoseFileKind { None, Kitti, Tum };

bool isRotation(const std::vector<double>& v) {
  // Rows of the 3x4 matrix: r(i, j) = v[4 * i + j].
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double dot = 0.0;
      for (int j = 0; j < 3; ++j) dot += v[4 * a + j] * v[4 * b + j];
      if (std::abs(dot - (a == b ? 1.0 : 0.0)) > 1e-3) return false;
    }
  return true;
}

bool isUnitQuaternion(const std::vector<double>& v) {
  const double n = v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7];
  return std::abs(n - 1.0) < 1e-3;
}

PoseFileKind lineKind(std::string_view line) {
  const size_t hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  const auto fields = detail::splitFields(line);
  if (fields.size() != 12 && fields.size() != 8) return PoseFileKind::None;
  std::vector<double> v(fields.size());
  for (size_t k = 0; k < fields.size(); ++k)
    if (!detail::parseDouble(fields[k], v[k]) || !std::isfinite(v[k])) return PoseFileKind::None;
  if (fields.size() == 12) return isRotation(v) ? PoseFileKind::Kitti : PoseFileKind::None;
  return isUnitQuaternion(v) ? PoseFileKind::Tum : PoseFileKind::None;
}

// The kind of the first few data lines when they all agree.
PoseFileKind poseFileKind(const std::string& path) {
  detail::LineReader lines(path);
  std::string_view line;
  PoseFileKind kind = PoseFileKind::None;
  int seen = 0;
  while (seen < 3 && lines.next(line)) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') continue;
    const PoseFileKind k = lineKind(line);
    if (k == PoseFileKind::None || (seen > 0 && k != kind)) return PoseFileKind::None;
    kind = k;
    ++seen;
  }
  return kind;
}

}  // namespace

XyzSource::XyzSource(const std::string& path) : path_(path) {
  detail::regularFileSize(path);
  switch (poseFileKind(path)) {
    case PoseFileKind::Kitti:
      throw InputError(path, "looks like a KITTI pose file (12 numbers a line: a 3x4 pose), not an x y z scan; "
                             "a sequence's poses.txt is read from its folder: give the sequence folder (with "
                             "velodyne/ and poses.txt) as the input");
    case PoseFileKind::Tum:
      throw InputError(path, "looks like a TUM trajectory (8 numbers a line: time tx ty tz qx qy qz qw), not "
                             "an x y z scan; give the scans themselves as the input");
    case PoseFileKind::None:
      break;
  }
}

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
