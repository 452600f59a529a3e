// Unit tests of the pore network: geometry kernels against closed forms, conservation (pore mass
// residual, force balance), invariances, input errors and the hard cases of issue 3.
#include "dem/InstabilityError.hpp"
#include "dempnm/FlowNetwork.hpp"
#include "dempnm/GeometryKernels.hpp"
#include "dempnm/NestedDissection.hpp"
#include "dempnm/Permeability.hpp"
#include "dempnm/PnmFluidModel.hpp"
#include "dempnm/PressureSolver.hpp"
#include "tests/pnm/PnmTestPackings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

namespace {

using dem::Vec3;
using dempnm::computePermeability;
using dempnm::PnmOptions;
using pnmtest::diagnostic;
constexpr double kPi = std::numbers::pi;

// --- pressure solver: geometric nested dissection against METIS --------------------------------

// A 3-D grid Laplacian (n^3 unknowns, random conductances, Dirichlet rows on the z = 0 face).
struct GridSystem {
  std::vector<std::array<double, 3>> position;
  std::vector<std::pair<int, int>> pairs;
  std::vector<double> weight, diagonal, rhs;
};
GridSystem gridSystem(int n) {
  GridSystem g;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  auto id = [n](int i, int j, int k) { return (k * n + j) * n + i; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        g.position.push_back({double(i), double(j), double(k)});
        g.diagonal.push_back(k == 0 ? 1.0 : 0.0);
        g.rhs.push_back(u(rng) - 0.5);
        if (i + 1 < n)
          g.pairs.emplace_back(id(i, j, k), id(i + 1, j, k));
        if (j + 1 < n)
          g.pairs.emplace_back(id(i, j, k), id(i, j + 1, k));
        if (k + 1 < n)
          g.pairs.emplace_back(id(i, j, k), id(i, j, k + 1));
      }
  for (std::size_t p = 0; p < g.pairs.size(); ++p)
    g.weight.push_back(u(rng));
  return g;
}

TEST(PnmSolver, NestedDissectionIsAPermutationAndMatchesMetis) {
  const GridSystem g = gridSystem(14);
  std::vector<int> perm = dempnm::nestedDissectionOrder(g.position, g.pairs);
  ASSERT_EQ(perm.size(), g.position.size());
  std::sort(perm.begin(), perm.end());
  for (std::size_t k = 0; k < perm.size(); ++k)
    ASSERT_EQ(perm[k], static_cast<int>(k));
  const int n = static_cast<int>(g.position.size());
  dempnm::PressureSolver nd, metis;
  nd.setPattern(n, g.pairs, g.position);
  metis.setPattern(n, g.pairs);
  nd.factorize(g.weight, g.diagonal);
  metis.factorize(g.weight, g.diagonal);
  std::vector<double> xNd, xMetis;
  nd.solve(g.rhs, xNd);
  metis.solve(g.rhs, xMetis);
  double diff = 0.0, scale = 0.0;
  for (int i = 0; i < n; ++i) {
    diff = std::max(diff, std::abs(xNd[i] - xMetis[i]));
    scale = std::max(scale, std::abs(xMetis[i]));
  }
  // Both are direct solves of the same SPD system: agreement to round-off (condition ~1e3).
  EXPECT_LT(diff, 1e-11 * scale);
  // Fill (supernodal, padding included): measured ND/METIS = 1.57 on this 14^3 grid (1.31 on the
  // 8 000-sphere walled pore graph). Bound 1.75: an order without working separators is worse.
  EXPECT_LT(static_cast<double>(nd.factorNonzeros()), 1.75 * static_cast<double>(metis.factorNonzeros()))
      << nd.factorNonzeros() << " vs METIS " << metis.factorNonzeros();
}

// A matrix that is not positive definite is refused with what makes it so (PressureSolver.cpp,
// matrixProblem): the message names the cause the expanded-bed u_mb ramps need to tell apart.
std::string factorError(const std::vector<double>& weight, const std::vector<double>& diagonal) {
  // Two chains 0-1 and 2-3; only unknown 0 is tied to a fixed pressure unless `diagonal` says more.
  dempnm::PressureSolver s;
  s.setPattern(4, {{0, 1}, {2, 3}});
  try {
    s.factorize(weight, diagonal);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

// pressure_solve = float_refined (dempnm/FloatFactor.hpp): a float copy of the supernodal factor
// with iterative refinement in double. On a bed large enough for CHOLMOD's supernodal factor, it
// must take at least one refinement step (so the float path ran), reach the relative residual asked
// for, and give the double solve's k to 1e-9 at the default 1e-10; with 1e-6 asked, k to 1e-4. (k
// sums window fluxes g (p_i - p_j), so its relative error is about 100x the relative residual:
// measured 1.2e-11 at a residual of 2.0e-13, 2.1e-5 at 1.5e-7.)
TEST(PnmSolver, FloatRefinedSolveReachesItsResidualAndTheDoubleSolvesK) {
  const auto p = pnmtest::randomBed(0.40, 2000, {true, true, false}, 3);
  dempnm::PnmOptions o;
  dempnm::FlowNetwork reference(p, o);
  reference.solve(100.0);
  o.pressureSolve = "float_refined";
  dempnm::FlowNetwork mixed(p, o);
  mixed.solve(100.0);
  EXPECT_GE(mixed.solveRefinements(), 1);
  EXPECT_LE(mixed.solveResidual(), 1e-10);
  EXPECT_NEAR(mixed.permeability() / reference.permeability(), 1.0, 1e-9);
  o.pressureSolveTolerance = 1e-6;
  dempnm::FlowNetwork loose(p, o);
  loose.solve(100.0);
  EXPECT_LE(loose.solveResidual(), 1e-6);
  EXPECT_NEAR(loose.permeability() / reference.permeability(), 1.0, 1e-4);
  std::printf("float_refined: residual %.3g after %d step(s); at 1e-6: %.3g after %d, k off by %.3g\n",
              mixed.solveResidual(), mixed.solveRefinements(), loose.solveResidual(),
              loose.solveRefinements(), loose.permeability() / reference.permeability() - 1.0);
  o.pressureSolve = "single";
  EXPECT_THROW(dempnm::FlowNetwork(p, o), std::invalid_argument);
}

TEST(PnmSolver, ANonPositiveDefiniteMatrixIsRefusedNamingItsCause) {
  EXPECT_EQ(factorError({1.0, 1.0}, {1.0, 0.0, 1.0, 0.0}), "no error");
  const std::string floating = factorError({1.0, 1.0}, {1.0, 0.0, 0.0, 0.0});
  EXPECT_NE(
      floating.find("2 unknown(s), the first 2, have no path of conducting throats to a fixed pressure"),
      std::string::npos)
      << floating;
  const std::string cut = factorError({0.0, 1.0}, {1.0, 0.0, 1.0, 0.0});
  EXPECT_NE(cut.find("1 unknown(s), the first 1, have no path"), std::string::npos) << cut;
  const std::string nan = factorError({NAN, 1.0}, {1.0, 0.0, 1.0, 0.0});
  EXPECT_NE(nan.find("the weight of the pair (0, 1) is nan"), std::string::npos) << nan;
  const std::string negative = factorError({1.0, 1.0}, {1.0, 0.0, -2.0, 0.0});
  EXPECT_NE(negative.find("the boundary term of unknown 2 is -2"), std::string::npos) << negative;
}

// --- kernels against closed forms -------------------------------------------------------------

TEST(PnmKernels, SolidAngleOfOctantAndRegularTetrahedron) {
  EXPECT_NEAR(dempnm::kernels::solidAngle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), kPi / 2.0, 1e-14);
  // Regular tetrahedron vertex: 3 acos(1/3) - pi = 0.5512855984 sr.
  const Vec3 a{1, 1, 1}, b{1, -1, -1}, c{-1, 1, -1}, d{-1, -1, 1};
  EXPECT_NEAR(dempnm::kernels::solidAngle(b - a, c - a, d - a), 3.0 * std::acos(1.0 / 3.0) - kPi, 1e-14);
}

TEST(PnmKernels, LensVolumeAndAreaLimits) {
  // Equal spheres at d = r: h = r, V = pi h^2 (d^2 + 4 d r) / (12 d) = 5 pi r^3 / 12.
  EXPECT_NEAR(dempnm::kernels::lensVolume(1.0, 1.0, 1.0), 5.0 * kPi / 12.0, 1e-14);
  EXPECT_EQ(dempnm::kernels::lensVolume(1.0, 1.0, 2.0), 0.0);
  // Equal discs at d = r: 2 r^2 (pi/3 - sqrt(3)/4)... = r^2 (2 pi / 3 - sqrt(3) / 2).
  EXPECT_NEAR(dempnm::kernels::lensArea(1.0, 1.0, 1.0), 2.0 * kPi / 3.0 - std::sqrt(3.0) / 2.0, 1e-14);
}

TEST(PnmKernels, ClippedTetrahedronVolumeAndCap) {
  // Corner tetrahedron (0, e_x, e_y, e_z) of volume 1/6 clipped by x >= 0.5 leaves the corner
  // tetrahedron at e_x scaled by 1/2: volume 1/48; the cap is the triangle of area 1/8.
  const std::array<Vec3, 4> x{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  const dempnm::kernels::HalfSpace h{{0.5, 0, 0}, {1, 0, 0}, 0};
  const auto ct = dempnm::kernels::clipTetrahedron(x, &h, 1);
  EXPECT_NEAR(ct.volume, 1.0 / 48.0, 1e-15);
  EXPECT_NEAR(ct.capArea[0], 1.0 / 8.0, 1e-15);
  const auto whole = dempnm::kernels::clipTetrahedron(x, nullptr, 0);
  EXPECT_NEAR(whole.volume, 1.0 / 6.0, 1e-15);
}

// --- conservation -----------------------------------------------------------------------------

TEST(PnmConservation, PeriodicSimpleCubicMassAndForceBalance) {
  for (double phi : {0.125, 0.343, 0.5235987755982988}) {
    const auto r = computePermeability(pnmtest::simpleCubic(phi, 2));
    EXPECT_LT(diagnostic(r, "mass_residual_rel"), 1e-10) << "phi " << phi;
    EXPECT_LT(r.force_balance_rel_error, 1e-8) << "phi " << phi;
    EXPECT_NEAR(r.porosity, 1.0 - phi, 1e-12);
    EXPECT_NEAR(diagnostic(r, "porosity_from_pores"), 1.0 - phi, 1e-9);
    EXPECT_EQ(diagnostic(r, "unmatched_facets"), 0.0);
  }
}

TEST(PnmConservation, WalledRandomBedMassAndForceBalance) {
  // Inlet/outlet along z, walls on x and y (spheres may cross the walls: a hard case too).
  auto p = pnmtest::randomBed(0.44, 300, {true, true, true}, 3);
  p.packing.periodic = {false, false, false};
  for (const char* law : {"thompson_fogler", "chareyre_hydraulic_radius"}) {
    PnmOptions o;
    o.conductance = law;
    const auto r = computePermeability(p, o);
    EXPECT_GT(r.permeability_m2, 0.0);
    EXPECT_LT(diagnostic(r, "mass_residual_rel"), 1e-10) << law;
    EXPECT_LT(diagnostic(r, "inlet_outlet_flow_mismatch_rel"), 1e-10) << law;
    EXPECT_LT(r.force_balance_rel_error, 1e-8) << law;
  }
}

TEST(PnmConservation, PeriodicXYWithInletOutletAlongZ) {
  const auto p = pnmtest::randomBed(0.44, 300, {true, true, false}, 5);
  const auto r = computePermeability(p);
  EXPECT_LT(diagnostic(r, "mass_residual_rel"), 1e-10);
  EXPECT_LT(diagnostic(r, "inlet_outlet_flow_mismatch_rel"), 1e-10);
  EXPECT_LT(r.force_balance_rel_error, 1e-8);
}

TEST(PnmConservation, ParticleForcesOpposeTheFlowAndSumToPressureDropTimesArea) {
  const auto p = pnmtest::randomBed(0.40, 300, {true, true, true}, 11);
  dempnm::FlowNetwork net(p, PnmOptions{});
  net.solve(10.0);
  net.computeForces();
  Vec3 sum;
  for (const Vec3& f : net.particleForces())
    sum += f;
  // Fully periodic: no walls, so the particles carry all of dP A along +z (flow direction).
  EXPECT_NEAR(sum.z, 10.0 * net.crossSection(), 1e-8 * 10.0 * net.crossSection());
  EXPECT_NEAR(sum.x, 0.0, 1e-8 * 10.0 * net.crossSection());
}

TEST(PnmConservation, MovingBedVolumeRateEntersThePoreBalance) {
  // Paper Eq. 4 with the -dV/dt term: sum_j q_ij = -dV_i/dt for every free pore.
  const auto p = pnmtest::randomBed(0.44, 250, {true, true, false}, 41);
  dempnm::FlowNetwork net(p, PnmOptions{});
  net.solve(1.0);
  const double q0 = net.flowRate();
  std::vector<double> rate(net.tessellation().pores.size());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& r : rate)
    r = 1e-3 * q0 * u(rng);
  net.solve(1.0, rate);
  EXPECT_LT(net.massResidualRelative(), 1e-10);
  std::vector<double> balance(rate.size(), 0.0);
  for (std::size_t t = 0; t < net.tessellation().throats.size(); ++t) {
    const auto& th = net.tessellation().throats[t];
    if (th.pore[0] == th.pore[1])
      continue;
    balance[th.pore[0]] += net.throatFlux()[t];
    balance[th.pore[1]] -= net.throatFlux()[t];
  }
  // Interior pores (no wall site): the balance holds with the volume rate.
  int checked = 0;
  for (std::size_t i = 0; i < rate.size(); ++i) {
    bool interior = true;
    for (int s : net.tessellation().pores[i].site)
      interior = interior && net.tessellation().sites[s].face < 0;
    if (!interior)
      continue;
    EXPECT_NEAR(balance[i] + rate[i], 0.0, 1e-10 * std::abs(q0)) << "pore " << i;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// --- invariance -------------------------------------------------------------------------------

TEST(PnmInvariance, TranslationRotationPermutationPeriodic) {
  const auto p = pnmtest::randomBed(0.42, 250, {true, true, true}, 21);
  const double k0 = computePermeability(p).permeability_m2;
  const Vec3 d{0.37e-3, -1.13e-3, 2.9e-4};
  EXPECT_NEAR(computePermeability(pnmtest::translated(p, d, true)).permeability_m2 / k0, 1.0, 1e-10);
  // Periodic: moving the particles but not the box re-wraps them (a different set of ghosts).
  EXPECT_NEAR(computePermeability(pnmtest::translated(p, d, false)).permeability_m2 / k0, 1.0, 1e-10);
  EXPECT_NEAR(computePermeability(pnmtest::rotatedZ(p)).permeability_m2 / k0, 1.0, 1e-10);
  EXPECT_NEAR(computePermeability(pnmtest::permuted(p, 99)).permeability_m2 / k0, 1.0, 1e-10);
}

TEST(PnmInvariance, TranslationRotationPermutationWalled) {
  auto p = pnmtest::randomBed(0.44, 250, {true, true, true}, 23);
  p.packing.periodic = {false, false, false};
  const double k0 = computePermeability(p).permeability_m2;
  EXPECT_NEAR(computePermeability(pnmtest::translated(p, {1e-3, 2e-3, -3e-3}, true)).permeability_m2 / k0,
              1.0, 1e-10);
  EXPECT_NEAR(computePermeability(pnmtest::rotatedZ(p)).permeability_m2 / k0, 1.0, 1e-10);
  EXPECT_NEAR(computePermeability(pnmtest::permuted(p, 5)).permeability_m2 / k0, 1.0, 1e-10);
}

// --- hard cases: finite and reported ------------------------------------------------------------

TEST(PnmHardCases, OverlappingSpheresPorosityIsExact) {
  // SC with r = 0.55 s: each sphere overlaps its 6 neighbours (no triple overlap while r < s/sqrt(2)),
  // solid = 4/3 pi r^3 - 3 lens(r, r, s) per cell.
  const double s = 1e-3, r = 0.55e-3;
  dem::PermeabilityProblem p;
  p.packing = dem::latticePacking(dem::Lattice::SimpleCubic, {2, 2, 2}, 1e-4, s); // positions only
  for (double& ri : p.packing.radius)
    ri = r;
  p.viscosity = 1e-3;
  const auto res = computePermeability(p);
  const double solid = 4.0 / 3.0 * kPi * r * r * r - 3.0 * dempnm::kernels::lensVolume(r, r, s);
  EXPECT_NEAR(res.porosity, 1.0 - solid / (s * s * s), 1e-12);
  EXPECT_NEAR(diagnostic(res, "porosity_from_pores"), res.porosity, 1e-9);
  EXPECT_TRUE(std::isfinite(res.permeability_m2));
  EXPECT_GT(res.permeability_m2, 0.0);
  EXPECT_LT(res.force_balance_rel_error, 1e-8);
}

TEST(PnmHardCases, NearTouchingAndTouchingSimpleCubicAreContinuous) {
  // Gap 1e-9 of the radius: the permeability must be close to the touching array's.
  const auto touching =
      computePermeability(pnmtest::simpleCubic(dem::maxSolidFraction(dem::Lattice::SimpleCubic), 2));
  const double phi = dem::maxSolidFraction(dem::Lattice::SimpleCubic) * std::pow(1.0 - 1e-9, 3);
  const auto near = computePermeability(pnmtest::simpleCubic(phi, 2));
  EXPECT_TRUE(std::isfinite(near.permeability_m2));
  EXPECT_NEAR(near.permeability_m2 / touching.permeability_m2, 1.0, 1e-6);
}

TEST(PnmHardCases, SliverTetrahedraFromAPerturbedLattice) {
  // An SC lattice perturbed by 1e-7 of the spacing: co-spherical sets break into slivers.
  auto p = pnmtest::simpleCubic(0.343, 3);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double s = p.packing.box.size().x / 3.0;
  for (auto& c : p.packing.centre)
    c += Vec3{u(rng), u(rng), u(rng)} * (1e-7 * s);
  const auto r = computePermeability(p);
  const auto r0 = computePermeability(pnmtest::simpleCubic(0.343, 3));
  EXPECT_TRUE(std::isfinite(r.permeability_m2));
  EXPECT_GT(r.permeability_m2, 0.0);
  EXPECT_LT(r.force_balance_rel_error, 1e-8);
  EXPECT_LT(diagnostic(r, "mass_residual_rel"), 1e-10);
  // Slivers change which diagonal splits a face, not the physics: same K within 50 %.
  EXPECT_NEAR(r.permeability_m2 / r0.permeability_m2, 1.0, 0.5);
  RecordProperty("sliver_k_ratio", std::to_string(r.permeability_m2 / r0.permeability_m2));
}

TEST(PnmHardCases, ClosedThroatsIsolatePoresAndAreCounted) {
  // SC with r = 0.72 s > s / sqrt(2): every face throat is closed by the overlaps, each cubic pore
  // is sealed. One component is kept, the others are isolated and counted; no flow.
  const double s = 1e-3;
  dem::PermeabilityProblem p;
  p.packing = dem::latticePacking(dem::Lattice::SimpleCubic, {2, 2, 2}, 1e-4, s);
  for (double& ri : p.packing.radius)
    ri = 0.72e-3;
  p.viscosity = 1e-3;
  const auto r = computePermeability(p);
  EXPECT_GT(diagnostic(r, "isolated_pores"), 0.0);
  EXPECT_EQ(r.permeability_m2, 0.0);
  EXPECT_LT(r.force_balance_rel_error, 1e-8); // the solid carries dP A
}

TEST(PnmHardCases, ParticleExactlyOnThePeriodicBoundary) {
  // The SC lattice shifted by half a cell puts every centre exactly on the box faces.
  auto p = pnmtest::simpleCubic(0.343, 2);
  const double s = p.packing.box.size().x / 2.0;
  const auto r0 = computePermeability(p);
  const auto r1 = computePermeability(pnmtest::translated(p, {-0.5 * s, -0.5 * s, -0.5 * s}, false));
  EXPECT_TRUE(std::isfinite(r1.permeability_m2));
  EXPECT_LT(r1.force_balance_rel_error, 1e-8);
  EXPECT_NEAR(r1.permeability_m2 / r0.permeability_m2, 1.0, 1e-6);
}

// --- flux control -------------------------------------------------------------------------------

TEST(PnmFluxControl, ViscousReachesTheTargetWithRelaxationHalf) {
  const auto p = pnmtest::randomBed(0.42, 250, {true, true, false}, 31);
  const auto k = computePermeability(p).permeability_m2;
  const double u = 0.01;
  const auto fc = dempnm::solveForSuperficialVelocity(p, u);
  EXPECT_TRUE(fc.converged);
  EXPECT_NEAR(fc.superficialVelocity / u, 1.0, 1e-6);
  EXPECT_GT(fc.iterations, 1);
  // Darcy: dP = mu U L / k.
  const double l = p.packing.box.size().z;
  EXPECT_NEAR(fc.pressureDrop / (p.viscosity * u * l / k), 1.0, 2e-6);
}

TEST(PnmFluxControl, InertialTermRaisesThePressureDropAndVanishesAtLowRe) {
  const auto p = pnmtest::randomBed(0.42, 250, {true, true, false}, 31);
  PnmOptions visc, inert;
  inert.inertial = true;
  for (double u : {1e-6, 0.5}) {
    const auto fv = dempnm::solveForSuperficialVelocity(p, u, visc);
    const auto fi = dempnm::solveForSuperficialVelocity(p, u, inert);
    ASSERT_TRUE(fi.converged);
    EXPECT_LT(diagnostic(fi.result, "mass_residual_rel"), 1e-10);
    EXPECT_GE(fi.pressureDrop, fv.pressureDrop);
    if (u < 1e-3) {
      EXPECT_NEAR(fi.pressureDrop / fv.pressureDrop, 1.0, 1e-3);
      // Negligible inertia: the chord iterations on the viscous factor converge alone, no
      // refactorisation (FlowNetwork::solve).
      EXPECT_GE(diagnostic(fi.result, "chord_iterations"), 1.0);
      EXPECT_EQ(diagnostic(fi.result, "newton_iterations"), 0.0);
    } else {
      EXPECT_GT(fi.pressureDrop / fv.pressureDrop, 1.01);
    }
  }
}

// --- input errors -------------------------------------------------------------------------------

TEST(PnmInput, ErrorsNameTheProblem) {
  auto p = pnmtest::simpleCubic(0.2, 1);
  PnmOptions o;
  o.conductance = "darcy";
  try {
    computePermeability(p, o);
    FAIL() << "unknown law accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thompson_fogler"), std::string::npos);
  }
  auto bad = p;
  bad.packing.radius[0] = -1.0;
  EXPECT_THROW(computePermeability(bad), std::invalid_argument);
  auto visc = p;
  visc.viscosity = 0.0;
  EXPECT_THROW(computePermeability(visc), std::invalid_argument);
  dem::PermeabilityProblem empty;
  empty.packing.box = dem::Box{{0, 0, 0}, {1, 1, 1}};
  EXPECT_THROW(computePermeability(empty), std::invalid_argument);
}

TEST(PnmFluidModelInput, ParticleLeavingTheBoxIsAnInstabilityNamingTimeParticleAndFix) {
  // A bed blown out of the top of the network's box (stability suite pnm_coupled_particles_leave_top):
  // the exchange in which a centre is above the non-periodic top face must stop with
  // dem::InstabilityError naming the time, the exchange step, the particle, its position, the box and
  // the fix, not std::invalid_argument from the tessellation. The exchange before it must run.
  const auto p = pnmtest::randomBed(0.44, 60, {true, true, false}, 5);
  std::vector<dem::Vec3> x = p.packing.centre, v(x.size()), w(x.size());
  const std::vector<double> r = p.packing.radius;
  dempnm::PnmFluidConfig o;
  o.box = p.packing.box;
  o.viscosity = 1.8e-5;
  o.density = 1.2;
  o.fluidTimeStep = 1e-4;
  o.initialPressureDrop = 10.0;
  dempnm::PnmFluidModel model(o);
  std::vector<dem::Vec3> f(x.size()), t(x.size());
  model.exchange({x, v, w, r, 0.0}, f, t);
  EXPECT_GT(model.superficialRelativeVelocity(), 0.0);
  const std::size_t out = 9;
  x[out].z = o.box.hi.z + 0.3 * r[out];
  try {
    model.exchange({x, v, w, r, 1e-4}, f, t);
    FAIL() << "a centre above the box was accepted";
  } catch (const dem::InstabilityError& e) {
    const std::string m = e.what();
    std::printf("%s\n", m.c_str());
    EXPECT_EQ(e.particle(), out);
    EXPECT_EQ(e.step(), 1u);
    EXPECT_NE(m.find("particle 9"), std::string::npos);
    EXPECT_NE(m.find("t = 0.0001 s"), std::string::npos);
    EXPECT_NE(m.find("step 1"), std::string::npos);
    EXPECT_NE(m.find("blown out"), std::string::npos);
    EXPECT_NE(m.find("superficial velocity"), std::string::npos);
    EXPECT_NE(m.find("enlarge the box"), std::string::npos);
  }
}

} // namespace
