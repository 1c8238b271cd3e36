// Queries of a map: the occupied cells as one structured array, a cell by
// coordinate, and the keep/remove decision for points (the library's
// classifyPoints, the decision of `cndt clean`).
#include "Bindings.h"

#include <pybind11/numpy.h>

#include <Eigen/Core>
#include <sstream>
#include <vector>

#include "Arrays.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/eval/PointClassification.h"

namespace cndt::python {

namespace py = pybind11;

namespace {

using Tree = ClusteredNdtOcTree;

/// One row of occupied_cells().
struct CellRecord {
  double centre[3];
  double size;
  double mean[3];
  double covariance[3][3];
  uint32_t label;  // class | instance << 16
  uint32_t cluster_id;
  float membership;
  float occupancy;
  float point_count;
  bool has_gaussian;
};

/// What search() finds.
struct CellInfo {
  Eigen::Vector3d centre;
  double log_odds = 0.0;
  double occupancy = 0.0;
  bool occupied = false;
  bool has_payload = false;
  bool has_gaussian = false;
  uint32_t label = 0;
  uint32_t cluster_id = 0;
  float membership = 0.f;
  float point_count = 0.f;
  float hits = 0.f;
  float passes = 0.f;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

uint32_t encodedLabel(const ClusteredNdtOcTreeNode& n) {
  return static_cast<uint32_t>(n.getLabel()) | (static_cast<uint32_t>(n.getInstance()) << 16);
}

void fillRecord(CellRecord& r, const Tree::leaf_iterator& it) {
  const ClusteredNdtOcTreeNode& n = *it;
  const octomap::point3d c = it.getCoordinate();
  r.centre[0] = c.x();
  r.centre[1] = c.y();
  r.centre[2] = c.z();
  r.size = it.getSize();
  r.point_count = n.getPointCount();
  const Eigen::Vector3d mean =
      r.point_count > 0.f ? n.getMean() : Eigen::Vector3d(r.centre[0], r.centre[1], r.centre[2]);
  const Eigen::Matrix3d cov = n.hasPayload() ? n.getCovariance() : Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    r.mean[i] = mean[i];
    for (int j = 0; j < 3; ++j) r.covariance[i][j] = cov(i, j);
  }
  r.label = encodedLabel(n);
  r.cluster_id = n.getClusterId();
  r.membership = n.getMembership();
  r.occupancy = static_cast<float>(n.getOccupancy());
  r.has_gaussian = n.hasGaussian();
}

py::array occupiedCells(const Tree& tree) {
  std::vector<CellRecord> cells;
  {
    py::gil_scoped_release released;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      if (!tree.isNodeOccupied(*it)) continue;
      cells.emplace_back();
      fillRecord(cells.back(), it);
    }
  }
  return ownedArray(std::move(cells));
}

py::object search(const Tree& tree, const py::handle& xyz) {
  const octomap::point3d p = pointFromObject(xyz, "xyz");
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(p, key)) return py::none();
  const ClusteredNdtOcTreeNode* n = tree.search(key);
  if (!n) return py::none();
  CellInfo c;
  const octomap::point3d centre = tree.keyToCoord(key);
  c.centre = Eigen::Vector3d(centre.x(), centre.y(), centre.z());
  c.log_odds = n->getLogOdds();
  c.occupancy = n->getOccupancy();
  c.occupied = tree.isNodeOccupied(n);
  c.has_payload = n->hasPayload();
  c.has_gaussian = n->hasGaussian();
  c.label = encodedLabel(*n);
  c.cluster_id = n->getClusterId();
  c.membership = n->getMembership();
  c.point_count = n->getPointCount();
  c.hits = n->getHitCount();
  c.passes = n->getPassCount();
  if (n->hasPayload()) {
    c.mean = n->getMean();
    c.covariance = n->getCovariance();
  }
  return py::cast(c);
}

// 1 kept, 0 removed (as classifyPoints), 2 removed because no cell holds
// the point: space the map never observed.
constexpr uint8_t kRemoved = 0, kKept = 1, kUnknown = 2;

