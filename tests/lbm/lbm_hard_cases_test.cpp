// Moving particles and hard cases: a sphere moving through a periodic box at Re ~ 0.1 (drag vs
// Zick & Homsy 1982, reference/zick_homsy), total momentum of fluid + free particle conserved,
// Galilean invariance across a periodic boundary, covering/uncovering every step, two touching
// spheres, tau = 0.505 at Re = 100 in a periodic 7.5 d cell, the stability checks of Units and of
// computePermeability (Mach refused up front), its non-convergence message, and Bouzidi reaching the
// steady state on a random packing (its mass leak).
#include "ScUnitCell.hpp"
#include "dem/PackingGenerator.hpp"
#include "lbm/Permeability.hpp"
#include "lbm/Solver.hpp"
#include "lbm/Units.hpp"
#include "reference/zick_homsy/zick_homsy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace lbm;

std::unique_ptr<Solver> periodicBox(int n, double tau = 1.0) {
  SolverConfig c;
  c.nx = c.ny = c.nz = n;
  c.tau = tau;
  auto s = Solver::create(c);
  s->geometry().buildWallLinks();
  s->setRemapEachStep(true);
  return s;
}

TEST(LbmMovingSphere, DragMatchesZickHomsyAtLowRe) {
  // Sphere (d = 12 lu) moving at V = 0.02 lu/step along x through a 16^3 periodic box, fluid
  // pushed by a body force g: in the sphere's frame this is Stokes flow through an SC array at
  // phi = 0.221 (Galilean invariance), K = g V_box/(6 pi nu a U_s), with U_s the superficial
  // velocity relative to the sphere. The sphere crosses the periodic boundary (it travels 40 lu).
  // (A dilute box relaxes too slowly for ctest: the Darcy time k/nu is 860 steps at phi = 0.03,
  // 29 here.) Tolerances: against the same sphere held fixed (computePermeability, same lattice)
  // 1.5 %, the Galilean-invariance error of moving bounce-back with refilling; against Z&H 4 %,
  // because at 12 cells per diameter the fixed sphere itself is 2.5 % low (docs/lbm.md; the 3 % figure
  // of the issue is for >= 24 cells).
  const int L = 16;
  const double a = 6.0, V = 0.02, nu = 1.0 / 6.0;
  const double phi = 4.0 / 3.0 * M_PI * a * a * a / (L * L * L);
  const double kRef = reference::zick_homsy::dragK(phi);
  const double usTarget = 0.1 * nu / (2 * a); // Re = U_s d / nu = 0.1
  const double g = 6 * M_PI * nu * a * kRef * usTarget / (L * L * L);
  auto s = periodicBox(L);
  s->setBodyForce({g, 0, 0});
  s->initialise([&](int, int, int) { return CellState{1.0, {V, 0, 0}}; });
  LatticeSphere p{{10.3, 7.7, 8.2}, a, {V, 0, 0}, {}};
  s->setParticles({p});
  s->mapParticles();
  double fSum = 0, usSum = 0;
  int samples = 0;
  const int steps = 2000;
  for (int t = 0; t < steps; ++t) {
    p.centre.x = std::fmod(10.3 + V * t, double(L));
    s->setParticles({p});
    s->step();
    if (t >= steps - 400) {
      fSum += s->particleForce()[0].x;
      const dem::Vec3 j = s->fluidMomentum();
      const double fluidCells = double(s->geometry().fluidCellCount());
      usSum += (j.x - V * fluidCells) / double(L * L * L); // relative to the sphere, rho ~ 1
      ++samples;
    }
  }
  const double us = usSum / samples, f = fSum / samples;
  const double K = g * L * L * L / (6 * M_PI * nu * a * us);
  const double fluidCells = double(s->geometry().fluidCellCount());
  // The same sphere fixed, same lattice (dx = d/12, L = 16 dx).
  dem::PermeabilityProblem pr;
  const double dx = 1e-4;
  pr.packing.box = {{0, 0, 0}, {L * dx, L * dx, L * dx}};
  pr.packing.periodic = {true, true, true};
  pr.packing.centre = {{0.5 * L * dx, 0.5 * L * dx, 0.5 * L * dx}};
  pr.packing.radius = {a * dx};
  pr.axis = 0;
  pr.viscosity = 1e-3;
  pr.density = 1000;
  LbmOptions o;
  o.resolution = 2 * a;
  const double kFixed =
      L * L * L * dx * dx * dx / (6 * M_PI * a * dx * computePermeability(pr, o).permeability_m2);
  std::printf(
      "moving sphere: Re %.3f, K %.4f vs fixed %.4f (%+.4f) vs Z&H %.4f (%+.4f), F_MEM/(g N_fluid) %.5f\n",
      us * 2 * a / nu, K, kFixed, K / kFixed - 1, kRef, K / kRef - 1, f / (g * fluidCells));
  EXPECT_NEAR(K / kFixed, 1.0, 0.015);
  EXPECT_NEAR(K / kRef, 1.0, 0.04);
  EXPECT_NEAR(f / (g * fluidCells), 1.0, 0.01); // steady momentum balance
}

