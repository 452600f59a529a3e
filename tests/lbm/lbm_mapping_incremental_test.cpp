// The incremental re-mapping schemes of moving spheres against the full re-map
// (Geometry::mapParticles), MappingScheme in lbm/Mapping.hpp:
//  - Shell (Geometry::updateParticles, lbm/MappingIncremental.cpp) and Surface
//    (Geometry::trackParticles, lbm/MappingSurface.cpp) follow the same moving packing as a full
//    re-map; after every call the owner of every cell, the covered and uncovered cells (in cell
//    order) and every particle link (cells, direction, owner, q, second node, arm) must be equal
//    (==: the same predicates on the same arithmetic; the Surface links are compared as a set,
//    sorted, since its lists keep no order). Moves of 0.05-0.6 cells per call, periodic wrap,
//    overlapping spheres, Bouzidi fractions; one call moves a sphere by 2 cells (the fallback).
//  - The solver with the Surface scheme (compact links, SurfaceBounce.hpp) against the solver with
//    the full re-map and the link loop of Solver.cpp, over coupled steps: every cell, force,
//    torque, the fluid mass, the refill ledger and the bounce-back mass shift within 1e-13
//    relative. Tolerance: the two sum the same terms in another order (per sphere in list order
//    against per thread in direction order), so they differ by rounding only, ~1e-16 per step.
#include "dem/PackingGenerator.hpp"
#include "lbm/Mapping.hpp"
#include "lbm/Solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <tuple>

namespace {

using namespace lbm;

std::vector<Link> sortedLinks(const std::vector<Link>& links) {
  std::vector<Link> v = links;
  std::sort(v.begin(), v.end(), [](const Link& a, const Link& b) {
    return std::tie(a.owner, a.solid, a.dir) < std::tie(b.owner, b.solid, b.dir);
  });
  return v;
}

void expectSameGeometry(const Geometry& a, const Geometry& b, int step, bool asSets = false) {
  ASSERT_EQ(a.owners(), b.owners()) << "owners, step " << step;
  const auto la = asSets ? sortedLinks(a.particleLinks()) : a.particleLinks();
  const auto lb = asSets ? sortedLinks(b.particleLinks()) : b.particleLinks();
  ASSERT_EQ(la.size(), lb.size()) << "links, step " << step;
  for (std::size_t k = 0; k < la.size(); ++k) {
    ASSERT_EQ(la[k].fluid, lb[k].fluid) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].solid, lb[k].solid) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].second, lb[k].second) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].owner, lb[k].owner) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].dir, lb[k].dir) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].q, lb[k].q) << "link " << k << " step " << step;
    for (int d = 0; d < 3; ++d)
      ASSERT_EQ(la[k].arm[d], lb[k].arm[d]) << "link " << k << " step " << step;
  }
  const auto same = [&](const std::vector<Geometry::Change>& ca, const std::vector<Geometry::Change>& cb) {
    ASSERT_EQ(ca.size(), cb.size()) << "covered/uncovered, step " << step;
    for (std::size_t k = 0; k < ca.size(); ++k) {
      ASSERT_EQ(ca[k].cell, cb[k].cell) << "step " << step << " entry " << k << " of " << ca.size()
                                        << (&ca == &a.covered() ? " covered" : " uncovered");
      ASSERT_EQ(ca[k].particle, cb[k].particle) << "step " << step;
      for (int d = 0; d < 3; ++d)
        ASSERT_EQ(ca[k].arm[d], cb[k].arm[d]) << "step " << step;
    }
  };
  same(a.covered(), b.covered());
  same(a.uncovered(), b.uncovered());
  ASSERT_EQ(a.particleLinkCount(), b.particleLinkCount());
}

