// `porebench drag` (harness/Drag.hpp, harness/DragCommand.cpp): the flux control reaches the target
// Re, the normalised drag agrees with the permeability it implies (Stokes: F_tot = mu U_s V / (k N))
// and with Zick & Homsy 1982 for a simple-cubic cell, and bad input exits with code 2.
#include "harness/Drag.hpp"

#include "dem/PackingGenerator.hpp"
#include "lbm/Permeability.hpp"
#include "reference/zick_homsy/zick_homsy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

constexpr double kRadius = 0.5e-3;

dem::PermeabilityProblem simpleCubic(double phi) {
  const double cell = dem::latticeCellSize(dem::Lattice::SimpleCubic, kRadius, phi);
  dem::PermeabilityProblem p;
  p.packing = dem::latticePacking(dem::Lattice::SimpleCubic, {1, 1, 1}, kRadius, cell);
  p.axis = 2;
  return p;
}

TEST(Drag, PnmFluxControlReachesReAndMatchesItsPermeabilityInStokesFlow) {
  const dem::PermeabilityProblem p = simpleCubic(0.343);
  const harness::FluidModelRow& row = harness::fluidModel("pnm");
  // inertial=false set by the user: the Stokes network, whose k does not depend on the drive.
  auto options = row.permeabilityDefaults();
  const harness::DragResult r = harness::fixedBedDrag(row, p, options, 0.5, {"inertial"});
  EXPECT_NEAR(r.reynolds, 0.5, 1e-5);
  const dem::PermeabilityResult k = row.permeability(p, row.permeabilityDefaults(), 0);
  const double d = 2.0 * kRadius;
  const double expected = r.porosity * p.packing.box.volume() / (3.0 * M_PI * d * k.permeability_m2);
  EXPECT_NEAR(r.normalizedDrag / expected, 1.0, 1e-4);
  EXPECT_NEAR(r.normalizedTotalForce * r.porosity, r.normalizedDrag, 1e-12);
}

TEST(Drag, PnmInertialTermRaisesTheDragWithRe) {
  const dem::PermeabilityProblem p = simpleCubic(0.343);
  const harness::FluidModelRow& row = harness::fluidModel("pnm");
  const auto low = harness::fixedBedDrag(row, p, row.permeabilityDefaults(), 0.1, {});
  const auto high = harness::fixedBedDrag(row, p, row.permeabilityDefaults(), 100.0, {});
  EXPECT_NEAR(high.reynolds, 100.0, 1e-3);
  EXPECT_GT(high.normalizedDrag, 1.05 * low.normalizedDrag);
}

// Z&H Table 2: K = F_tot / (6 pi mu a U_s) = F_tot / (3 pi mu d U_s). SC at phi = 0.125, 16 cells/d,
// Re = 0.1 (inertia a ~1e-3 effect): within 3 %, the permeability suite's tolerance for TRT with
// Bouzidi at this resolution; the flux control within its tolerance 1e-3 of the target.
TEST(Drag, LbmFluxControlReachesReAndMatchesZickHomsy) {
  const dem::PermeabilityProblem p = simpleCubic(0.125);
  const harness::FluidModelRow& row = harness::fluidModel("lbm");
  auto options = row.permeabilityDefaults();
  std::any_cast<lbm::LbmOptions&>(options).resolution = 16.0;
  const harness::DragResult r = harness::fixedBedDrag(row, p, options, 0.1, {});
  EXPECT_NEAR(r.reynolds / 0.1, 1.0, 1.5e-3);
  EXPECT_NEAR(r.normalizedTotalForce / reference::zick_homsy::dragK(0.125), 1.0, 0.03);
}

TEST(Drag, NonPeriodicFlowAxisIsRefused) {
  dem::PermeabilityProblem p = simpleCubic(0.2);
  p.packing.periodic = {true, true, false};
  const harness::FluidModelRow& row = harness::fluidModel("pnm");
  EXPECT_THROW(harness::fixedBedDrag(row, p, row.permeabilityDefaults(), 1.0, {}), std::invalid_argument);
}

int porebench(const std::string& args, const fs::path& dir) {
  const std::string command =
      std::string(POREBENCH_EXE) + " " + args + " > " + (dir / "console.txt").string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(DragCli, WritesTheKeysAndRefusesBadInputWithCode2) {
  const fs::path dir = fs::temp_directory_path() / ("porebench_drag_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "sc.csv");
    csv << "x,y,z,r\n0.001,0.001,0.001,0.0005\n";
  }
  const std::string base = "drag --packing " + (dir / "sc.csv").string() + " --box 0,0,0,0.002,0.002,0.002";
  ASSERT_EQ(porebench(base + " --reynolds 1 --json " + (dir / "d.json").string(), dir), 0);
  std::ifstream in(dir / "d.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key : {"\"normalized_drag\"", "\"reynolds\"", "\"porosity\"", "\"wall_s\"",
                          "\"component_wall_s\"", "\"diagnostics\""})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  EXPECT_EQ(porebench(base + " --reynolds 0", dir), 2);
  EXPECT_EQ(porebench(base + " --reynolds 1 --periodic x,y", dir), 2);
  EXPECT_EQ(porebench(base + " --reynolds 1 --set no_such_key=1", dir), 2);
  EXPECT_FALSE(fs::exists(dir / "e.json"));
  fs::remove_all(dir);
}

} // namespace
