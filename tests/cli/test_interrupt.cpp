// SIGINT, SIGTERM and SIGHUP during `cndt map`, `cndt sim` and `cndt eval`:
// one line saying what was (not) written, exit 128 + the signal, no
// temporary file and no partial output left, an existing output untouched;
// leftovers of a killed run removed by the next run on the same output; an
// unfinished simulation refused by `cndt map` with a clear message.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <array>
#include <map>
#include <random>
#include <thread>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::test {
namespace {

namespace fs = std::filesystem;

// A started `cndt`, stdout discarded, stderr in a file.
struct Child {
  pid_t pid = -1;
  std::string err_path;
};

Child start(const std::vector<std::string>& args, const std::string& err_path) {
  std::vector<std::string> all = {CNDT_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Child c;
  c.err_path = err_path;
  EXPECT_EQ(posix_spawn(&c.pid, CNDT_EXE, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return c;
}

struct Ended {
  bool exited = false;  // false: killed by the signal's default action
  int code = -1;        // exit status, or the signal that killed it
  std::string err;
};

Ended wait(const Child& c) {
  int status = 0;
  waitpid(c.pid, &status, 0);
  Ended e;
  e.exited = WIFEXITED(status);
  e.code = e.exited ? WEXITSTATUS(status) : WTERMSIG(status);
  e.err = readFile(c.err_path);
  return e;
}

// Waits until the child has written `text` to stderr (or has ended), so that
// a signal lands in a known phase; the bound only keeps a broken run from
// hanging the test.
bool waitForStderr(const Child& c, const std::string& text) {
  for (int i = 0; i < 12000; ++i) {
    if (readFile(c.err_path).find(text) != std::string::npos) return true;
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(c.pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid != 0)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// Every entry below `folder` whose name marks it temporary (X.tmp.PID.N).
std::vector<std::string> temporaries(const std::string& folder) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) found.push_back(e.path().string());
  return found;
}

// Path (relative) -> bytes of every file below `folder`.
std::map<std::string, std::string> snapshot(const std::string& folder) {
  std::map<std::string, std::string> files;
  if (!fs::exists(folder)) return files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files[fs::relative(e.path(), folder).string()] = readFile(e.path().string());
  return files;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// A small simulated sequence (10 scans) shared by the tests.
class CliInterrupt : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = new TempDir;
    const RunResult r = runCndt({"sim", "--preset", "tiny", "-q", "-o", data_->file("sim")});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }
  static void TearDownTestSuite() {
    delete data_;
    data_ = nullptr;
  }
  static std::string sequence() { return data_->file("sim") + "/sequences/00"; }
  static TempDir* data_;
};
TempDir* CliInterrupt::data_ = nullptr;

// ---- one case each ----------------------------------------------------------------

class CliInterruptMapSignal : public CliInterrupt, public ::testing::WithParamInterface<int> {};

TEST_P(CliInterruptMapSignal, AbandonsTheRunSaysSoAndLeavesTheOldMap) {
  const int sig = GetParam();
  TempDir dir;
  const std::string map = dir.file("u.ot");
  writeFile(map, "the old map\n");
  // A real scan of 125k points: long enough that the signal lands in a scan.
  const Child c = start({"map", kitti00(), "--pose", "identity", "-o", map}, dir.file("err"));
  ASSERT_TRUE(waitForStderr(c, "inserting"));
  kill(c.pid, sig);
  const Ended e = wait(c);
  ASSERT_TRUE(e.exited) << "killed by signal " << e.code << " without a word";
  EXPECT_EQ(e.code, 128 + sig) << e.err;
  EXPECT_EQ(count(e.err, "interrupted by SIG"), 1u) << e.err;
  EXPECT_NE(e.err.find("cndt map: interrupted by SIG" + std::string(sigabbrev_np(sig))), std::string::npos) << e.err;
  EXPECT_NE(e.err.find("nothing written (" + map + " unchanged)"), std::string::npos) << e.err;
  EXPECT_EQ(readFile(map), "the old map\n");
  EXPECT_EQ(filesIn(dir.path().string()), (std::vector<std::string>{"err", "u.ot"}));
}

INSTANTIATE_TEST_SUITE_P(Signals, CliInterruptMapSignal, ::testing::Values(SIGINT, SIGTERM, SIGHUP),
                         [](const ::testing::TestParamInfo<int>& p) { return std::string(sigabbrev_np(p.param)); });

// The only scan is the last one: a signal during it still writes nothing.
TEST_F(CliInterrupt, SignalDuringTheLastScanWritesNothing) {
  TempDir dir;
  const std::string map = dir.file("u.ot");
  const Child c = start({"map", kitti00(), "--pose", "identity", "--frames", "0:0", "-o", map}, dir.file("err"));
  ASSERT_TRUE(waitForStderr(c, "inserting 1"));
  kill(c.pid, SIGINT);
  const Ended e = wait(c);
  ASSERT_TRUE(e.exited) << e.code;
  EXPECT_EQ(e.code, 130) << e.err;
  EXPECT_NE(e.err.find("nothing written (" + map + " not created)"), std::string::npos) << e.err;
  EXPECT_FALSE(fs::exists(map));
  EXPECT_EQ(filesIn(dir.path().string()), (std::vector<std::string>{"err"}));
}

// A second signal ends the process at once, and still no temporary file
// survives it.
TEST_F(CliInterrupt, SecondSignalEndsAtOnceWithoutTemporaryFiles) {
  TempDir dir;
  const std::string map = dir.file("u.ot");
  std::mt19937 rng(18);
  for (int round = 0; round < 4; ++round) {
    const Child c = start({"map", sequence(), "-q", "-o", map}, dir.file("err"));
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 150)(rng)));
    kill(c.pid, SIGTERM);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // two deliveries, not one pending
    kill(c.pid, SIGTERM);
    const Ended e = wait(c);
    EXPECT_TRUE(!e.exited ? e.code == SIGTERM : e.code == 143 || e.code == 0) << e.code << e.err;
    EXPECT_TRUE(temporaries(dir.path().string()).empty()) << "round " << round;
  }
}

