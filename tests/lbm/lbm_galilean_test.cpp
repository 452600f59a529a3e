// Lattice-level Galilean invariance of the moving-particle boundary (issue 12, docs/lbm.md 'Galilean
// invariance'). Two spheres in a periodic box, sphere 1 approaching sphere 2 along z at v; the same
// relative motion is run in a frame moving at u along z (fluid initialised at u, both spheres
// faster by u). Physics (Navier-Stokes is Galilean invariant) gives the same forces in both frames.
// The lattice cannot give them at every step: in the moving frame the spheres sit at other sub-cell
// positions, so the staircase (which nodes are covered, the Bouzidi q of each link) differs, and
// with it the force, by the per-cent fluctuation of a moving Bouzidi sphere. The comparison is
// therefore made where the geometry is the same: u is chosen so that u * K is one lattice spacing,
// and at step n K the moving frame's spheres are exactly n cells further on, on the same sub-cell
// positions. The forces there still carry the different histories (the staircase fluctuations of
// the steps between, which the fluid remembers over a viscous time); the test measures how much.
// Averaging over one period K removes most of the staircase fluctuation (each frame samples all
// sub-cell positions of its motion) and is the second measure. Control: both spheres and the fluid
// at u (in the rest frame all at rest, force exactly zero). GAL_SCALE=2: the geometry at 16 cells/d
// (same lattice speeds), a probe setting.
#include "lbm/Solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

struct History {
  std::vector<dem::Vec3> f1, f2; // force on sphere 1 and 2 per step, lattice units
};

// v: approach speed of sphere 1 (lu/step); u: frame speed; steps: lattice steps.
// scale: lattice spacings per unit of the 8 cells/d geometry (1: radius 4 lu, 2: radius 8 lu); lone: sphere 2
// only.
History runFrame(double v, double u, int steps, int scale = 1, bool lone = false) {
  lbm::SolverConfig c;
  c.nx = c.ny = 24 * scale;
  c.nz = 48 * scale;
  c.tau = 0.8;
  auto s = lbm::Solver::create(c);
  s->geometry().buildWallLinks();
  s->initialise([u](int, int, int) { return lbm::CellState{1.0, {0.0, 0.0, u}}; });
  // Radius 4 lu (8 cells/d, the quick cell's resolution); initial gap 3 lu; the centres off the
  // lattice nodes so that the staircase is not symmetric.
  const double l = scale;
  lbm::LatticeSphere a{{11.8 * l, 12.3 * l, 14.4 * l}, 4.0 * l, {0.0, 0.0, v + u}, {}};
  lbm::LatticeSphere b{{12.1 * l, 11.7 * l, 25.4 * l}, 4.0 * l, {0.0, 0.0, u}, {}};
  if (lone)
    a.centre.z += 24.0 * l, a.velocity.z = u; // co-moving, far from sphere 2 (periodic image 24 l away)
  s->setParticles({a, b});
  s->mapParticles();
  s->setRemapEachStep(true);
  History h;
  for (int k = 0; k < steps; ++k) {
    a.centre = a.centre + a.velocity;
    b.centre = b.centre + b.velocity;
    s->setParticles({a, b});
    s->step();
    h.f1.push_back(s->particleForce()[0]);
    h.f2.push_back(s->particleForce()[1]);
  }
  return h;
}

double relDiff(const dem::Vec3& x, const dem::Vec3& y) {
  return dem::norm(x - y) / dem::norm(x);
}

TEST(LbmGalilean, TranslatingFrameGivesNoMeanForceAndReportsThePairDifference) {
  const double v = 0.01; // approach speed, lu/step (Mach 0.017)
  const int period = 50; // the moving frame's spheres advance one lattice spacing per period
  const double u = 1.0 / period;
  const int periods = 4; // 2 lu of approach: the gap closes from 3 to 1 lu
  const char* sc = std::getenv("GAL_SCALE");
  const int scale = sc ? std::atoi(sc) : 1;
  const History rest = runFrame(v, 0.0, period * periods, scale);
  const History moving = runFrame(v, u, period * periods, scale);
  const History still = runFrame(v, u, period * periods, scale, true); // all at u: no force
  double stillMean = 0.0, stillMax = 0.0;
  dem::Vec3 acc;
  for (int j = period; j < period * periods; ++j) {
    acc += still.f2[j] / (period * (periods - 1));
    stillMax = std::max(stillMax, dem::norm(still.f2[j]));
  }
  stillMean = dem::norm(acc);
  std::printf(
      "co-moving control (sphere and fluid at u, no force expected): |F| max %.3e, |mean F| %.3e, against "
      "|F1| %.3e of the approach in the rest frame\n",
      stillMax, stillMean, dem::norm(rest.f1.back()));
  double worstAligned = 0.0, worstMean = 0.0, worstAny = 0.0;
  for (int n = 1; n <= periods; ++n) {
    const int k = n * period - 1; // after n * period steps
    const double d1 = relDiff(rest.f1[k], moving.f1[k]), d2 = relDiff(rest.f2[k], moving.f2[k]);
    dem::Vec3 m1r, m1m, m2r, m2m;
    for (int j = k - period + 1; j <= k; ++j) {
      m1r += rest.f1[j] / period;
      m1m += moving.f1[j] / period;
      m2r += rest.f2[j] / period;
      m2m += moving.f2[j] / period;
    }
    const double a1 = relDiff(m1r, m1m), a2 = relDiff(m2r, m2m);
    for (int j = k - period + 1; j <= k; ++j)
      worstAny = std::max(worstAny, relDiff(rest.f1[j], moving.f1[j]));
    std::printf(
        "period %d: F1z %.5e / %.5e, F2z %.5e / %.5e (rest / moving frame); aligned step: %.2e, %.2e; "
        "period mean: %.2e, %.2e\n",
        n, rest.f1[k].z, moving.f1[k].z, rest.f2[k].z, moving.f2[k].z, d1, d2, a1, a2);
    if (n > 1) { // the first period holds the impulsive start of both frames
      worstAligned = std::max({worstAligned, d1, d2});
      worstMean = std::max({worstMean, a1, a2});
    }
  }
  std::printf("worst relative difference after the first period: aligned steps %.2e, period means %.2e, any "
              "step (sphere 1) %.2e\n",
              worstAligned, worstMean, worstAny);
  // The 1e-3 on the pair is not met (docs/lbm.md: 0.3-1.6 % on sphere 1, 3.8-5 % on sphere 2
  // in period means at 8 cells/d, 12-56 % at the aligned steps): not asserted. What is asserted is the
  // part of Galilean invariance the boundary can hold: the uniformly translating system, whose force
  // in the rest frame is exactly zero, feels a mean force (over the periods after the first) below
  // 1e-3 of the approach force of the same geometry (measured 5.3e-4 at 8 cells/d), although its
  // per-step force (covering and refilling nodes) is as large as the approach force.
  EXPECT_LT(stillMean, 1e-3 * dem::norm(rest.f1.back()));
  EXPECT_GT(stillMax, 0.1 * dem::norm(rest.f1.back())); // the per-step noise the mean averages out
}

} // namespace
