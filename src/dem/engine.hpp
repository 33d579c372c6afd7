// The discrete-element engine (docs/model.md §5–9): spheres in a deformable periodic cuboid cell.
// One cycle follows the ASBAL flowchart: contacts → forces → motion → cell → servo → measurements.
//
// Conventions of this API
// - Units: whatever the deck uses (docs/model.md §1); the engine never converts. Angles are returned in
//   degrees only where a field says so.
// - Size types and surface types are 1..5 (the deck's numbers). Particle and contact indices are
//   0-based; error messages print particles 1-based ("particle 18"), as the deck's addresses.
// - Stress is tension positive (TRUBAL). Strains e_ii = Σ ė_ii Δt since START (or zero_strains()),
//   so compression is negative; ed = (2/3)(e33 − e11) keeps that sign (negative in axial compression;
//   the dissertation prints its magnitude).
// - Shear GRID rate ed12 is the tensor component: the affine field has v_x = 2·ed12·y and the
//   x-offset between a particle and its image across the y boundary grows at 2·ed12·Ly.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/linearisation.hpp"
#include "dem/state.hpp"
#include "dem/vec3.hpp"

namespace asbal::dem {

// A guard fired in cycle(): NaN, a particle moving more than its radius in one step, or an overlap
// deeper than the set fraction of the smaller radius. particle/contact are −1 when not applicable.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(const std::string& what, long cycle, int particle, int contact)
      : std::runtime_error(what), cycle_(cycle), particle_(particle), contact_(contact) {}
  long cycle() const { return cycle_; }
  int particle() const { return particle_; }
  int contact() const { return contact_; }

 private:
  long cycle_;
  int particle_, contact_;
};

// Servo targets of CYCLE (docs/model.md §8); an empty optional is not controlled.
struct ServoTargets {
  std::optional<double> s0, s11, s22, s33, s1ms2;
  bool any() const { return s0 || s11 || s22 || s33 || s1ms2; }
};

// A servo pinned at its clip: the consecutive cycles, up to the last one, in which a servo-controlled
// rate was held at ±edmax (0: the last cycle's rates were within it), the target it was held for
// ("S0", "S11", ...), and that target's stress error (target − stress) at the last cycle.
struct ServoClip {
  long cycles = 0;
  const char* target = "";
  double error = 0;
};

enum class ProbeComponent { E11, E22, E33, E12, E23, E31, E1M2, E2M3, E3M1 };

// Everything a summary row (PRINT G I S, the CSV time series) needs, at the end of a cycle.
struct Measurement {
  long cycle = 0;
  double time = 0;                     // Σ Δt
  double dt = 0;                       // current time step
  double lx = 0, ly = 0, lz = 0;       // cell edges
  double shear_step = 0;               // x-offset of the image across the y boundary (ed12)
  double e11 = 0, e22 = 0, e33 = 0;    // Σ ė Δt (negative in compression)
  double ev = 0;                       // e11 + e22 + e33
  double ed = 0;                       // (2/3)(e33 − e11)
  double ed11 = 0, ed22 = 0, ed33 = 0, ed12 = 0;  // current strain rates (servo-adjusted)
  double s11 = 0, s22 = 0, s33 = 0, s12 = 0, s23 = 0, s31 = 0;  // tension positive
  double s0 = 0;                       // (s11 + s22 + s33)/3
  double s1ms2 = 0;                    // (s11 + s22)/2
  double q = 0;                        // |s33 − (s11 + s22)/2|
  double q_signed = 0;                 // s33 − (s11 + s22)/2 (negative in axial compression)
  double sp1 = 0, sp2 = 0, sp3 = 0;    // principal stresses, ascending (sp1 most compressive)
  double vma = 0;                      // 1 − V_spheres/V_cell
  double coord = 0;                    // 2·(force-carrying contacts)/particles
  long n_contacts = 0;                 // contacts in the list (L ≤ Lmin + tolerance)
  long n_force = 0;                    // force-carrying contacts
  long n_type1 = 0, n_type2 = 0;       // Type I (dry) and Type II (asphalt) contacts
  long n_sliding = 0;
  long n_bond_intact = 0, n_bond_softening = 0, n_bond_broken = 0;  // BOND: bridges by stage (contacts in range)
  double sliding_fraction = 0;         // sliding / force-carrying contacts (0 if none)
  double kinetic_energy = 0;           // of the fluctuating translational and rotational velocities
  double max_rel_disp = 0;             // largest |displacement| since PLOT SAVE, relative to the affine field
  double max_rotation_deg = 0;         // largest |rotation| since PLOT SAVE, degrees
  double max_overlap_ratio = 0;        // largest −L / min(Ra, Rb) over contacts
};

// Read-only view of one contact for output writers.
struct ContactView {
  int a = 0, b = 0;                    // particle indices (a < b)
  Vec3 normal = Vec3::Zero();          // unit, a → b (nearest image)
  Vec3 branch = Vec3::Zero();          // centre of b's image minus centre of a
  double gap = 0;                      // L
  double fn = 0;                       // compression positive
  Vec3 fs = Vec3::Zero();              // shear force on b
  Vec3 force_on_b = Vec3::Zero();      // total, damping included
  ContactType type = ContactType::None;
  bool sliding = false;
  int bond = -1;                       // BOND: 0 intact, 1 softening, 2 broken; −1 no bridge that can break
};

