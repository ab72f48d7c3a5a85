// VTK output read back with a real VTK reader (Debian's python3-vtk9, required).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

TEST_CASE("Flow fields written as VTK image data are read back by VTK's own XML reader", "[cfd][vtk][io]") {
  const MacGrid grid({6, 5, 4}, Vec3(0.6, 0.5, 0.4), Vec3(1.0, 2.0, 3.0));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({0.1}), p);
  flow.set_velocity([](const Vec3& x) { return Vec3(x[1] - 2.0, 0.0, 0.0); });
  const std::filesystem::path out = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "cfd_vtk_roundtrip.vti";
  write_flow_vtk(flow, out);
  REQUIRE(std::filesystem::exists(out));
  // Expected values computed here, independently of the reader.
  const Vec3 u_cell = flow.cell_velocity(2, 3, 1);
  const Index id = 2 + 6 * (3 + 5 * 1);

  // The reader is a required test dependency (README: apt-get install python3-vtk9): without it
  // this test fails instead of passing unchecked (issue 9, defect 5).
  INFO("python3-vtk9 is required for this test: apt-get install python3-vtk9 (file written to " << out
                                                                                                << ")");
  REQUIRE(std::system("/usr/bin/python3 -c 'import vtk' > /dev/null 2>&1") == 0);
  const std::filesystem::path script = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "cfd_vtk_read.py";
  const std::filesystem::path result = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "cfd_vtk_read.txt";
  {
    std::ofstream py(script);
    py << "import sys, vtk\n"
          "r = vtk.vtkXMLImageDataReader()\n"
          "r.SetFileName(sys.argv[1])\n"
          "r.Update()\n"
          "img = r.GetOutput()\n"
          "cd = img.GetCellData()\n"
          "u = cd.GetArray('velocity').GetTuple3(int(sys.argv[3]))\n"
          "with open(sys.argv[2], 'w') as f:\n"
          "    f.write('%d %d %d\\n' % img.GetDimensions())\n"
          "    f.write('%.17g %.17g %.17g\\n' % img.GetOrigin())\n"
          "    f.write('%d\\n' % img.GetNumberOfCells())\n"
          "    f.write('%.17g %.17g %.17g\\n' % u)\n"
          "    f.write('%d\\n' % (cd.GetArray('pressure') is not None))\n";
  }
  // Built with a stream: GCC 12 reports a false -Wrestrict on chained std::string operator+.
  std::ostringstream cmd_stream;
  cmd_stream << "/usr/bin/python3 '" << script.string() << "' '" << out.string() << "' '" << result.string()
             << "' " << id;
  const std::string cmd = cmd_stream.str();
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(result);
  int dx = 0, dy = 0, dz = 0, cells = 0, has_p = 0;
  double ox = 0, oy = 0, oz = 0, ux = 0, uy = 0, uz = 0;
  in >> dx >> dy >> dz >> ox >> oy >> oz >> cells >> ux >> uy >> uz >> has_p;
  CHECK(dx == 7);  // points = cells + 1
  CHECK(dy == 6);
  CHECK(dz == 5);
  CHECK(cells == 120);
  CHECK(ox == 1.0);
  CHECK(oy == 2.0);
  CHECK(oz == 3.0);
  CHECK(ux == u_cell[0]);  // 17 digits: exact round trip
  CHECK(uy == u_cell[1]);
  CHECK(uz == u_cell[2]);
  CHECK(has_p == 1);
}

TEST_CASE("VTK writer rejects arrays of the wrong length", "[cfd][vtk][io][errors]") {
  CHECK_THROWS_WITH(io::write_vtk_image(std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "bad.vti",
                                        {2, 2, 2}, Vec3::Zero(), Vec3::Ones(), {{"p", {1.0, 2.0}}}),
                    "write_vtk_image: p.size = 2 is outside [8, 8]");
}
