// NDT-OM step by step: moments, the maximum-likelihood
// point on a ray, exact traversal, the pass evidence and the free-cell rule.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <map>
#include <random>
#include <set>
#include <thread>

#include "SyntheticScene.h"
#include "TempDir.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/LocalNdtGrid.h"
#include "cndt_octomap/NdtMoments.h"
#include "cndt_octomap/RayTraversal.h"
#include "cndt_octomap/io/KittiFormat.h"

namespace cndt {
namespace {

void batchMoments(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& mean,
                  Eigen::Matrix3d& cov) {
  mean.setZero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  cov.setZero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  cov /= static_cast<double>(pts.size() - 1);
}

TEST(NdtMoments, ParallelMergeEqualsBatchComputation) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 300; ++i)
    pts.emplace_back(100.0 + 0.2 * n(rng), -40.0 + 0.05 * n(rng) + 0.1 * pts.size() / 300.0,
                     2.0 + 0.01 * n(rng));
  NdtMoments m;
  // Merge in uneven chunks, each summarised as (n, mean, scatter).
  size_t begin = 0;
  for (size_t chunk : {1u, 7u, 50u, 242u}) {
    std::vector<Eigen::Vector3d> part(pts.begin() + begin, pts.begin() + begin + chunk);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : part) mean += p;
    mean /= static_cast<double>(chunk);
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (const auto& p : part) S += (p - mean) * (p - mean).transpose();
    m.merge(static_cast<double>(chunk), mean, S, 10000.0);
    begin += chunk;
  }
  Eigen::Vector3d mean;
  Eigen::Matrix3d cov;
  batchMoments(pts, mean, cov);
  EXPECT_FLOAT_EQ(m.count, 300.0f);
  EXPECT_LT((m.meanVector() - mean).norm(), 1e-4);  // float storage at |x| ~ 100 m
  EXPECT_LT((m.covariance() - cov).norm(), 1e-6 + 1e-4 * cov.norm());
}

TEST(NdtMoments, CapKeepsCountAndFavoursNewPoints) {
  NdtMoments m;
  m.merge(90.0, Eigen::Vector3d(0, 0, 0), Eigen::Matrix3d::Identity() * 9.0, 100.0);
  m.merge(20.0, Eigen::Vector3d(1, 0, 0), Eigen::Matrix3d::Identity() * 2.0, 100.0);
  EXPECT_FLOAT_EQ(m.count, 100.0f);
  // Old points down-weighted to 80: mean = 20/100.
  EXPECT_NEAR(m.mean[0], 0.2, 1e-6);
}

TEST(NdtMoments, RegularizedInverseRaisesSmallEigenvalues) {
  Eigen::Matrix3d cov = Eigen::Vector3d(1.0, 0.5, 0.0).asDiagonal();  // a plane
  Eigen::Matrix3d inv;
  ASSERT_TRUE(regularizedInverseCovariance(cov, 1000.0, inv));
  EXPECT_NEAR(inv(2, 2), 1000.0, 1e-6);
  EXPECT_NEAR(inv(0, 0), 1.0, 1e-9);
  EXPECT_FALSE(regularizedInverseCovariance(Eigen::Matrix3d::Zero(), 1000.0, inv));
}

TEST(NdtMoments, MaxLikelihoodPointMatchesBruteForce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3d A;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A(i, j) = u(rng);
    const Eigen::Matrix3d cov = A * A.transpose() + 0.01 * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d inv = cov.inverse();
    const Eigen::Vector3d mean(5 + u(rng), u(rng), u(rng));
    const Eigen::Vector3d origin(0, 0, 0);
    Eigen::Vector3d dir(1.0, 0.3 * u(rng), 0.3 * u(rng));
    dir.normalize();
    const double t = maxLikelihoodPointOnRay(origin, dir, mean, inv);
    double best_t = 0, best = 1e300;
    for (double s = 0.0; s < 20.0; s += 1e-4) {
      const Eigen::Vector3d d = origin + s * dir - mean;
      const double m = d.dot(inv * d);
      if (m < best) {
        best = m;
        best_t = s;
      }
    }
    EXPECT_NEAR(t, best_t, 2e-4) << "trial " << trial;
  }
}

