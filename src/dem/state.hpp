// The engine's whole state, as plain data (structure of arrays): copying it is capture(),
// assigning it back is restore(); serialize.cpp writes it field by field.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dem/contact_law.hpp"
#include "dem/large_vector.hpp"
#include "dem/law/prony_element.hpp"
#include "dem/vec3.hpp"
#include "rheology/elements.hpp"

namespace asbal::dem {

inline constexpr int kTypes = 5;  // size and surface types 1..5

// MODE 0: the servo adds g·error to the rate (ė ← ė + g·error); MODE 1: it sets it (ė = g·error).
enum class ServoMode : int { Incremental = 0, Direct = 1 };
// CONSTANTS AS-GIVEN: the deck's binder constants are the contact's; FILM: they are the binder's
// moduli and viscosities, turned into a contact's through the film's area and thickness.
enum class ConstantsMode : int { AsGiven = 0, FromBinderFilm = 1 };
// TIMESTEP: which binders k_max counts (docs/model.md §6): the 1995 rule leaves out a Burgers
// binder given AS-GIVEN; Total counts every binder's instantaneous stiffness.
enum class TimeStepRule : int { Asbal1995 = 0, Total = 1 };

// Burgers parameters of the binder in one direction, as the deck gives them (E1 λ1 E2 λ2).
using Burgers = rheology::Burgers;

struct Particles {
  LargeVector<Vec3> pos;             // centre, in [0, lx) × [0, ly) × [0, lz)
  LargeVector<Vec3> vel;             // translational velocity minus the affine field ė·x
  LargeVector<Vec3> spin;            // angular velocity
  LargeVector<Vec3> force, torque;   // resultant of the last cycle's contacts (their damping included;
                                     // the motion adds gravity)
  LargeVector<double> radius, mass, inertia;
  LargeVector<std::int8_t> size_type, surf_type;  // 1..5
  LargeVector<std::uint8_t> fixed;   // bit k set: component k of (vx vy vz wx wy wz) is held
  LargeVector<Vec3> disp_since_save; // Σ vel·Δt since PLOT SAVE (displacement relative to the affine field)
  LargeVector<Vec3> rot_since_save;  // Σ spin·Δt since PLOT SAVE (radians)
  LargeVector<Vec3> rotation;        // Σ spin·Δt since RESET (radians)
  int size() const { return static_cast<int>(pos.size()); }
};

// Contacts sorted by (a, b), a < b: the order is a function of the configuration only. The engine
// keeps them in its pair store while it runs; this list is what capture() and serialize() give.
struct Contacts {
  std::vector<int> a, b;
  std::vector<ContactState> state;
  std::vector<Vec3> normal, branch;  // branch = centre of b's nearest image − centre of a
  std::vector<double> gap;
  std::vector<double> fn;            // compression positive
  std::vector<Vec3> fs;              // shear force on b
  std::vector<Vec3> force_on_b;      // total (law + stiffness damping)
  std::vector<std::int8_t> type;     // ContactType
  std::vector<std::uint8_t> sliding;
  // the contact law's own history columns (ContactLaw::history_columns): contact i's at
  // [i·w, (i + 1)·w), w = history_names.size()
  std::vector<std::string> history_names;
  std::vector<double> history;
  int size() const { return static_cast<int>(a.size()); }
};

struct SizeType {
  double radius = 0, density = 0;
  bool hertz = false;
  double shear_modulus = 0, poisson = 0;
};

struct SurfacePair {
  double kn = 0, ks = 0;
  Burgers bn{}, bs{};
  // PRONY: the binder as a Prony series (normal, shear); in a direction where it is active it
  // replaces the Burgers constants bn / bs (docs/model.md §4.2)
  PronyBinder pn{}, ps{};
  double mu_p = 0, mu_a = 0;
  double coh_p = 0, coh_a = 0, lmin = 0;
};

struct Settings {
  std::array<SizeType, kTypes> sizes{};
  std::array<std::array<SurfacePair, kTypes>, kTypes> pairs{};  // kept symmetric
  double damp_frac = 0, damp_freq = 0;
  bool damp_mass = false, damp_stiff = false;
  double fraction = 0.05;
  Vec3 gravity = Vec3::Zero();
  double gain = 0, edmax = 0;
  ServoMode servo_mode = ServoMode::Incremental;
  bool two_d = false;
  BinderIntegration integration = BinderIntegration::Exact;
  ConstantsMode constants_mode = ConstantsMode::AsGiven;
  TimeStepRule time_step_rule = TimeStepRule::Asbal1995;
  bool binder_tension = false;
  double bond_strength = 0, bond_softening = 0;  // BOND (stress, length); 0: bonds do not break
  std::string law_name = "asbal";
  double overlap_limit = 0.5;
  int capacity = 0, nbox = 0;
};

struct EngineState {
  Settings set;
  Vec3 cell = Vec3::Zero();          // lx ly lz
  double shear_step = 0;             // x-offset of the image across the y boundary
  std::array<double, 6> rate{};      // ed11 ed22 ed33 ed12 ed23 ed31 (servo-adjusted)
  std::array<double, 6> grid_rate{}; // as last given by GRID (mode 1 keeps its deviatoric part)
  std::array<double, 6> applied_rate{};  // the rates of the last motion step (affine contact velocity)
  std::array<double, 3> strain{};    // Σ ė_ii Δt
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();  // of the last cycle
  long cycle = 0;
  double time = 0;
  double last_dt = 0;
  std::mt19937_64 rng;
  Particles p;
  Contacts c;
};

}  // namespace asbal::dem
