// Writes a small ClusteredNdtOcTree map to argv[1] (setup for the linking tests).
#include <cndt_octomap/ClusteredNdtOcTree.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  cndt::ClusteredNdtOcTree tree(0.5);
  octomap::Pointcloud pc;
  for (int i = 0; i < 50; ++i) pc.push_back(5.0f + 0.01f * i, 0.1f, 0.2f);
  tree.insertPointCloud(pc, octomap::point3d(0, 0, 0));
  tree.write(argv[1]);
  std::printf("wrote %zu nodes\n", tree.size());
  return 0;
}
