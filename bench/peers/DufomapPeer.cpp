// DUFOMap's map update (UFOMap with seen-free, reflection and label layers,
// integrated with the parameters of DUFOMap's published configuration)
// behind the PeerMap interface. UFOMap needs C++20: this file is its own
// target built at that standard.
#include <ufo/map/integration/integration.hpp>
#include <ufo/map/integration/integration_parameters.hpp>
#include <ufo/map/point_cloud.hpp>
#include <ufo/map/ufomap.hpp>

#include "../PeerMaps.h"

namespace cndt::bench {
namespace {

using DufoMapType =
    ufo::Map<ufo::MapType::SEEN_FREE | ufo::MapType::REFLECTION | ufo::MapType::LABEL>;

// DUFOMap's defaults as its configuration file ships them, with the
// resolution under test. Points arrive cut to 2.5-120 m, so its own
// 0.2 m minimum range removes nothing.
ufo::IntegrationParams dufomapParams(unsigned threads) {
  ufo::IntegrationParams p;
  p.inflate_unknown = 1;
  p.inflate_unknown_compensation = true;
  p.inflate_hits_dist = 0.2f;
  p.ray_passthrough_hits = false;
  p.down_sampling_method = ufo::DownSamplingMethod::CENTER;
  p.min_range = 0.2f;
  p.max_range = -1.f;
  p.only_valid = false;
  p.hit_depth = 0;
  p.miss_depth = 0;
  p.ray_casting_depth = 0;
  p.ray_casting_method = ufo::RayCastingMethod::PROPER;
  p.simple_ray_casting_factor = 1.0f;
  // One thread: its serial path. Otherwise its own choice of thread count
  // (8 per hardware thread when given 0).
  p.parallel = threads > 1;
  p.num_threads = threads > 1 ? 8 * static_cast<size_t>(threads) : 1;
  return p;
}

class DufomapMap : public PeerMap {
 public:
  DufomapMap(double resolution, unsigned threads)
      : map_(static_cast<ufo::node_size_t>(resolution), kLevels), params_(dufomapParams(threads)) {
    // As DUFOMap's own program does: reserved address space is not resident
    // until used, so this changes time (no regrowth), not peak RSS.
    map_.reserve(100'000'000);
  }
  void stage(const FlatScan& scan) override {
    cloud_.clear();
    cloud_.reserve(scan.xyz.size() / 3);
    for (size_t i = 0; i + 2 < scan.xyz.size(); i += 3)
      cloud_.emplace_back(ufo::Point(scan.xyz[i], scan.xyz[i + 1], scan.xyz[i + 2]));
    origin_ = ufo::Point(scan.origin[0], scan.origin[1], scan.origin[2]);
  }
  // Like DUFOMap's program: no propagation per scan, once at the end.
  void insertStaged() override { ufo::insertPointCloud(map_, cloud_, origin_, params_, false); }
  void finish() override { map_.propagateModified(); }

 private:
  static constexpr ufo::depth_t kLevels = 20;
  DufoMapType map_;
  ufo::IntegrationParams params_;
  ufo::PointCloud cloud_;
  ufo::Point origin_;
};

}  // namespace

std::unique_ptr<PeerMap> makeDufomap(double resolution, unsigned threads) {
  return std::make_unique<DufomapMap>(resolution, threads);
}

}  // namespace cndt::bench
