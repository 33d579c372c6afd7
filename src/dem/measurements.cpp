// GLOBE and the summary of the flowchart: averaged quantities of docs/model.md §7.
#include <cmath>

#include <Eigen/Eigenvalues>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

Measurement Engine::measure() const {
  const EngineState& s = impl_->s;
  const Particles& p = s.p;
  Measurement m;
  m.cycle = s.cycle;
  m.time = s.time;
  m.dt = impl_->dt();
  m.lx = s.cell.x();
  m.ly = s.cell.y();
  m.lz = s.cell.z();
  m.shear_step = s.shear_step;
  m.e11 = s.strain[0];
  m.e22 = s.strain[1];
  m.e33 = s.strain[2];
  m.ev = m.e11 + m.e22 + m.e33;
  m.ed = (2.0 / 3.0) * (m.e33 - m.e11);
  m.ed11 = s.rate[0];
  m.ed22 = s.rate[1];
  m.ed33 = s.rate[2];
  m.ed12 = s.rate[3];

  const Eigen::Matrix3d sym = 0.5 * (s.stress + s.stress.transpose());
  m.s11 = sym(0, 0);
  m.s22 = sym(1, 1);
  m.s33 = sym(2, 2);
  m.s12 = sym(0, 1);
  m.s23 = sym(1, 2);
  m.s31 = sym(2, 0);
  m.s0 = (m.s11 + m.s22 + m.s33) / 3.0;
  m.s1ms2 = 0.5 * (m.s11 + m.s22);
  m.q_signed = m.s33 - m.s1ms2;
  m.q = std::abs(m.q_signed);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sym, Eigen::EigenvaluesOnly);
  m.sp1 = eig.eigenvalues()[0];
  m.sp2 = eig.eigenvalues()[1];
  m.sp3 = eig.eigenvalues()[2];

  double vs = 0, ke = 0, disp = 0, rot = 0;
  for (int i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    vs += (4.0 / 3.0) * M_PI * r * r * r;
    ke += 0.5 * p.mass[i] * p.vel[i].squaredNorm() + 0.5 * p.inertia[i] * p.spin[i].squaredNorm();
    disp = std::max(disp, p.disp_since_save[i].norm());
    rot = std::max(rot, p.rot_since_save[i].norm());
  }
  m.vma = 1.0 - vs / (m.lx * m.ly * m.lz);
  m.kinetic_energy = ke;
  m.max_rel_disp = disp;
  m.max_rotation_deg = rot * 180.0 / M_PI;

  impl_->for_each_contact([&](const ContactView& c) {
    ++m.n_contacts;
    const bool carries = c.type != ContactType::None && (c.fn != 0 || c.fs.squaredNorm() != 0);
    if (carries) ++m.n_force;
    if (c.type == ContactType::TypeI) ++m.n_type1;
    if (c.type == ContactType::TypeII) ++m.n_type2;
    if (carries && c.sliding) ++m.n_sliding;
    m.n_bond_intact += c.bond == law::kBondIntact;
    m.n_bond_softening += c.bond == law::kBondSoftening;
    m.n_bond_broken += c.bond == law::kBondBroken;
    const double rmin = std::min(p.radius[c.a], p.radius[c.b]);
    m.max_overlap_ratio = std::max(m.max_overlap_ratio, -c.gap / rmin);
  });
  m.coord = p.size() > 0 ? 2.0 * static_cast<double>(m.n_force) / p.size() : 0.0;
  m.sliding_fraction = m.n_force > 0 ? static_cast<double>(m.n_sliding) / static_cast<double>(m.n_force) : 0.0;
  return m;
}

}  // namespace asbal::dem
