#include "deck/vtk_writer.hpp"

#include <filesystem>
#include <cstdint>
#include <span>
#include <type_traits>

#include <fmt/format.h>

#include "deck/file_util.hpp"

namespace asbal::deck {
namespace {

// VTK XML PolyData with its arrays in raw appended binary (little-endian hosts, UInt64 block
// headers): about a fifth of the ASCII form's size, and read back bit for bit.
class PolyData {
 public:
  std::string xml;  // the elements up to the appended data

  template <class T, class F>
  void array(const char* name, int comps, long n, F value) {
    xml += fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
                       "offset=\"{}\"/>\n",
                       vtk_type<T>(), name, comps, data_.size());
    const std::uint64_t bytes = static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(comps) * sizeof(T);
    put(&bytes, sizeof bytes);
    for (long i = 0; i < n; ++i)
      for (int k = 0; k < comps; ++k) {
        const T v = static_cast<T>(value(i, k));
        put(&v, sizeof v);
      }
  }
  void vec_array(const char* name, std::span<const dem::Vec3> v) {
    array<double>(name, 3, static_cast<long>(v.size()), [&](long i, int k) { return v[i][k]; });
  }
  void connectivity(const char* tag, long cells, int per_cell, const std::vector<std::int64_t>* points = nullptr) {
    xml += fmt::format("<{}>\n", tag);
    array<std::int64_t>("connectivity", 1, cells * per_cell, [&](long i, int) { return points ? (*points)[i] : i; });
    array<std::int64_t>("offsets", 1, cells, [&](long i, int) { return (i + 1) * per_cell; });
    xml += fmt::format("</{}>\n", tag);
  }
  std::string file() const {
    return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n<PolyData>\n" +
           xml + "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_" + data_ + "\n</AppendedData>\n</VTKFile>\n";
  }

 private:
  template <class T>
  static const char* vtk_type() {
    if constexpr (std::is_same_v<T, double>) return "Float64";
    else if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
    else return "Int64";
  }
  void put(const void* p, std::size_t n) { data_.append(static_cast<const char*>(p), n); }
  std::string data_;
};

std::string piece(long points, long verts, long lines) {
  return fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" "
                     "NumberOfPolys=\"0\">\n",
                     points, verts, lines);
}

}  // namespace

std::string particles_vtp(const dem::Particles& p) {
  const long n = p.size();
  PolyData d;
  d.xml = piece(n, n, 0) + "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  d.array<double>("radius", 1, n, [&](long i, int) { return p.radius[i]; });
  d.vec_array("velocity", p.vel);
  d.vec_array("spin", p.spin);
  d.vec_array("displacement", p.disp_since_save);
  d.array<std::int32_t>("size_type", 1, n, [&](long i, int) { return p.size_type[i]; });
  d.array<std::int32_t>("surface_type", 1, n, [&](long i, int) { return p.surf_type[i]; });
  d.array<std::int32_t>("id", 1, n, [&](long i, int) { return i + 1; });
  d.xml += "</PointData>\n<Points>\n";
  d.vec_array("position", p.pos);
  d.xml += "</Points>\n";
  d.connectivity("Verts", n, 1);
  return d.file();
}

std::string contacts_vtp(const dem::Particles& p, const std::vector<dem::ContactView>& c) {
  const long n = static_cast<long>(c.size());
  PolyData d;
  d.xml = piece(2 * n, 0, n) + "<CellData Scalars=\"normal_force\" Vectors=\"shear_force\">\n";
  d.array<double>("normal_force", 1, n, [&](long i, int) { return c[i].fn; });
  d.array<double>("shear_force", 3, n, [&](long i, int k) { return c[i].fs[k]; });
  d.array<std::int32_t>("type", 1, n, [&](long i, int) {
    return c[i].type == dem::ContactType::TypeI ? 1 : c[i].type == dem::ContactType::TypeII ? 2 : 0;
  });
  d.array<double>("gap", 1, n, [&](long i, int) { return c[i].gap; });
  d.array<std::int32_t>("sliding", 1, n, [&](long i, int) { return c[i].sliding ? 1 : 0; });
  d.array<std::int32_t>("bond", 1, n, [&](long i, int) { return c[i].bond; });
  d.xml += "</CellData>\n<Points>\n";
  // each contact from a's centre to the centre of b's nearest image, so lines never span the cell
  d.array<double>("position", 3, 2 * n, [&](long j, int k) {
    const auto& v = c[j / 2];
    return j % 2 == 0 ? p.pos[v.a][k] : p.pos[v.a][k] + v.branch[k];
  });
  d.xml += "</Points>\n";
  d.connectivity("Lines", n, 2);
  return d.file();
}

std::string cell_vtp(const dem::Vec3& L, double shear_step) {
  // the 8 corners of the periodic cell; the face at y = ly is offset by the shear step in x
  std::vector<dem::Vec3> corner;
  for (int k = 0; k < 8; ++k) {
    const double y = (k & 2) ? L.y() : 0;
    corner.push_back({((k & 1) ? L.x() : 0) + ((k & 2) ? shear_step : 0), y, (k & 4) ? L.z() : 0});
  }
  std::vector<std::int64_t> edges;
  for (int a = 0; a < 8; ++a)
    for (int bit : {1, 2, 4})
      if (!(a & bit)) edges.push_back(a), edges.push_back(a | bit);
  PolyData d;
  d.xml = piece(8, 0, 12) + "<Points>\n";
  d.vec_array("position", corner);
  d.xml += "</Points>\n";
  d.connectivity("Lines", 12, 2, &edges);
  return d.file();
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
  write_file_atomic(fmt::format(fmt::runtime(stem), "cell"), cell_vtp(e.cell(), e.measure().shear_step));
  steps_.push_back({cyc, e.time()});
  write_pvd(particles_pvd(), "particles");
  write_pvd(contacts_pvd(), "contacts");
}

void VtkWriter::write_pvd(const std::string& path, const std::string& kind) const {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& st : steps_) {
    s += fmt::format("<DataSet timestep=\"{}\" part=\"0\" file=\"{}_vtk/{}_{:08d}.vtp\"/>\n", st.time, name_, kind,
                     st.cycle);
    s += fmt::format("<DataSet timestep=\"{}\" part=\"1\" name=\"cell\" file=\"{}_vtk/cell_{:08d}.vtp\"/>\n",
                     st.time, name_, st.cycle);
  }
  s += "</Collection>\n</VTKFile>\n";
  write_file_atomic(path, s);
}

}  // namespace asbal::deck
