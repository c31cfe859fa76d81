// The compiled half of the Python package `ilpo` (python/ilpo/ is the other): the environment
// registry, single environments, the C++ VectorEnv and saved policies.
#include <pybind11/pybind11.h>

#include "base/input_error.h"
#include "base/missing_file_error.h"
#include "bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_ilpo, m) {
  m.doc() = "ilpo's C++ environments and saved policies (use the package `ilpo`, not this)";
  // Bad input is the user's: the command line's one-line message, as the Python exception a
  // caller would expect. The most derived type first, since translators run newest first.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ilpo::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ilpo::MissingFileError& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    }
  });
  ilpo::python::bind_registry(m);
  ilpo::python::bind_env(m);
  ilpo::python::bind_vector_env(m);
  ilpo::python::bind_policy(m);
}
