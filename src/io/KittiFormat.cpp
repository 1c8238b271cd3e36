#include "cndt_octomap/io/KittiFormat.h"

#include <Eigen/LU>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "FileAccess.h"
#include "TextNumbers.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"

// The .bin and .label files are raw little-endian arrays; this build reads
// them with a plain memory copy.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "KITTI readers assume a little-endian host");
static_assert(sizeof(cndt::io::KittiPoint) == 16, "KittiPoint must be 4 packed floats");

namespace cndt::io {
namespace {

using detail::formatScientific;
using detail::parseDouble;
using detail::quoteToken;
using detail::splitFields;
using detail::trim;

constexpr int kDigits = 9;  // %.9e: see writeKittiPoses

// A whole array file of fixed-size records, its size checked against the
// record size before anything is allocated.
template <typename T>
std::vector<T> readRecords(const std::string& path, const char* record_name) {
  const auto size = detail::regularFileSize(path);
  if (size % sizeof(T) != 0)
    throw InputError(path, "size " + std::to_string(size) + " bytes is not a multiple of " +
                               std::to_string(sizeof(T)) + " (" + record_name +
                               "): the file is truncated or of another format");
  std::vector<T> records(static_cast<size_t>(size / sizeof(T)));
  auto in = detail::openForReading(path);
  detail::readExactly(in, records.data(), static_cast<size_t>(size), path, "the data");
  return records;
}

// The 12 numbers of a 3x4 row-major matrix as the bottom-padded 4x4.
Eigen::Matrix4d homogeneousFrom12(const double* v) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[4 * r + c];
  return m;
}

// Parses `fields` as exactly 12 finite numbers; on failure returns the reason.
std::string parse12(const std::vector<std::string_view>& fields, double* out) {
  if (fields.size() != 12)
    return "holds " + std::to_string(fields.size()) + " values, expected 12 (a 3x4 row-major matrix)";
  for (size_t i = 0; i < 12; ++i) {
    if (!parseDouble(fields[i], out[i])) return "value " + quoteToken(fields[i]) + " is not a number";
    if (!std::isfinite(out[i])) return "value " + quoteToken(fields[i]) + " is not finite";
  }
  return {};
}

std::string lineOf(size_t number) { return "line " + std::to_string(number) + ": "; }

void write12(std::ostream& out, const Eigen::Matrix4d& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      if (r != 0 || c != 0) out << ' ';
      out << formatScientific(m(r, c), kDigits);
    }
}

}  // namespace

std::vector<KittiPoint> readKittiBin(const std::string& path) {
  auto points = readRecords<KittiPoint>(path, "float32 x y z intensity per point");
  if (points.empty()) throw InputError(path, "contains no points");
  return points;
}

std::vector<uint32_t> readKittiLabels(const std::string& path, long long expected_count) {
  auto labels = readRecords<uint32_t>(path, "one uint32 label per point");
  if (expected_count >= 0 && static_cast<long long>(labels.size()) != expected_count)
    throw InputError(path, "holds " + std::to_string(labels.size()) + " labels but its scan has " +
                               std::to_string(expected_count) + " points");
  return labels;
}

std::vector<Eigen::Matrix4d> readKittiPoses(const std::string& path) {
  detail::regularFileSize(path);
  auto in = detail::openForReading(path);
  std::vector<Eigen::Matrix4d> poses;  // grows with the lines actually read
  std::string line;
  size_t line_number = 0;
  size_t first_blank = 0;  // a blank line is only allowed at the end
  while (std::getline(in, line)) {
    ++line_number;
    const auto fields = splitFields(line);
    if (fields.empty()) {
      if (first_blank == 0) first_blank = line_number;
      continue;
    }
    if (first_blank != 0)
      throw InputError(path, lineOf(first_blank) +
                                 "blank line between poses (every line must hold one frame's pose)");
    double v[12];
    const std::string problem = parse12(fields, v);
    if (!problem.empty()) throw InputError(path, lineOf(line_number) + problem);
    poses.push_back(homogeneousFrom12(v));
  }
  if (in.bad()) throw InputError(path, "read error");
  if (poses.empty()) throw InputError(path, "contains no poses");
  return poses;
}