TEST(LbmMovingSphere, FreeSphereConservesTotalMomentum) {
  // A free sphere (density ratio 4) launched at 0.02 lu/step into fluid at rest, no driving: the
  // momentum it loses goes into the fluid through momentum exchange plus the covering and
  // refilling corrections. Tolerance 2 % of the initial momentum over 300 steps: the
  // Galilean-invariant exchange and the equilibrium refill are not exactly conservative
  // (the measured drift was not recovered: docs/lbm.md, 'Measurements').
  auto s = periodicBox(24);
  s->initialise([](int, int, int) { return CellState{1.0, {}}; });
  const double a = 4.0, mass = 4.0 * 4.0 / 3.0 * M_PI * a * a * a;
  LatticeSphere p{{8.2, 12.1, 11.7}, a, {0.02, 0.0, 0.0}, {}};
  s->setParticles({p});
  s->mapParticles();
  const double p0 = mass * p.velocity.x + s->fluidMomentum().x;
  double worst = 0;
  for (int t = 0; t < 300; ++t) {
    s->setParticles({p});
    s->step();
    p.velocity += s->particleForce()[0] / mass;
    p.centre += p.velocity;
    for (int a3 = 0; a3 < 3; ++a3)
      p.centre[a3] = std::fmod(p.centre[a3] + 24.0, 24.0);
    const double total = mass * p.velocity.x + s->fluidMomentum().x;
    worst = std::max(worst, std::abs(total - p0) / std::abs(p0));
  }
  std::printf("free sphere: particle velocity %.5f after 300 steps, worst momentum drift %.3e\n",
              p.velocity.x, worst);
  EXPECT_LT(p.velocity.x, 0.02); // it slowed down
  EXPECT_LT(worst, 0.02);
}

TEST(LbmHardCases, SphereCoMovingWithFluidFeelsNoForceAcrossPeriodicBoundary) {
  // Galilean invariance (Wen et al. 2014): a sphere moving with the fluid feels no net force, also
  // while it straddles and crosses the periodic boundary. Bounds: the time-averaged force below
  // 1 % of the Stokes drag 6 pi nu a V the sphere would feel in fluid at rest; single steps
  // fluctuate (a covered or refilled node moves rho V at once) and are bounded by one Stokes drag.
  const int L = 20;
  const double a = 3.5, V = 0.03, nu = 1.0 / 6.0;
  auto s = periodicBox(L);
  s->initialise([&](int, int, int) { return CellState{1.0, {V, V, 0}}; });
  LatticeSphere p{{16.0, 17.3, 9.6}, a, {V, V, 0}, {}};
  s->setParticles({p});
  s->mapParticles(); // the initial covering is not a force
  double worst = 0;
  dem::Vec3 mean;
  const int steps = 300;
  for (int t = 0; t < steps; ++t) {
    p.centre.x = std::fmod(16.0 + V * t, double(L));
    p.centre.y = std::fmod(17.3 + V * t, double(L));
    s->setParticles({p});
    s->step();
    worst = std::max(worst, dem::norm(s->particleForce()[0]));
    mean += s->particleForce()[0] / double(steps);
  }
  const double stokes = 6 * M_PI * nu * a * V * std::sqrt(2.0);
  std::printf("co-moving sphere: mean |F| %.3e, worst step %.3e (in Stokes drags)\n",
              dem::norm(mean) / stokes, worst / stokes);
  EXPECT_LT(dem::norm(mean), 0.01 * stokes);
  EXPECT_LT(worst, stokes);
}