// The voxels a segment really passes through, by slab test on every voxel
// of its bounding box.
std::set<octomap::OcTreeKey, bool (*)(const octomap::OcTreeKey&, const octomap::OcTreeKey&)>
bruteForceVoxels(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double res) {
  auto less = [](const octomap::OcTreeKey& x, const octomap::OcTreeKey& y) {
    return std::tie(x[0], x[1], x[2]) < std::tie(y[0], y[1], y[2]);
  };
  std::set<octomap::OcTreeKey, bool (*)(const octomap::OcTreeKey&, const octomap::OcTreeKey&)>
      out(less);
  const Eigen::Vector3d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (int x = static_cast<int>(std::floor(lo.x() / res)); x <= static_cast<int>(std::floor(hi.x() / res)); ++x)
    for (int y = static_cast<int>(std::floor(lo.y() / res)); y <= static_cast<int>(std::floor(hi.y() / res)); ++y)
      for (int z = static_cast<int>(std::floor(lo.z() / res)); z <= static_cast<int>(std::floor(hi.z() / res)); ++z) {
        test::Box box{Eigen::Vector3d(x, y, z) * res, Eigen::Vector3d(x + 1, y + 1, z + 1) * res, 0};
        // Clip the segment against the voxel (parametric, t in [0, 1]).
        double t0 = 0.0, t1 = 1.0;
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k) {
          const double d = b[k] - a[k];
          if (std::abs(d) < 1e-15) {
            inside = a[k] >= box.min[k] && a[k] < box.max[k];
            continue;
          }
          double ta = (box.min[k] - a[k]) / d, tb = (box.max[k] - a[k]) / d;
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        if (inside && t1 - t0 > 1e-9)
          out.insert(octomap::OcTreeKey(static_cast<octomap::key_type>(x + 32768),
                                        static_cast<octomap::key_type>(y + 32768),
                                        static_cast<octomap::key_type>(z + 32768)));
      }
  return out;
}

TEST(RayTraversal, VisitsExactlyTheVoxelsTheSegmentCrossesExceptTheEnd) {
  ClusteredNdtOcTree tree(0.3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng) * 0.3), b(u(rng), u(rng), u(rng));
    octomap::OcTreeKey ka, kb;
    ASSERT_TRUE(tree.coordToKeyChecked(a.x(), a.y(), a.z(), ka));
    ASSERT_TRUE(tree.coordToKeyChecked(b.x(), b.y(), b.z(), kb));
    std::vector<octomap::OcTreeKey> visited;
    traverseRayKeys(ka, kb, a, b, 0.3, [&](const octomap::OcTreeKey& k) { visited.push_back(k); });
    auto expected = bruteForceVoxels(a, b, 0.3);
    expected.erase(kb);
    ASSERT_EQ(visited.size(), expected.size()) << "trial " << trial;
    for (const auto& k : visited) EXPECT_TRUE(expected.count(k)) << "trial " << trial;
    // Consecutive voxels share a face: the walk is connected.
    for (size_t i = 1; i < visited.size(); ++i) {
      int l1 = 0;
      for (int k = 0; k < 3; ++k) l1 += std::abs(visited[i][k] - visited[i - 1][k]);
      EXPECT_EQ(l1, 1);
    }
  }
}

TEST(LocalNdtGrid, MortonOrderIsOctoMapChildOrder) {
  ClusteredNdtOcTree tree(0.5);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 65535);
  for (int trial = 0; trial < 1000; ++trial) {
    const octomap::OcTreeKey k(static_cast<octomap::key_type>(u(rng)),
                               static_cast<octomap::key_type>(u(rng)),
                               static_cast<octomap::key_type>(u(rng)));
    const uint64_t m = mortonCode(k);
    for (unsigned depth = 0; depth < 16; ++depth) {
      const unsigned level = 15 - depth;
      EXPECT_EQ((m >> (3 * level)) & 7u, octomap::computeChildIdx(k, static_cast<int>(level)));
    }
  }
}

