// The simulator's presets: a scenario made from a preset and a seed, its
// scans simulated one at a time (world frame, ready for the map), or the
// whole scenario written as SemanticKITTI sequences (what `cndt sim` does).
#include "Bindings.h"

#include <pybind11/stl.h>

#include <memory>

#include "Arrays.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::python {

namespace py = pybind11;

namespace {

using sim::Scenario;

const sim::Traversal& traversalAt(const Scenario& s, size_t t) {
  if (t >= s.traversals.size())
    throw py::index_error("traversal " + std::to_string(t) + " of " + std::to_string(s.traversals.size()));
  return s.traversals[t];
}

// One simulated sweep, points moved into the world frame (double precision,
// then float as the map takes them).
struct WorldScan {
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  std::vector<float> intensity;
  Eigen::Isometry3d T_world_sensor = Eigen::Isometry3d::Identity();
  double time_s = 0.0;
};

std::shared_ptr<WorldScan> simulate(const Scenario& s, size_t t, size_t k) {
  const sim::Traversal& tr = traversalAt(s, t);
  if (k >= tr.scans) throw py::index_error("scan " + std::to_string(k) + " of " + std::to_string(tr.scans));
  auto out = std::make_shared<WorldScan>();
  py::gil_scoped_release released;
  sim::SimulatedScan scan = sim::simulateScan(s, t, k);
  out->points.reserve(scan.points.size());
  out->intensity.reserve(scan.points.size());
  for (const Eigen::Vector4f& p : scan.points) {
    const Eigen::Vector3d w = scan.T_world_sensor * p.head<3>().cast<double>();
    out->points.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
    out->intensity.push_back(p[3]);
  }
  out->labels = std::move(scan.labels);
  out->T_world_sensor = scan.T_world_sensor;
  out->time_s = scan.time_s;
  return out;
}

}  // namespace

void bindSimulator(py::module_& m) {
  m.def("scenario_presets", &sim::scenarioPresets, "The preset names (tiny, high-dynamic, low-dynamic, lifelong, ...)");
  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario",
                                                  "A generated world and the routes driven through it (cndt::sim::Scenario)")
      .def_readonly("preset", &Scenario::preset)
      .def_readonly("seed", &Scenario::seed)
      .def_property_readonly("traversal_count", [](const Scenario& s) { return s.traversals.size(); })
      .def("sequence", [](const Scenario& s, size_t t) { return traversalAt(s, t).sequence; }, py::arg("traversal"),
           "The traversal's sequence name (\"00\", \"01\", ...)")
      .def("scan_count", [](const Scenario& s, size_t t) { return traversalAt(s, t).scans; }, py::arg("traversal"))
      .def(
          "ground_truth_poses",
          [](const Scenario& s, size_t t) {
            traversalAt(s, t);
            py::list out;
            for (const Eigen::Isometry3d& T : sim::groundTruthSensorPoses(s, t)) out.append(matrixArray(T));
            return out;
          },
          py::arg("traversal"), "T_world_sensor of every scan, as the sensor truly was")
      .def("__repr__", [](const Scenario& s) {
        return "Scenario(preset=" + s.preset + ", seed=" + std::to_string(s.seed) + ", traversals=" +
               std::to_string(s.traversals.size()) + ")";
      });
  m.def(
      "make_scenario",
      [](const std::string& preset, uint64_t seed, size_t scans) {
        py::gil_scoped_release released;
        return std::make_shared<Scenario>(sim::makeScenario(preset, seed, scans));
      },
      py::arg("preset"), py::arg("seed") = 1, py::arg("scans_per_traversal") = 0,
      "Generates a preset (ValueError names the valid ones); scans_per_traversal 0: the preset's own");

  py::class_<WorldScan, std::shared_ptr<WorldScan>>(m, "SimulatedScan", "One simulated sweep, world frame")
      .def_property_readonly("points", [](py::object self) { return pointsView(self.cast<const WorldScan&>().points, self); },
                             "(N, 3) float32, world frame")
      .def_property_readonly(
          "labels",
          [](py::object self) {
            const WorldScan& s = self.cast<const WorldScan&>();
            return py::array_t<uint32_t>(static_cast<py::ssize_t>(s.labels.size()), s.labels.data(), self);
          },
          "(N,) uint32, SemanticKITTI encoding")
      .def_property_readonly(
          "intensity",
          [](py::object self) {
            const WorldScan& s = self.cast<const WorldScan&>();
            return py::array_t<float>(static_cast<py::ssize_t>(s.intensity.size()), s.intensity.data(), self);
          })
      .def_property_readonly("pose", [](const WorldScan& s) { return matrixArray(s.T_world_sensor); }, "T_world_sensor (4, 4)")
      .def_property_readonly("origin", [](const WorldScan& s) {
        const Eigen::Vector3d o = s.T_world_sensor.translation();
        return vectorArray(o.x(), o.y(), o.z());
      })
      .def_readonly("time_s", &WorldScan::time_s)
      .def("__len__", [](const WorldScan& s) { return s.points.size(); });
  m.def("simulate_scan", &simulate, py::arg("scenario"), py::arg("traversal"), py::arg("scan"),
        "Scan `scan` of `traversal`, deterministic (any scan on its own, in any order); the GIL is released");
  m.def(
      "write_scenario",
      [](const Scenario& s, const std::string& out_dir) {
        py::gil_scoped_release released;
        sim::writeScenario(s, out_dir);
      },
      py::arg("scenario"), py::arg("out_dir"),
      "Writes out_dir/sequences/NN/... (velodyne, labels, poses, calib, ground truth) as `cndt sim` does; raises "
      "FileError");
}

}  // namespace cndt::python