TEST(LbmHardCases, CoveringAndUncoveringEveryStepStaysBounded) {
  // A sphere (a = 4.3) moving at 0.05 lu/step (Mach 0.087) through fluid at rest changes nodes
  // nearly every step; the run must stay finite with the force bounded by a few Stokes drags.
  auto s = periodicBox(24);
  s->initialise([](int, int, int) { return CellState{1.0, {}}; });
  LatticeSphere p{{6.1, 12.2, 11.9}, 4.3, {0.05, 0.0, 0.0}, {}};
  s->setParticles({p});
  s->mapParticles();
  int changing = 0;
  double worst = 0;
  const int steps = 200;
  for (int t = 0; t < steps; ++t) {
    p.centre.x = std::fmod(6.1 + 0.05 * t, 24.0);
    s->setParticles({p});
    s->step();
    changing += (!s->geometry().covered().empty() || !s->geometry().uncovered().empty());
    worst = std::max(worst, dem::norm(s->particleForce()[0]));
    if (t % 50 == 49)
      s->checkHealth(0.3);
  }
  const double stokes = 6 * M_PI / 6.0 * 4.3 * 0.05;
  std::printf("covering/uncovering: %d of %d steps changed nodes, worst |F| = %.2f Stokes drags\n", changing,
              steps, worst / stokes);
  EXPECT_GE(changing, steps * 9 / 10);
  EXPECT_LT(worst, 20.0 * stokes); // impulsive start included
}

TEST(LbmHardCases, TwoTouchingSpheres) {
  // Two touching spheres in a periodic box: the shared contact point covers no node, the gap
  // closes to zero cells; the solve must converge with the momentum balance intact.
  const double d = 1e-3;
  dem::PermeabilityProblem pr;
  pr.packing.box = {{0, 0, 0}, {2.5 * d, 1.5 * d, 1.5 * d}};
  pr.packing.periodic = {true, true, true};
  pr.packing.centre = {{0.75 * d, 0.75 * d, 0.75 * d}, {1.75 * d, 0.75 * d, 0.75 * d}};
  pr.packing.radius = {0.5 * d, 0.5 * d};
  pr.axis = 1;
  pr.viscosity = 1e-3;
  pr.density = 1000;
  LbmOptions o;
  o.resolution = 10;
  const auto r = computePermeability(pr, o);
  std::printf("touching spheres: k/d^2 %.5f, force balance %.2e\n", r.k_over_d2, r.force_balance_rel_error);
  EXPECT_GT(r.k_over_d2, 0.0);
  EXPECT_TRUE(std::isfinite(r.permeability_m2));
  EXPECT_LT(r.force_balance_rel_error, 1e-3);
}