py::array_t<uint8_t> classify(const Tree& tree, const py::handle& points, const eval::ClassifySettings& settings) {
  const octomap::Pointcloud cloud = pointsFromArray(points);
  std::vector<uint8_t> out;
  {
    py::gil_scoped_release released;
    out = eval::classifyPoints(tree, cloud, settings);
    for (size_t i = 0; i < out.size(); ++i)
      if (out[i] == 0 && !tree.search(cloud[i])) out[i] = kUnknown;
  }
  return ownedArray(std::move(out));
}

void bindCellInfo(py::module_& m) {
  py::class_<CellInfo>(m, "Cell", "A map cell found by ClusteredNdtOcTree.search()")
      .def_property_readonly("centre", [](const CellInfo& c) { return vectorArray(c.centre.x(), c.centre.y(), c.centre.z()); },
                             "Centre of the finest cell that holds the point")
      .def_readonly("log_odds", &CellInfo::log_odds)
      .def_readonly("occupancy", &CellInfo::occupancy, "Occupancy probability")
      .def_readonly("occupied", &CellInfo::occupied, "isNodeOccupied")
      .def_readonly("has_payload", &CellInfo::has_payload)
      .def_readonly("has_gaussian", &CellInfo::has_gaussian)
      .def_readonly("label", &CellInfo::label, "Majority class | instance << 16")
      .def_property_readonly("label_class", [](const CellInfo& c) { return c.label & 0xFFFFu; })
      .def_property_readonly("instance", [](const CellInfo& c) { return c.label >> 16; })
      .def_readonly("cluster_id", &CellInfo::cluster_id, "0: in no cluster")
      .def_readonly("membership", &CellInfo::membership)
      .def_readonly("point_count", &CellInfo::point_count)
      .def_readonly("hits", &CellInfo::hits)
      .def_readonly("passes", &CellInfo::passes)
      .def_property_readonly("mean", [](const CellInfo& c) { return vectorArray(c.mean.x(), c.mean.y(), c.mean.z()); })
      .def_property_readonly("covariance",
                             [](const CellInfo& c) {
                               py::array_t<double> a({3, 3});
                               auto v = a.mutable_unchecked<2>();
                               for (int i = 0; i < 3; ++i)
                                 for (int j = 0; j < 3; ++j) v(i, j) = c.covariance(i, j);
                               return a;
                             })
      .def("__repr__", [](const CellInfo& c) {
        std::ostringstream o;
        o << "Cell(centre=(" << c.centre.x() << ", " << c.centre.y() << ", " << c.centre.z()
          << "), occupancy=" << c.occupancy << ", label=" << c.label << ", cluster_id=" << c.cluster_id << ")";
        return o.str();
      });
}

}  // namespace

void bindQueries(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(CellRecord, centre, size, mean, covariance, label, cluster_id, membership, occupancy,
                       point_count, has_gaussian);
  bindCellInfo(m);
  m.attr("KEPT") = kKept;
  m.attr("REMOVED") = kRemoved;
  m.attr("UNKNOWN") = kUnknown;
  auto c = py::reinterpret_borrow<py::class_<Tree>>(m.attr("ClusteredNdtOcTree"));
  c.def("occupied_cells", &occupiedCells,
        "Every occupied leaf as a structured array with the fields centre (3 float64), size (the leaf's edge), "
        "mean (3), covariance (3x3), label (uint32, class | instance << 16), cluster_id (uint32, 0: none), "
        "membership, occupancy (probability), point_count (float32) and has_gaussian, in the tree's "
        "depth-first order; mean is the centre for a cell without points");
  c.def("search", &search, py::arg("xyz"),
        "The cell that holds the point (a Cell), or None where the map knows nothing");
  c.def("classify_points", &classify, py::arg("points"), py::arg("settings") = eval::ClassifySettings{},
        "For each point (N, 3), world frame: KEPT (1) when the final map keeps it, REMOVED (0) when it "
        "removes it, UNKNOWN (2) when no cell holds it (removed too). Kept is exactly "
        "cndt::eval::classifyPoints, the decision of `cndt clean`, which uses ClassifySettings.recommended(); "
        "the default, ClassifySettings(), is occupancy alone as in C++. The GIL is released.");
}

}  // namespace cndt::python
