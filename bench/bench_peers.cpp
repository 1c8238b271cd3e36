// Per-scan CPU time, wall time and peak resident memory of this project's
// update modes against octomap::OcTree and, when built with
// CNDT_BENCH_PEERS=ON, against DUFOMap and Bonxai's ProbabilisticMap, on the
// same real scans in one run. Run with --help for the options.
//
// Every measurement is one child process (this executable run again with
// --child) that builds one structure from an empty map, so that its peak RSS
// is its own: the kernel's high-water mark is reset once the child has
// started, and the scans are read from disk one at a time (untimed), so that
// the peak is the map plus the update's scratch plus one scan. The runs of
// all structures are interleaved, round after round, and the tables give the
// median of the rounds: a shared machine drifts between slow and fast spells
// that last seconds to minutes.
//
// Timed is the insertion call alone; every structure is handed its input in
// the form it takes (OcTree and the peers the points already cut to
// 2.5-120 m, the NDT modes the raw scan, which they range-limit themselves
// inside the update, as `cndt map` does).

#include <malloc.h>
#include <octomap/OcTree.h>
#include <tbb/global_control.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "BenchData.h"
#include "PeerMaps.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/KittiSequence.h"

namespace cndt::bench {
namespace {

#ifdef CNDT_HAVE_DUFOMAP
constexpr bool kHaveDufomap = true;
#else
constexpr bool kHaveDufomap = false;
#endif
#ifdef CNDT_HAVE_BONXAI
constexpr bool kHaveBonxai = true;
#else
constexpr bool kHaveBonxai = false;
#endif

enum class Structure { OcTree, OcTreeDiscretize, OctoMapMode, NdtOm, ClusteredNdtOm, Dufomap, Bonxai };
constexpr Structure kAllStructures[] = {Structure::OcTree,  Structure::OcTreeDiscretize,
                                        Structure::OctoMapMode, Structure::NdtOm,
                                        Structure::ClusteredNdtOm, Structure::Dufomap,
                                        Structure::Bonxai};

const char* nameOf(Structure s) {
  switch (s) {
    case Structure::OcTree: return "OcTree";
    case Structure::OcTreeDiscretize: return "OcTree-discretize";
    case Structure::OctoMapMode: return "octomap";
    case Structure::NdtOm: return "ndt-om";
    case Structure::ClusteredNdtOm: return "c-ndt-om";
    case Structure::Dufomap: return "DUFOMap";
    case Structure::Bonxai: return "Bonxai";
  }
  return "?";
}

// Whether a structure can use more than one thread (the others run once,
// at one thread, and serve every thread count's table).
bool threaded(Structure s) {
  return s == Structure::OctoMapMode || s == Structure::NdtOm || s == Structure::ClusteredNdtOm ||
         s == Structure::Dufomap;
}

bool available(Structure s) {
  if (s == Structure::Dufomap) return kHaveDufomap;
  if (s == Structure::Bonxai) return kHaveBonxai;
  return true;
}

enum class Workload { Kitti, Raw };

const char* nameOf(Workload w) { return w == Workload::Kitti ? "kitti" : "raw"; }

// kitti: the six SemanticKITTI frames, each at the identity pose, inserted
// twice; the second pass is timed (the steady state of a map that has seen
// the place). raw: the consecutive posed scans of kitti-raw-0005, each once,
// all timed (what a user's mapping run does).
std::string folderOf(Workload w, const std::string& data) {
  return data + (w == Workload::Kitti ? "/semantickitti/sequences/00" : "/kitti-raw-0005/sequences/00");
}

constexpr double kMinRange = 2.5, kMaxRange = 120.0;

struct Result {
  double cpu_ms = 0, wall_ms = 0;  ///< per timed scan
  double first_ms = 0;             ///< wall time of the first scan into the empty map
  double peak_mib = 0;             ///< the child's peak RSS after its start-up
  double growth_mib = 0;           ///< that peak above the RSS before the map was built
  size_t scans = 0;                ///< scans timed
};

double now(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// One structure fed one scan at a time.
class AnyMap {
 public:
  AnyMap(Structure s, double res, unsigned threads) : s_(s) {
    switch (s) {
      case Structure::OcTree:
      case Structure::OcTreeDiscretize: octree_ = std::make_unique<octomap::OcTree>(res); break;
      case Structure::Dufomap: peer_ = makeDufomap(res, threads); break;
      case Structure::Bonxai: peer_ = makeBonxai(res); break;
      default:
        tree_ = std::make_unique<ClusteredNdtOcTree>(res);
        tree_->setThreadCount(threads);
        if (s != Structure::OctoMapMode) tree_->setSensorModel(NdtSensorModel::kitti());
        tree_->setUpdateMode(s == Structure::OctoMapMode ? UpdateMode::OctoMap
                             : s == Structure::NdtOm     ? UpdateMode::NdtOm
                                                         : UpdateMode::ClusteredNdtOm);
    }
    if ((s == Structure::Dufomap || s == Structure::Bonxai) && !peer_)
      throw std::runtime_error(std::string(nameOf(s)) + " is not built into this executable");
  }

  // Puts the scan into the structure's input form (untimed).
  void stage(io::Scan scan) {
    scan_ = std::move(scan);
    const bool ndt = s_ == Structure::NdtOm || s_ == Structure::ClusteredNdtOm;
    if (ndt) return;
    in_range_.clear();
    FlatScan flat;
    for (const auto& p : scan_.points) {
      const double r = (p - scan_.origin).norm();
      if (r < kMinRange || r > kMaxRange) continue;
      if (peer_) {
        flat.xyz.insert(flat.xyz.end(), {p.x(), p.y(), p.z()});
      } else {
        in_range_.push_back(p);
      }
    }
    if (peer_) {
      flat.origin[0] = scan_.origin.x();
      flat.origin[1] = scan_.origin.y();
      flat.origin[2] = scan_.origin.z();
      peer_->stage(flat);
    }
    scan_.points.clear();
  }

  void insert() {
    switch (s_) {
      case Structure::OcTree: octree_->insertPointCloud(in_range_, scan_.origin, kMaxRange, false, false); break;
      case Structure::OcTreeDiscretize:
        octree_->insertPointCloud(in_range_, scan_.origin, kMaxRange, false, true);
        break;
      case Structure::OctoMapMode:
        tree_->insertPointCloud(in_range_, scan_.origin, kMaxRange, false, false);
        break;
      case Structure::NdtOm: tree_->insertPointCloud(scan_.points, scan_.origin); break;
      case Structure::ClusteredNdtOm:
        // Labels where the sequence has them; a scan without falls back to
        // the unlabelled update.
        if (scan_.labels.empty())
          tree_->insertPointCloud(scan_.points, scan_.origin);
        else
          tree_->insertPointCloud(scan_.points, scan_.labels, scan_.origin);
        break;
      case Structure::Dufomap:
      case Structure::Bonxai: peer_->insertStaged(); break;
    }
  }

  void finish() {
    if (peer_) peer_->finish();
  }

 private:
  Structure s_;
  std::unique_ptr<octomap::OcTree> octree_;
  std::unique_ptr<ClusteredNdtOcTree> tree_;
  std::unique_ptr<PeerMap> peer_;
  io::Scan scan_;
  octomap::Pointcloud in_range_;
};

Result runChild(Structure s, Workload w, double res, unsigned threads, size_t max_scans,
                const std::string& data) {
  // Thread limits for everything underneath: TBB (this library, and the
  // parallel algorithms DUFOMap calls) and OpenMP (DUFOMap's ray casting).
  if (threads == 1) setenv("OMP_NUM_THREADS", "1", 1);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  io::SourceOptions options;
  if (w == Workload::Kitti) options.pose = io::SourceOptions::Pose::Identity;
  options.use_labels = s == Structure::ClusteredNdtOm;
  const io::KittiSequence sequence(folderOf(w, data), options);
  const size_t n = std::min(max_scans, sequence.size());
  const int passes = w == Workload::Kitti ? 2 : 1;

  malloc_trim(0);
  resetPeakRss();
  const size_t before = currentRssBytes();
  Result r;
  double cpu = 0, wall = 0;
  {
    AnyMap map(s, res, threads);
    for (int pass = 0; pass < passes; ++pass) {
      for (size_t i = 0; i < n; ++i) {
        map.stage(sequence.read(i));
        const double c0 = now(CLOCK_PROCESS_CPUTIME_ID), w0 = now(CLOCK_MONOTONIC);
        map.insert();
        const double c1 = now(CLOCK_PROCESS_CPUTIME_ID), w1 = now(CLOCK_MONOTONIC);
        if (pass == 0 && i == 0) r.first_ms = w1 - w0;
        if (pass == passes - 1) {
          cpu += c1 - c0;
          wall += w1 - w0;
        }
      }
    }
    const double c0 = now(CLOCK_PROCESS_CPUTIME_ID), w0 = now(CLOCK_MONOTONIC);
    map.finish();
    cpu += now(CLOCK_PROCESS_CPUTIME_ID) - c0;
    wall += now(CLOCK_MONOTONIC) - w0;
    const size_t peak = peakRssSinceReset();
    r.peak_mib = peak / 1048576.0;
    r.growth_mib = (peak > before ? peak - before : 0) / 1048576.0;
  }
  r.scans = n;
  r.cpu_ms = n ? cpu / n : 0;
  r.wall_ms = n ? wall / n : 0;
  return r;
}

struct Config {
  Workload workload;
  double res;
  unsigned threads;
  Structure structure;
  bool operator<(const Config& o) const {
    return std::tie(workload, res, threads, structure) < std::tie(o.workload, o.res, o.threads, o.structure);
  }
};

struct Options {
  std::vector<Workload> workloads{Workload::Raw, Workload::Kitti};
  std::vector<double> kitti_res{0.1, 0.2, 0.6}, raw_res{0.2, 0.6};
  std::vector<unsigned> threads;
  std::vector<Structure> structures;
  int reps = 3;
  size_t scans = 80;
  std::string data = CNDT_DATA_DIR;
  bool plain_octree_fine = false;  ///< run OcTree without discretize below 0.2 m too
};

void printHelp(const char* argv0) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  std::printf(
      "Usage: %s [options]\n\n"
      "Per-scan CPU and wall time and peak RSS of octomap::OcTree (with and without\n"
      "discretize), this library's octomap / ndt-om / c-ndt-om modes and, when built\n"
      "with -DCNDT_BENCH_PEERS=ON, DUFOMap and Bonxai's ProbabilisticMap, on real\n"
      "KITTI scans. Each run is a fresh child process; runs are interleaved round\n"
      "after round and the tables give medians. Peers in this build: DUFOMap %s, Bonxai %s.\n\n"
      "Workloads (range 2.5-120 m):\n"
      "  raw    kitti-raw-0005: consecutive posed scans through one map, all timed\n"
      "  kitti  semantickitti 00: six frames at the identity pose, inserted twice,\n"
      "         the second pass timed (the first scan into the empty map is\n"
      "         reported on its own)\n\n"
      "Options:\n"
      "  --workload raw|kitti|both   default both\n"
      "  --resolutions LIST          comma-separated metres, for every workload;\n"
      "                              default 0.2,0.6 for raw and 0.1,0.2,0.6 for kitti\n"
      "                              (0.1 m on 80 consecutive scans takes OcTree\n"
      "                              minutes per run, so raw leaves it out)\n"
      "  --threads LIST              comma-separated counts, 'all' = %u here;\n"
      "                              default 1,all. Structures that use one thread\n"
      "                              only (OcTree, Bonxai) run at 1 and serve every table\n"
      "  --reps N                    rounds (default 3)\n"
      "  --scans N                   at most N scans of each sequence (default 80)\n"
      "  --structures LIST           names from: OcTree OcTree-discretize octomap ndt-om\n"
      "                              c-ndt-om DUFOMap Bonxai (default all built).\n"
      "                              OcTree without discretize is left out below 0.2 m\n"
      "                              unless named here (several seconds per scan)\n"
      "  --data DIR                  the shared data folder (default %s)\n"
      "  --quick                     a short run: raw, 0.6 m, 1 thread, 1 round, 4 scans\n"
      "                              (options after it still apply)\n"
      "  --help\n",
      argv0, kHaveDufomap ? "yes" : "no", kHaveBonxai ? "yes" : "no", hw, CNDT_DATA_DIR);
}

[[noreturn]] void usageError(const std::string& what) {
  std::fprintf(stderr, "bench_peers: %s (see --help)\n", what.c_str());
  std::exit(2);
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

double parsePositive(const std::string& s, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !(v > 0)) usageError(std::string("bad ") + what + " '" + s + "'");
  return v;
}

Options parseOptions(int argc, char** argv) {
  Options o;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  o.threads = hw > 1 ? std::vector<unsigned>{1, hw} : std::vector<unsigned>{1};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      printHelp(argv[0]);
      std::exit(0);
    } else if (a == "--quick") {
      o.workloads = {Workload::Raw};
      o.raw_res = o.kitti_res = {0.6};
      o.threads = {1};
      o.reps = 1;
      o.scans = 4;
    } else if (a == "--workload") {
      const std::string v = value();
      if (v == "raw") o.workloads = {Workload::Raw};
      else if (v == "kitti") o.workloads = {Workload::Kitti};
      else if (v == "both") o.workloads = {Workload::Raw, Workload::Kitti};
      else usageError("unknown workload '" + v + "'");
    } else if (a == "--resolutions") {
      std::vector<double> res;
      for (const auto& s : splitList(value())) res.push_back(parsePositive(s, "resolution"));
      if (res.empty()) usageError("--resolutions needs at least one value");
      o.raw_res = o.kitti_res = res;
    } else if (a == "--threads") {
      o.threads.clear();
      for (const auto& s : splitList(value()))
        o.threads.push_back(s == "all" ? hw : static_cast<unsigned>(parsePositive(s, "thread count")));
      if (o.threads.empty()) usageError("--threads needs at least one value");
    } else if (a == "--reps") {
      o.reps = static_cast<int>(parsePositive(value(), "--reps"));
    } else if (a == "--scans") {
      o.scans = static_cast<size_t>(parsePositive(value(), "--scans"));
    } else if (a == "--structures") {
      o.structures.clear();
      for (const auto& s : splitList(value())) {
        bool found = false;
        for (Structure st : kAllStructures)
          if (s == nameOf(st)) {
            if (!available(st)) usageError(s + " is not built into this executable (CNDT_BENCH_PEERS)");
            o.structures.push_back(st);
            found = true;
          }
        if (!found) usageError("unknown structure '" + s + "'");
      }
      o.plain_octree_fine = true;
    } else if (a == "--data") {
      o.data = value();
    } else {
      usageError("unknown option '" + a + "'");
    }
  }
  if (o.structures.empty())
    for (Structure st : kAllStructures)
      if (available(st)) o.structures.push_back(st);
  std::sort(o.threads.begin(), o.threads.end());
  o.threads.erase(std::unique(o.threads.begin(), o.threads.end()), o.threads.end());
  if (o.threads.front() != 1) o.threads.insert(o.threads.begin(), 1);  // the baseline
  return o;
}

