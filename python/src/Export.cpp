// The exports of `cndt export`: the occupied cells as a PCD or PLY cloud,
// and the map as an octomap::ColorOcTree for octovis. (The .bt is the
// tree's write_binary_const.)
#include "Bindings.h"

#include <string>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/CellCloudExport.h"
#include "cndt_octomap/io/ColorOcTreeExport.h"

namespace cndt::python {

namespace py = pybind11;

namespace {

io::CloudEncoding encodingOf(bool ascii) { return ascii ? io::CloudEncoding::Ascii : io::CloudEncoding::Binary; }

}  // namespace

void bindExport(py::module_& m) {
  m.def(
      "write_cells_pcd",
      [](const ClusteredNdtOcTree& tree, const std::string& path, bool ascii) {
        py::gil_scoped_release released;
        io::writeCellsPcd(path, io::occupiedCellPoints(tree), encodingOf(ascii));
      },
      py::arg("tree"), py::arg("path"), py::arg("ascii") = false,
      "The occupied cells as a PCD cloud (x y z = the cell's mean, label, cluster, occupancy), as `cndt export "
      "MAP.ot CELLS.pcd`; crash-safe, raises FileError");
  m.def(
      "write_cells_ply",
      [](const ClusteredNdtOcTree& tree, const std::string& path, bool ascii) {
        py::gil_scoped_release released;
        io::writeCellsPly(path, io::occupiedCellPoints(tree), encodingOf(ascii));
      },
      py::arg("tree"), py::arg("path"), py::arg("ascii") = false, "The same as a PLY file");
  m.def(
      "write_color_octree",
      [](const ClusteredNdtOcTree& tree, const std::string& path, const std::string& coloring, bool include_free) {
        io::ColorOcTreeExportOptions options;
        options.coloring = io::cellColoringFromString(coloring);
        options.include_free = include_free;
        py::gil_scoped_release released;
        io::writeColorOcTree(tree, path, options);
      },
      py::arg("tree"), py::arg("path"), py::arg("coloring") = "label", py::arg("include_free") = false,
      "The map as an octomap::ColorOcTree .ot for octovis, coloured by \"label\", \"cluster\", \"membership\" or "
      "\"occupancy\" (ValueError otherwise); raises FileError");
}

}  // namespace cndt::python
