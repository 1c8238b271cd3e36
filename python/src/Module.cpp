// The compiled part of the cndt_octomap package (cndt_octomap._core); the
// package's __init__.py adds the generators and re-exports it.
#include "Bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "Bindings of the cndt_octomap C++ library (the Clustered NDT Occupancy Map)";
  m.attr("__version__") = CNDT_VERSION;
  cndt::python::bindErrors(m);
  cndt::python::bindSettings(m);
  cndt::python::bindTree(m);
  cndt::python::bindQueries(m);
  cndt::python::bindReaders(m);
  cndt::python::bindSimulator(m);
  cndt::python::bindRegistration(m);
  cndt::python::bindExport(m);
  cndt::python::bindOccupancyGrid(m);
}
