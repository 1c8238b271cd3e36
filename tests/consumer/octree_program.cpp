// A program written against octomap::OcTree's API only (the tree type
// comes from tree_type.h). It maps a synthetic room, walks, queries, prunes
// and expands the tree through OcTreeNode*, writes and reads .bt and .ot
// files, and prints what it sees. Run once on octomap::OcTree and once on
// ClusteredNdtOcTree in OctoMap mode, the two outputs must be equal.

#include <octomap/octomap.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "tree_type.h"

using octomap::OcTreeKey;
using octomap::OcTreeNode;
using octomap::point3d;

namespace {

// FNV-1a of a file's bytes, so that the output shows whether files agree.
uint64_t fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint64_t h = 1469598103934665603ull;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
    h ^= static_cast<unsigned char>(*it);
    h *= 1099511628211ull;
  }
  return h;
}

// Walls of a 6 x 4 x 2.5 m room with a box in it, seen from (x, 1, 1.2):
// one scan per pose, the near box included (it is 1.2 m from the sensor).
octomap::Pointcloud roomScan(float x) {
  octomap::Pointcloud scan;
  const point3d origin(x, 1.0f, 1.2f);
  for (int az = 0; az < 360; az += 2)
    for (int el = -40; el <= 40; el += 4) {
      const float a = static_cast<float>(az) * 0.0174533f, e = static_cast<float>(el) * 0.0174533f;
      const point3d dir(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      float best = 100.0f;
      auto plane = [&](float o, float d, float at) {
        if (std::fabs(d) > 1e-6f) {
          const float t = (at - o) / d;
          if (t > 0.0f && t < best) best = t;
        }
      };
      plane(origin.x(), dir.x(), -1.0f);
      plane(origin.x(), dir.x(), 5.0f);
      plane(origin.y(), dir.y(), -1.0f);
      plane(origin.y(), dir.y(), 3.0f);
      plane(origin.z(), dir.z(), 0.0f);
      plane(origin.z(), dir.z(), 2.5f);
      // the box: x in [x+1, x+1.4], any y, z below 1.5 (a front face)
      if (dir.x() > 1e-6f) {
        const float t = 1.0f / dir.x();
        const point3d p = origin + dir * t;
        if (t < best && p.z() < 1.5f) best = t;
      }
      scan.push_back(origin + dir * best);
    }
  return scan;
}

template <class T>
size_t countLeaves(const T& tree, bool occupied) {
  size_t n = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it) == occupied) ++n;
  return n;
}

