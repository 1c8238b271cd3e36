#pragma once
// One function per part of the module; Module.cpp calls them in order
// (exceptions first, so every later part can throw them; settings before
// the tree that takes them).
#include <pybind11/pybind11.h>

namespace cndt::python {

void bindErrors(pybind11::module_& m);
void bindSettings(pybind11::module_& m);
void bindTree(pybind11::module_& m);
void bindQueries(pybind11::module_& m);
void bindReaders(pybind11::module_& m);
void bindSimulator(pybind11::module_& m);
void bindRegistration(pybind11::module_& m);
void bindExport(pybind11::module_& m);
void bindOccupancyGrid(pybind11::module_& m);

}  // namespace cndt::python
