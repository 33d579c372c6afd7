// ParaView files: particles as .vtp points (radius, velocity, spin, displacement, types, id),
// contacts as .vtp lines (normal force, shear force, type, gap, sliding), the cell's outline as
// .vtp lines, and one .pvd time series for particles and one for contacts, each with the cell as
// its part 1, rewritten after every snapshot (all files by temporary name and rename). The arrays
// are raw appended binary.
#pragma once

#include <string>
#include <vector>

#include "dem/engine.hpp"

namespace asbal::deck {

std::string particles_vtp(const dem::Particles& p);
std::string contacts_vtp(const dem::Particles& p, const std::vector<dem::ContactView>& c);
std::string cell_vtp(const dem::Vec3& edges, double shear_step);

class VtkWriter {
 public:
  // Files go to DIR/NAME_vtk/, the .pvd files to DIR/NAME_particles.pvd and DIR/NAME_contacts.pvd.
  VtkWriter(std::string dir, std::string name);
  void snapshot(const dem::Engine& e);
  int snapshots() const { return static_cast<int>(steps_.size()); }
  std::string particles_pvd() const;
  std::string contacts_pvd() const;

 private:
  struct Step {
    long cycle;
    double time;
  };
  void write_pvd(const std::string& path, const std::string& kind) const;
  std::string dir_, name_;
  std::vector<Step> steps_;
};

}  // namespace asbal::deck