TEST(LocalNdtGrid, GroupsPointsPerVoxelWithExactMomentsAndLabels) {
  octomap::Pointcloud pc;
  std::vector<uint32_t> labels;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  std::map<std::tuple<int, int, int>, std::vector<Eigen::Vector3d>> by_voxel;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d p(u(rng) + 10, u(rng), u(rng));
    pc.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    const Eigen::Vector3d pf(pc.back().x(), pc.back().y(), pc.back().z());
    labels.push_back(i % 3 == 0 ? makeLabel(10, 1) : makeLabel(40, 0));
    by_voxel[{static_cast<int>(std::floor(pf.x() / 0.5)), static_cast<int>(std::floor(pf.y() / 0.5)),
              static_cast<int>(std::floor(pf.z() / 0.5))}]
        .push_back(pf);
  }
  pc.push_back(std::nanf(""), 0.0f, 0.0f);
  labels.push_back(0);
  const LocalNdtGrid grid = buildLocalNdtGrid(pc, labels.data(), octomap::point3d(0, 0, 0), 0.5, {});
  EXPECT_EQ(grid.points_used, 5000u);
  EXPECT_EQ(grid.points_skipped, 1u);
  ASSERT_EQ(grid.cells.size(), by_voxel.size());
  for (size_t i = 1; i < grid.cells.size(); ++i)
    EXPECT_LT(mortonCode(grid.cells[i - 1].key), mortonCode(grid.cells[i].key));
  uint32_t total = 0;
  for (const LocalNdtCell& c : grid.cells) {
    const auto& pts = by_voxel.at({c.key[0] - 32768, c.key[1] - 32768, c.key[2] - 32768});
    ASSERT_EQ(c.count, pts.size());
    total += c.count;
    if (pts.size() < 2) continue;
    Eigen::Vector3d mean;
    Eigen::Matrix3d cov;
    batchMoments(pts, mean, cov);
    EXPECT_LT((c.mean - mean).norm(), 1e-9);
    EXPECT_LT((c.scatter / (pts.size() - 1.0) - cov).norm(), 1e-9);
    uint32_t label_points = 0;
    for (const auto& l : c.labels) label_points += l.second;
    EXPECT_EQ(label_points, c.count);
  }
  EXPECT_EQ(total, 5000u);
}