// Runs one configuration in a child process; false (and a message) if the
// child failed.
bool runInChild(const Config& c, const Options& o, Result& out) {
  char cmd[1024];
  std::snprintf(cmd, sizeof(cmd), "/proc/%d/exe --child %d %d %.4f %u %zu '%s'", static_cast<int>(getpid()),
                static_cast<int>(c.structure), static_cast<int>(c.workload), c.res, c.threads, o.scans,
                o.data.c_str());
  FILE* child = popen(cmd, "r");
  if (!child) return false;
  char line[512] = {};
  bool ok = false;
  while (std::fgets(line, sizeof(line), child)) {
    if (std::sscanf(line, "RESULT %lf %lf %lf %lf %lf %zu", &out.cpu_ms, &out.wall_ms, &out.first_ms,
                    &out.peak_mib, &out.growth_mib, &out.scans) == 6)
      ok = true;
  }
  const int status = pclose(child);
  return ok && status == 0;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Summary {
  Result med;
  int runs = 0;
};

Summary summarize(const std::vector<Result>& runs) {
  Summary s;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> cpu, wall, first, peak, growth;
  for (const Result& r : runs) {
    cpu.push_back(r.cpu_ms);
    wall.push_back(r.wall_ms);
    first.push_back(r.first_ms);
    peak.push_back(r.peak_mib);
    growth.push_back(r.growth_mib);
    s.med.scans = r.scans;
  }
  s.med.cpu_ms = median(cpu);
  s.med.wall_ms = median(wall);
  s.med.first_ms = median(first);
  s.med.peak_mib = median(peak);
  s.med.growth_mib = median(growth);
  return s;
}

std::string ratio(double a, double b) {
  if (!(a > 0) || !(b > 0)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), a / b < 0.1 ? "%.3f" : "%.2f", a / b);
  return buf;
}