// The periodic cell's packing at 8 cells/d, spheres moved back and forth by up to `amplitude`
// cells per call (0.6: the Surface bands are outgrown and rescanned), one jump of 2 cells.
std::vector<LatticeSphere> packingSpheres(int& n) {
  const double side = 7.5, cellsPerDiameter = 8.0;
  const dem::Packing packing =
      dem::randomPacking({{0, 0, 0}, {side, side, side}}, {true, true, true}, 0.5, 0.5, 0.0, 20190343);
  n = static_cast<int>(std::lround(side * cellsPerDiameter));
  const double dx = side / n;
  std::vector<LatticeSphere> s(packing.size());
  for (std::size_t p = 0; p < s.size(); ++p) {
    s[p].radius = packing.radius[p] / dx;
    for (int a = 0; a < 3; ++a)
      s[p].centre[a] = packing.centre[p][a] / dx - 0.5;
  }
  return s;
}

void move(std::vector<LatticeSphere>& s, int step, double amplitude, int n, bool wrapYZ = true) {
  for (std::size_t p = 0; p < s.size(); ++p) {
    const double swing = std::cos(0.7 * step); // back and forth: overlaps stay bounded
    const dem::Vec3 v{amplitude * std::sin(1.0 * p) * swing, amplitude * std::cos(2.0 * p) * swing,
                      amplitude * std::sin(3.0 * p) * swing};
    for (int a = 0; a < 3; ++a)
      s[p].centre[a] =
          a == 0 || wrapYZ ? std::fmod(s[p].centre[a] + v[a] + n, double(n)) : s[p].centre[a] + v[a];
  }
  if (step == 12)
    s[5].centre.x = std::fmod(s[5].centre.x + 2.0, double(n)); // more than one cell: full map
}

void surfaceAgainstFull(double amplitude, bool walls) {
  int n = 0;
  std::vector<LatticeSphere> s = packingSpheres(n);
  const GridShape g = GridShape::make(n, n, n, sizeof(double));
  const std::array<bool, 3> periodic = {true, !walls, !walls};
  Geometry full(g, periodic), surface(g, periodic);
  if (walls) // no-slip walls on y, open planes on z, as the permeability and bed cases set them
    for (Geometry* geo : {&full, &surface})
      for (int a = 0; a < n; ++a)
        for (int x = 0; x < n; ++x) {
          geo->setStatic(x, 0, a, Geometry::Wall);
          geo->setStatic(x, n - 1, a, Geometry::Wall);
          geo->setStatic(x, a, 0, Geometry::Open);
          geo->setStatic(x, a, n - 1, Geometry::Open);
        }
  std::size_t changed = 0;
  for (int step = 0; step < 30; ++step) {
    move(s, step, amplitude, n, !walls);
    full.mapParticles(s, BoundaryLaw::Bouzidi);
    surface.trackParticles(s, BoundaryLaw::Bouzidi);
    expectSameGeometry(full, surface, step, true);
    if (::testing::Test::HasFatalFailure())
      return;
    changed += full.covered().size() + full.uncovered().size();
  }
  EXPECT_GT(changed, 2000u); // the spheres did move
  const auto [fullMaps, tracks] = surface.trackingCounts();
  EXPECT_GE(fullMaps, 2u); // the first call and the jump of step 12
  EXPECT_GE(tracks, 25u) << "the tracking path ran too rarely to be tested";
  std::printf("surface tracking (amplitude %.2f, walls %d): %zu full maps, %zu tracked\n", amplitude, walls,
              fullMaps, tracks);
}

TEST(LbmIncrementalMapping, SurfaceEqualsFullRemapSmallMoves) {
  surfaceAgainstFull(0.05, false);
}
TEST(LbmIncrementalMapping, SurfaceEqualsFullRemapLargeMovesRescanBands) {
  surfaceAgainstFull(0.35, false);
}
TEST(LbmIncrementalMapping, SurfaceEqualsFullRemapWallsAndOpenPlanes) {
  surfaceAgainstFull(0.2, true);
}