// A voxel's points spread over several 16384-point chunks and more labels
// than a cell keeps inline: counts and label histograms must still be exact,
// on any runner, and a reused workspace must not leak one scan into the next.
TEST(LocalNdtGrid, ChunksLabelsAndWorkspaceReuse) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  octomap::Pointcloud pc;
  std::vector<uint32_t> labels;
  std::map<std::tuple<int, int, int>, std::map<uint32_t, uint32_t>> expected;
  for (int i = 0; i < 60000; ++i) {
    pc.push_back(static_cast<float>(u(rng) + 5), static_cast<float>(u(rng)), static_cast<float>(u(rng)));
    const uint32_t label = makeLabel(static_cast<uint16_t>(10 + (i * 7) % 6), 0);  // six labels
    labels.push_back(label);
    const auto& p = pc.back();
    ++expected[{static_cast<int>(std::floor(p.x() / 0.5)), static_cast<int>(std::floor(p.y() / 0.5)),
                static_cast<int>(std::floor(p.z() / 0.5))}][label];
  }
  auto check = [&](const LocalNdtGrid& grid) {
    ASSERT_EQ(grid.cells.size(), expected.size());
    EXPECT_EQ(grid.points_used, 60000u);
    for (size_t i = 1; i < grid.cells.size(); ++i)
      EXPECT_LT(mortonCode(grid.cells[i - 1].key), mortonCode(grid.cells[i].key));
    for (const LocalNdtCell& c : grid.cells) {
      const auto& want = expected.at({c.key[0] - 32768, c.key[1] - 32768, c.key[2] - 32768});
      ASSERT_EQ(c.labels.size(), want.size());
      for (size_t k = 0; k < c.labels.size(); ++k) {
        EXPECT_EQ(c.labels[k].second, want.at(c.labels[k].first));
        if (k > 0) {
          EXPECT_GE(c.labels[k - 1].second, c.labels[k].second);  // heaviest first
        }
      }
    }
  };
  const LocalNdtGrid serial = buildLocalNdtGrid(pc, labels.data(), octomap::point3d(0, 0, 0), 0.5, {});
  check(serial);
  // A runner that really runs in parallel, and one workspace for two scans:
  // this one, then a one-point scan, then this one again.
  const ParallelFor threads = [](size_t n, const std::function<void(size_t)>& body) {
    std::vector<std::thread> pool;
    for (size_t i = 0; i < n; ++i) pool.emplace_back(body, i);
    for (std::thread& t : pool) t.join();
  };
  LocalGridWorkspace workspace;
  LocalNdtGrid grid;
  buildLocalNdtGrid(pc, labels.data(), octomap::point3d(0, 0, 0), 0.5, {}, threads, workspace, grid);
  check(grid);
  octomap::Pointcloud one;
  one.push_back(5.1f, 0.1f, 0.1f);
  const uint32_t one_label = makeLabel(99, 0);
  buildLocalNdtGrid(one, &one_label, octomap::point3d(0, 0, 0), 0.5, {}, threads, workspace, grid);
  ASSERT_EQ(grid.cells.size(), 1u);
  EXPECT_EQ(grid.cells[0].count, 1u);
  ASSERT_EQ(grid.cells[0].labels.size(), 1u);
  EXPECT_EQ(grid.cells[0].labels.front(), std::make_pair(one_label, 1u));
  buildLocalNdtGrid(pc, labels.data(), octomap::point3d(0, 0, 0), 0.5, {}, threads, workspace, grid);
  check(grid);
  for (size_t i = 0; i < grid.cells.size(); ++i) {
    EXPECT_EQ(grid.cells[i].mean, serial.cells[i].mean);  // bit for bit
    EXPECT_EQ(grid.cells[i].scatter, serial.cells[i].scatter);
  }
}

TEST(LabelPoints, GrowsPastItsInlineEntriesAndMovesOut) {
  LabelPoints l;
  EXPECT_TRUE(l.empty());
  for (uint32_t label = 1; label <= 5; ++label) l.add(label, label);
  l.add(2, 10);  // an existing label, after the list moved to the heap
  ASSERT_EQ(l.size(), 5u);
  l.sortHeaviestFirst();
  EXPECT_EQ(l.front(), std::make_pair(2u, 12u));
  EXPECT_EQ(l[1], std::make_pair(5u, 5u));
  LabelPoints moved = std::move(l);
  EXPECT_EQ(moved.size(), 5u);
  EXPECT_TRUE(l.empty());  // NOLINT(bugprone-use-after-move): moving leaves it empty
  l.add(7, 1);
  EXPECT_EQ(l.front(), std::make_pair(7u, 1u));
}

TEST(LocalNdtGrid, RangeLimits) {
  octomap::Pointcloud pc;
  pc.push_back(1.0f, 0.0f, 0.0f);    // closer than min range
  pc.push_back(10.0f, 0.0f, 0.0f);
  pc.push_back(200.0f, 0.0f, 0.0f);  // beyond max range
  LocalGridLimits limits;
  limits.min_range_m = 2.5;
  limits.max_range_m = 120.0;
  const LocalNdtGrid grid = buildLocalNdtGrid(pc, nullptr, octomap::point3d(0, 0, 0), 0.6, limits);
  EXPECT_EQ(grid.points_used, 1u);
  EXPECT_EQ(grid.points_skipped, 2u);
}

// ---- the ray model on a hand-made cell ------------------------------------------

