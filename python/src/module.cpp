// asbal._core: the library bound for Python (the package asbal re-exports it; see docs/python.md).
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  using namespace asbal::python;
  m.doc() = "asbal's library: the deck interpreter, the discrete-element engine and the rheology toolkit";
  bind_errors(m);
  bind_deck(m);
  py::class_<PyEngine> engine(m, "Engine", R"doc(
The discrete-element engine: spheres in a deformable periodic cell (docs/engine.md).

Engine(xmax, ymax, zmax, nbox, nball, seed=1995) is the deck's START: cell edges (length unit of the
deck, e.g. mm), nbox a hint for the cell list, nball the particle capacity. The deck's commands are
methods with the same names, arguments in the deck's order and the same checks (radius, density,
generate, normal, shear, friction, cohesion, hertz, damping, fraction, gravity, grid, gain, mode, fix,
zero, cycle, probe, plot_save, reset, binder, constants, tension, seed, two_d).

An Engine is not thread-safe: use one from one Python thread at a time. cycle() releases the GIL, so
other Python threads (and other engines) run meanwhile.)doc");
  bind_engine(m, engine);
  bind_engine_setters(engine);
  bind_arrays(engine);
  bind_rheology(m);
  bind_temperature(m);
}