TEST(LbmIncrementalMapping, EqualsFullRemapOnAMovingPeriodicPacking) {
  const double side = 7.5, cellsPerDiameter = 8.0;
  const dem::Packing packing =
      dem::randomPacking({{0, 0, 0}, {side, side, side}}, {true, true, true}, 0.5, 0.5, 0.0, 20190343);
  const int n = static_cast<int>(std::lround(side * cellsPerDiameter));
  const double dx = side / n;
  const GridShape g = GridShape::make(n, n, n, sizeof(double));
  Geometry full(g, {true, true, true}), incremental(g, {true, true, true});
  std::vector<LatticeSphere> s(packing.size());
  for (std::size_t p = 0; p < s.size(); ++p) {
    s[p].radius = packing.radius[p] / dx;
    for (int a = 0; a < 3; ++a)
      s[p].centre[a] = packing.centre[p][a] / dx - 0.5;
  }
  std::size_t covered = 0, uncovered = 0;
  for (int step = 0; step < 24; ++step) {
    for (std::size_t p = 0; p < s.size(); ++p) {
      const double swing = std::cos(0.7 * step); // back and forth: overlaps stay bounded
      const dem::Vec3 v{0.25 * std::sin(1.0 * p) * swing, 0.25 * std::cos(2.0 * p) * swing,
                        0.25 * std::sin(3.0 * p) * swing};
      for (int a = 0; a < 3; ++a)
        s[p].centre[a] = std::fmod(s[p].centre[a] + v[a] + n, double(n));
    }
    if (step == 12)
      s[5].centre.x = std::fmod(s[5].centre.x + 2.0, double(n)); // more than one cell: full map
    full.mapParticles(s, BoundaryLaw::Bouzidi);
    incremental.updateParticles(s, BoundaryLaw::Bouzidi);
    expectSameGeometry(full, incremental, step);
    if (::testing::Test::HasFatalFailure())
      return;
    covered += full.covered().size();
    uncovered += full.uncovered().size();
  }
  EXPECT_GT(covered, 1000u); // the spheres did move
  EXPECT_GT(uncovered, 1000u);
  const auto [fullMaps, shellMaps] = incremental.mappingCounts();
  EXPECT_GE(fullMaps, 2u); // the first call and the jump of step 12
  EXPECT_GE(shellMaps, 12u) << "the incremental path ran too rarely to be tested";
  std::printf("incremental mapping: %zu full maps, %zu shell updates\n", fullMaps, shellMaps);
}

struct CoupledScene {
  bool walls = false; // walls on y, pressure planes on z; else fully periodic
  BoundaryLaw law = BoundaryLaw::Bouzidi;
  KernelVariant kernel = KernelVariant::InPlacePrefetch;
  Precision precision = Precision::Double; // of the Surface solver (the reference is double)
  double tolerance = 1e-13;
  // The reference: the Full map with Solver.cpp's link loop, or (previousKernels) the Surface
  // scheme with the previous coupled kernels (Solver::setFastCoupling(false)), same precision.
  bool previousKernels = false;
  double speed = 1.0; // scales the spheres' velocities
};

std::unique_ptr<Solver> coupled(const CoupledScene& sc, MappingScheme scheme, int n,
                                Precision precision = Precision::Double) {
  SolverConfig c;
  c.precision = precision;
  c.nx = c.ny = c.nz = n;
  c.tau = 0.7;
  c.boundaryLaw = sc.law;
  c.kernel = sc.kernel;
  c.mapping = scheme;
  if (sc.walls)
    c.periodic = {true, false, false};
  auto s = Solver::create(c);
  if (sc.walls) {
    for (int z = 0; z < n; ++z)
      for (int x = 0; x < n; ++x) {
        s->geometry().setStatic(x, 0, z, Geometry::Wall);
        s->geometry().setStatic(x, n - 1, z, Geometry::Wall);
      }
    OpenPlane in;
    in.axis = 2;
    in.index = 0;
    in.inwardStep = 1;
    OpenPlane out = in;
    out.index = n - 1;
    out.inwardStep = -1;
    s->addOpenPlane(in);
    s->addOpenPlane(out);
    s->setOpenDensities(1.001, 0.999);
  }
  s->geometry().buildWallLinks();
  s->setBodyForce({1e-6, -2e-6, 3e-6});
  s->setRemapEachStep(true);
  s->initialise([](int x, int y, int z) {
    return CellState{1.0 + 1e-3 * std::sin(0.7 * x + 0.3 * z),
                     {0.01 * std::sin(0.4 * y), 0.005 * std::cos(0.5 * z), 0.002 * std::sin(0.9 * x)}};
  });
  return s;
}