TEST(LbmHardCases, Tau0505AtRe100BoundedOrDiagnosed) {
  // The periodic 7.5 d cell (d = 4 lu, 30^3) with 8 spheres at tau = 0.505 and Re = U d/nu = 100
  // (U = 0.042 lu, Mach 0.07): TRT may stay bounded; if it does not, it must stop with a
  // DivergenceError naming step, cell and fix, never return NaN silently.
  const int L = 30;
  const double tau = 0.505, nu = (tau - 0.5) / 3.0, d = 4.0, U = 100 * nu / d;
  auto s = periodicBox(L, tau);
  std::vector<LatticeSphere> ps;
  for (int k = 0; k < 8; ++k)
    ps.push_back({{3.7 + 15.0 * (k & 1) + 2.1 * k, 4.2 + 15.0 * ((k >> 1) & 1), 5.1 + 15.0 * (k >> 2)},
                  0.5 * d,
                  {},
                  {}});
  s->setParticles(ps);
  s->setRemapEachStep(false);
  s->mapParticles();
  s->setBodyForce({2e-4, 0, 0});
  s->initialise([&](int, int, int) { return CellState{1.0, {U, 0, 0}}; });
  bool diagnosed = false;
  try {
    for (int t = 0; t < 600; ++t) {
      s->step();
      if (t % 50 == 49)
        s->checkHealth(0.3);
    }
  } catch (const DivergenceError& e) {
    diagnosed = true;
    const std::string m = e.what();
    std::printf("tau=0.505 Re=100: stopped: %s\n", m.c_str());
    EXPECT_NE(m.find("step"), std::string::npos);
    EXPECT_NE(m.find("cell ("), std::string::npos);
    EXPECT_NE(m.find("Likely fix"), std::string::npos);
  }
  if (!diagnosed) {
    const double umax = s->maxSpeed();
    std::printf("tau=0.505 Re=100: bounded, max |u| = %.4f lu (Mach %.3f)\n", umax, Units::mach(umax));
    EXPECT_TRUE(std::isfinite(umax));
    EXPECT_LT(umax, 0.3);
  }
}

TEST(LbmPermeability, RefusesMachAbove01UpFront) {
  // The stability suite's lbm_mach_rejected_permeability: SC phi = 0.216, 6 cells per side
  // (4.47 per diameter), tau = 2 (nu = 0.5 lu), Re = 1: U_s = Re nu / d = 0.11 lu, superficial
  // Mach 0.19 > 0.1 (physics.md 5.6). It must be refused before stepping (std::invalid_argument,
  // naming Mach and the options to change), not run to maxSteps. The same lattice at Re = 0.01
  // (Mach 0.002) is not refused: it runs and stops for want of steps (runtime_error).
  const double phi = 0.216, d = 1e-3;
  const auto p = lbmtest::scUnitCell(phi, d);
  LbmOptions o;
  o.tau = 2.0;
  o.reynolds = 1.0;
  o.resolution = 6.0 * d / p.packing.box.size().x;
  o.maxSteps = 20000;
  try {
    computePermeability(p, o);
    FAIL() << "Mach 0.19 accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    std::printf("Mach 0.19: %s\n", m.c_str());
    EXPECT_NE(m.find("Mach"), std::string::npos);
    EXPECT_NE(m.find("tau"), std::string::npos);
    EXPECT_NE(m.find("resolution"), std::string::npos);
    EXPECT_NE(m.find("reynolds"), std::string::npos);
  }
  o.reynolds = 0.01;
  o.maxSteps = 20;
  o.checkInterval = 10;
  EXPECT_THROW(computePermeability(p, o), std::runtime_error);
}

TEST(LbmPermeability, NonConvergenceReportsTheLastRelativeChange) {
  // A run stopped at maxSteps must print the relative change of U_s of its last check interval
  // (the value compared with the tolerance), not 0. 5 checks of 10 steps from rest: U_s still
  // grows by percents per interval, far above the tolerance 1e-12.
  const auto p = lbmtest::scUnitCell(0.216, 1e-3);
  LbmOptions o;
  o.resolution = 8;
  o.tolerance = 1e-12;
  o.checkInterval = 10;
  o.maxSteps = 50;
  try {
    computePermeability(p, o);
    FAIL() << "converged to 1e-12 in 50 steps";
  } catch (const std::invalid_argument& e) {
    FAIL() << "refused up front: " << e.what();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    std::printf("not converged: %s\n", m.c_str());
    const std::string key = "relative change of U_s ";
    const std::size_t at = m.find(key);
    ASSERT_NE(at, std::string::npos);
    const double change = std::stod(m.substr(at + key.size()));
    EXPECT_TRUE(std::isfinite(change));
    EXPECT_GT(change, o.tolerance);
  }
}

