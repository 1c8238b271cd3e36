#pragma once
// numpy <-> C++ conversions shared by the bindings. Arrays that leave C++
// own (or keep alive) the buffer they view: nothing is copied on the way
// out. On the way in, octomap::Pointcloud owns its points, so an (N, 3)
// array is copied once into it (a memcpy-speed loop, well under 1 % of an
// update).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <octomap/Pointcloud.h>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace cndt::python {

namespace py = pybind11;

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// An (N, 3) array (any real dtype) as a point cloud; `what` names the
/// argument in the ValueError for another shape.
octomap::Pointcloud pointsFromArray(const py::handle& points, const char* what = "points");
/// An (N,) array of non-negative integers as labels (uint32; a negative or
/// too large value is a ValueError rather than a silent wrap).
std::vector<uint32_t> labelsFromArray(const py::handle& labels, size_t expected, const char* what = "labels");
/// Three numbers (a sequence or an array) as a point.
octomap::point3d pointFromObject(const py::handle& xyz, const char* what = "origin");
/// A (4, 4) array as a rigid transform (the bottom row must be 0 0 0 1).
Eigen::Isometry3d isometryFromArray(const py::handle& matrix, const char* what = "pose");

/// A (4, 4) float64 array of a transform (a fresh, owned array).
py::array_t<double> matrixArray(const Eigen::Isometry3d& T);
py::array_t<double> matrixArray(const Eigen::Matrix4d& T);
/// A (3,) float64 array.
py::array_t<double> vectorArray(double x, double y, double z);

/// An array that takes over `values` (moved to the heap; the array's
/// capsule frees it): no copy.
template <typename T>
py::array_t<T> ownedArray(std::vector<T>&& values, std::vector<py::ssize_t> shape = {}) {
  auto* held = new std::vector<T>(std::move(values));
  py::capsule free_when_done(held, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  if (shape.empty()) shape.push_back(static_cast<py::ssize_t>(held->size()));
  return py::array_t<T>(shape, held->data(), free_when_done);
}

/// An (N, 3) float32 view of a point cloud owned elsewhere, kept alive by `owner`.
py::array_t<float> pointsView(const octomap::Pointcloud& points, const py::handle& owner);

}  // namespace cndt::python