void expectClose(double a, double b, double scale, const char* what, int step, double tolerance = 1e-13) {
  ASSERT_LE(std::fabs(a - b), tolerance * scale) << what << ", step " << step << ": " << a << " vs " << b;
}

void solverAgainstFull(const CoupledScene& sc) {
  int n = 0;
  std::vector<LatticeSphere> s0 = packingSpheres(n);
  n /= 2; // 4 cells per diameter: 30^3, 403 spheres of radius 2
  for (LatticeSphere& p : s0) {
    p.radius *= 0.5;
    p.centre = p.centre * 0.5;
  }
  auto full = sc.previousKernels ? coupled(sc, MappingScheme::Surface, n, sc.precision)
                                 : coupled(sc, MappingScheme::Full, n),
       surface = coupled(sc, MappingScheme::Surface, n, sc.precision);
  if (sc.previousKernels)
    full->setFastCoupling(false);
  const double tol = sc.tolerance;
  double force = 0.0;
  for (int t = 0; t < 24; ++t) {
    std::vector<LatticeSphere> s = s0;
    for (std::size_t p = 0; p < s.size(); ++p) {
      // With walls the spheres move along the periodic x only (a sphere jumping across a wall
      // is no scene to compare on).
      const double across = sc.walls ? 0.0 : 1.0;
      s[p].velocity = {0.03 * std::sin(1.0 * p), 0.03 * across * std::cos(2.0 * p),
                       0.05 * across * std::sin(3.0 * p)};
      s[p].velocity = s[p].velocity * sc.speed;
      s[p].angularVelocity = {0.002 * std::cos(1.0 * p), 0.004, -0.003 * std::sin(2.0 * p)};
      for (int a = 0; a < 3; ++a)
        s[p].centre[a] = std::fmod(s0[p].centre[a] + s[p].velocity[a] * t + 10.0 * n, double(n));
    }
    full->setParticles(s);
    surface->setParticles(s);
    if (t == 0) { // the initial covering is a new geometry, not a motion (as LbmFluidModel maps)
      full->mapParticles();
      surface->mapParticles();
    }
    full->step();
    surface->step();
    double umax = full->maxSpeed(), fmax = 0.0, tmax = 0.0;
    for (std::size_t p = 0; p < s.size(); ++p) {
      fmax = std::max(fmax, dem::norm(full->particleForce()[p]));
      tmax = std::max(tmax, dem::norm(full->particleTorque()[p]));
    }
    const GridShape& g = full->geometry().shape();
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          if (full->geometry().owner(g.index(x, y, z)) != Geometry::Fluid)
            continue; // solid and wall slots hold no physics (only the bounced values, compared below)
          const CellState u = full->cell(x, y, z), v = surface->cell(x, y, z);
          expectClose(u.density, v.density, 1.0, "density", t, tol);
          for (int k = 0; k < 3; ++k)
            expectClose(u.velocity[k], v.velocity[k], umax, "velocity", t, tol);
          if (::testing::Test::HasFatalFailure())
            return;
        }
    for (std::size_t p = 0; p < s.size(); ++p)
      for (int k = 0; k < 3; ++k) {
        expectClose(full->particleForce()[p][k], surface->particleForce()[p][k], fmax, "force", t, tol);
        expectClose(full->particleTorque()[p][k], surface->particleTorque()[p][k], tmax, "torque", t, tol);
      }
    for (int k = 0; k < 3; ++k)
      expectClose(full->wallForce()[k], surface->wallForce()[k], 1.0, "wall force", t, tol);
    expectClose(full->fluidMass(), surface->fluidMass(), full->fluidMass(), "fluid mass", t, tol);
    expectClose(full->pendingMass(), surface->pendingMass(), full->fluidMass(), "ledger", t, tol);
    expectClose(full->bounceBackMassShift(), surface->bounceBackMassShift(), full->bounceBackMassShift(),
                "bounce-back mass shift", t, tol);
    if (::testing::Test::HasFatalFailure())
      return;
    force = std::max(force, fmax);
  }
  EXPECT_GT(force, 1e-4);   // the exchange is not trivial
  if (sc.previousKernels) { // the changed kernel acted, as often in both
    EXPECT_GE(surface->ledgerSpreadCount(), 20);
    EXPECT_EQ(surface->ledgerSpreadCount(), full->ledgerSpreadCount());
  }
  EXPECT_GT(surface->geometry().particleLinkCount(), 10000u);
  const auto [fullMaps, tracks] = surface->geometry().trackingCounts();
  EXPECT_GE(tracks, 20u) << fullMaps << " full maps";
}

