#include <cndt_octomap/ClusteredNdtOcTree.h>
#include <octomap/AbstractOcTree.h>

#include <cstdio>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  cndt::ClusteredNdtOcTree tree(0.5);
  octomap::Pointcloud pc;
  for (int i = 0; i < 50; ++i) pc.push_back(5.0f + 0.01f * i, 0.1f, 0.2f);
  tree.insertPointCloud(pc, std::vector<uint32_t>(pc.size(), 10u), octomap::point3d(0, 0, 0));
  const std::string path = std::string(argv[1]) + "/consumer.ot";
  tree.write(path);
  std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(path));
  auto* typed = dynamic_cast<cndt::ClusteredNdtOcTree*>(read.get());
  if (!typed || !(*typed == tree)) {
    std::printf("round trip failed\n");
    return 1;
  }
  std::printf("consumer ok: %zu nodes, %zu payload cells\n", typed->size(), typed->payloadCellCount());
  return 0;
}
