#include "Arrays.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace cndt::python {

namespace {

std::string shapeText(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

}  // namespace

octomap::Pointcloud pointsFromArray(const py::handle& points, const char* what) {
  const FloatArray a = FloatArray::ensure(points);
  if (!a) throw py::type_error(std::string(what) + ": expected an (N, 3) array of numbers");
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(what) + ": expected an (N, 3) array, got shape " + shapeText(a));
  const size_t n = static_cast<size_t>(a.shape(0));
  const float* p = a.data();
  octomap::Pointcloud cloud;
  cloud.reserve(n);
  for (size_t i = 0; i < n; ++i, p += 3) cloud.push_back(p[0], p[1], p[2]);
  return cloud;
}

std::vector<uint32_t> labelsFromArray(const py::handle& labels, size_t expected, const char* what) {
  // Through int64 so that negative values are seen, not wrapped.
  using Int64Array = py::array_t<int64_t, py::array::c_style | py::array::forcecast>;
  const py::array raw = py::array::ensure(labels);
  if (!raw) throw py::type_error(std::string(what) + ": expected an (N,) array of integers");
  const char kind = raw.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'b')
    throw py::type_error(std::string(what) + ": expected integers, got an array of dtype " +
                         std::string(py::str(raw.dtype())));
  if (raw.ndim() != 1 || static_cast<size_t>(raw.shape(0)) != expected)
    throw py::value_error(std::string(what) + ": expected shape (" + std::to_string(expected) +
                          ",), one per point, got " + shapeText(raw));
  std::vector<uint32_t> out(expected);
  if (raw.dtype().is(py::dtype::of<uint32_t>())) {
    const auto a = py::array_t<uint32_t, py::array::c_style | py::array::forcecast>::ensure(raw);
    if (!a) throw py::type_error(std::string(what) + ": expected an (N,) array of integers");
    std::copy(a.data(), a.data() + expected, out.begin());
    return out;
  }
  const Int64Array a = Int64Array::ensure(raw);
  if (!a) throw py::type_error(std::string(what) + ": expected an (N,) array of integers");
  for (size_t i = 0; i < expected; ++i) {
    const int64_t v = a.data()[i];
    if (v < 0 || v > std::numeric_limits<uint32_t>::max())
      throw py::value_error(std::string(what) + "[" + std::to_string(i) + "] = " + std::to_string(v) +
                            ": a label is class | instance << 16, in 0..4294967295");
    out[i] = static_cast<uint32_t>(v);
  }
  return out;
}

octomap::point3d pointFromObject(const py::handle& xyz, const char* what) {
  const DoubleArray a = DoubleArray::ensure(xyz);
  if (!a || a.size() != 3)
    throw py::value_error(std::string(what) + ": expected three numbers x, y, z");
  const double* p = a.data();
  return octomap::point3d(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
}

Eigen::Isometry3d isometryFromArray(const py::handle& matrix, const char* what) {
  const DoubleArray a = DoubleArray::ensure(matrix);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw py::value_error(std::string(what) + ": expected a (4, 4) homogeneous transform");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = a.data()[4 * r + c];
  if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0)
    throw py::value_error(std::string(what) + ": the bottom row of a rigid transform is 0 0 0 1");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = m;
  return T;
}

py::array_t<double> matrixArray(const Eigen::Matrix4d& T) {
  py::array_t<double> out({4, 4});
  auto v = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) v(r, c) = T(r, c);
  return out;
}

py::array_t<double> matrixArray(const Eigen::Isometry3d& T) { return matrixArray(Eigen::Matrix4d(T.matrix())); }

py::array_t<double> vectorArray(double x, double y, double z) {
  py::array_t<double> out(3);
  double* p = out.mutable_data();
  p[0] = x;
  p[1] = y;
  p[2] = z;
  return out;
}

py::array_t<float> pointsView(const octomap::Pointcloud& points, const py::handle& owner) {
  static_assert(sizeof(octomap::point3d) == 3 * sizeof(float), "point3d must be three packed floats");
  const py::ssize_t n = static_cast<py::ssize_t>(points.size());
  const float* data = n > 0 ? &points[0](0) : nullptr;
  return py::array_t<float>({n, py::ssize_t{3}}, {py::ssize_t{3 * sizeof(float)}, py::ssize_t{sizeof(float)}},
                            data, owner);
}


}  // namespace cndt::python
