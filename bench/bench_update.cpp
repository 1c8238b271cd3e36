// Per-scan update time and map memory of every update mode against
// octomap::OcTree::insertPointCloud, on the same real KITTI scans, at 0.6 m
// and 0.2 m, range 2.5-120 m, in one run. Prints Google Benchmark's table,
// then the ratios to OcTree that the README and the issues quote.
//
//   build/bench/bench_update                  # everything (about 10 minutes)
//   build/bench/bench_update --quick          # 0.6 m only
//
// Each benchmark is repeated (10 times at 0.6 m, 5 at 0.2 m), all
// repetitions in random order, and the tables use the fastest repetition of
// each (Google Benchmark's --benchmark_* flags, given after these, override
// the order and the output).
//
// OcTree is given the points already cut to 2.5-120 m (it has no minimum
// range); the NDT modes cut them themselves, inside the timed update.

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "BenchData.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::bench {
namespace {

enum class Structure { OcTree, OcTreeDiscretize, OctoMapMode, NdtOm, ClusteredNdtOm };

const char* nameOf(Structure s) {
  switch (s) {
    case Structure::OcTree: return "OcTree";
    case Structure::OcTreeDiscretize: return "OcTree-discretize";
    case Structure::OctoMapMode: return "octomap";
    case Structure::NdtOm: return "ndt-om";
    case Structure::ClusteredNdtOm: return "c-ndt-om";
  }
  return "?";
}

// A map of one structure that scans can be fed to, one at a time.
class AnyMap {
 public:
  AnyMap(Structure s, double res, unsigned threads) : s_(s) {
    if (s == Structure::OcTree || s == Structure::OcTreeDiscretize) {
      octree_ = std::make_unique<octomap::OcTree>(res);
    } else {
      tree_ = std::make_unique<ClusteredNdtOcTree>(res);
      tree_->setThreadCount(threads);
      // The NDT modes range-limit the raw scans themselves (as cndt map);
      // OctoMap mode, like OcTree, is given the scans already limited.
      if (s != Structure::OctoMapMode) tree_->setSensorModel(NdtSensorModel::kitti());
      tree_->setUpdateMode(s == Structure::OctoMapMode ? UpdateMode::OctoMap
                           : s == Structure::NdtOm     ? UpdateMode::NdtOm
                                                       : UpdateMode::ClusteredNdtOm);
    }
  }
  void insert(const ScanSet& set, size_t i) {
    switch (s_) {
      case Structure::OcTree:
        octree_->insertPointCloud(set.points_in_range[i], set.origins[i], 120.0, false, false);
        break;
      case Structure::OcTreeDiscretize:
        octree_->insertPointCloud(set.points_in_range[i], set.origins[i], 120.0, false, true);
        break;
      case Structure::OctoMapMode:
        tree_->insertPointCloud(set.points_in_range[i], set.origins[i], 120.0, false, false);
        break;
      case Structure::NdtOm:
      case Structure::ClusteredNdtOm:
        if (set.labels[i].empty())
          tree_->insertPointCloud(set.points[i], set.origins[i]);
        else
          tree_->insertPointCloud(set.points[i], set.labels[i], set.origins[i]);
        break;
    }
  }
  size_t memoryUsage() const { return octree_ ? octree_->memoryUsage() : tree_->memoryUsage(); }
  size_t nodes() const { return octree_ ? octree_->size() : tree_->size(); }