void printTables(const Options& o, const std::map<Config, std::vector<Result>>& results) {
  for (Workload w : o.workloads) {
    for (double res : w == Workload::Kitti ? o.kitti_res : o.raw_res) {
      size_t scans = 0;
      for (const auto& [c, runs] : results)
        if (c.workload == w && c.res == res && !runs.empty()) scans = runs.front().scans;
      std::printf("\n### %s, %.2g m: %s\n\n", w == Workload::Kitti ? "semantickitti 00" : "kitti-raw-0005", res,
                  w == Workload::Kitti
                      ? (std::to_string(scans) + " frames at the identity pose, second pass timed").c_str()
                      : (std::to_string(scans) + " consecutive posed scans through one map").c_str());
      std::printf(
          "| structure | threads | CPU ms/scan | wall ms/scan | CPU / OcTree-d | wall / OcTree-d | "
          "first scan ms | peak RSS MiB | RSS growth MiB | growth / OcTree-d | runs |\n");
      std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
      const auto base_it = results.find({w, res, 1, Structure::OcTreeDiscretize});
      const Summary base = base_it == results.end() ? Summary{} : summarize(base_it->second);
      for (unsigned t : o.threads) {
        for (Structure s : o.structures) {
          const auto it = results.find({w, res, t, s});
          if (it == results.end()) continue;
          const Summary m = summarize(it->second);
          if (m.runs == 0) {
            std::printf("| %s | %u | failed | | | | | | | | 0 |\n", nameOf(s), t);
            continue;
          }
          std::printf("| %s | %u | %.1f | %.1f | %s | %s | %.1f | %.1f | %.1f | %s | %d |\n", nameOf(s), t,
                      m.med.cpu_ms, m.med.wall_ms, ratio(m.med.cpu_ms, base.med.cpu_ms).c_str(),
                      ratio(m.med.wall_ms, base.med.wall_ms).c_str(), m.med.first_ms, m.med.peak_mib,
                      m.med.growth_mib, ratio(m.med.growth_mib, base.med.growth_mib).c_str(), m.runs);
        }
      }
      if (o.threads.size() > 1) {
        std::printf("\n| structure | speed-up, %u threads over 1 (wall) |\n|---|---:|\n", o.threads.back());
        for (Structure s : o.structures) {
          if (!threaded(s)) continue;
          const auto one = results.find({w, res, 1, s});
          const auto many = results.find({w, res, o.threads.back(), s});
          if (one == results.end() || many == results.end()) continue;
          std::printf("| %s | %s |\n", nameOf(s),
                      ratio(summarize(one->second).med.wall_ms, summarize(many->second).med.wall_ms).c_str());
        }
      }
    }
  }
  std::printf(
      "\nCPU: process CPU time (all threads) per scan; wall: elapsed. OcTree-d: octomap::OcTree with "
      "discretize, one thread, same scans. Peak RSS: the child's high-water mark after start-up (map, "
      "update scratch, one scan); growth: that peak above the RSS before the map was built. Medians of the "
      "runs.\n");
}

