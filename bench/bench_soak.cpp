// Long runs on simulated data:
//   growth  a long street (default 1000 scans, never revisited): per-scan
//           time early vs late must not grow with the map;
//   soak    the lifelong route driven over and over (default 5000 scans):
//           memory must level off once the route repeats.
// Prints a table every --every scans and a summary at the end.
//
//   build/bench/bench_soak [--growth-scans N] [--soak-scans N] [--every N]
//                          [--threads N] [--azimuth N] [--resolution R]

#include <malloc.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "BenchData.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/sim/Scenario.h"

namespace {

struct Options {
  size_t growth_scans = 1000;
  size_t soak_scans = 5000;
  size_t every = 250;
  unsigned threads = 1;
  int azimuth = 2000;
  double resolution = 0.6;
};

octomap::Pointcloud toWorld(const cndt::sim::SimulatedScan& s) {
  octomap::Pointcloud pc;
  pc.reserve(s.points.size());
  for (const auto& p : s.points) {
    const Eigen::Vector3d w = s.T_world_sensor * Eigen::Vector3d(p.x(), p.y(), p.z());
    pc.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
  }
  return pc;
}

double insert(cndt::ClusteredNdtOcTree& tree, const cndt::sim::SimulatedScan& s) {
  const octomap::Pointcloud pc = toWorld(s);
  const Eigen::Vector3d o = s.T_world_sensor.translation();
  const auto t0 = std::chrono::steady_clock::now();
  tree.insertPointCloud(pc, s.labels, octomap::point3d(static_cast<float>(o.x()), static_cast<float>(o.y()),
                                                       static_cast<float>(o.z())));
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

cndt::ClusteredNdtOcTree makeTree(const Options& o) {
  cndt::ClusteredNdtOcTree tree(o.resolution);
  tree.setSensorModel(cndt::NdtSensorModel::kitti());  // cndt map's range limits
  tree.setThreadCount(o.threads);
  return tree;
}

void growth(const Options& o) {
  if (o.growth_scans < 40) return;
  cndt::sim::Scenario sc = cndt::sim::makeScenario("low-dynamic", 3, o.growth_scans);
  sc.lidar.azimuth_steps = o.azimuth;
  cndt::ClusteredNdtOcTree tree = makeTree(o);
  cndt::sim::SimulatedScan scan;
  std::vector<double> ms;
  std::printf("## Growth: low-dynamic street, %zu scans, never revisited (c-ndt-om, %.1f m, %u thread%s)\n\n",
              sc.traversals[0].scans, o.resolution, o.threads, o.threads > 1 ? "s" : "");
  std::printf("| scan | ms/scan (mean of 20) | nodes | memoryUsage MB |\n|---|---|---|---|\n");
  for (size_t i = 0; i < sc.traversals[0].scans; ++i) {
    cndt::sim::simulateScan(sc, 0, i, scan);
    ms.push_back(insert(tree, scan));
    if ((i + 1) % o.every == 0 || i + 1 == 20) {
      double sum = 0;
      for (size_t k = ms.size() - 20; k < ms.size(); ++k) sum += ms[k];
      std::printf("| %zu | %.1f | %zu | %.1f |\n", i + 1, sum / 20, tree.size(), tree.memoryUsage() / 1e6);
    }
  }
  // Scan 10 against scan 1000 (means over 11 scans around each).
  auto around = [&](size_t c) {
    double sum = 0;
    size_t n = 0;
    for (size_t k = c >= 5 ? c - 5 : 0; k <= c + 5 && k < ms.size(); ++k, ++n) sum += ms[k];
    return sum / n;
  };
  const size_t late = std::min<size_t>(ms.size() - 6, 999);
  std::printf("\nper-scan time at scan 10: %.1f ms, at scan %zu: %.1f ms, ratio %.2f\n\n", around(9),
              late + 1, around(late), around(late) / around(9));
}

void soak(const Options& o) {
  if (o.soak_scans == 0) return;
  cndt::sim::Scenario sc = cndt::sim::makeScenario("lifelong", 5);
  sc.lidar.azimuth_steps = o.azimuth;
  cndt::ClusteredNdtOcTree tree = makeTree(o);
  cndt::sim::SimulatedScan scan;
  std::printf("## Soak: the lifelong route's traversals driven in turn, %zu scans (c-ndt-om, %.1f m)\n\n",
              o.soak_scans, o.resolution);
  std::printf("| scans | lap | ms/scan (mean since last row) | nodes | payload cells | clusters | "
              "memoryUsage MB | RSS MB |\n|---|---|---|---|---|---|---|---|\n");
  double window = 0;
  size_t window_n = 0, done = 0, lap = 0;
  while (done < o.soak_scans) {
    const size_t t = lap % sc.traversals.size();
    for (size_t i = 0; i < sc.traversals[t].scans && done < o.soak_scans; ++i, ++done) {
      cndt::sim::simulateScan(sc, t, i, scan);
      window += insert(tree, scan);
      ++window_n;
      if ((done + 1) % o.every == 0) {
        std::printf("| %zu | %zu | %.1f | %zu | %zu | %zu | %.1f | %.1f |\n", done + 1, lap + 1,
                    window / window_n, tree.size(), tree.payloadCellCount(), tree.clusters().count(),
                    tree.memoryUsage() / 1e6, cndt::bench::currentRssBytes() / 1e6);
        std::fflush(stdout);
        window = 0;
        window_n = 0;
      }
    }
    ++lap;
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--growth-scans") o.growth_scans = std::strtoul(argv[i + 1], nullptr, 10);
    else if (a == "--soak-scans") o.soak_scans = std::strtoul(argv[i + 1], nullptr, 10);
    else if (a == "--every") o.every = std::max<size_t>(1, std::strtoul(argv[i + 1], nullptr, 10));
    else if (a == "--threads") o.threads = static_cast<unsigned>(std::max(1L, std::strtol(argv[i + 1], nullptr, 10)));
    else if (a == "--azimuth") o.azimuth = std::atoi(argv[i + 1]);
    else if (a == "--resolution") o.resolution = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: %s [--growth-scans N] [--soak-scans N] [--every N] [--threads N] "
                           "[--azimuth N] [--resolution R]\n", argv[0]);
      return 2;
    }
  }
  growth(o);
  soak(o);
  return 0;
}
