// Mass kept by the particle boundary (docs/lbm.md 'Mass', lbm/Solver.cpp): without any global
// correction, (1) a fixed Bouzidi sphere in a driven periodic box conserves the fluid mass to
// round-off (the per-particle bounce-back shift closes Bouzidi's leak, measured +7e-7 per step before),
// and (2) a sphere translating and rotating through the box conserves fluid mass plus the refill
// ledger to round-off, with the fluid mass alone bounded by the ledger, which stays below half a
// node mass (Solver.cpp spreadLedger).
#include "lbm/Solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

std::unique_ptr<lbm::Solver> box(lbm::BoundaryLaw law) {
  lbm::SolverConfig c;
  c.nx = c.ny = c.nz = 20;
  c.tau = 0.8;
  c.boundaryLaw = law;
  auto s = lbm::Solver::create(c);
  s->geometry().buildWallLinks();
  s->initialise([](int, int, int) { return lbm::CellState{1.0, {}}; });
  return s;
}

TEST(LbmMass, FixedBouzidiSphereConservesFluidMassToRoundOff) {
  auto s = box(lbm::BoundaryLaw::Bouzidi);
  s->setBodyForce({2e-5, 0.0, 0.0});
  s->setParticles({lbm::LatticeSphere{{9.7, 10.2, 9.9}, 5.3, {}, {}}});
  s->mapParticles();
  const double m0 = s->fluidMass();
  for (int k = 0; k < 400; ++k)
    s->step();
  const double drift = std::fabs(s->fluidMass() / m0 - 1.0);
  std::printf("fixed Bouzidi sphere: mass drift %.2e over 400 steps, bounce-back shift %.2e of the mass\n",
              drift, s->bounceBackMassShift() / m0);
  EXPECT_LT(drift, 1e-10); // round-off of 400 steps x 7000 nodes; the old leak: ~3e-4 over as many
  EXPECT_GT(s->bounceBackMassShift(), 0.0); // Bouzidi does leak; the shift acted
}

TEST(LbmMass, MovingSphereKeepsFluidMassPlusLedger) {
  for (lbm::BoundaryLaw law : {lbm::BoundaryLaw::Ladd, lbm::BoundaryLaw::Bouzidi}) {
    auto s = box(law);
    lbm::LatticeSphere sp{{6.3, 10.1, 9.8}, 4.2, {0.02, 0.007, -0.004}, {0.0, 0.0, 0.003}};
    s->setParticles({sp});
    s->mapParticles();
    s->setRemapEachStep(true);
    const double m0 = s->fluidMass();
    double worst = 0.0;
    for (int k = 0; k < 400; ++k) { // 8 lattice spacings along x, across the periodic face
      sp.centre = sp.centre + sp.velocity;
      s->setParticles({sp});
      s->step();
      worst = std::max(worst, std::fabs(s->fluidMass() - m0) / m0);
      ASSERT_NEAR((s->fluidMass() + s->pendingMass()) / m0, 1.0, 1e-10) << "step " << k; // round-off
    }
    std::printf("%s moving sphere: largest fluid mass change %.2e, ledger %.2e (node masses %.2f)\n",
                lbm::toString(law).c_str(), worst, s->pendingMass() / m0, s->pendingMass());
    // The ledger is spread over the link nodes beyond half a node mass (Solver.cpp spreadLedger).
    EXPECT_LE(std::fabs(s->pendingMass()), 0.5 + 1e-9);
    EXPECT_LT(worst, 5e-4); // ~3 node masses of ~7000: what one step covers before its refill
  }
}

} // namespace
