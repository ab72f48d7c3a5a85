// Observer output: the progress line, CSV series, and the VTK/PVD series read back by VTK's own
// readers (python3-vtk9). The read-back FAILS when python3-vtk9 is missing: a series nobody
// can open is not verified.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

#include "proppant/io/csv.hpp"
#include "proppant/solver.hpp"

using namespace proppant;
using Solver = solver::TenCateSettlingSphere;

namespace {
Solver make_small() {
  geometry::Box box({Vec3(0.012, 0.008, 0.016),
                     {12, 8, 16},
                     {geometry::BoxAxis::periodic, geometry::BoxAxis::walls, geometry::BoxAxis::walls}});
  Solver::Params p;
  p.flow.max_time_step = 2e-3;
  p.dem.time_step = 1e-4;
  p.dem.time_step_check = dem::TimeStepCheck::allow_unsafe;
  dem::Material m;
  m.density = 1500.0;
  Solver s(box, rheology::Newtonian({1e-3}), {m}, p);
  dem::ParticleSpec a;
  a.position = Vec3(0.004, 0.004, 0.010);
  a.radius = 0.002;
  s.add_particle(a);
  a.position = Vec3(0.009, 0.004, 0.006);
  a.radius = 0.0015;
  a.angular_velocity = Vec3(0.0, 3.0, 0.0);
  s.add_particle(a);
  return s;
}
}  // namespace

TEST_CASE("The progress line shows time, steps per second and the ETA, and is quiet off a terminal",
          "[solver][observers]") {
  CHECK(solver::Progress::line(0.112, 0.5, 412.3, 942.0) == "t 0.112/0.5 s  412 steps/s  ETA 0:15:42");
  std::ostringstream os;
  {
    Solver s = make_small();
    auto obs = std::tuple{solver::Progress(4e-3, solver::ProgressOutput::always, &os, 0.0)};
    s.run(4e-3, obs);
  }
  const std::string text = os.str();
  CHECK(text.find("t 0.004/0.004 s") != std::string::npos);
  CHECK(text.back() == '\n');  // the destructor ends the line
  // ctest runs tests with stderr on a pipe: the automatic mode stays quiet.
  if (::isatty(2) != 1) CHECK(!solver::Progress(1.0).enabled());
  CHECK(!solver::Progress(1.0, solver::ProgressOutput::never).enabled());
  CHECK_THROWS_WITH(solver::Progress(0.0), "Progress: t_end = 0 is outside (0, inf)");
}

TEST_CASE("CSV series write a summary row per call and a row per particle", "[solver][observers][io]") {
  const auto dir = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "solver_csv";
  {
    Solver s = make_small();
    auto obs =
        std::tuple{solver::CsvSeries(dir / "summary.csv", {"z0", "n"},
                                     [](const Solver& q) {
                                       return std::vector<double>{q.particles().position[0].z(),
                                                                  static_cast<double>(q.particles().size())};
                                     }),
                   solver::every_steps(2, solver::ParticleCsv(dir / "particles.csv"))};
    s.run(8e-3, obs);  // 4 steps
  }
  const auto sum = io::read_csv(dir / "summary.csv");
  CHECK(sum.rows() == 5);
  CHECK(sum.column("t").front() == 0.0);
  CHECK(sum.column("z0").front() == 0.010);
  CHECK(sum.column("z0").back() < 0.010);  // it sank
  const auto per = io::read_csv(dir / "particles.csv");
  CHECK(per.rows() == 3 * 2);  // steps 0, 2, 4; two particles each
  CHECK(per.column("id")[1] == 1.0);
  CHECK(per.column("wy")[1] == 3.0);
}

TEST_CASE("The PVD series lists particle and field snapshots that VTK's readers open",
          "[solver][observers][vtk]") {
  const auto dir = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "solver_pvd";
  std::filesystem::remove_all(dir);
  Solver s = make_small();
  auto obs = std::tuple{solver::every(4e-3, solver::PvdSeries(dir))};
  s.run(8e-3, obs);  // snapshots at 0, 4, 8 ms
  REQUIRE(std::filesystem::exists(dir / "series.pvd"));
  const Vec3 x1 = s.particles().position[1];
  const Vec3 u = s.flow().cell_velocity(3, 4, 5);
  const auto script = dir / "read.py";
  const auto result = dir / "read.txt";
  {
    std::ofstream py(script);
    py << "import sys, os, xml.etree.ElementTree as ET\n"
          "import vtk\n"  // no fallback: a missing python3-vtk9 fails the test
          "root = ET.parse(sys.argv[1]).getroot()\n"
          "sets = root.find('Collection').findall('DataSet')\n"
          "base = os.path.dirname(sys.argv[1])\n"
          "out = open(sys.argv[2], 'w')\n"
          "out.write('%d\\n' % len(sets))\n"
          "last = {}\n"
          "for d in sets:\n"
          "    last[d.get('part')] = (float(d.get('timestep')), os.path.join(base, d.get('file')))\n"
          "t, f = last['0']\n"
          "r = vtk.vtkPolyDataReader(); r.SetFileName(f); r.ReadAllScalarsOn(); r.ReadAllVectorsOn(); "
          "r.Update()\n"
          "p = r.GetOutput()\n"
          "out.write('%.17g %d %.17g %.17g %.17g %.17g\\n' % ((t, p.GetNumberOfPoints()) + p.GetPoint(1) + "
          "(p.GetPointData().GetArray('angular_velocity').GetTuple3(1)[1],)))\n"
          "t, f = last['1']\n"
          "r = vtk.vtkXMLImageDataReader(); r.SetFileName(f); r.Update()\n"
          "img = r.GetOutput()\n"
          "u = img.GetCellData().GetArray('velocity').GetTuple3(3 + 12 * (4 + 8 * 5))\n"
          "out.write('%.17g %d %.17g %.17g %.17g\\n' % ((t, img.GetNumberOfCells()) + u))\n";
  }
  std::ostringstream cmd;
  cmd << "/usr/bin/python3 '" << script.string() << "' '" << (dir / "series.pvd").string() << "' '"
      << result.string() << "'";
  INFO("python3-vtk9 must be installed (Debian package; cmake/scripts/bootstrap.sh installs it)");
  REQUIRE(std::system(cmd.str().c_str()) == 0);
  std::ifstream in(result);
  int sets = 0, np = 0, nc = 0;
  double t0 = 0, px = 0, py = 0, pz = 0, wy = 0, t1 = 0, ux = 0, uy = 0, uz = 0;
  in >> sets >> t0 >> np >> px >> py >> pz >> wy >> t1 >> nc >> ux >> uy >> uz;
  CHECK(sets == 6);  // 3 times x (particles, fields)
  CHECK(t0 == s.time());
  CHECK(t1 == s.time());
  CHECK(np == 2);
  CHECK(px == x1.x());  // 17 digits: exact
  CHECK(py == x1.y());
  CHECK(pz == x1.z());
  CHECK(wy == s.particles().angular_velocity[1].y());
  CHECK(nc == 12 * 8 * 16);
  CHECK(ux == u.x());
  CHECK(uy == u.y());
  CHECK(uz == u.z());
}
