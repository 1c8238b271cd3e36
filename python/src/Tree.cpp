// ClusteredNdtOcTree: construction, files, settings, the update.
// Long calls (file reads and writes, the update) release the GIL, so other
// Python threads run while the tree works; the tree itself must not be used
// from two threads at once, as in C++.
#include "Bindings.h"

#include <pybind11/stl.h>

#include <memory>
#include <sstream>

#include "Arrays.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::python {

namespace py = pybind11;

namespace {

using Tree = ClusteredNdtOcTree;

void insert(Tree& tree, const py::handle& points, const py::handle& origin, const py::handle& labels,
            double max_range) {
  const octomap::Pointcloud cloud = pointsFromArray(points);
  const octomap::point3d sensor = pointFromObject(origin);
  if (labels.is_none()) {
    py::gil_scoped_release released;
    tree.insertPointCloud(cloud, sensor, max_range);
    return;
  }
  const std::vector<uint32_t> label_values = labelsFromArray(labels, cloud.size());
  py::gil_scoped_release released;
  tree.insertPointCloud(cloud, label_values, sensor, max_range);
}

void bindFiles(py::class_<Tree>& c) {
  c.def_static(
       "from_file",
       [](const std::string& path) {
         py::gil_scoped_release released;
         return std::make_unique<Tree>(path);
       },
       py::arg("path"),
       "Loads a map file: a native .ot (mode, settings, payloads, clusters as saved), an OctoMap .bt or an "
       "octomap::OcTree .ot (occupancy only, loaded in OctoMap mode). Raises FileError or MapFormatError.")
      .def(
          "write",
          [](const Tree& t, const std::string& path) {
            py::gil_scoped_release released;
            t.write(path);
          },
          py::arg("path"), "Writes the native .ot crash-safely (temporary file + rename); raises FileError")
      .def(
          "to_bytes",
          [](const Tree& t) {
            std::ostringstream s;
            {
              py::gil_scoped_release released;
              t.write(s);
            }
            return py::bytes(s.str());
          },
          "The native .ot as bytes (what write() puts in a file)")
      .def_static(
          "from_bytes",
          [](const py::bytes& data) {
            std::istringstream s{std::string(data)};
            py::gil_scoped_release released;
            return readClusteredNdtOcTree(s, "bytes");
          },
          py::arg("data"), "A map from native .ot bytes; raises MapFormatError")
      .def(
          "write_binary",
          [](Tree& t, const std::string& path) {
            py::gil_scoped_release released;
            t.writeBinary(path);
          },
          py::arg("path"),
          "The .bt OcTree::writeBinary writes; in OctoMap mode it then thresholds and prunes this map as "
          "OcTree's does. Raises FileError")
      .def(
          "write_binary_const",
          [](const Tree& t, const std::string& path) {
            py::gil_scoped_release released;
            t.writeBinaryConst(path);
          },
          py::arg("path"), "The .bt of the tree as it is; never modifies the map. Raises FileError")
      .def(
          "read_binary",
          [](Tree& t, const std::string& path) {
            py::gil_scoped_release released;
            t.readBinary(path);
          },
          py::arg("path"),
          "Reads a .bt as OcTree::readBinary does (occupancy only); raises FileError or MapFormatError and then "
          "leaves the map as it was");
}

void bindSettingsAccess(py::class_<Tree>& c) {
  c.def_property("update_mode", &Tree::getUpdateMode, &Tree::setUpdateMode, "The update model (UpdateMode)")
      .def("set_update_mode", &Tree::setUpdateMode, py::arg("mode"))
      .def_property(
          "sensor_model", [](const Tree& t) { return t.getSensorModel(); }, &Tree::setSensorModel,
          "A copy of the sensor model; assign a changed one back (ValueError when out of range)")
      .def("set_sensor_model", &Tree::setSensorModel, py::arg("model"))
      .def_property(
          "clustering_settings", [](const Tree& t) { return t.getClusteringSettings(); },
          &Tree::setClusteringSettings,
          "A copy of the clustering settings; assign changed ones back (ValueError when out of range)")
      .def("set_clustering_settings", &Tree::setClusteringSettings, py::arg("settings"))
      .def_property("thread_count", &Tree::getThreadCount, &Tree::setThreadCount,
                    "Threads of insert_point_cloud (>= 1); results do not depend on it")
      .def("set_thread_count", &Tree::setThreadCount, py::arg("threads"),
           "Threads of insert_point_cloud (>= 1); not saved; results do not depend on it")
      // OctoMap mode's own parameters, on the tree as in OcTree.
      .def_property("octomap_prob_hit", &Tree::getProbHit, &Tree::setProbHit, "OctoMap mode: p_hit (0.7)")
      .def_property("octomap_prob_miss", &Tree::getProbMiss, &Tree::setProbMiss, "OctoMap mode: p_miss (0.4)")
      .def_property("octomap_occupancy_threshold", &Tree::getOccupancyThres, &Tree::setOccupancyThres,
                    "Occupancy threshold of every mode (0.5)")
      .def_property("octomap_clamping_min", &Tree::getClampingThresMin, &Tree::setClampingThresMin,
                    "OctoMap mode: lower clamp (probability, 0.1192)")
      .def_property("octomap_clamping_max", &Tree::getClampingThresMax, &Tree::setClampingThresMax,
                    "OctoMap mode: upper clamp (probability, 0.971)");
}

void bindSummary(py::class_<Tree>& c) {
  c.def_property_readonly("resolution", &Tree::getResolution, "Edge of the finest cell (m)")
      .def_property_readonly("tree_type", &Tree::getTreeType)
      .def("last_scan_stats", &Tree::lastScanStats, "What the last insert_point_cloud did (a copy)")
      .def_property_readonly("scan_count", &Tree::scanCount, "Scans inserted since the map was created")
      .def("memory_usage", &Tree::memoryUsage, "Bytes of nodes, payloads and indices (memoryUsage())")
      .def("size", &Tree::size, "Nodes in the tree")
      .def("num_leaf_nodes", &Tree::getNumLeafNodes)
      .def("payload_cell_count", &Tree::payloadCellCount, "Cells that hold a payload (Gaussian, labels, cluster)")
      .def("cluster_count", [](const Tree& t) { return t.clusters().count(); }, "Live clusters")
      .def("largest_cluster_size", [](const Tree& t) { return t.clusters().largestClusterSize(); })
      .def(
          "bounding_box",
          [](const Tree& t) {
            double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
            t.getMetricMin(x0, y0, z0);
            t.getMetricMax(x1, y1, z1);
            return py::make_tuple(vectorArray(x0, y0, z0), vectorArray(x1, y1, z1));
          },
          "(min, max) corners of the known cells (getMetricMin/Max), each a (3,) array; zeros for an empty map")
      .def("clear", &Tree::clear)
      .def("__eq__", [](const Tree& a, const Tree& b) { return a == b; },
           "Same nodes, payloads, mode, settings and clusters")
      .def("__copy__", [](const Tree& t) { return std::make_unique<Tree>(t); })
      .def("__deepcopy__", [](const Tree& t, py::dict) { return std::make_unique<Tree>(t); }, py::arg("memo"))
      .def("__repr__", [](const Tree& t) {
        std::ostringstream o;
        o << "ClusteredNdtOcTree(resolution=" << t.getResolution() << ", mode=" << toString(t.getUpdateMode())
          << ", nodes=" << t.size() << ", scans=" << t.scanCount() << ")";
        return o.str();
      });
}

}  // namespace

void bindTree(py::module_& m) {
  py::class_<Tree> c(m, "ClusteredNdtOcTree",
                     "The Clustered NDT Occupancy Map (cndt::ClusteredNdtOcTree): an octomap::OcTree that runs "
                     "OctoMap's update, NDT-OM or C-NDT-OM.");
  c.def(py::init<double>(), py::arg("resolution"),
        "An empty map; update mode ClusteredNdtOm, default settings (NdtSensorModel(): no range limits)");
  c.def(
      "insert_point_cloud",
      [](Tree& t, const py::handle& points, const py::handle& origin, const py::handle& labels, double max_range) {
        insert(t, points, origin, labels, max_range);
      },
      py::arg("points"), py::arg("origin"), py::arg("labels") = py::none(), py::arg("max_range") = -1.0,
      "Inserts one scan: points (N, 3) in the world frame, the sensor origin (3,), optional labels (N,) "
      "uint32 (SemanticKITTI: class | instance << 16; None: an unlabelled NDT-OM update as OcTree's "
      "signature). max_range > 0 overrides the sensor model's maximum range. The GIL is released while the "
      "map updates.");
  bindFiles(c);
  bindSettingsAccess(c);
  bindSummary(c);
}

}  // namespace cndt::python
