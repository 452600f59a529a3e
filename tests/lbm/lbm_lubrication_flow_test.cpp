// The lattice plus the sub-grid lubrication correction (lbm/Lubrication.hpp) against Brenner 1961
// (reference/brenner): a sphere approaching a no-slip wall, and two equal spheres closing along
// their line of centres (= a sphere approaching a free surface). Quasi-steady Stokes flow: the
// spheres keep their position and carry the approach velocity in the moving bounce-back, so each
// gap is a steady problem (as Nguyen and Ladd 2002 test it), run until the force changes by less
// than 1e-4 over 100 steps; the gaps are run from the widest down, each from the last flow.
//
// The box (periodic sides of 6 a, the far wall) adds its own, nearly gap-independent, share to the
// resistance, so the test compares lambda(h) - lambda(h_ref) with Brenner's, h_ref = a, and holds
// the difference to 5 % of Brenner's lambda(h) (the tolerance) for h/a = 0.5 ... 1/16, i.e.
// 2 down to 0.25 lattice spacings at a = 4 (8 cells per diameter, the periodic cell's resolution).
// Without the correction the smallest gap misses by more than 5 % (checked: the test can fail).
#include "lbm/Lubrication.hpp"
#include "lbm/Solver.hpp"
#include "reference/brenner/brenner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <vector>

namespace {

constexpr double speed = 1e-3, tau = 1.5;

struct Cell {
  bool wall = true; // sphere at a wall, or two spheres closing
  int n = 24;       // periodic side (cells)
  int nz = 34;
  double radius = 4.0;
};

// Resistance lambda = F / (6 pi mu a U) of the lattice alone and with the correction, per gap.
struct Resistance {
  double lattice, corrected;
};

std::vector<Resistance> resistances(const Cell& s, const std::vector<double>& gaps) {
  const double radius = s.radius;
  lbm::SolverConfig cfg;
  cfg.nx = cfg.ny = s.n;
  cfg.nz = s.nz;
  cfg.periodic = {true, true, !s.wall};
  cfg.tau = tau;
  cfg.boundaryLaw = lbm::BoundaryLaw::Bouzidi;
  auto solver = lbm::Solver::create(cfg);
  if (s.wall) {
    for (int y = 0; y < s.n; ++y)
      for (int x = 0; x < s.n; ++x) {
        solver->geometry().setStatic(x, y, 0, lbm::Geometry::Wall);
        solver->geometry().setStatic(x, y, s.nz - 1, lbm::Geometry::Wall);
      }
  }
  solver->geometry().buildWallLinks();
  solver->initialise([](int, int, int) { return lbm::CellState{1.0, {}}; });
  const double mu = (tau - 0.5) / 3.0;
  lbm::LubricationConfig lc;
  lc.viscosity = mu;
  lc.cells = {s.n, s.n, s.nz};
  lc.periodic = cfg.periodic;
  std::vector<Resistance> out;
  for (double h : gaps) {
    std::vector<lbm::LatticeSphere> spheres;
    const double cx = 0.5 * s.n + 0.3, cy = 0.5 * s.n - 0.2;
    if (s.wall) {
      spheres.push_back({{cx, cy, 0.5 + radius + h}, radius, {0.0, 0.0, -speed}, {}});
    } else {
      const double mid = 0.5 * s.nz + 0.1;
      spheres.push_back({{cx, cy, mid - radius - h}, radius, {0.0, 0.0, speed}, {}});
      spheres.push_back({{cx, cy, mid + radius + h}, radius, {0.0, 0.0, -speed}, {}});
    }
    solver->setParticles(spheres);
    solver->mapParticles();
    double previous = 0.0, fz = 0.0;
    int k = 1;
    for (; k <= 20000; ++k) {
      solver->step();
      const double now = solver->particleForce()[0].z;
      solver->step();
      fz = 0.5 * (now + solver->particleForce()[0].z); // the period-2 part averaged out
      if (k % 50 == 0) {
        if (std::fabs(fz - previous) < 1e-4 * std::fabs(fz))
          break;
        previous = fz;
      }
    }
    std::printf("gap %.3f lu: %d double steps\n", h, k);
    std::vector<lbm::LubricationSphere> ls;
    for (const auto& sp : spheres)
      ls.push_back({sp.centre, sp.radius, sp.velocity, {}, 0.0});
    std::vector<dem::Vec3> f(ls.size()), t(ls.size());
    lbm::addLubrication(ls, lc, f, t);
    // Sphere 0 moves down at a wall (force up, +z) or up towards sphere 1 (force down, -z).
    const double sign = s.wall ? 1.0 : -1.0;
    const double scale = 6.0 * M_PI * mu * radius * speed;
    out.push_back({sign * fz / scale, sign * (fz + f[0].z) / scale});
  }
  return out;
}

void check(const Cell& s, double (*brenner)(double)) {
  const double radius = s.radius;
  const std::vector<double> gapsOverA{1.0, 0.5, 0.25, 0.125, 0.0625};
  std::vector<double> gaps;
  for (double x : gapsOverA)
    gaps.push_back(x * radius);
  const std::vector<Resistance> r = resistances(s, gaps);
  const double ref = brenner(gapsOverA[0]);
  double lastLatticeError = 0.0;
  for (std::size_t k = 1; k < gaps.size(); ++k) {
    const double b = brenner(gapsOverA[k]);
    const double corrected = (r[k].corrected - r[0].corrected - (b - ref)) / b;
    lastLatticeError = (r[k].lattice - r[0].lattice - (b - ref)) / b;
    std::printf("%s h/a = %.4f (h = %.2f lu): Brenner %.3f, lattice %.3f, corrected %.3f; error of the "
                "difference to h/a = 1: corrected %+.4f, lattice alone %+.4f\n",
                s.wall ? "wall" : "pair", gapsOverA[k], gaps[k], b, r[k].lattice - r[0].lattice + ref,
                r[k].corrected - r[0].corrected + ref, corrected, lastLatticeError);
    EXPECT_LT(std::fabs(corrected), 0.05) << "h/a = " << gapsOverA[k];
  }
  EXPECT_GT(std::fabs(lastLatticeError), 0.05) << "the lattice alone should miss the smallest gap";
}

TEST(LbmLubrication, DISABLED_Probe) {
  const char* e = std::getenv("PROBE");
  const int r = e ? std::atoi(e) : 8;
  check(Cell{true, 6 * r, 6 * r + 10, double(r)}, reference::brenner::lambdaRigidWall);
}

TEST(LbmLubrication, SphereApproachingAWallFollowsBrennerWithinFivePercent) {
  check(Cell{true, 24, 34}, reference::brenner::lambdaRigidWall);
}

TEST(LbmLubrication, TwoSpheresClosingFollowBrennerWithinFivePercent) {
  check(Cell{false, 24, 40}, reference::brenner::lambdaFreeSurface);
}

} // namespace
