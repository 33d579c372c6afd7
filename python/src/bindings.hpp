// The compiled part of the Python module, asbal._core: one file per area, each adding its part.
#pragma once

#include <pybind11/pybind11.h>

#include "dem/engine.hpp"

namespace asbal::python {

namespace py = pybind11;

// The engine as Python holds it. Views handed out by arrays.cpp point into the particle arrays; an
// operation that may move those arrays (adding particles, restoring a state) refuses while any is alive.
struct PyEngine {
  dem::Engine engine;
  int live_views = 0;
  void check_no_views(const char* what) const;
};

void bind_errors(py::module_& m);
void bind_deck(py::module_& m);
void bind_engine(py::module_& m, py::class_<PyEngine>& cls);
void bind_engine_setters(py::class_<PyEngine>& cls);
void bind_arrays(py::class_<PyEngine>& cls);
void bind_rheology(py::module_& m);
void bind_temperature(py::module_& m);

// The end-of-cycle measurement as a dict, keyed as the CSV columns of a run (same values).
py::dict measurement_dict(const dem::Measurement& m);

}  // namespace asbal::python
