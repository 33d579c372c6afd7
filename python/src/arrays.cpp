// Particle and contact data as numpy arrays.
//   particles(copy=False): read-only views into the engine's arrays (live: they show the state after
//     each cycle; writing raises ValueError). A view keeps its engine alive; while any is alive the
//     engine refuses the calls that would move the arrays (generate, create, seed).
//   particles(copy=True): writable copies. contacts(): always copies (the contact list is assembled).
#include <pybind11/numpy.h>

#include "bindings.hpp"

namespace asbal::python {

namespace {

static_assert(sizeof(dem::Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

// The base object of the views: holds the engine and counts itself in live_views.
struct ViewToken {
  py::object owner;
  explicit ViewToken(py::object o) : owner(std::move(o)) { owner.cast<PyEngine&>().live_views++; }
  ~ViewToken() { owner.cast<PyEngine&>().live_views--; }
  ViewToken(const ViewToken&) = delete;
  ViewToken& operator=(const ViewToken&) = delete;
};

template <class T>
py::array view_or_copy(const T* data, std::size_t n, std::size_t width, const py::object& base, bool copy) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(n)}, strides{static_cast<py::ssize_t>(width * sizeof(T))};
  if (width > 1) {
    shape.push_back(static_cast<py::ssize_t>(width));
    strides.push_back(sizeof(T));
  }
  if (copy || n == 0) return py::array_t<T>(shape, strides, data);  // owns a copy
  py::array a(py::dtype::of<T>(), shape, strides, data, base);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

template <class V>
py::array vec3s(const V& v, const py::object& base, bool copy) {
  return view_or_copy(v.empty() ? nullptr : v.data()->data(), v.size(), 3, base, copy);
}
template <class V>
py::array scalars(const V& v, const py::object& base, bool copy) {
  return view_or_copy(v.data(), v.size(), 1, base, copy);
}

}  // namespace

void bind_arrays(py::class_<PyEngine>& c) {
  py::class_<ViewToken>(c, "_ViewToken");
  c.def("particles", [](py::object self, bool copy) {
      const dem::Particles& p = self.cast<PyEngine&>().engine.particles();
      py::object base = copy ? py::none() : py::cast(new ViewToken(self), py::return_value_policy::take_ownership);
      py::dict d;
      d["pos"] = vec3s(p.pos, base, copy);
      d["vel"] = vec3s(p.vel, base, copy);
      d["spin"] = vec3s(p.spin, base, copy);
      d["force"] = vec3s(p.force, base, copy);
      d["torque"] = vec3s(p.torque, base, copy);
      d["radius"] = scalars(p.radius, base, copy);
      d["mass"] = scalars(p.mass, base, copy);
      d["inertia"] = scalars(p.inertia, base, copy);
      d["size_type"] = scalars(p.size_type, base, copy);
      d["surf_type"] = scalars(p.surf_type, base, copy);
      d["fixed"] = scalars(p.fixed, base, copy);
      d["disp_since_save"] = vec3s(p.disp_since_save, base, copy);
      d["rot_since_save"] = vec3s(p.rot_since_save, base, copy);
      d["rotation"] = vec3s(p.rotation, base, copy);
      return d;
    }, py::arg("copy") = false, R"doc(
The particles as numpy arrays in a dict (index = particle index, 0-based):
pos (n,3) centres in [0, L) (length); vel (n,3) velocity minus the affine field ė·x (length/s);
spin (n,3) (rad/s); force, torque (n,3) of the last cycle's contacts; radius, mass, inertia (n,);
size_type, surf_type (n,) int8 1..5; fixed (n,) uint8 bit k = component k of (vx vy vz wx wy wz) held;
disp_since_save (n,3), rot_since_save (n,3) (rad) since PLOT SAVE; rotation (n,3) (rad) since RESET.

copy=False: read-only views into the engine, updated in place by every cycle; writing raises
ValueError. Each view keeps the engine alive, and while any is alive generate/create/seed raise
RuntimeError (they would move the arrays). copy=True: independent, writable copies.)doc");

  c.def("contacts", [](const PyEngine& e) {
      const std::vector<dem::ContactView> cs = e.engine.contacts();
      const auto n = static_cast<py::ssize_t>(cs.size());
      py::array_t<int> a(n), b(n);
      py::array_t<double> normal({n, py::ssize_t{3}}), branch({n, py::ssize_t{3}}), fs({n, py::ssize_t{3}}),
          fb({n, py::ssize_t{3}});
      py::array_t<double> gap(n), fn(n);
      py::array_t<std::int8_t> type(n);
      py::array_t<bool> sliding(n);
      auto A = a.mutable_unchecked<1>(), B = b.mutable_unchecked<1>();
      auto N = normal.mutable_unchecked<2>(), Br = branch.mutable_unchecked<2>(), Fs = fs.mutable_unchecked<2>(),
           Fb = fb.mutable_unchecked<2>();
      auto G = gap.mutable_unchecked<1>(), Fn = fn.mutable_unchecked<1>();
      auto T = type.mutable_unchecked<1>();
      auto S = sliding.mutable_unchecked<1>();
      for (py::ssize_t i = 0; i < n; ++i) {
        const dem::ContactView& cv = cs[static_cast<std::size_t>(i)];
        A(i) = cv.a;
        B(i) = cv.b;
        for (py::ssize_t k = 0; k < 3; ++k) {
          N(i, k) = cv.normal[k];
          Br(i, k) = cv.branch[k];
          Fs(i, k) = cv.fs[k];
          Fb(i, k) = cv.force_on_b[k];
        }
        G(i) = cv.gap;
        Fn(i) = cv.fn;
        T(i) = cv.type == dem::ContactType::TypeI ? 1 : cv.type == dem::ContactType::TypeII ? 2 : 0;
        S(i) = cv.sliding;
      }
      py::dict d;
      d["a"] = a;
      d["b"] = b;
      d["normal"] = normal;
      d["branch"] = branch;
      d["gap"] = gap;
      d["fn"] = fn;
      d["fs"] = fs;
      d["force_on_b"] = fb;
      d["type"] = type;
      d["sliding"] = sliding;
      return d;
    }, R"doc(
The contacts as numpy arrays in a dict (copies; the list is assembled on each call), sorted by (a, b):
a, b particle indices (a < b); normal (m,3) unit a -> b; branch (m,3) centre of b's nearest image
minus centre of a (length); gap L (length, negative = overlap); fn normal force (compression
positive); fs (m,3) shear force on b; force_on_b (m,3) total (damping included); type 0 none,
1 Type I (dry), 2 Type II (asphalt); sliding (bool).)doc");
}

}  // namespace asbal::python
