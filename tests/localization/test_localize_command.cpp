// `cndt localize` end to end on a small simulated sequence: the trajectory
// and ATE files, odometry from a file, thread-count independence, errors.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "CliTestSupport.h"
#include "cndt_octomap/io/KittiSequence.h"
#include "cndt_octomap/localization/TumTrajectory.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::test {
namespace {

// The tiny street, 30 scans, and a map of it by `cndt map`.
struct Fixture {
  TempDir dir;
  std::string sequence;
  std::string map;
};

const Fixture& fixture() {
  static Fixture* f = [] {
    auto* built = new Fixture;
    const sim::Scenario scenario = sim::makeScenario("tiny", 4, 30);
    sim::writeScenario(scenario, built->dir.path().string());
    built->sequence = sim::sequenceDirectory(built->dir.path().string(), scenario, 0);
    built->map = built->dir.file("map.ot");
    const RunResult r = runCndt({"map", built->sequence, "-o", built->map, "-q"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return built;
  }();
  return *f;
}

// Tracking from the known start pose, few particles: fast.
std::vector<std::string> localizeArgs(const std::string& out) {
  return {"localize", "--map", fixture().map, fixture().sequence, "-o", out, "--particles", "100",
          "--init-box", "0", "--init-yaw-range", "0", "--threads", "1"};
}

std::map<std::string, double> readAteFile(const std::string& path) {
  std::map<std::string, double> values;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string key;
    double v;
    if (fields >> key >> v) values[key] = v;
  }
  return values;
}

std::vector<double> readTimes(const std::string& path) {
  std::vector<double> t;
  std::ifstream in(path);
  double v;
  while (in >> v) t.push_back(v);
  return t;
}

TEST(LocalizeCommand, WritesTheTrajectoryAndTheAte) {
  TempDir out;
  const std::string traj = out.file("traj.txt");
  const RunResult r = runCndt(localizeArgs(traj));
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("ATE:"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("cndt localize"), std::string::npos) << r.err;  // progress

  const auto poses = localization::readTumTrajectory(traj);
  ASSERT_EQ(poses.size(), 30u);
  const std::vector<double> times = readTimes(fixture().sequence + "/times.txt");
  ASSERT_EQ(times.size(), 30u);
  for (size_t k = 0; k < poses.size(); ++k) EXPECT_NEAR(poses[k].time_s, times[k], 1e-6);

  const auto ate = readAteFile(out.file("traj.ate.txt"));
  for (const char* key : {"poses", "rmse_m", "aligned_rmse_m", "mean_m", "median_m", "max_m", "lost",
                          "lost_fraction", "odometry_rmse_m", "updates_per_s"})
    EXPECT_EQ(ate.count(key), 1u) << key;
  EXPECT_EQ(ate.at("poses"), 30.0);
  EXPECT_LT(ate.at("rmse_m"), 0.5);
  EXPECT_LE(ate.at("aligned_rmse_m"), ate.at("rmse_m") + 1e-6);
  EXPECT_EQ(ate.at("lost"), 0.0);

  // The estimate is close to the sequence's own LiDAR poses.
  const io::KittiSequence seq(fixture().sequence);
  for (size_t k = 0; k < poses.size(); ++k)
    EXPECT_LT((poses[k].pose.translation() - seq.lidarPose(k).block<3, 1>(0, 3)).head<2>().norm(), 1.0) << k;
  EXPECT_EQ(filesIn(out.path().string()), (std::vector<std::string>{"traj.ate.txt", "traj.txt"}));
}

TEST(LocalizeCommand, TakesOdometryFromAFile) {
  TempDir out;
  // Exact odometry in a frame of its own (shifted and turned): only its
  // increments and its z changes matter.
  const io::KittiSequence seq(fixture().sequence);
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  offset.translation() = Eigen::Vector3d(100.0, -50.0, 3.0);
  std::vector<localization::StampedPose> odometry;
  for (size_t k = 0; k < seq.size(); ++k)
    odometry.push_back({0.1 * k, offset * Eigen::Isometry3d(seq.lidarPose(k))});
  localization::writeTumTrajectory(out.file("odom.txt"), odometry);

  auto args = localizeArgs(out.file("traj.txt"));
  args.insert(args.end(), {"--odometry", out.file("odom.txt"), "--ate-out", out.file("figures.txt")});
  const RunResult r = runCndt(args);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto ate = readAteFile(out.file("figures.txt"));
  EXPECT_LT(ate.at("rmse_m"), 0.3);

  // One pose too few: an error that names the file, and nothing written.
  odometry.pop_back();
  localization::writeTumTrajectory(out.file("short.txt"), odometry);
  auto short_args = localizeArgs(out.file("traj2.txt"));
  short_args.insert(short_args.end(), {"--odometry", out.file("short.txt")});
  const RunResult bad = runCndt(short_args);
  EXPECT_EQ(bad.exit_code, 1) << describe(bad);
  EXPECT_NE(bad.err.find(out.file("short.txt")), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(out.file("traj2.txt")));
}

TEST(LocalizeCommand, TheThreadCountDoesNotChangeTheTrajectory) {
  TempDir out;
  std::vector<std::string> files;
  for (const char* threads : {"1", "2"}) {
    const std::string traj = out.file(std::string("traj") + threads + ".txt");
    const RunResult r = runCndt({"localize", "--map", fixture().map, fixture().sequence, "-o", traj, "--particles",
                                 "150", "--frames", "0:14", "--threads", threads, "-q"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_TRUE(r.out.empty()) << r.out;  // --quiet
    files.push_back(readFile(traj));
  }
  EXPECT_EQ(files[0], files[1]);
  EXPECT_FALSE(files[0].empty());
}

TEST(LocalizeCommand, BadInputsAreReported) {
  TempDir out;
  // Not a map.
  writeFile(out.file("junk.ot"), "not an octree");
  auto args = localizeArgs(out.file("traj.txt"));
  args[2] = out.file("junk.ot");
  RunResult r = runCndt(args);
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("junk.ot"), std::string::npos) << r.err;
  // A missing map is an input error, as for `cndt info` and `cndt map --update`.
  args[2] = out.file("missing.ot");
  r = runCndt(args);
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("missing.ot"), std::string::npos) << r.err;
  // An output folder that does not exist: refused before any work.
  r = runCndt(localizeArgs(out.file("no/such/folder/traj.txt")));
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("no/such/folder"), std::string::npos) << r.err;
  // A sequence that is not one.
  auto no_seq = localizeArgs(out.file("traj.txt"));
  no_seq[3] = out.path().string();
  r = runCndt(no_seq);
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_FALSE(std::filesystem::exists(out.file("traj.txt")));
}

TEST(LocalizeCommand, HelpShowsEveryParameterWithItsDefault) {
  const RunResult r = runCndt({"localize", "--help"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* text : {"--particles", "1000", "--init-box", "20", "--init-oversampling", "10", "--c", "0.1",
                           "--d2", "0.05", "--resample-threshold", "0.5", "--motion-xy-per-m", "--motion-yaw-floor",
                           "--odom-noise-trans", "--odom-noise-rot", "--odom-seed", "--odometry", "--init-pose",
                           "--lost-threshold", "--ate-out", "--threads", "--frames"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
  const RunResult top = runCndt({"--help"});
  EXPECT_NE(top.out.find("localize"), std::string::npos);
}

}  // namespace
}  // namespace cndt::test
