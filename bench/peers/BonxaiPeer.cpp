// Bonxai's ProbabilisticMap (hashed blocks of voxels, log-odds occupancy,
// no per-cell statistics) behind the PeerMap interface.
#include <bonxai_map/probabilistic_map.hpp>

#include "../PeerMaps.h"

namespace cndt::bench {
namespace {

class BonxaiMap : public PeerMap {
 public:
  explicit BonxaiMap(double resolution) : map_(resolution) {}
  void stage(const FlatScan& scan) override {
    points_.clear();
    points_.reserve(scan.xyz.size() / 3);
    for (size_t i = 0; i + 2 < scan.xyz.size(); i += 3)
      points_.emplace_back(scan.xyz[i], scan.xyz[i + 1], scan.xyz[i + 2]);
    origin_ = Eigen::Vector3d(scan.origin[0], scan.origin[1], scan.origin[2]);
  }
  // The points are cut to the benchmark's range already; the maximum range
  // only has to let every one of them through as a hit.
  void insertStaged() override { map_.insertPointCloud(points_, origin_, kNoMaxRange); }

 private:
  static constexpr double kNoMaxRange = 1e9;
  Bonxai::ProbabilisticMap map_;
  std::vector<Eigen::Vector3d> points_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
};

}  // namespace

std::unique_ptr<PeerMap> makeBonxai(double resolution) { return std::make_unique<BonxaiMap>(resolution); }

}  // namespace cndt::bench
