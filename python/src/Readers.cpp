// The scan readers: a log opened as `cndt map` opens it (open_scan_source),
// or as a KITTI sequence or PCD files, read scan by scan. A Scan's arrays
// view its own buffers (no copy) and keep it alive.
#include "Bindings.h"

#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "Arrays.h"
#include "cndt_octomap/io/KittiFormat.h"
#include "cndt_octomap/io/KittiSequence.h"
#include "cndt_octomap/io/PcdSource.h"
#include "cndt_octomap/io/PointCloudPcd.h"
#include "cndt_octomap/io/Scan.h"

namespace cndt::python {

namespace py = pybind11;

namespace {

using io::Scan;
using io::ScanSource;
using io::SourceOptions;

std::shared_ptr<Scan> readScan(const ScanSource& source, py::ssize_t i) {
  const py::ssize_t n = static_cast<py::ssize_t>(source.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw py::index_error("scan " + std::to_string(i) + " of " + std::to_string(n));
  py::gil_scoped_release released;
  // Constructed in place from the returned prvalue: the points are not copied.
  return std::shared_ptr<Scan>(new Scan(source.read(static_cast<size_t>(i))));
}

SourceOptions makeOptions(bool use_labels, const std::string& pose, const std::string& mask_folder) {
  SourceOptions o;
  o.use_labels = use_labels;
  if (pose == "identity")
    o.pose = SourceOptions::Pose::Identity;
  else if (pose != "source")
    throw py::value_error("pose " + pose + ": expected \"source\" or \"identity\"");
  o.mask_folder = mask_folder;
  return o;
}

void bindScan(py::module_& m) {
  py::class_<Scan, std::shared_ptr<Scan>>(m, "Scan", "One scan of a log, world frame (cndt::io::Scan)")
      .def_property_readonly(
          "points", [](py::object self) { return pointsView(self.cast<const Scan&>().points, self); },
          "(N, 3) float32, world frame, finite points only (a view of the scan's buffer)")
      .def_property_readonly(
          "labels",
          [](py::object self) -> py::object {
            const Scan& s = self.cast<const Scan&>();
            if (s.labels.empty()) return py::none();
            return py::array_t<uint32_t>(static_cast<py::ssize_t>(s.labels.size()), s.labels.data(), self);
          },
          "(N,) uint32 SemanticKITTI labels, or None when the source has none")
      .def_property_readonly("origin", [](const Scan& s) { return vectorArray(s.origin.x(), s.origin.y(), s.origin.z()); },
                             "Sensor origin, world frame (3,)")
      .def_property_readonly("pose", [](const Scan& s) { return matrixArray(s.T_world_sensor); },
                             "T_world_sensor (4, 4)")
      .def_readonly("source", &Scan::source, "The file the scan came from")
      .def_readonly("index", &Scan::index, "Frame index within its source")
      .def_readonly("skipped_nonfinite", &Scan::skipped_nonfinite, "NaN/Inf points dropped while reading")
      .def_property_readonly(
          "mask",
          [](py::object self) -> py::object {
            const Scan& s = self.cast<const Scan&>();
            if (s.mask.empty()) return py::none();
            return py::array_t<uint8_t>(static_cast<py::ssize_t>(s.mask.size()), s.mask.data(), self);
          },
          "(N,) uint8 per-point mask (1: score the point), or None")
      .def("__len__", [](const Scan& s) { return s.points.size(); })
      .def("__repr__", [](const Scan& s) {
        return "Scan(" + s.source + ", " + std::to_string(s.points.size()) + " points" +
               (s.labels.empty() ? "" : ", labelled") + ")";
      });
}

void bindSources(py::module_& m) {
  py::class_<ScanSource, std::shared_ptr<ScanSource>>(m, "ScanSource",
                                                      "A log of scans read one at a time (cndt::io::ScanSource)")
      .def("__len__", &ScanSource::size)
      .def("size", &ScanSource::size)
      .def("read", &readScan, py::arg("i"), "Scan i; raises InputError naming the file when it is malformed")
      .def("__getitem__", &readScan, py::arg("i"))
      .def("has_labels", &ScanSource::hasLabels)
      .def("describe", &ScanSource::describe)
      .def("__repr__", &ScanSource::describe);
  py::class_<io::KittiSequence, ScanSource, std::shared_ptr<io::KittiSequence>>(
      m, "KittiSequence", "A SemanticKITTI / KITTI odometry sequence folder (cndt::io::KittiSequence)")
      .def(py::init([](const std::string& folder, bool use_labels, const std::string& pose,
                       const std::string& mask_folder) {
             const SourceOptions o = makeOptions(use_labels, pose, mask_folder);
             py::gil_scoped_release released;
             return std::make_shared<io::KittiSequence>(folder, o);
           }),
           py::arg("folder"), py::arg("use_labels") = true, py::arg("pose") = "source", py::arg("mask_folder") = "")
      .def("lidar_pose", [](const io::KittiSequence& s, size_t i) { return matrixArray(s.lidarPose(i)); },
           py::arg("i"));
  py::class_<io::PcdSource, ScanSource, std::shared_ptr<io::PcdSource>>(
      m, "PcdSource", "A .pcd file, a folder of them, or a folder holding pcd/ (cndt::io::PcdSource)")
      .def(py::init([](const std::string& path, bool use_labels, const std::string& pose) {
             const SourceOptions o = makeOptions(use_labels, pose, "");
             py::gil_scoped_release released;
             return std::make_shared<io::PcdSource>(path, o);
           }),
           py::arg("path"), py::arg("use_labels") = true, py::arg("pose") = "source");
  m.def(
      "open_scan_source",
      [](const std::string& path, bool use_labels, const std::string& pose) {
        const SourceOptions o = makeOptions(use_labels, pose, "");
        py::gil_scoped_release released;
        return std::shared_ptr<ScanSource>(io::openScanSource(path, o));
      },
      py::arg("path"), py::arg("use_labels") = true, py::arg("pose") = "source",
      "Opens a log by what it is, as `cndt map` opens its INPUTs: a KITTI/SemanticKITTI sequence folder, PCD "
      "files, an OctoMap .graph, a log2graph log, or an x y z scan (.dat/.txt/.xyz, optionally .bz2). Raises "
      "InputError.");
}

void bindFiles(py::module_& m) {
  m.def(
      "read_kitti_bin",
      [](const std::string& path) {
        std::vector<io::KittiPoint> points;
        {
          py::gil_scoped_release released;
          points = io::readKittiBin(path);
        }
        static_assert(sizeof(io::KittiPoint) == 4 * sizeof(float), "x y z intensity, packed");
        auto* held = new std::vector<io::KittiPoint>(std::move(points));
        py::capsule owner(held, [](void* p) { delete static_cast<std::vector<io::KittiPoint>*>(p); });
        return py::array_t<float>({static_cast<py::ssize_t>(held->size()), py::ssize_t{4}},
                                  held->empty() ? nullptr : held->front().data(), owner);
      },
      py::arg("path"), "A velodyne .bin as an (N, 4) float32 array x y z intensity (sensor frame)");
  m.def(
      "read_kitti_labels",
      [](const std::string& path, long long expected_count) {
        std::vector<uint32_t> labels;
        {
          py::gil_scoped_release released;
          labels = io::readKittiLabels(path, expected_count);
        }
        return ownedArray(std::move(labels));
      },
      py::arg("path"), py::arg("expected_count") = -1, "A .label file as an (N,) uint32 array");
  m.def(
      "read_kitti_poses",
      [](const std::string& path) {
        const std::vector<Eigen::Matrix4d> poses = io::readKittiPoses(path);
        py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}, py::ssize_t{4}});
        auto v = out.mutable_unchecked<3>();
        for (size_t k = 0; k < poses.size(); ++k)
          for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) v(static_cast<py::ssize_t>(k), r, c) = poses[k](r, c);
        return out;
      },
      py::arg("path"), "poses.txt as a (K, 4, 4) float64 array (camera poses)");
  m.def(
      "write_point_cloud_pcd",
      [](const std::string& path, const py::handle& points, const py::handle& labels) {
        io::PointCloudData cloud;
        cloud.points = pointsFromArray(points);
        if (!labels.is_none()) cloud.labels = labelsFromArray(labels, cloud.points.size());
        py::gil_scoped_release released;
        io::writePointCloudPcd(path, cloud);
      },
      py::arg("path"), py::arg("points"), py::arg("labels") = py::none(),
      "Writes x y z [label] as binary PCD crash-safely (what `cndt clean` writes); raises FileError");
  m.def(
      "read_point_cloud_pcd",
      [](const std::string& path) {
        std::shared_ptr<io::PointCloudData> cloud;
        {
          py::gil_scoped_release released;
          cloud.reset(new io::PointCloudData(io::readPointCloudPcd(path)));  // in place: no copy
        }
        py::capsule owner(new std::shared_ptr<io::PointCloudData>(cloud),
                          [](void* p) { delete static_cast<std::shared_ptr<io::PointCloudData>*>(p); });
        py::object labels = py::none();
        if (!cloud->labels.empty())
          labels = py::array_t<uint32_t>(static_cast<py::ssize_t>(cloud->labels.size()), cloud->labels.data(), owner);
        return py::make_tuple(pointsView(cloud->points, owner), labels, matrixArray(cloud->viewpoint));
      },
      py::arg("path"),
      "A whole PCD cloud as (points (N, 3) float32, labels (N,) uint32 or None, viewpoint (4, 4)); raises "
      "InputError");
}

}  // namespace

void bindReaders(py::module_& m) {
  bindScan(m);
  bindSources(m);
  bindFiles(m);
}

}  // namespace cndt::python
