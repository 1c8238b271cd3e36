// The 2D occupancy grid of `cndt export MAP.ot -o MAP.pgm`: the projection
// settings, the grid (its states and probabilities as (height, width) numpy
// views of the grid's own memory, row 0 at the lowest y as in
// nav_msgs/OccupancyGrid) and the map_server PGM + YAML writer.
// EmptyGridError (nothing of the map in the band) is an Error subclass.
#include "Bindings.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/OccupancyGrid.h"

namespace cndt::python {

namespace py = pybind11;

namespace {

// A (height, width) view of one of the grid's per-pixel vectors; the grid
// object stays alive as long as the array does.
template <typename T>
py::array_t<T> pixelView(const io::OccupancyGrid2D& grid, const T* data, py::handle owner) {
  const auto h = static_cast<py::ssize_t>(grid.height), w = static_cast<py::ssize_t>(grid.width);
  py::array_t<T> view({h, w}, {static_cast<py::ssize_t>(sizeof(T)) * w, static_cast<py::ssize_t>(sizeof(T))},
                      data, owner);
  // Read-only: the states and probabilities describe the map as projected.
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

}  // namespace

void bindOccupancyGrid(py::module_& m) {
  static_assert(sizeof(io::GridCellState) == 1, "the states are exposed as uint8");

  static py::exception<io::EmptyGridError> empty_grid(m, "EmptyGridError", m.attr("Error").ptr());
  empty_grid.doc() =
      "project_to_grid found nothing of the map in the height band (or no occupied cell to find the ground "
      "from): there is nothing to draw (cndt::io::EmptyGridError).";
  // Registered after the module's other translators, so tried before them.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::EmptyGridError& e) {
      empty_grid(e.what());
    }
  });

  py::enum_<io::GridCellState>(m, "GridCellState", "The state of one pixel of an OccupancyGrid2D")
      .value("Unknown", io::GridCellState::Unknown, "nothing in the band was observed there")
      .value("Free", io::GridCellState::Free, "only free leaves in the band cover it")
      .value("Occupied", io::GridCellState::Occupied, "an occupied leaf in the band covers it");

  py::class_<io::GridProjectionSettings>(
      m, "GridProjectionSettings",
      "How a map is projected to a 2D grid (cndt::io::GridProjectionSettings): the height band [z_min, z_max] "
      "in metres, map frame (None: ground + min/max_height_above_ground_m, the ground from "
      "estimate_ground_height) and the occupancy thresholds (None: the map's own threshold).")
      .def(py::init<>())
      .def_readwrite("z_min", &io::GridProjectionSettings::z_min)
      .def_readwrite("z_max", &io::GridProjectionSettings::z_max)
      .def_readwrite("min_height_above_ground_m", &io::GridProjectionSettings::min_height_above_ground_m)
      .def_readwrite("max_height_above_ground_m", &io::GridProjectionSettings::max_height_above_ground_m)
      .def_readwrite("occupied_threshold", &io::GridProjectionSettings::occupied_threshold)
      .def_readwrite("free_threshold", &io::GridProjectionSettings::free_threshold);

  py::class_<io::OccupancyGrid2D>(
      m, "OccupancyGrid2D",
      "A map's 2D occupancy grid (cndt::io::OccupancyGrid2D): one pixel per finest column of the map, row 0 at "
      "the lowest y; origin_x/origin_y are the map-frame corner of pixel (0, 0), as map_server's origin.")
      .def_readonly("width", &io::OccupancyGrid2D::width)
      .def_readonly("height", &io::OccupancyGrid2D::height)
      .def_readonly("resolution", &io::OccupancyGrid2D::resolution)
      .def_readonly("origin_x", &io::OccupancyGrid2D::origin_x)
      .def_readonly("origin_y", &io::OccupancyGrid2D::origin_y)
      .def_readonly("z_min", &io::OccupancyGrid2D::z_min)
      .def_readonly("z_max", &io::OccupancyGrid2D::z_max)
      .def_readonly("ground_z", &io::OccupancyGrid2D::ground_z)
      .def_readonly("occupied_threshold", &io::OccupancyGrid2D::occupied_threshold)
      .def_readonly("free_threshold", &io::OccupancyGrid2D::free_threshold)
      .def_property_readonly(
          "cells",
          [](py::object self) {
            const auto& g = self.cast<const io::OccupancyGrid2D&>();
            return pixelView(g, reinterpret_cast<const uint8_t*>(g.cells.data()), self);
          },
          "The states as a read-only (height, width) uint8 array, a view: cells[y, x] is GridCellState(value)")
      .def_property_readonly(
          "occupancy",
          [](py::object self) {
            const auto& g = self.cast<const io::OccupancyGrid2D&>();
            return pixelView(g, g.occupancy.data(), self);
          },
          "The highest occupancy probability of the leaves that decided each pixel, (height, width) float32, "
          "NaN where unknown; a read-only view")
      .def("at", &io::OccupancyGrid2D::at, py::arg("x"), py::arg("y"), "The state of pixel (x, y)")
      .def(
          "pixel_of",
          [](const io::OccupancyGrid2D& g, double x, double y) -> std::optional<std::pair<size_t, size_t>> {
            size_t px = 0, py_ = 0;
            if (!g.pixelOf(x, y, px, py_)) return std::nullopt;
            return std::make_pair(px, py_);
          },
          py::arg("x"), py::arg("y"), "The pixel (x, y) of a map-frame position, or None outside the grid")
      .def("count", &io::OccupancyGrid2D::count, py::arg("state"), "How many pixels are in `state`");

  m.def(
      "estimate_ground_height",
      [](const ClusteredNdtOcTree& tree) {
        py::gil_scoped_release released;
        return io::estimateGroundHeight(tree);
      },
      py::arg("tree"),
      "The ground height (m, map frame) the default band starts from: the mean height of the occupied cells in "
      "the most populated 0.1 m bin; None when the map has no occupied cell");
  m.def(
      "project_to_grid",
      [](const ClusteredNdtOcTree& tree, const io::GridProjectionSettings& settings) {
        py::gil_scoped_release released;
        return io::projectToGrid(tree, settings);
      },
      py::arg("tree"), py::arg("settings") = io::GridProjectionSettings{},
      "The map's 2D occupancy grid, as `cndt export MAP.ot -o MAP.pgm` draws it: a pixel is occupied when an "
      "occupied leaf in the band covers it, free when only free leaves do, unknown otherwise. Raises "
      "ValueError for a bad band or threshold and EmptyGridError when nothing lies in the band");
  m.def(
      "write_map_server_map",
      [](const io::OccupancyGrid2D& grid, const std::string& pgm_path) {
        py::gil_scoped_release released;
        io::writeMapServerMap(grid, pgm_path);
      },
      py::arg("grid"), py::arg("pgm_path"),
      "Writes the grid as a binary PGM and the ROS map_server YAML beside it (map_server_yaml_path), each "
      "crash-safely, byte for byte what `cndt export` writes; raises FileError");
  m.def("map_server_yaml_path", &io::mapServerYamlPath, py::arg("pgm_path"),
        "The YAML path that goes with a PGM: its extension replaced by .yaml");
}

}  // namespace cndt::python
