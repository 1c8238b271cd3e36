#pragma once
// A plain-text scan, one "x y z" point a line, as octovis reads .dat files:
//   - extra columns after x y z are ignored (intensity, colour, ...);
//   - blank lines and everything after '#' are ignored;
//   - the file may be bzip2-compressed (name ending in .bz2), decoded as a
//     stream so only the points are held in memory.
// One scan: the sensor at the origin, identity pose, no labels.

#include <string>

#include "cndt_octomap/io/Scan.h"

namespace cndt::io {

class XyzSource : public ScanSource {
 public:
  /// Throws InputError if the file is missing or unreadable, or if its
  /// first lines are those of a pose file (KITTI poses.txt, TUM trajectory)
  /// rather than points; the rest of the content is checked by read().
  explicit XyzSource(const std::string& path);

  size_t size() const override { return 1; }
  /// Throws InputError for a line whose first three fields are not numbers
  /// (the message gives the line number), a truncated or corrupt .bz2, and
  /// a file with no points. NaN/Inf points are skipped and counted.
  Scan read(size_t i) const override;
  bool hasLabels() const override { return false; }
  std::string describe() const override;

 private:
  std::string path_;
};

}  // namespace cndt::io
