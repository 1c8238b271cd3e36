// Where a scan's update spends its time: the wall time of each step of the
// NDT pipeline (lastScanStats()), per mode and thread count, on the labelled
// KITTI frames at 0.6 m and 0.2 m. The speed-up column shows which steps
// scale with threads and which stay serial; bench_update has the totals
// against OcTree.
//
//   build/bench/bench_stages                    # 0.6 m and 0.2 m
//   build/bench/bench_stages --quick            # 0.6 m only
//   build/bench/bench_stages --quick --threads 2 --mode c-ndt-om --rounds 50
//                                               # one case, long (for perf)

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "BenchData.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::bench {
namespace {

struct StageTimes {
  double grid = 0, rays = 0, gather = 0, clusters = 0, apply = 0, total = 0;
  void add(const ScanUpdateStats& s) {
    grid += s.seconds_local_grid;
    rays += s.seconds_rays;
    gather += s.seconds_gather;
    clusters += s.seconds_clusters;
    apply += s.seconds_apply;
    total += s.seconds_total;
  }
  void scale(double k) {
    for (double* v : {&grid, &rays, &gather, &clusters, &apply, &total}) *v *= k;
  }
};

// Steady state as in bench_update: every scan once, then `rounds` more
// passes over the scans, timed. The fastest round counts (noise only adds).
StageTimes measure(UpdateMode mode, double res, unsigned threads, int rounds) {
  const ScanSet& set = kittiLabelledScans();
  ClusteredNdtOcTree tree(res);
  tree.setUpdateMode(mode);
  tree.setSensorModel(NdtSensorModel::kitti());  // cndt map's range limits
  tree.setThreadCount(threads);
  for (size_t i = 0; i < set.points.size(); ++i)
    tree.insertPointCloud(set.points[i], set.labels[i], set.origins[i]);
  StageTimes best;
  best.total = 1e30;
  for (int r = 0; r < rounds; ++r) {
    StageTimes t;
    for (size_t i = 0; i < set.points.size(); ++i) {
      tree.insertPointCloud(set.points[i], set.labels[i], set.origins[i]);
      t.add(tree.lastScanStats());
    }
    t.scale(1000.0 / static_cast<double>(set.points.size()));
    if (t.total < best.total) best = t;
  }
  return best;
}

}  // namespace
}  // namespace cndt::bench

int main(int argc, char** argv) {
  using namespace cndt;
  using namespace cndt::bench;
  bool quick = false;
  std::vector<unsigned> thread_counts{1u, 2u};
  std::vector<UpdateMode> modes{UpdateMode::NdtOm, UpdateMode::ClusteredNdtOm};
  int rounds_override = 0;
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--threads") == 0 && has_value && std::atoi(argv[i + 1]) > 0) {
      thread_counts = {static_cast<unsigned>(std::atoi(argv[++i]))};
    } else if (std::strcmp(argv[i], "--rounds") == 0 && has_value && std::atoi(argv[i + 1]) > 0) {
      rounds_override = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--repeat") == 0 && has_value && std::atoi(argv[i + 1]) > 0) {
      repeat = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--mode") == 0 && has_value &&
               (std::strcmp(argv[i + 1], "ndt-om") == 0 || std::strcmp(argv[i + 1], "c-ndt-om") == 0)) {
      modes = {std::strcmp(argv[++i], "ndt-om") == 0 ? UpdateMode::NdtOm : UpdateMode::ClusteredNdtOm};
    } else {
      std::fprintf(stderr,
                   "usage: %s [--quick] [--threads N] [--mode ndt-om|c-ndt-om] [--rounds R] [--repeat K]\n"
                   "  Per-step update time (ms per scan) on the labelled KITTI frames 0-2.\n"
                   "  --quick    0.6 m only (default: 0.6 m and 0.2 m)\n"
                   "  --threads  only this thread count (default: 1 and 2; the speed-up\n"
                   "             column is then relative to the first row of each mode)\n"
                   "  --mode     only this mode (default: both)\n"
                   "  --rounds   timed passes over the frames, the fastest is shown\n"
                   "             (default: 6 at 0.6 m, 3 at 0.2 m)\n"
                   "  --repeat   measurements of each case, interleaved with the other\n"
                   "             cases; the fastest is shown (default: 3)\n",
                   argv[0]);
      return 2;
    }
  }
  std::printf("| res | mode | threads | grid | rays | gather | clusters | apply | total | speed-up |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  const std::vector<double> resolutions = quick ? std::vector<double>{0.6} : std::vector<double>{0.6, 0.2};
  // Shared machines drift between slow and fast spells longer than one
  // measurement: every case is measured `repeat` times, the cases of one
  // resolution interleaved, and the fastest of each is shown.
  for (double res : resolutions) {
    const int rounds = rounds_override > 0 ? rounds_override : res < 0.5 ? 3 : 6;
    std::vector<std::pair<UpdateMode, unsigned>> cases;
    for (UpdateMode mode : modes)
      for (unsigned threads : thread_counts) cases.emplace_back(mode, threads);
    std::vector<StageTimes> best(cases.size());
    for (int r = 0; r < repeat; ++r)
      for (size_t c = 0; c < cases.size(); ++c) {
        const StageTimes t = measure(cases[c].first, res, cases[c].second, rounds);
        if (r == 0 || t.total < best[c].total) best[c] = t;
      }
    for (size_t c = 0; c < cases.size(); ++c) {
      const StageTimes& t = best[c];
      size_t first = c;  // the mode's first thread count
      while (first > 0 && cases[first - 1].first == cases[c].first) --first;
      std::printf("| %.1f | %s | %u | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f |\n", res,
                  cases[c].first == UpdateMode::NdtOm ? "ndt-om" : "c-ndt-om", cases[c].second, t.grid,
                  t.rays, t.gather, t.clusters, t.apply, t.total, best[first].total / t.total);
    }
    std::fflush(stdout);
  }
  return 0;
}