TEST(LbmPermeability, BouzidiReachesSteadyStateOnARandomPacking) {
  // Bouzidi's interpolated bounce-back leaks mass (the fluid mass of this periodic random packing
  // grows by ~7e-7 per step at Re 0.01), so U_s = j / rho drifts by ~7e-5 per 100 steps and never
  // met the 1e-6 tolerance (it ran to maxSteps; Ladd converged in ~900 steps). The steady quantity is
  // the mass flux rho U_s (mu = rho nu). Random packing eps = 0.40, 27 spheres (overlaps up to 15 % of
  // R), 8 cells per diameter: Bouzidi must converge within 20 000 steps (~1500 now). Its k is held to
  // Ladd's on the same lattice within 40 %: measured k/d^2 Bouzidi / Ladd 0.001313 / 0.000999 at 8,
  // 0.001134 / 0.000941 at 12, 0.001054 / 0.000918 at 16 cells/d: both fall with resolution towards
  // ~0.0009 and the gap (31, 20, 15 %) closes; 8 cells/d resolves the thin gaps of the overlapping
  // spheres poorly (docs/lbm.md, 'Bouzidi on random packings').
  const double eps = 0.40, d = 1e-3;
  const int n = 27;
  const double side = std::cbrt(n * M_PI * d * d * d / (6.0 * (1.0 - eps)));
  dem::PermeabilityProblem p;
  dem::RandomPackingOptions po;
  po.maxOverlapFraction = 0.15;
  p.packing =
      dem::randomPacking({{0, 0, 0}, {side, side, side}}, {true, true, true}, eps, 0.5 * d, 0.0, 1, po);
  p.axis = 2;
  p.viscosity = 1e-3;
  p.density = 1000.0;
  LbmOptions o;
  o.resolution = 8;
  o.maxSteps = 20000;
  o.boundaryLaw = BoundaryLaw::Ladd;
  const auto ladd = computePermeability(p, o);
  o.boundaryLaw = BoundaryLaw::Bouzidi;
  const auto bouzidi = computePermeability(p, o);
  double steps = 0.0;
  for (const auto& [key, value] : bouzidi.diagnostics)
    if (key == "steps")
      steps = value;
  std::printf("random eps 0.40, 8 cells/d: k/d^2 Ladd %.6f, Bouzidi %.6f in %.0f steps\n", ladd.k_over_d2,
              bouzidi.k_over_d2, steps);
  EXPECT_LT(steps, 20000.0);
  EXPECT_NEAR(bouzidi.k_over_d2 / ladd.k_over_d2, 1.0, 0.4);
}

TEST(LbmUnits, StabilityChecksNameTheKeys) {
  const Units u(1e-4, 1.0, 1e-6, 1000.0); // dt = (1/6) 1e-8 / 1e-6 = 1.67e-3 s
  EXPECT_NEAR(u.dt(), 1.0 / 6.0 * 1e-8 / 1e-6, 1e-12);
  EXPECT_NO_THROW(u.checkStability(Collision::Trt, 1e-3, "[lbm] tau"));
  try {
    u.checkStability(Collision::Trt, 10.0, "[lbm] tau, [lbm] resolution");
    FAIL() << "Mach > 0.1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Mach"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[lbm] resolution"), std::string::npos);
  }
  const Units bad(1e-4, 3.0, 1e-6, 1000.0);
  EXPECT_THROW(bad.checkStability(Collision::Bgk, 1e-5, "[lbm] tau"), std::invalid_argument);
  EXPECT_NO_THROW(bad.checkStability(Collision::Trt, 1e-5, "[lbm] tau"));
}

} // namespace