TEST(LbmIncrementalMapping, SolverMatchesFullRemapPeriodicBouzidi) {
  solverAgainstFull({});
}
TEST(LbmIncrementalMapping, SolverMatchesFullRemapWallsLaddTwoLattices) {
  solverAgainstFull({.walls = true, .law = BoundaryLaw::Ladd, .kernel = KernelVariant::SplitPrefetch});
}
TEST(LbmIncrementalMapping, SolverMatchesFullRemapWallsBouzidi) {
  solverAgainstFull({.walls = true});
}
// Single storage (f_i - w_i in float, double arithmetic; lbm/Storage.hpp) through the same coupled
// steps against double: the stored deviations keep float's 24 bits, 6e-8 relative; they reach
// ~0.3 w_i here (|u| up to 0.08 lu), so the fields and forces follow double to ~1e-7 of their
// scale (a first run with 1e-7 failed at 1.1e-7 on a velocity); tolerance 1e-6.
TEST(LbmIncrementalMapping, SolverSinglePrecisionTracksDouble) {
  solverAgainstFull({.precision = Precision::Single, .tolerance = 1e-6});
}

// The coupled kernel of issue 13's fourth session (the ledger spread once per node with k links,
// Solver::setFastCoupling) against the previous one (once per link), same scheme and precision:
// the spread adds k delta w_i once instead of delta w_i k times, a round-off change (~1e-16 of a
// population in double, a float rounding in single) per spread, so 1e-13 of the scales as above
// in double and 1e-6 in single (as for single against double). The spheres move twice as fast as
// above so that their ledgers pass the spread threshold (>= 20 spreads in 24 steps, checked).
TEST(LbmCoupledKernels, FastMatchesPreviousPeriodicBouzidi) {
  solverAgainstFull({.previousKernels = true, .speed = 2.0});
}
TEST(LbmCoupledKernels, FastMatchesPreviousWallsLaddTwoLattices) {
  solverAgainstFull({.walls = true,
                     .law = BoundaryLaw::Ladd,
                     .kernel = KernelVariant::SplitPrefetch,
                     .previousKernels = true,
                     .speed = 2.0});
}
TEST(LbmCoupledKernels, FastMatchesPreviousSinglePrecision) {
  solverAgainstFull(
      {.precision = Precision::Single, .tolerance = 1e-6, .previousKernels = true, .speed = 2.0});
}

} // namespace
