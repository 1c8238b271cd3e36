// Pose refinement while mapping (what `cndt clean` and `cndt map
// --refine-poses` do before each insert): the scan registered against the
// map, the correction carried to the next scan.
#include "Bindings.h"

#include <memory>

#include "Arrays.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/registration/PoseRefiner.h"

namespace cndt::python {

namespace py = pybind11;
using namespace cndt::registration;

void bindRegistration(py::module_& m) {
  py::class_<ScanMatchSettings>(m, "ScanMatchSettings", "Settings of the scan-to-map NDT registration")
      .def(py::init<>())
      .def_readwrite("voxel_m", &ScanMatchSettings::voxel_m)
      .def_readwrite("min_range_m", &ScanMatchSettings::min_range_m)
      .def_readwrite("max_range_m", &ScanMatchSettings::max_range_m)
      .def_readwrite("coarse_inflation_m", &ScanMatchSettings::coarse_inflation_m)
      .def_readwrite("fine_inflation_m", &ScanMatchSettings::fine_inflation_m)
      .def_readwrite("levels", &ScanMatchSettings::levels)
      .def_readwrite("iterations_per_level", &ScanMatchSettings::iterations_per_level)
      .def_readwrite("tolerance_m", &ScanMatchSettings::tolerance_m)
      .def_readwrite("tolerance_rad", &ScanMatchSettings::tolerance_rad)
      .def_readwrite("max_step_m", &ScanMatchSettings::max_step_m)
      .def_readwrite("max_step_rad", &ScanMatchSettings::max_step_rad)
      .def_readwrite("min_matched_centroids", &ScanMatchSettings::min_matched_centroids)
      .def_readwrite("threads", &ScanMatchSettings::threads)
      .def("validate", &ScanMatchSettings::validate)
      .def_static("for_map", &ScanMatchSettings::forMap, py::arg("map"),
                  "The defaults with the map's range limits (capped at 80 m) and thread count (what `cndt clean` uses)");
  py::class_<ScanMatchResult>(m, "ScanMatchResult", "What registering one scan found")
      .def_property_readonly("correction", [](const ScanMatchResult& r) { return matrixArray(r.correction); })
      .def_readonly("accepted", &ScanMatchResult::accepted)
      .def_readonly("centroids", &ScanMatchResult::centroids)
      .def_readonly("matched_centroids", &ScanMatchResult::matched_centroids)
      .def_readonly("iterations", &ScanMatchResult::iterations)
      .def_readonly("step_m", &ScanMatchResult::step_m)
      .def_readonly("step_rad", &ScanMatchResult::step_rad)
      .def_readonly("score", &ScanMatchResult::score);
  py::class_<PoseRefiner>(m, "PoseRefiner",
                          "Registers each scan against the map built so far before it is inserted "
                          "(cndt::registration::PoseRefiner)")
      .def(py::init<const ScanMatchSettings&>(), py::arg("settings") = ScanMatchSettings{})
      .def(
          "refine",
          [](PoseRefiner& r, const ClusteredNdtOcTree& map, const py::handle& points, const py::handle& origin,
             const py::handle& pose) {
            auto cloud = std::make_shared<octomap::Pointcloud>(pointsFromArray(points));
            octomap::point3d o = pointFromObject(origin);
            Eigen::Isometry3d T = isometryFromArray(pose);
            ScanCorrection c;
            {
              py::gil_scoped_release released;
              c = r.refine(map, *cloud, o, T);
            }
            py::capsule owner(new std::shared_ptr<octomap::Pointcloud>(cloud),
                              [](void* p) { delete static_cast<std::shared_ptr<octomap::Pointcloud>*>(p); });
            return py::make_tuple(pointsView(*cloud, owner), vectorArray(o.x(), o.y(), o.z()), matrixArray(T),
                                  c.match);
          },
          py::arg("map"), py::arg("points"), py::arg("origin"), py::arg("pose"),
          "Registers the scan (world frame) against `map`; returns (points, origin, pose, ScanMatchResult) moved "
          "by the correction, to insert next. The GIL is released.")
      .def_property_readonly("correction", [](const PoseRefiner& r) { return matrixArray(r.correction()); },
                             "The correction carried to the next scan (4, 4)")
      .def("scans_refined", &PoseRefiner::scansRefined)
      .def("scans_rejected", &PoseRefiner::scansRejected);
}

}  // namespace cndt::python
