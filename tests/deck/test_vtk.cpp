// The ParaView files read back by an independent reader: VTK's own XML reader (Debian's
// python3-vtk9 for /usr/bin/python3), checking array names, component counts and sizes.
#include <gtest/gtest.h>

#include <cstdlib>

#include <fmt/format.h>

#include "deck/vtk_writer.hpp"
#include "test_support.hpp"

namespace asbal::deck {
namespace {

using testing::read_text;
using testing::scratch_dir;
using testing::small_deck_head;
using testing::write_text;

constexpr const char* kPython = "/usr/bin/python3";

const char* kCheck = R"(
import sys, xml.etree.ElementTree as ET, vtk
d = sys.argv[1]
for kind in ("particles", "contacts"):
    every = ET.parse(f"{d}/v_{kind}.pvd").getroot().find("Collection").findall("DataSet")
    sets = [s for s in every if s.get("part") == "0"]
    print(kind, "steps", len(sets), " ".join(s.get("timestep") for s in sets))
    cells = [s for s in every if s.get("part") == "1"]
    c = vtk.vtkXMLPolyDataReader()
    c.SetFileName(f"{d}/" + cells[-1].get("file"))
    c.Update()
    b = c.GetOutput().GetBounds()
    print(kind, "cell", len(cells), "points", c.GetOutput().GetNumberOfPoints(), "lines", c.GetOutput().GetNumberOfLines(),
          "bounds", " ".join(f"{x:.6g}" for x in b))
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(f"{d}/" + sets[-1].get("file"))
    r.Update()
    pd = r.GetOutput()
    print(kind, "points", pd.GetNumberOfPoints(), "verts", pd.GetNumberOfVerts(), "lines", pd.GetNumberOfLines())
    data = pd.GetPointData() if kind == "particles" else pd.GetCellData()
    for i in range(data.GetNumberOfArrays()):
        a = data.GetArray(i)
        print(kind, "array", a.GetName(), a.GetNumberOfComponents(), a.GetNumberOfTuples(), repr(a.GetRange(0)))
)";

TEST(DeckVtk, ParaviewFilesReadBackWithVtk) {
  if (std::system((std::string(kPython) + " -c 'import vtk' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << kPython << " has no vtk module (Debian package python3-vtk9); ParaView files not read back";
  std::string dir = scratch_dir("vtk");
  write_text(dir + "/v.dat", small_deck_head() + "PARAVIEW 10\nC 25\nSTOP\n");
  Deck deck = parse_deck_file(dir + "/v.dat");
  RunOptions o;
  o.out_dir = dir;
  Interpreter in(deck, o);
  RunSummary r = in.run();
  const int contacts = in.engine()->contact_count();
  ASSERT_EQ(r.vtk_snapshots, 4);  // cycles 0 (PARAVIEW), 10, 20 and the end, 25
  write_text(dir + "/check.py", kCheck);
  ASSERT_EQ(std::system((std::string(kPython) + " " + dir + "/check.py " + dir + " > " + dir + "/result.txt 2>&1").c_str()), 0)
      << read_text(dir + "/result.txt");
  std::string got = read_text(dir + "/result.txt");
  auto has = [&](const std::string& line) { EXPECT_NE(got.find(line + "\n"), std::string::npos) << line << "\n" << got; };
  EXPECT_NE(got.find("particles steps 4 0 "), std::string::npos) << got;
  EXPECT_NE(got.find(fmt::format(" {}\ncontacts", r.final.time)), std::string::npos) << got;  // last timestep = end time
  has("particles points 12 verts 12 lines 0");
  const dem::Vec3 L = in.engine()->cell();
  has(fmt::format("particles cell 4 points 8 lines 12 bounds 0 {:.6g} 0 {:.6g} 0 {:.6g}", L.x(), L.y(), L.z()));
  EXPECT_NE(read_text(dir + "/v_vtk/particles_00000025.vtp").find("<AppendedData encoding=\"raw\">"), std::string::npos);
  has("particles array radius 1 12 (5.0, 5.0)");  // RAD 5 1
  EXPECT_NE(got.find("particles array velocity 3 12 "), std::string::npos);
  EXPECT_NE(got.find("particles array spin 3 12 "), std::string::npos);
  EXPECT_NE(got.find("particles array displacement 3 12 "), std::string::npos);
  has("particles array size_type 1 12 (1.0, 1.0)");
  has("particles array id 1 12 (1.0, 12.0)");
  EXPECT_NE(got.find("contacts steps 4 0 "), std::string::npos) << got;
  has(fmt::format("contacts points {} verts 0 lines {}", 2 * contacts, contacts));
  EXPECT_NE(got.find(fmt::format("contacts array normal_force 1 {} ", contacts)), std::string::npos) << got;
  EXPECT_NE(got.find(fmt::format("contacts array shear_force 3 {} ", contacts)), std::string::npos) << got;
  EXPECT_NE(got.find(fmt::format("contacts array type 1 {} ", contacts)), std::string::npos) << got;
}

}  // namespace
}  // namespace asbal::deck
