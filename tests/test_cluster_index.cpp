// The union-find cluster index: path compression, union by size, exact
// member lists, id reuse independent of the order clusters died.

#include <gtest/gtest.h>

#include <algorithm>

#include "cndt_octomap/ClusterIndex.h"

namespace cndt {
namespace {

octomap::OcTreeKey key(int i) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(i), 7, 9);
}

TEST(ClusterIndex, UnionBySizeKeepsTheLargerRootAndMovesMembers) {
  ClusterIndex index;
  const uint32_t a = index.create(10, 0), b = index.create(10, 0);
  for (int i = 0; i < 3; ++i) index.addMember(a, key(i));
  for (int i = 3; i < 8; ++i) index.addMember(b, key(i));
  EXPECT_EQ(index.count(), 2u);
  const uint32_t root = index.unite(a, b);
  EXPECT_EQ(root, b);  // b is larger
  EXPECT_EQ(index.find(a), b);
  EXPECT_EQ(index.cluster(b).members.size(), 8u);
  EXPECT_TRUE(index.cluster(a).members.empty());
  EXPECT_EQ(index.count(), 1u);
  EXPECT_EQ(index.largestClusterSize(), 8u);
  ASSERT_EQ(index.absorbedIds().size(), 1u);
  EXPECT_EQ(index.absorbedIds()[0], a);
}

TEST(ClusterIndex, EqualSizesKeepTheSmallerIdWhateverTheArgumentOrder) {
  ClusterIndex x, y;
  for (ClusterIndex* index : {&x, &y}) {
    const uint32_t a = index->create(10, 0), b = index->create(10, 0);
    index->addMember(a, key(1));
    index->addMember(b, key(2));
  }
  EXPECT_EQ(x.unite(1, 2), 1u);
  EXPECT_EQ(y.unite(2, 1), 1u);
}

TEST(ClusterIndex, PathCompressionPointsEveryIdAtItsRoot) {
  ClusterIndex index;
  const uint32_t a = index.create(10, 0), b = index.create(10, 0), c = index.create(10, 0),
                 d = index.create(10, 0);
  index.addMember(a, key(1));
  index.addMember(a, key(2));
  index.addMember(b, key(3));
  index.addMember(c, key(4));
  index.addMember(c, key(5));
  index.addMember(d, key(6));
  index.unite(a, b);  // b -> a
  index.unite(c, d);  // d -> c
  EXPECT_EQ(index.unite(c, a), a);  // equal sizes: the smaller id; now d -> c -> a
  EXPECT_EQ(index.cluster(d).parent, c);
  EXPECT_EQ(index.findConst(d), a);
  EXPECT_EQ(index.cluster(d).parent, c);  // findConst leaves the forest alone
  EXPECT_EQ(index.find(d), a);
  EXPECT_EQ(index.cluster(d).parent, a);  // compressed
  EXPECT_EQ(index.cluster(a).members.size(), 6u);
}

TEST(ClusterIndex, RemovedMembersAreReallyGoneAndIdsAreReusedSmallestFirst) {
  ClusterIndex index;
  const uint32_t a = index.create(10, 0), b = index.create(18, 0), c = index.create(30, 0);
  index.addMember(a, key(1));
  index.addMember(b, key(2));
  index.addMember(c, key(3));
  EXPECT_TRUE(index.removeMember(b, key(2)));
  EXPECT_FALSE(index.removeMember(b, key(2)));
  EXPECT_TRUE(index.cluster(b).members.empty());
  index.release(c);
  index.release(b);
  EXPECT_EQ(index.count(), 1u);
  EXPECT_EQ(index.create(11, 0), b);  // smallest free id first, whatever order they died in
  EXPECT_EQ(index.create(11, 0), c);
  EXPECT_EQ(index.create(11, 0), 4u);
}

TEST(ClusterIndex, CanonicalizeFreesAbsorbedIds) {
  ClusterIndex index;
  const uint32_t a = index.create(10, 0), b = index.create(10, 0);
  index.addMember(a, key(1));
  index.addMember(b, key(2));
  index.addMember(b, key(3));
  index.unite(a, b);
  index.canonicalize();
  EXPECT_TRUE(index.absorbedIds().empty());
  EXPECT_FALSE(index.isLive(a));
  EXPECT_EQ(index.create(10, 0), a);
}

TEST(ClusterIndex, SnapshotRestoresIdsAndFreeList) {
  ClusterIndex index;
  for (int i = 0; i < 5; ++i) index.addMember(index.create(static_cast<uint16_t>(10 + i), static_cast<uint16_t>(i)), key(i));
  index.release(2);
  const auto snap = index.snapshot();
  ClusterIndex restored;
  restored.restore(snap);
  EXPECT_EQ(restored.count(), 4u);
  EXPECT_EQ(restored.cluster(4).label, 13);
  EXPECT_EQ(restored.cluster(4).instance, 3);
  EXPECT_EQ(restored.create(1, 0), 2u);  // the free id survives the round trip
  EXPECT_EQ(restored.create(1, 0), 6u);
  ClusterIndex::Snapshot bad = snap;
  bad.live.push_back(bad.live.front());
  EXPECT_THROW(restored.restore(bad), std::invalid_argument);
}

}  // namespace
}  // namespace cndt
