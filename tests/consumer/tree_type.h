#pragma once
// The one line a program written for octomap::OcTree changes to run on
// cndt::ClusteredNdtOcTree: the name of its tree type. Built twice, with and
// without CNDT_SWAPPED; both builds must print the same.

#ifdef CNDT_SWAPPED
#include <cndt_octomap/ClusteredNdtOcTree.h>

#include <string>

// ClusteredNdtOcTree in OctoMap mode, constructed as an OcTree is.
class OctoMapModeTree : public cndt::ClusteredNdtOcTree {
 public:
  explicit OctoMapModeTree(double resolution) : cndt::ClusteredNdtOcTree(resolution) {
    setUpdateMode(cndt::UpdateMode::OctoMap);
  }
  explicit OctoMapModeTree(const std::string& filename) : cndt::ClusteredNdtOcTree(filename) {}
};
using Tree = OctoMapModeTree;
#else
#include <octomap/OcTree.h>
using Tree = octomap::OcTree;
#endif
