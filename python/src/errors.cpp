// C++ exceptions as Python ones, carrying the messages the CLI prints after "asbal: error: ".
//   deck::DeckError       -> asbal.DeckError (a ValueError), .errors = [(line, message), ...]
//   dem::NumericalError   -> asbal.NumericalError (a RuntimeError), .cycle .particle .contact
//   std::invalid_argument -> ValueError, other std::runtime_error -> RuntimeError (pybind11's own)
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "deck/commands.hpp"

namespace asbal::python {

void bind_errors(py::module_& m) {
  static py::handle deck_error, numerical_error;
  deck_error = py::exception<deck::DeckError>(m, "DeckError", PyExc_ValueError).release();
  numerical_error = py::exception<dem::NumericalError>(m, "NumericalError", PyExc_RuntimeError).release();
  deck_error.attr("__doc__") = "A malformed deck (a ValueError): str() lists every error as FILE:LINE: <line>: <what>, "
                               "as `asbal run` prints them; .errors is the list of (line, message).";
  numerical_error.attr("__doc__") = "A numerical guard of the engine fired (a RuntimeError): NaN, a particle moving "
                                    "more than its radius in a step, an overlap too deep. .cycle, .particle and "
                                    ".contact (0-based, or None) say where.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const deck::DeckError& e) {
      py::object inst = deck_error(e.what());
      py::list errors;
      for (const auto& d : e.errors()) errors.append(py::make_tuple(d.line, d.message));
      inst.attr("errors") = errors;
      PyErr_SetObject(deck_error.ptr(), inst.ptr());
    } catch (const dem::NumericalError& e) {
      py::object inst = numerical_error(e.what());
      inst.attr("cycle") = e.cycle();
      inst.attr("particle") = e.particle() >= 0 ? py::object(py::int_(e.particle())) : py::object(py::none());
      inst.attr("contact") = e.contact() >= 0 ? py::object(py::int_(e.contact())) : py::object(py::none());
      PyErr_SetObject(numerical_error.ptr(), inst.ptr());
    }
  });
}

}  // namespace asbal::python
