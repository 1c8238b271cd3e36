#include "cndt_octomap/io/Log2GraphSource.h"

#include <cmath>
#include <stdexcept>

#include "FileAccess.h"
#include "LineReader.h"
#include "ScanAssembly.h"
#include "TextNumbers.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {
namespace {

// The fields of a line with its comment removed.
std::vector<std::string_view> contentFields(std::string_view line) {
  const size_t hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  return detail::splitFields(line);
}

std::string at(const detail::LineReader& lines) { return "line " + std::to_string(lines.lineNumber()) + ": "; }

// x y z of a point line (extra columns ignored), or InputError.
void parsePoint(const std::vector<std::string_view>& fields, const detail::LineReader& lines, double* p) {
  if (fields.size() < 3)
    throw InputError(lines.path(), at(lines) + "expected a point \"x y z\" or a NODE line, got " +
                                       std::to_string(fields.size()) + " value(s)");
  for (int k = 0; k < 3; ++k)
    if (!detail::parseDouble(fields[k], p[k]))
      throw InputError(lines.path(), at(lines) + "value " + detail::quoteToken(fields[k]) + " is not a number");
}

Eigen::Isometry3d parseNode(const std::vector<std::string_view>& fields, const detail::LineReader& lines) {
  if (fields.size() != 7)
    throw InputError(lines.path(), at(lines) + "NODE expects x y z roll pitch yaw (6 numbers), got " +
                                       std::to_string(fields.size() - 1));
  double v[6];
  for (int k = 0; k < 6; ++k)
    if (!detail::parseDouble(fields[k + 1], v[k]) || !std::isfinite(v[k]))
      throw InputError(lines.path(), at(lines) + "NODE value " + detail::quoteToken(fields[k + 1]) +
                                         " is not a finite number");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  T.linear() = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

}  // namespace

Log2GraphSource::Log2GraphSource(const std::string& path, const SourceOptions& options)
    : path_(path), identity_poses_(options.pose == SourceOptions::Pose::Identity) {
  detail::regularFileSize(path);
  if (detail::isBzip2Name(path)) throw InputError(path, "a log2graph log must be uncompressed");
  detail::LineReader lines(path);
  std::string_view line;
  while (lines.next(line)) {
    const auto fields = contentFields(line);
    if (fields.empty()) continue;
    if (fields[0] == "NODE") {
      Node node;
      node.pose = parseNode(fields, lines);
      node.line = lines.lineNumber();
      node.offset = lines.offset();
      nodes_.push_back(node);
      continue;
    }
    double p[3];
    parsePoint(fields, lines, p);
    if (nodes_.empty()) throw InputError(path, at(lines) + "a point before the first NODE line");
    ++nodes_.back().n_points;
  }
  if (nodes_.empty()) throw InputError(path, "contains no NODE line: not a log2graph log");
}

Scan Log2GraphSource::read(size_t i) const {
  if (i >= nodes_.size())
    throw std::out_of_range("Log2GraphSource::read: index " + std::to_string(i) + " of " +
                            std::to_string(nodes_.size()) + " scans");
  const Node& node = nodes_[i];
  if (node.n_points == 0)
    throw InputError(path_, "scan " + std::to_string(i) + " (NODE at line " + std::to_string(node.line) +
                                ") contains no points");
  Scan scan = detail::beginScan(path_, i, identity_poses_ ? Eigen::Isometry3d::Identity() : node.pose,
                                node.n_points, false);
  detail::LineReader lines(path_, node.offset, node.line);
  std::string_view line;
  size_t seen = 0;
  while (seen < node.n_points && lines.next(line)) {
    const auto fields = contentFields(line);
    if (fields.empty()) continue;
    if (fields[0] == "NODE") break;  // the file changed since it was indexed
    double p[3];
    parsePoint(fields, lines, p);
    detail::addSensorPoint(scan, p[0], p[1], p[2]);
    ++seen;
  }
  if (seen != node.n_points) throw InputError(path_, "changed while it was being read");
  return scan;
}

std::string Log2GraphSource::describe() const {
  return "log2graph log " + path_ + " (" + std::to_string(nodes_.size()) +
         (nodes_.size() == 1 ? " scan; " : " scans; ") +
         (identity_poses_ ? "identity poses" : "NODE poses") + ")";
}

bool looksLikeLog2Graph(const std::string& path) {
  if (detail::isBzip2Name(path)) return false;
  try {
    detail::LineReader lines(path);
    std::string_view line;
    // A binary file may have no newline for a long way: look at a bounded
    // prefix only, and treat an over-long first line as "not a log".
    for (int n = 0; n < 10000 && lines.next(line); ++n) {
      const auto fields = contentFields(line);
      if (fields.empty()) continue;
      return fields[0] == "NODE";
    }
  } catch (const InputError&) {
  }
  return false;
}

}  // namespace cndt::io