// A killed writer's PATH.tmp.PID.N goes with the next run on PATH, named in
// one line; the file of a writer still running stays.
TEST_F(CliInterrupt, NextRunRemovesTheTemporaryFilesOfAKilledOne) {
  TempDir dir;
  const std::string map = dir.file("u.ot");
  // A PID that no longer runs: a child that has ended and been reaped.
  const Child gone = start({"--version"}, dir.file("version"));
  wait(gone);
  const std::string stale = map + ".tmp." + std::to_string(gone.pid) + ".0";
  const std::string live = map + ".tmp." + std::to_string(getpid()) + ".0";
  writeFile(stale, std::string(1000, 'x'));
  writeFile(live, "being written by this test");
  const RunResult r = runCndt({"map", sequence(), "--frames", "0:1", "-q", "-o", map});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_EQ(count(r.err, "\n"), 1u) << r.err;
  EXPECT_NE(r.err.find(stale), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(live), std::string::npos) << r.err;
}

TEST_F(CliInterrupt, SimInterruptedLeavesNoPartialSequence) {
  TempDir dir;
  const std::string out = dir.file("new");
  const Child c = start({"sim", "--preset", "lifelong", "--scans", "40", "-o", out}, dir.file("err"));
  ASSERT_TRUE(waitForStderr(c, "scans ("));  // the first progress line: some scans written
  kill(c.pid, SIGTERM);
  const Ended e = wait(c);
  ASSERT_TRUE(e.exited) << e.code;
  EXPECT_EQ(e.code, 143) << e.err;
  EXPECT_NE(e.err.find("cndt sim: interrupted by SIGTERM after "), std::string::npos) << e.err;
  EXPECT_NE(e.err.find("nothing written (" + out + " not created)"), std::string::npos) << e.err;
  EXPECT_EQ(filesIn(dir.path().string()), (std::vector<std::string>{"err"}));
}

TEST_F(CliInterrupt, SimInterruptedLeavesAnEarlierOutputAsItWas) {
  TempDir dir;
  const std::string out = dir.file("sim");
  ASSERT_EQ(runCndt({"sim", "--preset", "tiny", "--scans", "3", "--seed", "5", "-q", "-o", out}).exit_code, 0);
  writeFile(out + "/sequences/00/map.ot", "a map the user made");
  const auto before = snapshot(out);
  const Child c = start({"sim", "--preset", "tiny", "--scans", "30", "-o", out}, dir.file("err"));
  ASSERT_TRUE(waitForStderr(c, "scans ("));
  kill(c.pid, SIGINT);
  const Ended e = wait(c);
  ASSERT_TRUE(e.exited) << e.code;
  EXPECT_EQ(e.code, 130) << e.err;
  EXPECT_NE(e.err.find("(" + out + " unchanged)"), std::string::npos) << e.err;
  EXPECT_TRUE(snapshot(out) == before);
  EXPECT_TRUE(temporaries(dir.path().string()).empty());
  // A finished run replaces what cndt sim wrote and keeps the user's file.
  ASSERT_EQ(runCndt({"sim", "--preset", "tiny", "--scans", "4", "-q", "-o", out}).exit_code, 0);
  EXPECT_EQ(readFile(out + "/sequences/00/map.ot"), "a map the user made");
  EXPECT_EQ(filesIn(out + "/sequences/00/velodyne").size(), 4u);
  EXPECT_TRUE(temporaries(dir.path().string()).empty());
}

