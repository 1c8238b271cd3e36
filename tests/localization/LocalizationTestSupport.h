#pragma once
// Simulated sequences for the localization suites: scans in the sensor
// frame with their ground-truth poses, and maps built from them in code.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::localization::test {

struct SimulatedSequence {
  std::vector<std::vector<Eigen::Vector3d>> points_sensor;
  std::vector<std::vector<uint32_t>> labels;
  std::vector<Eigen::Isometry3d> T_world_sensor;
  size_t size() const { return T_world_sensor.size(); }
};

inline SimulatedSequence simulateSequence(const sim::Scenario& scenario, size_t traversal) {
  SimulatedSequence seq;
  sim::SimulatedScan scan;
  for (size_t k = 0; k < scenario.traversals.at(traversal).scans; ++k) {
    sim::simulateScan(scenario, traversal, k, scan);
    std::vector<Eigen::Vector3d> points;
    points.reserve(scan.points.size());
    for (const Eigen::Vector4f& p : scan.points) points.emplace_back(p.head<3>().cast<double>());
    seq.points_sensor.push_back(std::move(points));
    seq.labels.push_back(scan.labels);
    seq.T_world_sensor.push_back(scan.T_world_sensor);
  }
  return seq;
}

/// A map of the whole sequence, labelled scans inserted in order.
inline std::unique_ptr<ClusteredNdtOcTree> buildMap(const SimulatedSequence& seq, UpdateMode mode,
                                                    double resolution_m = 0.6) {
  auto tree = std::make_unique<ClusteredNdtOcTree>(resolution_m);
  tree->setUpdateMode(mode);
  for (size_t k = 0; k < seq.size(); ++k) {
    const Eigen::Isometry3d& T = seq.T_world_sensor[k];
    octomap::Pointcloud cloud;
    cloud.reserve(seq.points_sensor[k].size());
    for (const Eigen::Vector3d& p : seq.points_sensor[k]) {
      const Eigen::Vector3d w = T * p;
      cloud.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
    }
    const Eigen::Vector3d o = T.translation();
    const octomap::point3d origin(static_cast<float>(o.x()), static_cast<float>(o.y()), static_cast<float>(o.z()));
    tree->insertPointCloud(cloud, seq.labels[k], origin);
  }
  return tree;
}

}  // namespace cndt::localization::test