 private:
  Structure s_;
  std::unique_ptr<octomap::OcTree> octree_;
  std::unique_ptr<ClusteredNdtOcTree> tree_;
};

struct Config {
  const ScanSet* set;
  Structure structure;
  double res;
  unsigned threads;
  std::string key() const {
    char b[160];
    std::snprintf(b, sizeof(b), "%s/%.1fm/%s/threads:%u", set == &kittiLabelledScans() ? "labelled" : "kitti",
                  res, nameOf(structure), threads);
    return b;
  }
};

// Steady state: the map first takes every scan once, then each iteration
// inserts the next scan of the cycle into the growing map.
void runUpdate(benchmark::State& state, Config c) {
  AnyMap map(c.structure, c.res, c.threads);
  const ScanSet& set = *c.set;
  for (size_t i = 0; i < set.points.size(); ++i) map.insert(set, i);
  size_t next = 0;
  for (auto _ : state) {
    map.insert(set, next);
    next = (next + 1) % set.points.size();
  }
  state.counters["points/scan"] = static_cast<double>(set.totalPoints()) / set.points.size();
  state.counters["nodes"] = static_cast<double>(map.nodes());
}

// Builds the map from every scan once in a fresh process (this executable
// run again with --memory-child), so that its peak RSS is its own and no
// freed memory of earlier benchmarks is reused. Returns {memoryUsage(),
// peak RSS growth while building}.
std::pair<size_t, size_t> runMemoryChild(int labelled, int structure, double res) {
  char cmd[512];
  std::snprintf(cmd, sizeof(cmd), "/proc/%d/exe --memory-child %d %d %.3f", static_cast<int>(getpid()),
                labelled, structure, res);
  FILE* child = popen(cmd, "r");
  if (!child) return {0, 0};
  unsigned long long usage = 0, peak = 0;
  const int got = std::fscanf(child, "%llu %llu", &usage, &peak);
  pclose(child);
  return got == 2 ? std::pair<size_t, size_t>{usage, peak} : std::pair<size_t, size_t>{0, 0};
}

std::pair<size_t, size_t> measureMemory(const Config& c) {
  return runMemoryChild(c.set == &kittiLabelledScans() ? 1 : 0, static_cast<int>(c.structure), c.res);
}

// Loads the scans, hands freed heap back to the system, then builds the map
// and prints memoryUsage() and the largest resident growth seen after any
// scan (the map plus the scratch space the update keeps).
int memoryChild(int labelled, int structure, double res) {
  const ScanSet& set = labelled ? kittiLabelledScans() : kittiScans();
  malloc_trim(0);
  const size_t before = currentRssBytes();
  size_t peak = before;
  AnyMap map(static_cast<Structure>(structure), res, 1);
  for (size_t i = 0; i < set.points.size(); ++i) {
    map.insert(set, i);
    peak = std::max(peak, currentRssBytes());
  }
  std::printf("%zu %zu\n", map.memoryUsage(), peak - before);
  return 0;
}

// Keeps the fastest of the repetitions of each benchmark, by its registered
// name: noise on a shared machine only ever adds time.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ms_per_scan;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "min")
        ms_per_scan[r.run_name.function_name] =
            r.GetAdjustedRealTime() / (r.time_unit == benchmark::kMillisecond ? 1.0 : 1e6);
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace
}  // namespace cndt::bench

