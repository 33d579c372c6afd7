// The ASBAL compound contact law (model.md §4); conventions in contact_law.hpp, the law in
// docs/contact-law.md.
#include "dem/contact_law.hpp"

#include "dem/asbal_law.hpp"

#include <cmath>
#include <stdexcept>

namespace asbal::dem {
namespace {

class AsbalLaw final : public ContactLaw {
 public:
  std::string name() const override { return "asbal"; }
  ContactResult update(const ContactGeometry& g, const PairConstants& c, double dt, ContactState& s) const override {
    return asbal_update(g, c, dt, s);
  }
};

}  // namespace

ContactResult asbal_update(const ContactGeometry& g, const PairConstants& c, double dt, ContactState& s) noexcept {
  return asbal_law<true>(g, c, dt, s);
}

void prepare(PairConstants& c, double dt) {
  c.prepared = PreparedBinder{};
  c.prepared.dt = dt;
  c.prepared.n = c.binder_n;
  c.prepared.s = c.binder_s;
  if (c.binder_n.active()) {
    c.prepared.exact_n.emplace(c.binder_n.burgers(), dt);
    c.prepared.inc1995_n = rheology::asbal1995_increment(c.binder_n.burgers(), 1.0, dt);
  }
  if (c.binder_s.active()) {
    c.prepared.exact_s.emplace(c.binder_s.burgers(), dt);
    c.prepared.inc1995_s = rheology::asbal1995_increment(c.binder_s.burgers(), 1.0, dt);
  }
}

BinderConstants from_binder_film(const rheology::Burgers& E_moduli, double area, double lmin, bool shear) {
  if (!(lmin > 0) || !(area >= 0))
    throw std::invalid_argument("binder film constants need Lmin > 0 and a non-negative contact area");
  const double f = area / lmin / (shear ? 3.0 : 1.0);
  return {E_moduli.E1 * f, E_moduli.eta1 * f, E_moduli.E2 * f, E_moduli.eta2 * f};
}

std::unique_ptr<ContactLaw> make_contact_law(const std::string& name) {
  if (name == "asbal") return std::make_unique<AsbalLaw>();
  throw std::invalid_argument("unknown contact law '" + name + "' (known: asbal)");
}

std::vector<std::string> contact_law_names() { return {"asbal"}; }

}  // namespace asbal::dem