// A map cell at [0, 0.5)^3 holding a flat horizontal patch of 64 points at
// z = 0.05, observed from above.
ClusteredNdtOcTree patchMap(double eta) {
  ClusteredNdtOcTree tree(0.5);
  tree.setUpdateMode(UpdateMode::NdtOm);
  NdtSensorModel model;
  model.min_range_m = 0.0;
  model.eta = eta;
  tree.setSensorModel(model);
  octomap::Pointcloud patch;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      patch.push_back(0.03f + 0.06f * i, 0.03f + 0.06f * j, 0.05f);
  tree.insertPointCloud(patch, std::vector<uint32_t>(patch.size(), makeLabel(10, 3)),
                        octomap::point3d(0.25f, 0.25f, 6.0f));
  return tree;
}

// Rays from `origin` through the given points of the patch cell, each ending
// 6 m further on in a voxel of its own.
void castThrough(ClusteredNdtOcTree& tree, const Eigen::Vector3d& origin,
                 const std::vector<Eigen::Vector3d>& through) {
  octomap::Pointcloud pc;
  for (const auto& p : through) {
    const Eigen::Vector3d end = p + (p - origin).normalized() * 6.0;
    pc.push_back(static_cast<float>(end.x()), static_cast<float>(end.y()), static_cast<float>(end.z()));
  }
  tree.insertPointCloud(pc, octomap::point3d(static_cast<float>(origin.x()),
                                             static_cast<float>(origin.y()),
                                             static_cast<float>(origin.z())));
}

const ClusteredNdtOcTreeNode* patchCell(const ClusteredNdtOcTree& tree) {
  return tree.search(0.25, 0.25, 0.25);
}

TEST(NdtRayModel, PatchCellHasItsGaussianAndLabels) {
  const ClusteredNdtOcTree tree = patchMap(0.2);
  const auto* cell = patchCell(tree);
  ASSERT_NE(cell, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(cell));
  EXPECT_TRUE(cell->hasGaussian());
  EXPECT_FLOAT_EQ(cell->getPointCount(), 64.0f);
  EXPECT_NEAR(cell->getMean().z(), 0.05, 1e-6);
  EXPECT_NEAR(cell->getLogOdds(), 64 * std::log(0.6 / 0.4), 1e-3);
  EXPECT_EQ(cell->getLabel(), 10);
  EXPECT_EQ(cell->getInstance(), 3);
  EXPECT_FLOAT_EQ(cell->getLabelCount(10), 64.0f);
  EXPECT_FLOAT_EQ(cell->getHitCount(), 1.0f);
}

TEST(NdtRayModel, RaysThroughTheGaussianClearMoreThanRaysThatMissIt) {
  ClusteredNdtOcTree through = patchMap(0.2), beside = patchMap(0.2);
  const float start = patchCell(through)->getLogOdds();
  const Eigen::Vector3d origin(-6.0, 0.25, 3.0);
  std::vector<Eigen::Vector3d> on_patch, above_patch;
  for (int i = 0; i < 10; ++i) {
    on_patch.emplace_back(0.2, 0.07 + 0.04 * i, 0.05);  // crosses the patch plane inside the cell
  }
  // Parallel rays crossing the cell 0.35 m above the patch.
  const Eigen::Vector3d level_origin(-6.0, 0.25, 0.4);
  for (int i = 0; i < 10; ++i) above_patch.emplace_back(0.2, 0.07 + 0.04 * i, 0.4);
  castThrough(through, origin, on_patch);
  castThrough(beside, level_origin, above_patch);
  const float dropped_through = start - patchCell(through)->getLogOdds();
  const float dropped_beside = start - patchCell(beside)->getLogOdds();
  EXPECT_GT(dropped_through, 5.0f);  // ~10 * -logit(0.3) = 8.5
  EXPECT_LT(dropped_beside, 0.1f);   // h ~ 0: p ~ 0.5, no evidence
  EXPECT_GT(patchCell(through)->getPassCount(), 0.0f);  // decisive passes are counted
  EXPECT_FLOAT_EQ(patchCell(beside)->getPassCount(), 0.0f);
}