// What the engine accepts, so that the memory and time a run takes are bounded by its input.
// About 1.1 kB of memory a particle (docs/performance.md): 10^7 particles need about 11 GB.
inline constexpr long kMaxParticles = 10'000'000;
// The strain of the cell in one cycle, |ė|·Δt of any rate (GRID or the servo's): more and the cell
// runs away from its particles (each cycle rebuilds the neighbour list, then the cell grows without bound).
inline constexpr double kMaxStrainPerCycle = 0.01;
// A cell edge may not grow or shrink by more than this factor from its START (or RESTART) value.
inline constexpr double kMaxCellChange = 1e3;

struct EngineTesting;  // dem/engine_testing.hpp

// Every setter checks its arguments and throws std::invalid_argument naming the command, the value
// and what was expected; cycle() checks what only the whole set tells (a sphere larger than the
// cell, the spheres' volume above the cell's, contradictory servo targets).
class Engine {
 public:
  // START xmax ymax zmax nbox nball: nbox is a hint (the cell list picks its own boxes), nball the
  // particle capacity, 0..kMaxParticles (GENERATE/CREATE beyond it throw). The seed drives GENERATE.
  Engine(double xmax, double ymax, double zmax, long nbox, long nball, std::uint64_t seed);
  Engine(const Engine&);
  Engine& operator=(const Engine&);
  Engine(Engine&&) noexcept;
  Engine& operator=(Engine&&) noexcept;
  ~Engine();

  // --- particles -----------------------------------------------------------------------------
  void set_radius(int isize, double r);        // RADIUS r isize
  void set_density(int isize, double d);       // DENSITY d isize
  // GENERATE n isize isurf: uniform random centres in the cell, overlapping candidates rejected
  // (placed in the order the commands come, as ASBAL: give larger sizes first). Each candidate uses
  // three draws (x, y, z) of std::mt19937_64 converted as (u >> 11)·2^-53. Throws at once when the
  // spheres would fill more of the cell than spheres can (π/√18), and after
  // max_attempts_per_particle rejected candidates in a row (the cell is full for random placement).
  void generate(long n, int isize, int isurf, long max_attempts_per_particle = 100000);
  void discard_random(long n);                 // GEN SEED n
  int create(const Vec3& x, int isize, int isurf);  // CREATE; returns the index
  int particle_count() const;
  int capacity() const;

  // --- pair constants (surface types 1..5, symmetric) -------------------------------------------
  void set_normal(int isurf, int jsurf, double kn, const Burgers& binder);   // NORMAL
  void set_shear(int isurf, int jsurf, double ks, const Burgers& binder);    // SHEAR
  void set_friction(int isurf, int jsurf, double mu_p, double mu_a);         // FRICTION
  void set_cohesion(int isurf, int jsurf, double coh_p, double coh_a, double lmin);  // COHESION
  void set_hertz(int isize, double shear_modulus, double poisson);           // HERTZ
  // PRONY: the binder of the pair as Prony series, normal and shear (n 0..kMaxBinderTerms, k and tau
  // positive and finite for the n terms, k_inf >= 0; units as PronyBinder says). In a direction
  // whose series is active (n > 0 or k_inf > 0) it replaces NORMAL's / SHEAR's Burgers constants;
  // an inactive one (n = 0, k_inf = 0) leaves them in force.
  void set_binder_prony(int isurf, int jsurf, const PronyBinder& normal, const PronyBinder& shear);

  // --- run controls ----------------------------------------------------------------------------
  // DAMPING frac freq: mass-proportional α = 2·frac·(2π freq) on the fluctuating velocities;
  // stiffness-proportional β = 2·frac/(2π freq) times the contact's aggregate stiffness on the
  // relative contact velocity (Type I only, not stored in the contact history).
  void set_damping(double frac, double freq, bool mass_proportional, bool stiffness_proportional);
  void set_fraction(double f);                 // FRACTION
  void set_gravity(const Vec3& g);             // GRAVITY
  void set_grid(double ed11, double ed22, double ed33, double ed12, double ed23, double ed31);  // GRID
  void set_gain(double gain, double edmax);    // GAIN
  void set_servo_mode(ServoMode mode);         // MODE 0 | 1
  // FIX: flags = {vx, vy, vz, wx, wy, wz}; a fixed component keeps its current value.
  void fix(int particle, const std::array<bool, 6>& flags);
  void fix_all(const std::array<bool, 6>& flags);
  void zero_velocities();                      // ZERO (translational)
  void set_velocity(int particle, const Vec3& v, const Vec3& spin);  // fluctuating velocity (extension)
  void set_2d(bool on);                        // 2-D: motion in the x–y plane only

