#include "cndt_octomap/localization/TumTrajectory.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"

namespace cndt::localization {

std::vector<StampedPose> readTumTrajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot be opened (a trajectory in TUM format is expected)");
  std::vector<StampedPose> poses;
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double v[8];
    int n = 0;
    while (n < 8 && fields >> v[n]) ++n;
    std::string rest;
    const bool extra = static_cast<bool>(fields >> rest);
    bool finite = n == 8;
    for (int i = 0; finite && i < 8; ++i) finite = std::isfinite(v[i]);
    if (!finite || extra)
      throw InputError(path, "line " + std::to_string(number) +
                                 ": expected 8 numbers \"timestamp tx ty tz qx qy qz qw\" (TUM format)");
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (!(q.norm() > 1e-9)) throw InputError(path, "line " + std::to_string(number) + ": the quaternion is zero");
    q.normalize();
    StampedPose p;
    p.time_s = v[0];
    p.pose.linear() = q.toRotationMatrix();
    p.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    poses.push_back(p);
  }
  if (in.bad()) throw InputError(path, "read error");
  return poses;
}

void writeTumTrajectory(const std::string& path, const std::vector<StampedPose>& poses, const std::string& header) {
  writeFileAtomically(path, [&](std::ostream& out) {
    if (!header.empty()) {
      std::istringstream lines(header);
      std::string line;
      while (std::getline(lines, line)) out << "# " << line << '\n';
    }
    char buffer[256];
    for (const StampedPose& p : poses) {
      const Eigen::Quaterniond q(p.pose.linear());
      const Eigen::Vector3d& t = p.pose.translation();
      std::snprintf(buffer, sizeof(buffer), "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", p.time_s, t.x(), t.y(),
                    t.z(), q.x(), q.y(), q.z(), q.w());
      out << buffer;
    }
  });
}

}  // namespace cndt::localization
