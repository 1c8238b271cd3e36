// The update's internal building blocks, against brute force: the 4x4x4
// voxel blocks of the ray tables and the cell index, the index's block
// masks, the ray tables themselves, and the bound beyond which a pass adds
// nothing. The update takes its speed from these; a wrong bit in any of
// them would change maps silently, so each is checked on its own here.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "CellIndex.h"
#include "PassEvidence.h"
#include "ScanBlockMap.h"
#include "VoxelBlock.h"
#include "cndt_octomap/LocalNdtGrid.h"

namespace cndt {
namespace {

using detail::blockKeyOf;
using detail::keyInBlock;
using detail::packKey;
using detail::unpackKey;
using detail::voxelInBlock;

octomap::OcTreeKey randomKey(std::mt19937& rng, int lo = 0, int hi = 65535) {
  std::uniform_int_distribution<int> u(lo, hi);
  return octomap::OcTreeKey(static_cast<octomap::key_type>(u(rng)), static_cast<octomap::key_type>(u(rng)),
                            static_cast<octomap::key_type>(u(rng)));
}

TEST(VoxelBlock, NumberingIsTheLowBitsOfTheMortonCode) {
  std::mt19937 rng(11);
  for (int i = 0; i < 20000; ++i) {
    const octomap::OcTreeKey k = randomKey(rng);
    const uint64_t m = mortonCode(k);
    EXPECT_EQ(voxelInBlock(k), m & 63u);
    // The merge walks blocks in the Morton order of their keys and voxels
    // in voxelInBlock order: together, the voxels' Morton order.
    EXPECT_EQ(mortonCode(unpackKey(blockKeyOf(k))), m >> 6);
    EXPECT_EQ(detail::blockKeyOfPacked(packKey(k)), blockKeyOf(k));
    EXPECT_EQ(keyInBlock(blockKeyOf(k), voxelInBlock(k)), k);
  }
}

TEST(VoxelBlock, StepInBlockFollowsTheKeyAndWrapsAtTheBlockFace) {
  for (unsigned x = 4; x < 8; ++x)
    for (unsigned y = 4; y < 8; ++y)
      for (unsigned z = 4; z < 8; ++z)
        for (int axis = 0; axis < 3; ++axis)
          for (bool up : {false, true}) {
            const octomap::OcTreeKey k(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                                       static_cast<octomap::key_type>(z));
            octomap::OcTreeKey n = k;
            n[axis] = static_cast<octomap::key_type>(n[axis] + (up ? 1 : -1));
            EXPECT_EQ(detail::stepInBlock(voxelInBlock(k), axis, up), voxelInBlock(n));
            // Leaving the block is exactly what the walk tests for.
            EXPECT_EQ(blockKeyOf(n) != blockKeyOf(k), (n[axis] & 3u) == (up ? 0u : 3u));
          }
}

TEST(CellIndex, BlockMasksMatchTheIndexThroughInsertsAndErases) {
  std::mt19937 rng(5);
  detail::CellIndex index;
  std::set<uint64_t> keys;
  std::vector<ClusteredNdtOcTreeNode> nodes(1);  // any address will do
  auto check = [&] {
    std::map<uint64_t, uint64_t> masks;
    for (const uint64_t p : keys) masks[detail::blockKeyOfPacked(p)] |= uint64_t{1} << voxelInBlock(unpackKey(p));
    ASSERT_EQ(index.size(), keys.size());
    for (const auto& [block, mask] : masks) EXPECT_EQ(index.blockMask(block), mask);
    // Blocks emptied by erases read as empty.
    for (int i = 0; i < 200; ++i) {
      const uint64_t block = blockKeyOf(randomKey(rng, 32760, 32790));
      if (!masks.count(block)) {
        EXPECT_EQ(index.blockMask(block), 0u);
      }
    }
  };
  for (int round = 0; round < 20; ++round) {
    // A small region, so blocks hold several keys and lose them one by one.
    for (int i = 0; i < 300; ++i) {
      const uint64_t p = packKey(randomKey(rng, 32760, 32790));
      index.insert(p, &nodes[0]);
      keys.insert(p);
    }
    for (int i = 0; i < 250; ++i) {
      const uint64_t p = packKey(randomKey(rng, 32760, 32790));
      index.erase(p);  // absent keys are a no-op
      keys.erase(p);
    }
    check();
    for (const uint64_t p : keys) {
      auto* const* found = index.find(p);
      ASSERT_NE(found, nullptr);
      EXPECT_EQ(*found, &nodes[0]);
    }
  }
  index.clear();
  keys.clear();
  check();
}

struct Counter {
  int hits = 0;
};

TEST(ScanBlockMap, BlocksAreCreatedOncePerScanAndStayPut) {
  std::mt19937 rng(3);
  detail::ScanBlockMap<Counter> map;
  std::vector<uint64_t> order;  // first use
  std::map<uint64_t, detail::ScanBlockMap<Counter>::Block*> seen;
  // Enough blocks to make the index grow several times.
  for (int i = 0; i < 30000; ++i) {
    const uint64_t key = blockKeyOf(randomKey(rng, 30000, 31000));
    bool created = false;
    auto& b = map.block(key, created);
    EXPECT_EQ(created, seen.count(key) == 0);
    if (created) {
      EXPECT_EQ(b.visited, 0u);
      EXPECT_EQ(b.key, key);
      order.push_back(key);
      seen[key] = &b;
    }
    EXPECT_EQ(&b, seen[key]);  // the pool never moves a block
    ++b.entries[i % 64].hits;
    b.visited |= uint64_t{1} << (i % 64);
  }
  ASSERT_EQ(map.blocksUsed(), order.size());
  size_t i = 0;
  map.forEachBlock([&](const detail::ScanBlockMap<Counter>::Block& b) {
    ASSERT_LT(i, order.size());
    EXPECT_EQ(b.key, order[i++]);
  });
  // Scans of growing size: the index grows in later scans too (and
  // restarts its generation), and a block found in one scan must never be
  // handed out in another.
  for (int scan = 0; scan < 12; ++scan) {
    map.newScan();
    std::map<uint64_t, detail::ScanBlockMap<Counter>::Block*> in_scan;
    const int n = 2000 << (scan / 2);
    for (int k = 0; k < n; ++k) {
      const uint64_t key = blockKeyOf(randomKey(rng, 20000, 20000 + 40 * (scan + 2)));
      bool created = false;
      auto& b = map.block(key, created);
      ASSERT_EQ(created, in_scan.count(key) == 0) << "scan " << scan;
      ASSERT_EQ(b.key, key);
      if (created) {
        EXPECT_EQ(b.visited, 0u);
        in_scan[key] = &b;
        b.visited = 1;
      }
      ASSERT_EQ(&b, in_scan[key]);
    }
    ASSERT_EQ(map.blocksUsed(), in_scan.size());
  }
  // A new scan starts empty: every block is created again, unvisited.
  map.newScan();
  EXPECT_EQ(map.blocksUsed(), 0u);
  for (const uint64_t key : order) {
    bool created = false;
    const auto& b = map.block(key, created);
    EXPECT_TRUE(created);
    EXPECT_EQ(b.visited, 0u);
  }
}

// A growth of the index restarts its generation counter; a block from a
// scan before must not be found when the counter comes round to that
// scan's value again.
TEST(ScanBlockMap, NoBlockOutlivesItsScanAcrossAGrowth) {
  auto key = [](int i) { return static_cast<uint64_t>(i); };
  const int big = 3000;
  for (int wait = 0; wait < 10; ++wait) {
    detail::ScanBlockMap<Counter> map;
    bool created = false;
    // A few small scans raise the generation...
    for (int s = 0; s < 4; ++s) {
      map.newScan();
      for (int i = 0; i < 10; ++i) map.block(key(i), created);
    }
    // ...then one grows the index (any of its keys may trigger it)...
    map.newScan();
    for (int i = 0; i < big; ++i) map.block(key(1000 + i), created);
    // ...then, after `wait` empty scans (one of them brings the counter back
    // to the big scan's value), its keys again: each is new to this scan.
    for (int s = 0; s < wait; ++s) map.newScan();
    map.newScan();
    for (int i = 0; i < big; ++i) {
      auto& b = map.block(key(1000 + i), created);
      ASSERT_TRUE(created) << "wait " << wait << " key " << i;
      ASSERT_EQ(b.key, key(1000 + i));
    }
  }
}

// The skipped passes give what the full computation gives, bit for bit in
// fixed point, on Gaussians and rays spread around the bound.
TEST(PassEvidence, PassesBeyondTheZeroDistanceAddExactlyNothing) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const NdtSensorModel& model : {NdtSensorModel::kitti(), NdtSensorModel::paper()}) {
    for (const double max_points : {1.0, 7.0, 60.0, 900.0}) {
      const double zero_beyond = detail::zeroPassDistance(model, max_points);
      ASSERT_TRUE(std::isfinite(zero_beyond));
      int skipped = 0, near_bound = 0;
      for (int i = 0; i < 40000; ++i) {
        // A flat Gaussian (as surfaces give) under a random rotation.
        Eigen::Matrix3d r;
        r = Eigen::AngleAxisd(M_PI * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized());
        const Eigen::Vector3d sigma(0.05 + 0.1 * std::abs(u(rng)), 0.05 + 0.1 * std::abs(u(rng)),
                                    0.002 + 0.01 * std::abs(u(rng)));
        const Eigen::Matrix3d inv = r * sigma.cwiseInverse().cwiseAbs2().asDiagonal() * r.transpose();
        const Eigen::Vector3d mean(10.0 * u(rng), 10.0 * u(rng), u(rng));
        const Eigen::Vector3d origin(0.0, 0.0, 1.7);
        // Rays that pass at a distance from the mean of up to a few
        // thicknesses along its thin axis.
        const Eigen::Vector3d normal = r.col(2);
        const double offset = std::sqrt(zero_beyond) * sigma[2] * (0.5 + std::abs(u(rng)));
        const Eigen::Vector3d through = mean + normal * offset;
        const Eigen::Vector3d dir = (through - origin).normalized();
        const double length = (through - origin).norm() + 3.0 * std::abs(u(rng));
        const double n = std::floor(1.0 + (max_points - 1.0) * std::abs(u(rng)));
        const detail::PassResult full =
            detail::passEvidence(model, mean, inv, origin, dir, length, n, std::numeric_limits<double>::infinity());
        const detail::PassResult fast = detail::passEvidence(model, mean, inv, origin, dir, length, n, zero_beyond);
        EXPECT_EQ(fast.counted, full.counted);
        EXPECT_EQ(fast.decisive, full.decisive);
        EXPECT_EQ(detail::toFixed(fast.log_odds), detail::toFixed(full.log_odds));
        if (fast.counted && fast.log_odds == 0.0) ++skipped;
        if (full.counted && detail::toFixed(full.log_odds) != 0) ++near_bound;
      }
      // Both sides of the bound were sampled.
      EXPECT_GT(skipped, 1000) << max_points;
      EXPECT_GT(near_bound, 1000) << max_points;
    }
  }
}

TEST(PassEvidence, NoBoundWhereTheShortcutWouldNotBeExact) {
  NdtSensorModel model = NdtSensorModel::kitti();
  EXPECT_TRUE(std::isfinite(detail::zeroPassDistance(model, 10.0)));
  model.eta = 0.0;  // a decisive pass may carry no log-odds: its count still matters
  EXPECT_FALSE(std::isfinite(detail::zeroPassDistance(model, 10.0)));
  model = NdtSensorModel::kitti();
  model.decisive_likelihood = 1e-12;
  EXPECT_FALSE(std::isfinite(detail::zeroPassDistance(model, 10.0)));
  model = NdtSensorModel::kitti();
  model.min_pass_probability = 0.5 - 1e-9;
  EXPECT_FALSE(std::isfinite(detail::zeroPassDistance(model, 10.0)));
  EXPECT_FALSE(std::isfinite(detail::zeroPassDistance(NdtSensorModel::kitti(), 2e6)));
}

}  // namespace
}  // namespace cndt