  // --- extensions ------------------------------------------------------------------------------
  void set_binder_integration(BinderIntegration b);   // default Exact
  void set_constants_mode(ConstantsMode m);            // default AsGiven
  void set_time_step_rule(TimeStepRule r);             // TIMESTEP; default Asbal1995
  void set_binder_tension(bool on);                    // default off (ASBAL)
  // BOND: a binder bridge whose tension reaches strength × A_pap (stress × area) softens to nothing
  // over `softening` (length; 0: it breaks at once) and is then broken (docs/model.md §4.4). Needs
  // binder tension (cycle() refuses a strength without it). strength 0: bonds never break.
  void set_bond(double strength, double softening);
  void set_contact_law(const std::string& name);       // default "asbal"; see contact_law_names()
  void set_contact_law(std::shared_ptr<const ContactLaw> law);  // a custom law (tests)
  void set_threads(int n);                             // 1..kMaxThreads; results do not depend on it
  void set_overlap_limit(double fraction_of_radius);   // guard, (0, 1]; default 0.5
  void set_seed(std::uint64_t seed);                   // SEED: GENERATE's generator restarted
  void zero_strains();                                 // ZERO STRAIN: strain reference := now (keeps the cell)
  // Checked at each cycle boundary: once *flag is nonzero, cycle() ends after one more cycle (which
  // measures, as the last of a call does) and returns. Null: none. Not state.
  void set_stop_flag(const std::atomic<int>* flag);
  static constexpr int kMaxThreads = 1024;

  // --- running ---------------------------------------------------------------------------------
  using Progress = std::function<void(const Measurement&)>;
  // CYCLE n [targets]: throws NumericalError from a guard (the state is that of the failed cycle),
  // std::invalid_argument before the first cycle where the set-up cannot run (see above). Returns
  // the cycles run: n, or fewer when the stop flag was raised.
  long cycle(long n, const ServoTargets& targets = {}, const Progress& progress = {},
             long progress_every = 0);
  double time_step() const;                    // Δt = f·2·sqrt(m_min/k_max) (docs/model.md §6)
  // The step's stiffness against every binder's: the fraction the step is of 2·sqrt(m_min/k_total)
  // (k_total counting every binder's instantaneous stiffness), and whether that is past the safe
  // limit of §6. All 0 while there is no step.
  struct TimeStepCheck {
    double dt = 0, k_max = 0, k_total = 0, fraction = 0, effective_fraction = 0, safe_fraction = 0;
    bool unsafe = false;
  };
  TimeStepCheck time_step_check() const;
  ServoClip servo_clip() const;  // (not part of the state: a RESTART starts it at 0)

  void plot_save();                            // PLOT SAVE: reference for displacements, rotations
  void reset_rotations();                      // RESET
  // PROBE: state saved, strain increment applied over one cycle, then zero rate to 500 cycles in
  // all (no servo), returns Δσ/Δε of the component (E1M2: (Δσ11−Δσ22)/(Δε11−Δε22); E12: Δσ12/Δε12),
  // state restored. E23 and E31 throw (ed23, ed31 are not used, as in ASBAL).
  double probe(ProbeComponent c, double strain_increment = 1e-4, long cycles = 500);
  // The specimen linearised about its current state at angular frequency ω ≥ 0 (dem/linearisation.hpp):
  // the contacts with stiffness, from the law (law->complex_stiffness; the built-in law's split into
  // aggregate and binder models). Prepares the pair constants as cycle() does; the state is unchanged.
  // Throws std::invalid_argument for ω < 0 or a law that does not give its complex stiffness.
  Linearisation linearise(double omega);

  // --- reading ---------------------------------------------------------------------------------
  Measurement measure() const;
  const Settings& settings() const;            // everything the setters set
  const SurfacePair& surface_pair(int isurf, int jsurf) const;  // NORMAL … COHESION of a pair, 1..5
  const SizeType& size_type(int isize) const;  // RADIUS, DENSITY, HERTZ of a size type, 1..5
  std::array<double, 6> strain_rates() const;  // ed11 ed22 ed33 ed12 ed23 ed31 (servo-adjusted)
  const Particles& particles() const;          // positions in [0, L), fluctuating velocities, …
  int contact_count() const;
  // the Verlet list: pairs listed (contacts and pairs within the skin) and rebuilds so far
  struct NeighbourStats {
    long listed_pairs = 0, rebuilds = 0;
  };
  NeighbourStats neighbour_stats() const;
  ContactView contact(int i) const;
  std::vector<ContactView> contacts() const;
  Vec3 cell() const;                           // lx, ly, lz
  long cycle_count() const;
  double time() const;

  // --- whole state -----------------------------------------------------------------------------
  // capture/restore copy everything that determines the future (bitwise continuation); the law,
  // thread count and progress callback are not state (the law's name is).
  EngineState capture() const;
  void restore(const EngineState& s);
  std::vector<std::uint8_t> serialize() const;           // native byte order (little-endian hosts)
  void deserialize(const std::vector<std::uint8_t>& bytes);  // throws std::runtime_error if malformed

 private:
  friend struct EngineTesting;  // dem/engine_testing.hpp
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asbal::dem