// A killed simulation leaves its staging folder: `cndt map` refuses it by
// name (no --pose identity hint) and the next `cndt sim` on it removes it.
TEST_F(CliInterrupt, KilledSimIsRefusedByMapAndCleanedByTheNextSim) {
  TempDir dir;
  const std::string out = dir.file("sim");
  const Child c = start({"sim", "--preset", "lifelong", "--scans", "40", "-o", out}, dir.file("err"));
  ASSERT_TRUE(waitForStderr(c, "scans ("));
  kill(c.pid, SIGKILL);
  wait(c);
  EXPECT_FALSE(fs::exists(out));
  const std::string staging = out + ".tmp." + std::to_string(c.pid) + ".0";
  ASSERT_TRUE(fs::is_directory(staging + "/sequences/00"));
  const RunResult m = runCndt({"map", staging + "/sequences/00", "-q", "-o", dir.file("m.ot")});
  EXPECT_EQ(m.exit_code, 1) << describe(m);
  EXPECT_NE(m.err.find("unfinished output of a cndt sim"), std::string::npos) << m.err;
  EXPECT_EQ(m.err.find("--pose identity"), std::string::npos) << m.err;
  const RunResult s = runCndt({"sim", "--preset", "tiny", "--scans", "2", "-q", "-o", out});
  ASSERT_EQ(s.exit_code, 0) << describe(s);
  EXPECT_NE(s.err.find(staging), std::string::npos) << s.err;
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(filesIn(dir.path().string()), (std::vector<std::string>{"err", "sim"}));
}

// A sequence an earlier cndt sim left without poses.txt (it wrote in place,
// poses.txt last): named as an unfinished simulation, not mapped at the origin.
TEST_F(CliInterrupt, MapRefusesASimulatedSequenceWithoutPoses) {
  TempDir dir;
  const std::string out = dir.file("sim");
  ASSERT_EQ(runCndt({"sim", "--preset", "tiny", "--scans", "2", "-q", "-o", out}).exit_code, 0);
  fs::remove(out + "/sequences/00/poses.txt");
  const RunResult m = runCndt({"map", out + "/sequences/00", "-q", "-o", dir.file("m.ot")});
  EXPECT_EQ(m.exit_code, 1) << describe(m);
  EXPECT_NE(m.err.find("the simulation did not finish"), std::string::npos) << m.err;
  EXPECT_EQ(m.err.find("pass --pose identity"), std::string::npos) << m.err;
}

TEST_F(CliInterrupt, EvalInterruptedLeavesTheCsvFilesAsTheyWere) {
  TempDir dir;
  const std::string csv = dir.file("e.csv");
  for (const char* f : {"e.csv", "e-summary.csv", "e-objects.csv"}) writeFile(dir.file(f), "old\n");
  const Child c = start({"eval", "dynamic", sequence(), "--csv", csv}, dir.file("err"));
  ASSERT_TRUE(waitForStderr(c, "scans ("));
  kill(c.pid, SIGHUP);
  const Ended e = wait(c);
  ASSERT_TRUE(e.exited) << e.code;
  EXPECT_EQ(e.code, 129) << e.err;
  EXPECT_NE(e.err.find("cndt eval dynamic: interrupted by SIGHUP"), std::string::npos) << e.err;
  EXPECT_NE(e.err.find(csv + " unchanged"), std::string::npos) << e.err;
  for (const char* f : {"e.csv", "e-summary.csv", "e-objects.csv"}) EXPECT_EQ(readFile(dir.file(f)), "old\n") << f;
  EXPECT_TRUE(temporaries(dir.path().string()).empty());
}

// ---- signals at random moments -------------------------------------------------------

// Runs per command and signal: CNDT_SIGNAL_RUNS, else 20 (180 runs: 8-14 s
// on 2 cores, three tests), or 5 under AddressSanitizer, where every start
// of the instrumented program is slower (180 runs: 32 s, 79 s under load).
int signalRuns() {
  if (const char* v = std::getenv("CNDT_SIGNAL_RUNS")) return std::max(1, std::atoi(v));
#if defined(__SANITIZE_ADDRESS__)
  return 5;
#else
  return 20;
#endif
}

struct RandomCase {
  std::string name;
  std::vector<std::string> args;  // "OUT" stands for the output
  std::string output;             // file or folder name in the work folder
  bool folder = false;            // the output is a folder (compared file by file)
  bool create = false;            // ... that must exist before the command runs
};