size_t innerNodes(const Tree& tree, const OcTreeNode* node) {
  if (!tree.nodeHasChildren(node)) return 0;
  size_t n = 1;
  for (unsigned i = 0; i < 8; ++i)
    if (tree.nodeChildExists(node, i)) n += innerNodes(tree, tree.getNodeChild(node, i));
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FOLDER\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  Tree tree(0.1);
  tree.setProbHit(0.7);
  tree.setProbMiss(0.4);
  for (int i = 0; i < 4; ++i) tree.insertPointCloud(roomScan(0.5f * static_cast<float>(i)), point3d(0.5f * i, 1.0f, 1.2f));
  tree.insertPointCloud(roomScan(0.3f), point3d(0.3f, 1.0f, 1.2f), 3.0);  // maxrange 3 m
  tree.updateNode(point3d(2.0f, 1.0f, 0.5f), false);
  std::printf("map: %zu nodes, %zu leaves, %zu occupied, %zu free, %zu inner\n", tree.size(),
              tree.getNumLeafNodes(), countLeaves(tree, true), countLeaves(tree, false),
              innerNodes(tree, tree.getRoot()));
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  std::printf("extent: %.2f %.2f %.2f to %.2f %.2f %.2f\n", x0, y0, z0, x1, y1, z1);

  // Queries, and nodes passed back into the tree.
  for (const point3d& q : {point3d(1.0f, 1.0f, 1.0f), point3d(-1.0f, 1.0f, 1.0f), point3d(4.9f, 2.9f, 0.05f)}) {
    OcTreeNode* n = tree.search(q);
    if (!n) {
      std::printf("search %.1f %.1f %.1f: unknown\n", q.x(), q.y(), q.z());
      continue;
    }
    std::printf("search %.1f %.1f %.1f: %s p=%.4f children=%d\n", q.x(), q.y(), q.z(),
                tree.isNodeOccupied(n) ? "occupied" : "free", n->getOccupancy(), tree.nodeHasChildren(n) ? 1 : 0);
  }
  point3d end;
  const bool hit = tree.castRay(point3d(0.0f, 1.0f, 1.2f), point3d(1.0f, 0.1f, 0.0f), end, true, 10.0);
  std::printf("castRay: %d at %.2f %.2f %.2f\n", hit ? 1 : 0, end.x(), end.y(), end.z());

  // Expand the pruned free space in a box, through the node pointers the
  // iterator gives, then prune the tree back.
  size_t expanded = 0;
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<OcTreeNode*> pruned;
    for (auto it = tree.begin_leafs_bbx(point3d(0.0f, 0.0f, 0.5f), point3d(2.0f, 2.0f, 1.5f)),
              e = tree.end_leafs_bbx();
         it != e; ++it)
      if (it.getDepth() < tree.getTreeDepth()) pruned.push_back(&*it);
    for (OcTreeNode* n : pruned) tree.expandNode(n);
    expanded += pruned.size();
  }
  std::printf("expanded %zu nodes: %zu nodes\n", expanded, tree.size());
  std::vector<OcTreeNode*> parents;  // collected first: pruning frees what the iterator would visit
  for (auto it = tree.begin_tree(15), e = tree.end_tree(); it != e; ++it)
    if (it.getDepth() == 15 && tree.nodeHasChildren(&*it)) parents.push_back(&*it);
  size_t collapsed = 0;
  for (OcTreeNode* p : parents)
    if (tree.isNodeCollapsible(p) && tree.pruneNode(p)) ++collapsed;
  tree.prune();
  std::printf("pruned %zu by hand, then prune(): %zu nodes\n", collapsed, tree.size());

  // Files: OcTree's writeBinary thresholds and prunes the map it writes.
  const std::string bt = dir + "/map.bt", ot = dir + "/map.ot";
  tree.writeBinaryConst(dir + "/const.bt");
  std::printf("writeBinaryConst: %016llx\n", static_cast<unsigned long long>(fileHash(dir + "/const.bt")));
  if (!tree.writeBinary(bt)) return 1;
  std::printf("writeBinary: %016llx; map now %zu nodes, %zu leaves\n", static_cast<unsigned long long>(fileHash(bt)),
              tree.size(), tree.getNumLeafNodes());
  Tree from_bt(bt);
  Tree read_bt(0.5);
  if (!read_bt.readBinary(bt)) return 1;
  std::printf("Tree(map.bt): %zu nodes; readBinary: %zu nodes, resolution %.2f, equal %d\n", from_bt.size(),
              read_bt.size(), read_bt.getResolution(), read_bt == from_bt ? 1 : 0);
  if (!tree.write(ot)) return 1;
  std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(ot));
  auto* occupancy = dynamic_cast<octomap::AbstractOccupancyOcTree*>(any.get());
  if (!occupancy) return 1;
  std::printf("AbstractOcTree::read: %zu nodes, resolution %.2f, p_hit %.2f\n", occupancy->size(),
              occupancy->getResolution(), occupancy->getProbHit());
  Tree empty(0.2);
  empty.writeBinary(dir + "/empty.bt");
  Tree empty_back(dir + "/empty.bt");
  std::printf("empty: %zu nodes, equal %d\n", empty_back.size(), empty_back == empty ? 1 : 0);

  // Continue the map read back, delete a part of it.
  from_bt.insertPointCloud(roomScan(1.7f), point3d(1.7f, 1.0f, 1.2f));
  from_bt.deleteNode(point3d(4.0f, 2.0f, 1.0f), 13);
  OcTreeKey key;
  from_bt.coordToKeyChecked(point3d(0.5f, 0.5f, 1.0f), key);
  OcTreeNode* n = from_bt.search(key);
  std::printf("continued: %zu nodes, %zu leaves, key node %s\n", from_bt.size(), from_bt.getNumLeafNodes(),
              n ? (from_bt.isNodeOccupied(n) ? "occupied" : "free") : "unknown");
  return 0;
}
