// Choosing the free-side clamp by measurement: on simulated
// dense traffic (high-dynamic preset) with exact ground truth, for each
// clamp and NDT mode:
//   arrival   share of the points of moving objects in each scan that land in
//             occupied cells once the scan is in (are current objects mapped?)
//   trails    occupied moving-class cells outside every moving object's
//             current box, per scan (what moving objects leave behind)
//   static    share of the scan's static points in occupied cells
//   memory    nodes and memoryUsage() at the end
//
//   build/bench/bench_free_clamp [--scans N] [--azimuth N] [--resolution R]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/sim/GroundTruth.h"
#include "cndt_octomap/sim/Scenario.h"

namespace {

struct Row {
  double arrival = 0, trails = 0, statics = 0, ms = 0;
  size_t nodes = 0, memory = 0;
};

Row run(const cndt::sim::Scenario& sc, const cndt::sim::GroundTruth& truth, cndt::UpdateMode mode,
        double clamp_min, double res) {
  cndt::ClusteredNdtOcTree tree(res);
  tree.setUpdateMode(mode);
  cndt::NdtSensorModel model = cndt::NdtSensorModel::kitti();  // cndt map's range limits
  model.clamp_min_log_odds = clamp_min;
  tree.setSensorModel(model);
  cndt::sim::SimulatedScan scan;
  Row row;
  size_t scans = sc.traversals[0].scans;
  size_t moving_points = 0, moving_mapped = 0, static_points = 0, static_mapped = 0, trail_sum = 0;
  std::vector<const cndt::sim::BoxRecord*> moving_boxes;
  size_t box_cursor = 0;
  for (size_t i = 0; i < scans; ++i) {
    cndt::sim::simulateScan(sc, 0, i, scan);
    octomap::Pointcloud pc;
    pc.reserve(scan.points.size());
    for (const auto& p : scan.points) {
      const Eigen::Vector3d w = scan.T_world_sensor * Eigen::Vector3d(p.x(), p.y(), p.z());
      pc.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
    }
    const Eigen::Vector3d o = scan.T_world_sensor.translation();
    const auto t0 = std::chrono::steady_clock::now();
    tree.insertPointCloud(pc, scan.labels, octomap::point3d(static_cast<float>(o.x()), static_cast<float>(o.y()),
                                                            static_cast<float>(o.z())));
    row.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    for (size_t k = 0; k < pc.size(); ++k) {
      const double r = (Eigen::Vector3d(pc[k].x(), pc[k].y(), pc[k].z()) - o).norm();
      if (r < 2.5 || r > 120.0) continue;
      const auto* node = tree.search(pc[k]);
      const bool occupied = node && tree.isNodeOccupied(node);
      if (cndt::isMovingClass(cndt::labelClass(scan.labels[k]))) {
        ++moving_points;
        moving_mapped += occupied;
      } else if (cndt::labelClass(scan.labels[k]) >= 40 && cndt::labelClass(scan.labels[k]) < 100) {
        ++static_points;
        static_mapped += occupied;
      }
    }
    // Moving boxes of this scan.
    moving_boxes.clear();
    while (box_cursor < truth.boxes.size() && truth.boxes[box_cursor].scan < static_cast<long>(i)) ++box_cursor;
    for (size_t b = box_cursor; b < truth.boxes.size() && truth.boxes[b].scan == static_cast<long>(i); ++b) {
      const auto* obj = truth.findObject(truth.boxes[b].instance);
      if (obj && obj->motion == cndt::sim::ObjectMotion::Moving) moving_boxes.push_back(&truth.boxes[b]);
    }
    size_t trails = 0;
    for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
      if (!it->hasPayload() || !tree.isNodeOccupied(*it) || !cndt::isMovingClass(it->getLabel())) continue;
      const octomap::point3d c = it.getCoordinate();
      bool inside = false;
      for (const auto* box : moving_boxes) inside = inside || box->contains(Eigen::Vector3d(c.x(), c.y(), c.z()), res);
      trails += !inside;
    }
    trail_sum += trails;
  }
  row.arrival = moving_points ? double(moving_mapped) / moving_points : 0;
  row.statics = static_points ? double(static_mapped) / static_points : 0;
  row.trails = double(trail_sum) / scans;
  row.ms /= scans;
  row.nodes = tree.size();
  row.memory = tree.memoryUsage();
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  size_t scans = 100;
  int azimuth = 2000;
  double res = 0.6;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--scans") scans = std::strtoul(argv[i + 1], nullptr, 10);
    else if (a == "--azimuth") azimuth = std::atoi(argv[i + 1]);
    else if (a == "--resolution") res = std::atof(argv[i + 1]);
  }
  cndt::sim::Scenario sc = cndt::sim::makeScenario("high-dynamic", 1, scans);
  sc.lidar.azimuth_steps = azimuth;
  const cndt::sim::GroundTruth truth = cndt::sim::groundTruth(sc, 0);
  std::printf("## Free-side clamp on the high-dynamic preset (%zu scans, %.1f m)\n\n", sc.traversals[0].scans, res);
  std::printf("| mode | clamp min | moving points mapped | trail cells / scan | static points mapped | nodes | memory MB | ms/scan |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (auto mode : {cndt::UpdateMode::NdtOm, cndt::UpdateMode::ClusteredNdtOm}) {
    for (double clamp : {-2.0, -5.0, -10.0, -20.0, -40.0, -255.0}) {
      const Row r = run(sc, truth, mode, clamp, res);
      std::printf("| %s | %.0f | %.3f | %.1f | %.3f | %zu | %.2f | %.1f |\n", cndt::toString(mode), clamp,
                  r.arrival, r.trails, r.statics, r.nodes, r.memory / 1e6, r.ms);
      std::fflush(stdout);
    }
  }
  return 0;
}
