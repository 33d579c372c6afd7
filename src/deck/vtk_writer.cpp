#include "deck/vtk_writer.hpp"

#include <filesystem>
#include <span>

#include <fmt/format.h>

#include "deck/file_util.hpp"

namespace asbal::deck {
namespace {

const char* kHead =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
const char* kTail = "</Piece>\n</PolyData>\n</VTKFile>\n";

template <class F>
std::string array(const char* type, const char* name, int comps, int n, F value) {
  std::string s = fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
                              type, name, comps);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < comps; ++k) s += fmt::format("{} ", value(i, k));
    s += '\n';
  }
  return s + "</DataArray>\n";
}

std::string vec_array(const char* name, std::span<const dem::Vec3> v) {
  return array("Float64", name, 3, static_cast<int>(v.size()), [&](int i, int k) { return v[i][k]; });
}

std::string connectivity(const char* tag, int cells, int per_cell) {
  std::string s = fmt::format("<{}>\n", tag);
  s += array("Int64", "connectivity", 1, cells * per_cell, [](int i, int) { return i; });
  s += array("Int64", "offsets", 1, cells, [&](int i, int) { return (i + 1) * per_cell; });
  return s + fmt::format("</{}>\n", tag);
}

}  // namespace

std::string particles_vtp(const dem::Particles& p) {
  int n = p.size();
  std::string s = kHead;
  s += fmt::format("<Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n", n);
  s += "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  s += array("Float64", "radius", 1, n, [&](int i, int) { return p.radius[i]; });
  s += vec_array("velocity", p.vel);
  s += vec_array("spin", p.spin);
  s += vec_array("displacement", p.disp_since_save);
  s += array("Int32", "size_type", 1, n, [&](int i, int) { return static_cast<int>(p.size_type[i]); });
  s += array("Int32", "surface_type", 1, n, [&](int i, int) { return static_cast<int>(p.surf_type[i]); });
  s += array("Int32", "id", 1, n, [&](int i, int) { return i + 1; });
  s += "</PointData>\n<Points>\n" + vec_array("position", p.pos) + "</Points>\n";
  s += connectivity("Verts", n, 1);
  return s + kTail;
}

std::string contacts_vtp(const dem::Particles& p, const std::vector<dem::ContactView>& c) {
  int n = static_cast<int>(c.size());
  std::string s = kHead;
  s += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                   2 * n, n);
  s += "<CellData Scalars=\"normal_force\" Vectors=\"shear_force\">\n";
  s += array("Float64", "normal_force", 1, n, [&](int i, int) { return c[i].fn; });
  s += array("Float64", "shear_force", 3, n, [&](int i, int k) { return c[i].fs[k]; });
  s += array("Int32", "type", 1, n, [&](int i, int) {
    return c[i].type == dem::ContactType::TypeI ? 1 : c[i].type == dem::ContactType::TypeII ? 2 : 0;
  });
  s += array("Float64", "gap", 1, n, [&](int i, int) { return c[i].gap; });
  s += array("Int32", "sliding", 1, n, [&](int i, int) { return c[i].sliding ? 1 : 0; });
  s += "</CellData>\n<Points>\n";
  // each contact from a's centre to the centre of b's nearest image, so lines never span the cell
  s += array("Float64", "position", 3, 2 * n, [&](int j, int k) {
    const auto& v = c[j / 2];
    return j % 2 == 0 ? p.pos[v.a][k] : p.pos[v.a][k] + v.branch[k];
  });
  s += "</Points>\n" + connectivity("Lines", n, 2);
  return s + kTail;
}

VtkWriter::VtkWriter(std::string dir, std::string name) : dir_(std::move(dir)), name_(std::move(name)) {}

std::string VtkWriter::particles_pvd() const { return dir_ + "/" + name_ + "_particles.pvd"; }
std::string VtkWriter::contacts_pvd() const { return dir_ + "/" + name_ + "_contacts.pvd"; }

void VtkWriter::snapshot(const dem::Engine& e) {
  long cyc = e.cycle_count();
  if (!steps_.empty() && steps_.back().cycle == cyc) return;
  std::filesystem::create_directories(dir_ + "/" + name_ + "_vtk");
  std::string stem = fmt::format("{}/{}_vtk/{{}}_{:08d}.vtp", dir_, name_, cyc);
  write_file_atomic(fmt::format(fmt::runtime(stem), "particles"), particles_vtp(e.particles()));
  write_file_atomic(fmt::format(fmt::runtime(stem), "contacts"), contacts_vtp(e.particles(), e.contacts()));
  steps_.push_back({cyc, e.time()});
  write_pvd(particles_pvd(), "particles");
  write_pvd(contacts_pvd(), "contacts");
}

void VtkWriter::write_pvd(const std::string& path, const std::string& kind) const {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& st : steps_)
    s += fmt::format("<DataSet timestep=\"{}\" part=\"0\" file=\"{}_vtk/{}_{:08d}.vtp\"/>\n", st.time, name_, kind,
                     st.cycle);
  s += "</Collection>\n</VTKFile>\n";
  write_file_atomic(path, s);
}

}  // namespace asbal::deck
