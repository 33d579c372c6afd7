// The force law of one contact (model.md §4): the geometry of the pair comes in, the contact's
// history is updated, the forces go out. Three small pieces, as Yade separates them:
//   ContactGeometry  — what the engine measures for a pair this cycle;
//   PairConstants    — the physical constants of the pair of surface (and size) types;
//   ContactLaw       — the force law: Type I / Type II by gap, aggregate spring (linear or
//                      Hertz–Mindlin), Burgers binder (exact or asbal1995), no tension, Mohr–Coulomb.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dem/vec3.hpp"

namespace asbal::dem {

enum class ContactType { None, TypeII, TypeI };  // none: L > Lmin; Type II: 0 < L <= Lmin; Type I: L <= 0

enum class BinderIntegration { Exact, Asbal1995 };

// Burgers constants of the binder in one direction, in contact units (force/length, force·time/length):
// Maxwell spring Km and dashpot Cm in series with a Kelvin spring Kk and dashpot Ck (deck E1 λ1 E2 λ2).
struct BinderConstants {
  double Km = 0, Cm = 0, Kk = 0, Ck = 0;
  bool active() const { return Km > 0 && Cm > 0; }
};

// Hertz–Mindlin aggregate contact constants of a pair (from the two size types' G and ν).
struct HertzConstants {
  bool enabled = false;
  double G_a = 0, nu_a = 0, G_b = 0, nu_b = 0;
};

struct PairConstants {
  double kn = 0, ks = 0;            // linear aggregate springs (NORMAL akn, SHEAR aks)
  BinderConstants binder_n, binder_s;
  double mu_p = 0, mu_a = 0;        // aggregate and binder friction (FRICTION amu, asmu)
  double coh_p = 0, coh_a = 0;      // aggregate and binder cohesion, stress (COHESION coh, acoh)
  double lmin = 0;                  // twice the coating thickness (COHESION dmin)
  HertzConstants hertz;
  bool binder_tension = false;      // extension; ASBAL rules tension out
  BinderIntegration integration = BinderIntegration::Exact;
};

// What the engine measures for a pair (a, b) this cycle, nearest periodic image of b.
struct ContactGeometry {
  Vec3 normal = Vec3::Zero();        // unit, from a to b
  double distance = 0;               // centre distance D
  double gap = 0;                    // L = D − (Ra + Rb)
  double ra = 0, rb = 0;
  Vec3 rel_velocity = Vec3::Zero();  // velocity of b's contact point minus a's, affine field and spins included
};

// The history a contact keeps while it lasts (deleted with the contact).
struct ContactState {
  double fn_agg = 0;                 // aggregate normal force, compression positive
  Vec3 fs_agg = Vec3::Zero();        // aggregate shear force (on b)
  double fn_bind = 0;                // binder normal force, compression positive
  double uk_n = 0;                   // binder Kelvin displacement, normal (exact integration)
  Vec3 fs_bind = Vec3::Zero();       // binder shear force (on b)
  Vec3 uk_s = Vec3::Zero();          // binder Kelvin displacement, shear (exact integration)
  Vec3 last_normal = Vec3::Zero();   // normal of the previous update (for the shear-force rotation)
};

// The result of one update, for the engine to apply and to measure.
struct ContactResult {
  ContactType type = ContactType::None;
  double fn = 0;                     // total normal force, compression positive
  Vec3 fs = Vec3::Zero();            // total shear force on b
  Vec3 force_on_b = Vec3::Zero();    // = fn·n + fs... with the sign convention of the law; a gets −force_on_b
  Vec3 torque_a = Vec3::Zero(), torque_b = Vec3::Zero();
  bool sliding = false;
  bool carries_force() const { return type != ContactType::None && (fn != 0 || fs.squaredNorm() != 0); }
};

class ContactLaw {
 public:
  virtual ~ContactLaw() = default;
  virtual std::string name() const = 0;
  // Advance the contact by one step dt: classify by gap, update state, return forces.
  virtual ContactResult update(const ContactGeometry& g, const PairConstants& c, double dt,
                               ContactState& s) const = 0;
};

// Contact laws registered by name ("asbal": the ASBAL compound law of model.md §4).
std::unique_ptr<ContactLaw> make_contact_law(const std::string& name);
std::vector<std::string> contact_law_names();

// Appendix A areas.
double binder_area(double ra, double rb, double lmin);              // A_pap at h = Lmin/2
double dry_area(double ra, double rb, double distance);             // A_pp of overlapping spheres (0 if apart)

}  // namespace asbal::dem
