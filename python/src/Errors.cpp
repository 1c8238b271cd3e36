// The library's typed exceptions as Python exception classes with the same
// names and messages: cndt_octomap.Error (a RuntimeError) and below it
// FileError, InputError and MapFormatError; FileError and InputError also
// carry the file as `path` (and InputError the problem as `problem`). The
// library's std::invalid_argument (a setting out of range, mismatched
// sizes) arrives as ValueError and std::out_of_range as IndexError, as
// pybind11 translates them.
#include "Bindings.h"

#include "cndt_octomap/Errors.h"

namespace cndt::python {

namespace py = pybind11;

namespace {

// Raises `type` with the message and the file (and problem) as attributes.
void raiseWith(PyObject* type, const char* message, const std::string& path, const std::string* problem) {
  py::object exc = py::reinterpret_borrow<py::object>(type)(message);
  exc.attr("path") = path;
  if (problem) exc.attr("problem") = *problem;
  PyErr_SetObject(type, exc.ptr());
}

}  // namespace

void bindErrors(py::module_& m) {
  // Registered base first: pybind11 tries the translators last-registered
  // first, so the subclasses are matched before Error.
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  error.doc() = "Base of every error the library raises on purpose (cndt::Error).";
  static py::exception<FileError> file_error(m, "FileError", error.ptr());
  file_error.doc() = "A file could not be opened, written, flushed or renamed into place (cndt::FileError).";
  static py::exception<InputError> input_error(m, "InputError", error.ptr());
  input_error.doc() =
      "Input data (scan, label, pose, calibration, point-cloud file) is malformed; the message names the file "
      "and the problem (cndt::InputError).";
  static py::exception<MapFormatError> format_error(m, "MapFormatError", error.ptr());
  format_error.doc() =
      "A map file is truncated, corrupt, of another tree type or of a format version this build cannot read "
      "(cndt::MapFormatError).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileError& e) {
      raiseWith(file_error.ptr(), e.what(), e.path(), nullptr);
    } catch (const InputError& e) {
      raiseWith(input_error.ptr(), e.what(), e.path(), &e.problem());
    } catch (const MapFormatError& e) {
      format_error(e.what());
    } catch (const Error& e) {
      error(e.what());
    }
  });
}

}  // namespace cndt::python
