// The voxel-hash neighbour search behind the DynamicMap Benchmark's rule:
// the 5 cm boundary, agreement with brute force, and its contract.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "cndt_octomap/eval/RadiusSearch.h"

namespace cndt::test {
namespace {

TEST(RadiusSearch, FivePointNineCentimetresIsWithinFivePointOneIsNot) {
  eval::RadiusSearch search(0.05);
  // Output points on both sides of cell boundaries (multiples of 5 cm).
  const octomap::point3d a(10.024f, -3.001f, 0.049f), b(-7.5f, 2.5f, 1.0f);
  search.add(a);
  search.add(b);
  search.build();
  for (const octomap::point3d& p : {a, b}) {
    for (int axis = 0; axis < 3; ++axis)
      for (float sign : {-1.0f, 1.0f}) {
        octomap::point3d near = p, far = p;
        near(axis) += sign * 0.049f;
        far(axis) += sign * 0.051f;
        EXPECT_TRUE(search.anyWithin(near)) << axis << ' ' << sign;
        EXPECT_FALSE(search.anyWithin(far)) << axis << ' ' << sign;
      }
    const float d = 0.049f / std::sqrt(3.0f), e = 0.051f / std::sqrt(3.0f);  // along a diagonal
    EXPECT_TRUE(search.anyWithin(p + octomap::point3d(d, -d, d)));
    EXPECT_FALSE(search.anyWithin(p + octomap::point3d(e, -e, e)));
    EXPECT_TRUE(search.anyWithin(p));
  }
}

TEST(RadiusSearch, AgreesWithBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  octomap::Pointcloud cloud, queries;
  for (int i = 0; i < 3000; ++i) cloud.push_back(u(rng), u(rng), 0.2f * u(rng));
  for (int i = 0; i < 20000; ++i) queries.push_back(u(rng), u(rng), 0.2f * u(rng));
  eval::RadiusSearch search(0.05);
  search.add(cloud);
  search.build();
  EXPECT_EQ(search.size(), 3000u);
  const std::vector<uint8_t> one = search.anyWithin(queries, 1), four = search.anyWithin(queries, 4);
  EXPECT_EQ(one, four);
  size_t hits = 0;
  for (size_t q = 0; q < queries.size(); ++q) {
    bool brute = false;
    for (size_t i = 0; i < cloud.size() && !brute; ++i) {
      const double dx = cloud[i].x() - queries[q].x(), dy = cloud[i].y() - queries[q].y(),
                   dz = cloud[i].z() - queries[q].z();
      brute = dx * dx + dy * dy + dz * dz <= 0.05 * 0.05;
    }
    ASSERT_EQ(one[q] != 0, brute) << q;
    hits += brute;
  }
  EXPECT_GT(hits, 500u);  // the case tests both answers
  EXPECT_LT(hits, queries.size() - 500u);
}

TEST(RadiusSearch, EmptyCloudHoldsNothing) {
  eval::RadiusSearch search(0.05);
  search.build();
  EXPECT_FALSE(search.anyWithin(octomap::point3d(0, 0, 0)));
}

TEST(RadiusSearch, Contract) {
  EXPECT_THROW(eval::RadiusSearch(0.0), std::invalid_argument);
  EXPECT_THROW(eval::RadiusSearch(-1.0), std::invalid_argument);
  eval::RadiusSearch search(0.05);
  EXPECT_THROW(search.anyWithin(octomap::point3d(0, 0, 0)), std::logic_error);
  EXPECT_THROW(search.add(octomap::point3d(1e30f, 0, 0)), std::invalid_argument);
  search.add(octomap::point3d(1, 2, 3));
  search.build();
  EXPECT_THROW(search.add(octomap::point3d(1, 2, 3)), std::logic_error);
  EXPECT_THROW(search.anyWithin(octomap::Pointcloud(), 0), std::invalid_argument);
}

}  // namespace
}  // namespace cndt::test