TEST(NdtRayModel, HigherEtaClearsFaster) {
  ClusteredNdtOcTree low = patchMap(0.1), high = patchMap(0.4);
  const Eigen::Vector3d origin(-6.0, 0.25, 3.0);
  std::vector<Eigen::Vector3d> on_patch;
  for (int i = 0; i < 5; ++i) on_patch.emplace_back(0.2, 0.1 + 0.06 * i, 0.05);
  castThrough(low, origin, on_patch);
  castThrough(high, origin, on_patch);
  EXPECT_LT(patchCell(high)->getLogOdds(), patchCell(low)->getLogOdds() - 3.0f);
}

TEST(NdtRayModel, ACellThatGoesFreeLosesItsGaussianAndLabels) {
  ClusteredNdtOcTree tree = patchMap(0.4);
  EXPECT_EQ(tree.payloadCellCount(), 1u);
  const Eigen::Vector3d origin(-6.0, 0.25, 3.0);
  for (int scan = 0; scan < 6 && tree.isNodeOccupied(patchCell(tree)); ++scan) {
    std::vector<Eigen::Vector3d> on_patch;
    for (int i = 0; i < 8; ++i) on_patch.emplace_back(0.15 + 0.02 * scan, 0.07 + 0.05 * i, 0.05);
    castThrough(tree, origin, on_patch);
  }
  const auto* cell = patchCell(tree);
  ASSERT_NE(cell, nullptr);
  EXPECT_FALSE(tree.isNodeOccupied(cell));
  EXPECT_FALSE(cell->hasPayload());
  EXPECT_EQ(cell->getLabel(), 0);
  EXPECT_FLOAT_EQ(cell->getPointCount(), 0.0f);
  // The endpoints of the passing rays are the only payload cells left.
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (it->hasPayload()) {
      EXPECT_TRUE(tree.isNodeOccupied(*it));
    }
  }
}

TEST(NdtRayModel, CellWithoutGaussianTakesMissEvidencePerPoint) {
  ClusteredNdtOcTree tree(0.5);
  tree.setUpdateMode(UpdateMode::NdtOm);
  NdtSensorModel model;
  model.min_range_m = 0.0;
  tree.setSensorModel(model);
  // Three points in one far voxel: one ray of weight 3.
  octomap::Pointcloud pc;
  pc.push_back(10.1f, 0.1f, 0.1f);
  pc.push_back(10.2f, 0.2f, 0.2f);
  pc.push_back(10.3f, 0.3f, 0.1f);
  tree.insertPointCloud(pc, octomap::point3d(0.1f, 0.1f, 0.1f));
  const auto* passed = tree.search(5.1, 0.1, 0.1);
  ASSERT_NE(passed, nullptr);
  EXPECT_NEAR(passed->getLogOdds(), 3 * std::log(0.4 / 0.6), 1e-5);
  const auto* end = tree.search(10.2, 0.2, 0.2);
  ASSERT_NE(end, nullptr);
  EXPECT_NEAR(end->getLogOdds(), 3 * std::log(0.6 / 0.4), 1e-5);
  EXPECT_EQ(tree.lastScanStats().local_cells, 1u);
}

// Two points of a sparse surface (a wall far off, a branch) in one cell: too
// few for a Gaussian. Then rays pass through that cell, as rays pass just in
// front of a surface when the pose is a few centimetres off.
float sparseCellAfterPasses(const NdtSensorModel& base) {
  ClusteredNdtOcTree tree(0.5);
  tree.setUpdateMode(UpdateMode::NdtOm);
  NdtSensorModel model = base;
  model.min_range_m = 0.0;
  tree.setSensorModel(model);
  octomap::Pointcloud two;
  two.push_back(10.1f, 0.1f, 0.1f);
  two.push_back(10.3f, 0.3f, 0.2f);
  tree.insertPointCloud(two, octomap::point3d(0.1f, 0.1f, 0.1f));
  for (int scan = 0; scan < 2; ++scan) {
    std::vector<Eigen::Vector3d> through;
    for (int i = 0; i < 5; ++i) through.emplace_back(10.1 + 0.05 * i, 0.1 + 0.04 * scan, 0.3);
    castThrough(tree, Eigen::Vector3d(0.1, 0.1, 0.3), through);
  }
  return tree.search(10.2, 0.2, 0.2)->getLogOdds();
}

