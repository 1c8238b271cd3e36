// NDT-MCL on simulated sequences: it tracks near-perfectly in a map of the
// same sequence, converges from the uniform initialisation, weights
// particles by the score, and gives the same result on any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "LocalizationTestSupport.h"
#include "cndt_octomap/localization/Ate.h"
#include "cndt_octomap/localization/NdtMcl.h"
#include "cndt_octomap/localization/Odometry.h"

namespace cndt::localization {
namespace {

struct World {
  test::SimulatedSequence sequence;
  std::shared_ptr<const MapGaussianGrid> grid;
};

World makeWorld(const sim::Scenario& scenario) {
  World built;
  built.sequence = test::simulateSequence(scenario, 0);
  const auto map = test::buildMap(built.sequence, UpdateMode::ClusteredNdtOm);
  built.grid = std::make_shared<const MapGaussianGrid>(*map);
  return built;
}

// The tiny street (16 beams, 10 scans): for the tests of the mechanics.
const World& tinyWorld() {
  static const World w = makeWorld(sim::makeScenario("tiny", 1, 10));
  return w;
}

// The lifelong street with a lighter LiDAR (32 beams, 1000 columns), 80
// scans out and through the U-turn at its far end: for the tests of
// accuracy. The map is of traversal 00 itself.
const World& streetWorld() {
  static const World w = [] {
    sim::Scenario scenario = sim::makeScenario("lifelong", 1, 80);
    scenario.lidar.beams = 32;
    scenario.lidar.azimuth_steps = 1000;
    return makeWorld(scenario);
  }();
  return w;
}

double spreadOf(const std::vector<Particle>& particles) {
  double mx = 0, my = 0;
  for (const Particle& p : particles) {
    mx += p.weight * p.pose.x;
    my += p.weight * p.pose.y;
  }
  double s = 0;
  for (const Particle& p : particles) s += p.weight * (std::pow(p.pose.x - mx, 2) + std::pow(p.pose.y - my, 2));
  return std::sqrt(s);
}

double weightSum(const std::vector<Particle>& particles) {
  return std::accumulate(particles.begin(), particles.end(), 0.0,
                         [](double s, const Particle& p) { return s + p.weight; });
}

struct Trace {
  std::vector<Eigen::Isometry3d> estimates;
  std::vector<double> spread_m;
};

Trace localize(NdtMcl& filter, const test::SimulatedSequence& seq, const std::vector<Eigen::Isometry3d>& odometry,
             size_t scans) {
  Trace run;
  filter.initialize(seq.T_world_sensor[0], odometry[0]);
  for (size_t k = 0; k < scans; ++k) {
    run.estimates.push_back(filter.update(odometry[k], seq.points_sensor[k]));
    run.spread_m.push_back(spreadOf(filter.particles()));
  }
  return run;
}

TEST(NdtMcl, SettingsAreChecked) {
  const auto& grid = tinyWorld().grid;
  auto bad = [&](auto change) {
    NdtMclSettings s;
    change(s);
    EXPECT_THROW(NdtMcl(grid, s), std::invalid_argument);
  };
  bad([](NdtMclSettings& s) { s.particles = 0; });
  bad([](NdtMclSettings& s) { s.threads = 0; });
  bad([](NdtMclSettings& s) { s.d2 = 0.0; });
  bad([](NdtMclSettings& s) { s.outlier_weight = 1.5; });
  bad([](NdtMclSettings& s) { s.motion.xy_per_m = -0.1; });
  bad([](NdtMclSettings& s) { s.min_points_per_cell = 2; });
  NdtMcl filter(grid);
  EXPECT_THROW(filter.update(Eigen::Isometry3d::Identity(), {}), std::logic_error);
  EXPECT_THROW(filter.initialize(std::vector<Pose2>{}, Eigen::Isometry3d::Identity(), 0.0), std::invalid_argument);
}

TEST(NdtMcl, TheOversampledInitialSetIsUniformAndResampledToN) {
  const World& w = tinyWorld();
  NdtMclSettings s;
  s.particles = 100;
  NdtMcl filter(w.grid, s);
  const Eigen::Isometry3d& start = w.sequence.T_world_sensor[0];
  filter.initialize(start, start);
  ASSERT_EQ(filter.particles().size(), 1000u);
  EXPECT_NEAR(weightSum(filter.particles()), 1.0, 1e-9);
  const Pose2 c = planarPart(start);
  double min_yaw = 10, max_yaw = -10;
  for (const Particle& p : filter.particles()) {
    EXPECT_LE(std::abs(p.pose.x - c.x), 10.0);
    EXPECT_LE(std::abs(p.pose.y - c.y), 10.0);
    min_yaw = std::min(min_yaw, p.pose.yaw);
    max_yaw = std::max(max_yaw, p.pose.yaw);
  }
  EXPECT_LT(min_yaw, -3.0);  // all headings
  EXPECT_GT(max_yaw, 3.0);
  EXPECT_GT(spreadOf(filter.particles()), 7.0);  // a 20 m square: sqrt(2 * 20^2 / 12) = 8.2 m
  filter.update(start, w.sequence.points_sensor[0]);
  EXPECT_EQ(filter.particles().size(), 100u);
  EXPECT_TRUE(filter.lastStepStats().resampled);
  EXPECT_EQ(filter.lastStepStats().particles_scored, 1000u);
  EXPECT_NEAR(weightSum(filter.particles()), 1.0, 1e-9);
  EXPECT_GT(filter.lastStepStats().scan_cells, 200u);
}

TEST(NdtMcl, ParticlesAreWeightedByTheScore) {
  // Two particles, at the truth and 1 m off: after one update (no motion on
  // the first) their weights are in the ratio of their scores, and the
  // estimate is their weighted mean.
  const World& w = tinyWorld();
  NdtMclSettings s;
  s.particles = 2;
  NdtMcl filter(w.grid, s);
  const Eigen::Isometry3d& T = w.sequence.T_world_sensor[5];
  const Pose2 truth = planarPart(T);
  const Pose2 off{truth.x + 1.0, truth.y, truth.yaw};
  filter.initialize({truth, off}, T, T.translation().z());
  filter.update(T, w.sequence.points_sensor[5]);
  ASSERT_EQ(filter.particles().size(), 2u);
  EXPECT_FALSE(filter.lastStepStats().resampled);

  ScanCellSettings cs;
  cs.resolution_m = w.grid->resolution();
  cs.eigenvalue_ratio = w.grid->eigenvalueRatio();
  const std::vector<ScanCell> cells = computeScanCells(w.sequence.points_sensor[5], cs);
  EXPECT_EQ(filter.lastStepStats().scan_cells, cells.size());
  size_t matched = 0;
  const double at_truth = ndtMclScore(*w.grid, cells, T, s.outlier_weight, s.d2, &matched);
  const double at_off = ndtMclScore(*w.grid, cells, toIsometry(off, attitudeOf(T)), s.outlier_weight, s.d2);
  EXPECT_GT(at_truth, at_off);
  EXPECT_GT(matched, cells.size() / 2);
  const auto& p = filter.particles();
  EXPECT_NEAR(p[0].weight / p[1].weight, at_truth / at_off, 1e-5 * at_truth / at_off);
  EXPECT_NEAR(filter.estimate().translation().x(), p[0].weight * truth.x + p[1].weight * off.x, 1e-9);
  EXPECT_NEAR(filter.estimate().translation().z(), T.translation().z(), 1e-9);
}

TEST(NdtMcl, TracksNearPerfectlyInAMapOfTheSameSequence) {
  const World& w = streetWorld();
  NdtMclSettings s;
  s.particles = 250;
  s.threads = 2;
  s.init_box_m = 0.0;  // the start pose is known
  s.init_yaw_range_rad = 0.0;
  NdtMcl filter(w.grid, s);
  const auto odometry = simulateOdometry(w.sequence.T_world_sensor, OdometryNoise{}, 3);
  const Trace run = localize(filter, w.sequence, odometry, w.sequence.size());
  const AteResult ate = computeAte(run.estimates, w.sequence.T_world_sensor);
  const AteResult drift = computeAte(odometry, w.sequence.T_world_sensor);
  // Odometry noise in the U-turn (5 % of each yaw increment) leaves some
  // centimetres and a degree or two that the gentle score corrects over a
  // few scans.
  EXPECT_LT(ate.rmse_m, 0.2) << "odometry alone: " << drift.rmse_m;
  EXPECT_LT(ate.max_m, 0.5);
  EXPECT_EQ(ate.lost, 0u);
  EXPECT_LT(ate.rmse_m, 0.5 * drift.rmse_m);  // the map corrects the odometry's drift
  for (size_t k = 0; k < run.estimates.size(); ++k) {
    const double dyaw = wrapAngle(planarPart(run.estimates[k]).yaw - planarPart(w.sequence.T_world_sensor[k]).yaw);
    EXPECT_LT(std::abs(dyaw), 0.05) << "scan " << k;
  }
}

TEST(NdtMcl, ConvergesFromTheUniformInitialisation) {
  // The defaults: 1000 particles, 10000 drawn uniformly over 20 m x 20 m and
  // all headings. NDT-MCL's score discriminates gently (a sum over cells),
  // so the cloud takes some tens of scans to collapse onto the vehicle.
  const World& w = streetWorld();
  NdtMclSettings s;
  s.threads = 2;
  NdtMcl filter(w.grid, s);
  const auto odometry = simulateOdometry(w.sequence.T_world_sensor, OdometryNoise{}, 1);
  const Trace run = localize(filter, w.sequence, odometry, w.sequence.size());
  EXPECT_GT(run.spread_m.front(), 4.0);
  EXPECT_LT(run.spread_m.back(), 1.0);
  const size_t n = run.estimates.size();
  for (size_t k = n - 10; k < n; ++k)
    EXPECT_LT((run.estimates[k].translation() - w.sequence.T_world_sensor[k].translation()).head<2>().norm(), 0.5)
        << "scan " << k;
}

TEST(NdtMcl, TheResultDoesNotDependOnTheThreadCount) {
  const World& w = tinyWorld();
  const auto odometry = simulateOdometry(w.sequence.T_world_sensor, OdometryNoise{}, 2);
  std::vector<std::vector<Particle>> finals;
  std::vector<Trace> runs;
  for (unsigned threads : {1u, 2u, 5u}) {
    NdtMclSettings s;
    s.particles = 200;
    s.threads = threads;
    s.seed = 11;
    NdtMcl filter(w.grid, s);
    runs.push_back(localize(filter, w.sequence, odometry, w.sequence.size()));
    finals.push_back(filter.particles());
  }
  for (size_t r = 1; r < runs.size(); ++r) {
    ASSERT_EQ(finals[r].size(), finals[0].size());
    for (size_t i = 0; i < finals[0].size(); ++i) {
      EXPECT_EQ(finals[r][i].pose.x, finals[0][i].pose.x);
      EXPECT_EQ(finals[r][i].pose.y, finals[0][i].pose.y);
      EXPECT_EQ(finals[r][i].pose.yaw, finals[0][i].pose.yaw);
      EXPECT_EQ(finals[r][i].weight, finals[0][i].weight);
    }
    for (size_t k = 0; k < runs[0].estimates.size(); ++k)
      EXPECT_EQ(runs[r].estimates[k].matrix(), runs[0].estimates[k].matrix());
  }
  // Another seed gives another run.
  NdtMclSettings s;
  s.particles = 200;
  s.seed = 12;
  NdtMcl other(w.grid, s);
  localize(other, w.sequence, odometry, w.sequence.size());
  EXPECT_NE(other.particles()[0].pose.x, finals[0][0].pose.x);
}

}  // namespace
}  // namespace cndt::localization