int runParent(const Options& o) {
  // A missing or malformed sequence is reported once, before any run.
  for (Workload w : o.workloads) {
    try {
      io::SourceOptions options;
      if (w == Workload::Kitti) options.pose = io::SourceOptions::Pose::Identity;
      const io::KittiSequence check(folderOf(w, o.data), options);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_peers: %s\n", e.what());
      return 1;
    }
  }
  std::vector<Config> configs;
  for (Workload w : o.workloads)
    for (double res : w == Workload::Kitti ? o.kitti_res : o.raw_res)
      for (unsigned t : o.threads)
        for (Structure s : o.structures) {
          if (t > 1 && !threaded(s)) continue;
          if (s == Structure::OcTree && res < 0.2 - 1e-9 && !o.plain_octree_fine) continue;
          configs.push_back({w, res, t, s});
        }
  if (configs.empty()) usageError("nothing to run for these options");
  if (!kHaveDufomap || !kHaveBonxai)
    std::fprintf(stderr,
                 "bench_peers: built without %s%s%s (configure with -DCNDT_BENCH_PEERS=ON and the peers' "
                 "sources in CNDT_PEERS_DIR)\n",
                 kHaveDufomap ? "" : "DUFOMap", !kHaveDufomap && !kHaveBonxai ? " and " : "",
                 kHaveBonxai ? "" : "Bonxai");
  std::map<Config, std::vector<Result>> results;
  for (const Config& c : configs) results[c];
  int failures = 0;
  for (int rep = 0; rep < o.reps; ++rep) {
    // Each round starts at a different configuration and alternates the
    // direction, so no structure always follows the same neighbour.
    std::vector<Config> order = configs;
    std::rotate(order.begin(), order.begin() + (rep * 3) % order.size(), order.end());
    if (rep % 2) std::reverse(order.begin(), order.end());
    for (const Config& c : order) {
      std::fprintf(stderr, "round %d/%d: %s %.2g m, %u thread(s), %s ... ", rep + 1, o.reps, nameOf(c.workload),
                   c.res, c.threads, nameOf(c.structure));
      Result r;
      if (runInChild(c, o, r)) {
        results[c].push_back(r);
        std::fprintf(stderr, "%.1f ms/scan CPU, %.1f wall, %.1f MiB\n", r.cpu_ms, r.wall_ms, r.peak_mib);
      } else {
        ++failures;
        std::fprintf(stderr, "failed\n");
      }
    }
  }
  printTables(o, results);
  return failures ? 1 : 0;
}

}  // namespace
}  // namespace cndt::bench

int main(int argc, char** argv) {
  using namespace cndt::bench;
  if (argc == 8 && std::strcmp(argv[1], "--child") == 0) {
    try {
      const Result r = runChild(static_cast<Structure>(std::atoi(argv[2])), static_cast<Workload>(std::atoi(argv[3])),
                                std::atof(argv[4]), static_cast<unsigned>(std::atoi(argv[5])),
                                static_cast<size_t>(std::atoll(argv[6])), argv[7]);
      std::printf("RESULT %.4f %.4f %.4f %.3f %.3f %zu\n", r.cpu_ms, r.wall_ms, r.first_ms, r.peak_mib,
                  r.growth_mib, r.scans);
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_peers: %s\n", e.what());
      return 1;
    }
  }
  return runParent(parseOptions(argc, argv));
}
