// LbmMpi: the slab decomposition (lbm/Decomposition.hpp) gives one rank's result. Run under mpirun
// with 2 ranks (tests/lbm/CMakeLists.txt, registered only when CMake found MPI); every rank computes
// the permeability split into slabs and, alone, on the whole lattice, and the two must agree to
// 1e-12 relative. Tolerance: the sums over ranks (forces, the per-particle mass shift of Bouzidi's
// bounce-back, the flow rate) add the same terms in another order, ~1e-16 per step; the populations
// of the owned cells are otherwise computed as on one rank. A wrong or late halo (one population
// set missing, the exchange after the bounce-back) changes k at the 1e-3 level or more.
#include "lbm/Decomposition.hpp"
#include "lbm/Permeability.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mpi.h>
#include <string>

namespace {

// Three spheres (d = 0.3 mm) in a 0.6 mm cube, 8 cells/d, so 16 planes along z: one sphere crosses
// the periodic z boundary, one the boundary between the two slabs (z = 0.3 mm).
dem::PermeabilityProblem threeSpheres(std::array<bool, 3> periodic, int axis) {
  dem::PermeabilityProblem p;
  p.packing.box = {{0, 0, 0}, {0.6e-3, 0.6e-3, 0.6e-3}};
  p.packing.periodic = periodic;
  p.packing.centre = {{0.15e-3, 0.15e-3, 0.0}, {0.45e-3, 0.3e-3, 0.3e-3}, {0.2e-3, 0.45e-3, 0.45e-3}};
  if (!periodic[2]) // a walled or open z: keep the spheres inside the box
    p.packing.centre[0].z = 0.16e-3;
  p.packing.radius = {0.15e-3, 0.15e-3, 0.15e-3};
  p.axis = axis;
  p.viscosity = 1e-3;
  p.density = 1000.0;
  return p;
}

double diagnostic(const dem::PermeabilityResult& r, const std::string& name) {
  for (const auto& [key, value] : r.diagnostics)
    if (key == name)
      return value;
  ADD_FAILURE() << "no diagnostic " << name;
  return NAN;
}

void expectSlabsEqualOneRank(const dem::PermeabilityProblem& problem, lbm::LbmOptions options) {
  const lbm::Communicator* world = lbm::mpiWorld();
  if (!world)
    GTEST_SKIP() << "needs mpirun -np 2 or more";
  options.threads = 1;
  options.comm = nullptr;
  const dem::PermeabilityResult one = lbm::computePermeability(problem, options);
  options.comm = world;
  const dem::PermeabilityResult slabs = lbm::computePermeability(problem, options);
  auto rel = [](double a, double b) { return std::abs(a - b) / std::max(std::abs(a), 1e-300); };
  EXPECT_LE(rel(one.permeability_m2, slabs.permeability_m2), 1e-12)
      << one.permeability_m2 << " vs " << slabs.permeability_m2;
  EXPECT_LE(rel(one.pressure_drop_pa, slabs.pressure_drop_pa), 1e-12);
  EXPECT_LE(rel(one.flow_rate_m3_s, slabs.flow_rate_m3_s), 1e-12);
  EXPECT_EQ(one.porosity, slabs.porosity);
  // The force balance is looser: the momentum-exchange terms +-(f_i + b) per link are ~w_i and cancel
  // down to the net drag (~1e-5 of their sum at Re 0.01), so any change of summation order moves the
  // total by ~1e-16 / 1e-5; one rank's two mapping schemes already differ by ~1e-12 to 1e-11.
  EXPECT_LE(std::abs(one.force_balance_rel_error - slabs.force_balance_rel_error), 1e-10);
  if (world->rank() == 0)
    std::printf("k: one rank %.17g, %d slabs %.17g, relative difference %.3g\n", one.permeability_m2,
                world->size(), slabs.permeability_m2, rel(one.permeability_m2, slabs.permeability_m2));
  EXPECT_EQ(diagnostic(one, "steps"), diagnostic(slabs, "steps"));
  EXPECT_EQ(diagnostic(one, "particle_links"), diagnostic(slabs, "particle_links"));
  EXPECT_LE(rel(diagnostic(one, "mach_max"), diagnostic(slabs, "mach_max")), 1e-12);
  EXPECT_EQ(diagnostic(slabs, "ranks"), double(world->size()));
}

lbm::LbmOptions eightCellsPerDiameter() {
  lbm::LbmOptions o;
  o.resolution = 8.0;
  o.tolerance = 1e-7;
  return o;
}

TEST(LbmMpi, SlabsEqualOneRankPeriodicBodyForceBouzidi) {
  expectSlabsEqualOneRank(threeSpheres({true, true, true}, 0), eightCellsPerDiameter());
}

TEST(LbmMpi, SlabsEqualOneRankFlowAlongTheSplitAxis) {
  // Periodic z, the body force along the split axis: the flow crosses the slab boundaries.
  expectSlabsEqualOneRank(threeSpheres({true, true, true}, 2), eightCellsPerDiameter());
}

TEST(LbmMpi, SlabsEqualOneRankPressurePlanesOnTheSplitAxis) {
  // Open z: the inlet on the first rank, the outlet on the last; walls on y.
  expectSlabsEqualOneRank(threeSpheres({true, false, false}, 2), eightCellsPerDiameter());
}

TEST(LbmMpi, SlabsEqualOneRankWallsOnTheSplitAxisLaddSinglePrecision) {
  lbm::LbmOptions o = eightCellsPerDiameter();
  o.boundaryLaw = lbm::BoundaryLaw::Ladd;
  o.precision = lbm::Precision::Single;
  expectSlabsEqualOneRank(threeSpheres({true, true, false}, 0), o);
}

TEST(LbmMpi, FewerThanTwoPlanesPerRankIsRefused) {
  const lbm::Communicator* world = lbm::mpiWorld();
  if (!world)
    GTEST_SKIP() << "needs mpirun -np 2 or more";
  // A 0.3 x 0.3 x 0.075 mm box at dx = 0.0375 mm: 2 planes along z, fewer than 2 per rank.
  dem::PermeabilityProblem p;
  p.packing.box = {{0, 0, 0}, {0.3e-3, 0.3e-3, 0.075e-3}};
  p.packing.periodic = {true, true, true};
  p.packing.centre = {{0.15e-3, 0.15e-3, 0.0375e-3}};
  p.packing.radius = {0.05e-3};
  p.axis = 0;
  p.viscosity = 1e-3;
  p.density = 1000.0;
  lbm::LbmOptions o;
  o.resolution = 2.7; // d = 0.1 mm: 8.1 cells on x, rounded to 8, dx = 0.0375 mm
  o.comm = world;
  try {
    lbm::computePermeability(p, o);
    ADD_FAILURE() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than 2"), std::string::npos) << e.what();
  }
}

} // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) // one report: rank 0's (every rank checks, and mpirun fails if any rank fails)
    delete ::testing::UnitTest::GetInstance()->listeners().Release(
        ::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  const int rc = RUN_ALL_TESTS();
  MPI_Finalize();
  return rc;
}