TEST(NdtRayModel, CleaningSparesCellsWithoutAGaussianFromPassingRays) {
  EXPECT_LT(sparseCellAfterPasses(NdtSensorModel::kitti()), 0.0f);     // eroded: 2 hits, 10 misses of 0.4
  EXPECT_GT(sparseCellAfterPasses(NdtSensorModel::cleaning()), 0.3f);  // 10 misses of 0.49 cost 0.4
}

TEST(NdtRayModel, CleaningStillClearsACellWhoseGaussianTheRaysPass) {
  // The patch of a parked car that left: its Gaussian judges the rays, as
  // in the mapping settings, so it goes within a few scans.
  ClusteredNdtOcTree tree(0.5);
  tree.setUpdateMode(UpdateMode::NdtOm);
  NdtSensorModel model = NdtSensorModel::cleaning();
  model.min_range_m = 0.0;
  tree.setSensorModel(model);
  octomap::Pointcloud patch;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) patch.push_back(0.03f + 0.06f * i, 0.03f + 0.06f * j, 0.05f);
  tree.insertPointCloud(patch, octomap::point3d(0.25f, 0.25f, 6.0f));
  int scans = 0;
  for (; scans < 10 && tree.isNodeOccupied(patchCell(tree)); ++scans) {
    std::vector<Eigen::Vector3d> on_patch;
    for (int i = 0; i < 8; ++i) on_patch.emplace_back(0.15 + 0.02 * scans, 0.07 + 0.05 * i, 0.05);
    castThrough(tree, Eigen::Vector3d(-6.0, 0.25, 3.0), on_patch);
  }
  EXPECT_FALSE(tree.isNodeOccupied(patchCell(tree)));
  EXPECT_LE(scans, 6);
}

TEST(NdtRayModel, LabelHistogramsMatchTheRealLabelledScan) {
  const std::string seq = test::dataPath("semantickitti/sequences/07");
  const auto bin = io::readKittiBin(seq + "/velodyne/000964.bin");
  const auto labels = io::readKittiLabels(seq + "/labels/000964.label", static_cast<long long>(bin.size()));
  octomap::Pointcloud pc;
  for (const auto& p : bin) pc.push_back(p.x(), p.y(), p.z());
  ClusteredNdtOcTree tree(0.6);
  tree.setUpdateMode(UpdateMode::NdtOm);
  tree.setSensorModel(NdtSensorModel::kitti());  // the range limits counted below
  tree.insertPointCloud(pc, labels, octomap::point3d(0, 0, 0));
  // Direct count per voxel of the points within range.
  std::map<uint64_t, std::map<uint16_t, float>> counts;
  for (size_t i = 0; i < pc.size(); ++i) {
    const double r = pc[i].norm();
    if (r < 2.5 || r > 120.0) continue;
    octomap::OcTreeKey k;
    ASSERT_TRUE(tree.coordToKeyChecked(pc[i], k));
    counts[(uint64_t(k[0]) << 32) | (uint64_t(k[1]) << 16) | k[2]][labelClass(labels[i])] += 1.0f;
  }
  size_t checked = 0, moving_car_cells = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!it->hasPayload()) continue;
    const auto k = it.getKey();
    const auto& expect = counts.at((uint64_t(k[0]) << 32) | (uint64_t(k[1]) << 16) | k[2]);
    if (expect.size() > 4) continue;  // beyond the histogram's capacity
    uint16_t majority = 0;
    float best = 0;
    for (const auto& [c, w] : expect) {
      EXPECT_FLOAT_EQ(it->getLabelCount(c), w);
      if (w > best) best = w, majority = c;
    }
    EXPECT_EQ(it->getLabel(), majority);
    moving_car_cells += it->getLabel() == 252;
    ++checked;
  }
  EXPECT_GT(checked, 2000u);  // every occupied cell of the scan with <= 4 classes
  EXPECT_GT(moving_car_cells, 10u);  // the moving car (1,110 points) is in the map
}

}  // namespace
}  // namespace cndt
