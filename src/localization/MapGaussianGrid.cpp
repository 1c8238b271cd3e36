#include "cndt_octomap/localization/MapGaussianGrid.h"

#include <algorithm>
#include <stdexcept>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::localization {

MapGaussianGrid::MapGaussianGrid(const ClusteredNdtOcTree& map)
    : resolution_(map.getResolution()),
      inverse_resolution_(1.0 / map.getResolution()),
      eigenvalue_ratio_(map.getSensorModel().eigenvalue_ratio) {
  std::vector<std::pair<uint64_t, Gaussian>> keyed;
  const unsigned depth = map.getTreeDepth();
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) {
    // Only leaves with a payload carry a Gaussian, and pruning never
    // collapses those: every such leaf is a finest-level cell.
    if (it.getDepth() != depth || !it->hasGaussian() || !map.isNodeOccupied(*it)) continue;
    Gaussian g;
    g.mean = it->getMean();
    g.covariance = it->getCovariance();
    if (!g.mean.allFinite() || !regularizeCovariance(g.covariance, eigenvalue_ratio_)) continue;
    keyed.emplace_back(pack(it.getKey()), g);
  }
  buildTable(keyed);
}

MapGaussianGrid::MapGaussianGrid(double resolution_m, const std::vector<Gaussian>& cells, double eigenvalue_ratio)
    : resolution_(resolution_m), inverse_resolution_(1.0 / resolution_m), eigenvalue_ratio_(eigenvalue_ratio) {
  if (!(resolution_m > 0.0)) throw std::invalid_argument("MapGaussianGrid: resolution_m must be positive");
  std::vector<std::pair<uint64_t, Gaussian>> keyed;
  keyed.reserve(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    uint64_t key;
    if (packedKey(cells[i].mean, key)) keyed.emplace_back(key, cells[i]);
  }
  // The last of equal keys wins: keep input order among equals, then drop
  // all but the last of each run.
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<uint64_t, Gaussian>> unique;
  unique.reserve(keyed.size());
  for (size_t i = 0; i < keyed.size(); ++i)
    if (i + 1 == keyed.size() || keyed[i + 1].first != keyed[i].first) unique.push_back(keyed[i]);
  buildTable(unique);
}

void MapGaussianGrid::buildTable(std::vector<std::pair<uint64_t, Gaussian>>& keyed) {
  // Cells in key order, so that the layout does not depend on the order in
  // which the tree was traversed.
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  cells_.clear();
  cells_.reserve(keyed.size());
  // Load factor <= 1/2.
  size_t capacity = 16;
  int bits = 4;
  while (capacity < 2 * keyed.size()) {
    capacity *= 2;
    ++bits;
  }
  slots_.assign(capacity, Slot{kEmpty, 0, CompactGaussian{}});
  mask_ = capacity - 1;
  shift_ = 64 - bits;
  for (const auto& [key, gaussian] : keyed) {
    const uint32_t index = static_cast<uint32_t>(cells_.size());
    cells_.push_back(gaussian);
    size_t i = slotOf(key);
    while (slots_[i].key != kEmpty) i = (i + 1) & mask_;
    const Eigen::Matrix3d& S = gaussian.covariance;
    const Eigen::Vector3d& m = gaussian.mean;
    CompactGaussian compact{{static_cast<float>(m.x()), static_cast<float>(m.y()), static_cast<float>(m.z())},
                            {static_cast<float>(S(0, 0)), static_cast<float>(S(0, 1)), static_cast<float>(S(0, 2)),
                             static_cast<float>(S(1, 1)), static_cast<float>(S(1, 2)), static_cast<float>(S(2, 2))}};
    slots_[i] = Slot{key, index, compact};
  }
}

size_t MapGaussianGrid::memoryUsage() const {
  return sizeof(*this) + cells_.capacity() * sizeof(Gaussian) + slots_.capacity() * sizeof(Slot);
}

}  // namespace cndt::localization