int main(int argc, char** argv) {
  using namespace cndt::bench;
  if (argc == 5 && std::strcmp(argv[1], "--memory-child") == 0)
    return memoryChild(std::atoi(argv[2]), std::atoi(argv[3]), std::atof(argv[4]));
  bool quick = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      quick = true;
    else
      args.push_back(argv[i]);
  }
  // Shared machines drift between slow and fast spells that last seconds
  // to minutes: every benchmark runs several times, the runs of all
  // benchmarks in random order, and the tables use the fastest run of each
  // (flags given on the command line come later and win).
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  std::string aggregates = "--benchmark_report_aggregates_only=true";
  args.insert(args.begin() + 1, {interleave.data(), aggregates.data()});
  int bench_argc = static_cast<int>(args.size());
  benchmark::Initialize(&bench_argc, args.data());

  const ScanSet& kitti = kittiScans();
  const ScanSet& labelled = kittiLabelledScans();
  std::vector<Config> configs;
  std::vector<double> resolutions = quick ? std::vector<double>{0.6} : std::vector<double>{0.6, 0.2};
  for (double res : resolutions) {
    for (Structure s : {Structure::OcTree, Structure::OcTreeDiscretize, Structure::OctoMapMode})
      configs.push_back({&kitti, s, res, 1});
    for (unsigned threads : {1u, 2u}) configs.push_back({&kitti, Structure::NdtOm, res, threads});
    // c-ndt-om needs labels: frames 0-2 with their ground truth, and the
    // baselines on those same scans.
    configs.push_back({&labelled, Structure::OcTreeDiscretize, res, 1});
    for (unsigned threads : {1u, 2u}) {
      configs.push_back({&labelled, Structure::NdtOm, res, threads});
      configs.push_back({&labelled, Structure::ClusteredNdtOm, res, threads});
    }
  }
  for (const Config& c : configs) {
    const int iterations = c.res < 0.5 ? 6 : 18;
    benchmark::RegisterBenchmark(("update/" + c.key()).c_str(), runUpdate, c)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(iterations)
        ->Repetitions(c.res < 0.5 ? 5 : 10)
        ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); })
        ->UseRealTime();
  }
  // Memory: each structure built in a fresh process of its own.
  struct MemoryRow {
    Config config;
    std::pair<size_t, size_t> measured, base;
  };
  std::vector<MemoryRow> memory_rows;
  for (double res : resolutions) {
    const auto base = measureMemory({&kitti, Structure::OcTree, res, 1});
    const auto base_l = measureMemory({&labelled, Structure::OcTree, res, 1});
    for (const Config& c : std::vector<Config>{{&kitti, Structure::OcTree, res, 1},
                                               {&kitti, Structure::OctoMapMode, res, 1},
                                               {&kitti, Structure::NdtOm, res, 1},
                                               {&labelled, Structure::OcTree, res, 1},
                                               {&labelled, Structure::NdtOm, res, 1},
                                               {&labelled, Structure::ClusteredNdtOm, res, 1}})
      memory_rows.push_back({c, measureMemory(c), c.set == &kitti ? base : base_l});
  }
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  auto ms = [&](const Config& c) {
    auto it = reporter.ms_per_scan.find("update/" + c.key());
    return it == reporter.ms_per_scan.end() ? 0.0 : it->second;
  };
  std::printf("\n## Per-scan update time (ms, fastest repetition) and ratio to OcTree on the same scans\n\n");
  std::printf("| scans | res | structure | threads | ms/scan | / OcTree | / OcTree discretize |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const Config& c : configs) {
    const double t = ms(c);
    const double base = ms({&kitti, Structure::OcTree, c.res, 1});
    const double base_disc = ms({c.set, Structure::OcTreeDiscretize, c.res, 1});
    std::printf("| %s | %.1f | %s | %u | %.1f | %s | %.2f |\n",
                c.set == &kitti ? "kitti 0-5" : "labelled 0-2", c.res, nameOf(c.structure),
                c.threads, t,
                c.set == &kitti && base > 0 ? std::to_string(t / base).substr(0, 4).c_str() : "-",
                base_disc > 0 ? t / base_disc : 0.0);
  }
  std::printf("\n## Two threads against one (same scans, fastest repetitions)\n\n");
  std::printf("| scans | res | structure | 1 thread ms | 2 threads ms | speed-up |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const Config& c : configs) {
    if (c.threads != 2) continue;
    const double two = ms(c), one = ms({c.set, c.structure, c.res, 1});
    std::printf("| %s | %.1f | %s | %.1f | %.1f | %.2f |\n",
                c.set == &kitti ? "kitti 0-5" : "labelled 0-2", c.res, nameOf(c.structure), one, two,
                two > 0 ? one / two : 0.0);
  }
  std::printf("\n## Map memory after all scans (fresh process per structure)\n\n");
  std::printf("| scans | res | structure | memoryUsage() MB | / OcTree | resident growth MB | / OcTree |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const MemoryRow& row : memory_rows) {
    const auto& m = row.measured;
    const auto& b = row.base;
    std::printf("| %s | %.1f | %s | %.2f | %.2f | %.1f | %.2f |\n",
                row.config.set == &kitti ? "kitti 0-5" : "labelled 0-2", row.config.res,
                nameOf(row.config.structure), m.first / 1e6, b.first ? double(m.first) / b.first : 0.0,
                m.second / 1e6, b.second ? double(m.second) / b.second : 0.0);
  }
  benchmark::Shutdown();
  return 0;
}
