// Reads argv[1] through octomap::AbstractOcTree::read only. This program
// names no symbol of cndt_octomap: whether the tree type is known depends
// on how the library was linked (the point of the test). Exit 0 when the
// map comes back as a non-empty ClusteredNdtOcTree, 1 when the factory did
// not know the type, 2 on other errors.
#include <octomap/AbstractOcTree.h>

#include <cstdio>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::unique_ptr<octomap::AbstractOcTree> tree;
  try {
    tree.reset(octomap::AbstractOcTree::read(argv[1]));
  } catch (const std::exception& e) {
    std::printf("read threw: %s\n", e.what());
    return 2;
  }
  if (!tree) {
    std::printf("the factory does not know the tree type\n");
    return 1;
  }
  std::printf("read a %s with %zu nodes\n", tree->getTreeType().c_str(), tree->size());
  return tree->getTreeType() == "ClusteredNdtOcTree" && tree->size() > 0 ? 0 : 2;
}