class CliInterruptRandom : public CliInterrupt, public ::testing::WithParamInterface<int> {};

// Each run has an output from before (made by a run with other arguments, so
// a finished run changes it); the signal comes at a random moment from
// before the command starts to after it would have finished.
void runRandomCase(const RandomCase& rc, const std::vector<std::string>& baseline_args, unsigned seed) {
  TempDir dir;
  const std::string out = dir.file(rc.output);
  const auto with_out = [&](std::vector<std::string> args) {
    for (auto& a : args)
      if (a.compare(0, 3, "OUT") == 0) a = out + a.substr(3);
    return args;
  };
  const auto make_baseline = [&] {
    std::error_code ec;
    fs::remove_all(out, ec);
    if (rc.create) fs::create_directory(out);
    const RunResult r = runCndt(with_out(baseline_args));
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  };
  const auto read_output = [&] {
    return rc.folder ? snapshot(out) : std::map<std::string, std::string>{{"", readFile(out)}};
  };
  make_baseline();
  // How long the program takes to start and a whole run takes here (the
  // faster of two), to spread the signals from late in the start-up (where
  // the default action still ends it) to just after the end.
  const auto duration_us = [&](const std::vector<std::string>& args) {
    int best = 0;
    for (int i = 0; i < 2; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      wait(start(args, dir.file("err")));
      const int us = static_cast<int>(
          std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count());
      best = i == 0 ? us : std::min(best, us);
    }
    return best;
  };
  const int start_us = duration_us({"--version"});
  const int run_us = duration_us(with_out(rc.args));
  make_baseline();

  std::mt19937 rng(seed);
  const int signals[] = {SIGINT, SIGTERM, SIGHUP};
  std::map<int, std::array<int, 3>> tally;  // signal -> {interrupted, finished, killed before the handler}
  for (const int sig : signals)
    for (int run = 0; run < signalRuns(); ++run) {
      const auto before = read_output();
      const int delay_us =
          std::uniform_int_distribution<int>(start_us / 2, std::max(start_us, run_us + run_us / 10))(rng);
      const Child c = start(with_out(rc.args), dir.file("err"));
      std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
      kill(c.pid, sig);
      const Ended e = wait(c);
      const std::string where = rc.name + " " + sigabbrev_np(sig) + " run " + std::to_string(run) + ": exit " +
                                std::to_string(e.code) + (e.exited ? "" : " (signal)") + "\n" + e.err;
      EXPECT_TRUE(temporaries(dir.path().string()).empty()) << where;
      if (e.exited && e.code == 0) {
        ++tally[sig][1];
        make_baseline();
        continue;
      }
      if (!e.exited) {
        // Only before the handler is installed (the program still starting).
        EXPECT_EQ(e.code, sig) << where;
        EXPECT_TRUE(e.err.empty()) << where;
        ++tally[sig][2];
      } else {
        EXPECT_EQ(e.code, 128 + sig) << where;
        EXPECT_EQ(count(e.err, "interrupted by " + std::string("SIG") + sigabbrev_np(sig)), 1u) << where;
        ++tally[sig][0];
      }
      EXPECT_TRUE(read_output() == before) << where;
    }
  for (const int sig : signals)
    std::cout << rc.name << " SIG" << sigabbrev_np(sig) << ": " << tally[sig][0] << " interrupted, "
              << tally[sig][1] << " finished first, " << tally[sig][2] << " killed while starting\n";
}

TEST_F(CliInterrupt, RandomSignalsDuringMap) {
  runRandomCase({"map", {"map", sequence(), "--frames", "0:3", "-q", "-o", "OUT"}, "u.ot"},
                {"map", sequence(), "--frames", "0:0", "-q", "-o", "OUT"}, 1);
}

TEST_F(CliInterrupt, RandomSignalsDuringSim) {
  runRandomCase({"sim", {"sim", "--preset", "tiny", "--scans", "4", "-q", "-o", "OUT"}, "sim", true},
                {"sim", "--preset", "tiny", "--scans", "2", "--seed", "3", "-q", "-o", "OUT"}, 2);
}

TEST_F(CliInterrupt, RandomSignalsDuringEval) {
  // Three CSV files: all or none.
  runRandomCase({"eval", {"eval", "dynamic", sequence(), "--frames", "0:2", "-q", "--csv", "OUT/e.csv"}, "csv", true,
                 true},
                {"eval", "dynamic", sequence(), "--frames", "0:0", "-q", "--csv", "OUT/e.csv"}, 3);
}

}  // namespace
}  // namespace cndt::test