KittiCalib readKittiCalib(const std::string& path) {
  detail::regularFileSize(path);
  auto in = detail::openForReading(path);
  KittiCalib calib;
  bool have_tr = false;
  std::string line;
  size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    const size_t colon = text.find(':');
    if (colon == std::string_view::npos || colon == 0)
      throw InputError(path, lineOf(line_number) + "expected \"NAME: numbers\", got " + quoteToken(text));
    const std::string_view name = trim(text.substr(0, colon));
    const auto fields = splitFields(text.substr(colon + 1));
    const bool is_tr = name == "Tr" || name == "Tr_velo_to_cam";
    const bool is_p = name.size() == 2 && name[0] == 'P' && name[1] >= '0' && name[1] <= '3';
    if (!is_tr && !is_p) {
      // Other entries (R0_rect, Tr_imu_to_velo, ...) are not used, but a
      // line that is not numbers means this is not a calibration file.
      for (const auto& f : fields) {
        double ignored;
        if (!parseDouble(f, ignored))
          throw InputError(path, lineOf(line_number) + "value " + quoteToken(f) + " is not a number");
      }
      continue;
    }
    double v[12];
    const std::string problem = parse12(fields, v);
    if (!problem.empty()) throw InputError(path, lineOf(line_number) + std::string(name) + " " + problem);
    if (is_tr) {
      if (have_tr) throw InputError(path, lineOf(line_number) + "a second Tr entry");
      calib.Tr = homogeneousFrom12(v);
      have_tr = true;
    } else {
      calib.P.push_back(homogeneousFrom12(v).topRows<3>());
    }
  }
  if (in.bad()) throw InputError(path, "read error");
  if (!have_tr) throw InputError(path, "has no \"Tr:\" (velodyne-to-camera) entry");
  if (std::abs(calib.Tr.topLeftCorner<3, 3>().determinant()) < 1e-6)
    throw InputError(path, "Tr is not invertible");
  return calib;
}

Eigen::Matrix4d lidarPoseFromCameraPose(const Eigen::Matrix4d& P, const Eigen::Matrix4d& Tr) {
  return Tr.inverse() * P * Tr;
}

Eigen::Matrix4d cameraPoseFromLidarPose(const Eigen::Matrix4d& T_lidar, const Eigen::Matrix4d& Tr) {
  return Tr * T_lidar * Tr.inverse();
}

void writeKittiBin(const std::string& path, const std::vector<KittiPoint>& points) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(points.data()),
              static_cast<std::streamsize>(points.size() * sizeof(KittiPoint)));
  });
}

void writeKittiLabels(const std::string& path, const std::vector<uint32_t>& labels) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(labels.data()),
              static_cast<std::streamsize>(labels.size() * sizeof(uint32_t)));
  });
}

void writeKittiPoses(const std::string& path, const std::vector<Eigen::Matrix4d>& poses) {
  for (size_t i = 0; i < poses.size(); ++i)
    if (!poses[i].allFinite())
      throw FileError(path, "refusing to write pose " + std::to_string(i) + ": it is not finite");
  writeFileAtomically(path, [&](std::ostream& out) {
    for (const auto& pose : poses) {
      write12(out, pose);
      out << '\n';
    }
  });
}

void writeKittiCalib(const std::string& path, const KittiCalib& calib) {
  if (!calib.Tr.allFinite()) throw FileError(path, "refusing to write Tr: it is not finite");
  for (size_t i = 0; i < calib.P.size(); ++i)
    if (!calib.P[i].allFinite())
      throw FileError(path, "refusing to write P" + std::to_string(i) + ": it is not finite");
  writeFileAtomically(path, [&](std::ostream& out) {
    for (size_t i = 0; i < calib.P.size(); ++i) {
      Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
      p.topRows<3>() = calib.P[i];
      out << 'P' << i << ": ";
      write12(out, p);
      out << '\n';
    }
    out << "Tr: ";
    write12(out, calib.Tr);
    out << '\n';
  });
}

std::string kittiFrameName(size_t index) {
  std::string digits = std::to_string(index);
  if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
  return digits;
}

}  // namespace cndt::io
