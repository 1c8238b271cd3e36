#include "BenchData.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "cndt_octomap/io/KittiFormat.h"

namespace cndt::bench {
namespace {

std::string framePath(const char* folder, int frame, const char* ext) {
  char name[256];
  std::snprintf(name, sizeof(name), "%s/semantickitti/sequences/00/%s/%06d.%s", CNDT_DATA_DIR,
                folder, frame, ext);
  return name;
}

ScanSet load(int frames, bool labelled) {
  ScanSet set;
  set.name = labelled ? "KITTI 00 frames 0-2, labelled" : "KITTI 00 frames 0-5";
  for (int f = 0; f < frames; ++f) {
    const float dx = 0.7f * f;
    const auto bin = io::readKittiBin(framePath("velodyne", f, "bin"));
    octomap::Pointcloud all, in_range;
    const octomap::point3d origin(dx, 0.0f, 0.0f);
    for (const auto& p : bin) {
      const octomap::point3d q(p.x() + dx, p.y(), p.z());
      all.push_back(q);
      const double r = (q - origin).norm();
      if (r >= 2.5 && r <= 120.0) in_range.push_back(q);
    }
    set.points.push_back(all);
    set.points_in_range.push_back(in_range);
    set.origins.push_back(origin);
    set.labels.push_back(labelled ? io::readKittiLabels(framePath("labels", f, "label"),
                                                        static_cast<long long>(bin.size()))
                                  : std::vector<uint32_t>{});
  }
  return set;
}

}  // namespace

size_t ScanSet::totalPoints() const {
  size_t n = 0;
  for (const auto& p : points) n += p.size();
  return n;
}

const ScanSet& kittiScans() {
  static const ScanSet set = load(6, false);
  return set;
}

const ScanSet& kittiLabelledScans() {
  static const ScanSet set = load(3, true);
  return set;
}

size_t peakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<size_t>(usage.ru_maxrss) * 1024;
}

size_t currentRssBytes() {
  std::ifstream statm("/proc/self/statm");
  size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<size_t>(sysconf(_SC_PAGESIZE));
}

bool resetPeakRss() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

size_t peakRssSinceReset() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      size_t kib = 0;
      status >> kib;
      return kib * 1024;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0;
}

}  // namespace cndt::bench
