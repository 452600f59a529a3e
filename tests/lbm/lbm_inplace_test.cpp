// In-place streaming (AA pattern, lbm/InPlaceStream.hpp) against the two-lattice pull
// (lbm/StreamCollide.hpp): the same logical state, bit for bit, after every step of a full solver
// run with everything that touches the populations outside the sweep: moving Bouzidi and Ladd
// particles (covering, refilling, bounce-back, momentum exchange, the sandwiched-node damping),
// static walls, pressure planes, Guo forcing, the mass correction. Odd sizes exercise the wrap and
// the row padding; both step parities are compared. Tolerance: none (==): both run the same
// arithmetic in the same order on the same values; any difference is a wrong slot.
#include "lbm/InPlaceStream.hpp"
#include "lbm/Solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

namespace {

using namespace lbm;

struct Scene {
  BoundaryLaw law = BoundaryLaw::Bouzidi;
  Precision precision = Precision::Double;
  Collision collision = Collision::Trt;
  bool open = false; // walls on y, pressure planes on z; else fully periodic
};

std::unique_ptr<Solver> make(const Scene& sc, KernelVariant kernel) {
  SolverConfig c;
  c.nx = 19;
  c.ny = 14;
  c.nz = 17;
  c.kernel = kernel;
  c.boundaryLaw = sc.law;
  c.precision = sc.precision;
  c.collision = sc.collision;
  c.tau = 0.7;
  if (sc.open)
    c.periodic = {true, false, false};
  auto s = Solver::create(c);
  if (sc.open) {
    for (int z = 0; z < c.nz; ++z)
      for (int x = 0; x < c.nx; ++x) {
        s->geometry().setStatic(x, 0, z, Geometry::Wall);
        s->geometry().setStatic(x, c.ny - 1, z, Geometry::Wall);
      }
    OpenPlane in;
    in.axis = 2;
    in.index = 0;
    in.inwardStep = 1;
    OpenPlane out = in;
    out.index = c.nz - 1;
    out.inwardStep = -1;
    s->addOpenPlane(in);
    s->addOpenPlane(out);
    s->setOpenDensities(1.001, 0.999);
  }
  s->geometry().buildWallLinks();
  s->setBodyForce({2e-6, -1e-6, 3e-6});
  s->setRemapEachStep(true);
  s->initialise([](int x, int y, int z) {
    return CellState{1.0 + 1e-3 * std::sin(0.7 * x + 0.3 * z),
                     {0.01 * std::sin(0.4 * y), 0.005 * std::cos(0.5 * z), 0.002 * std::sin(0.9 * x)}};
  });
  return s;
}

// Two spheres that move across the periodic x face and nearly touch, so that cells are covered,
// uncovered, and sandwiched.
std::vector<LatticeSphere> spheres(int t) {
  std::vector<LatticeSphere> p(2);
  p[0].radius = 3.3;
  p[0].velocity = {0.15, 0.02, 0.0};
  p[0].angularVelocity = {0.0, 0.0, 0.01};
  p[0].centre = {std::fmod(15.0 + 0.15 * t, 19.0), 6.4 + 0.02 * t, 8.2};
  p[1].radius = 2.7;
  p[1].velocity = {-0.05, 0.0, 0.03};
  p[1].centre = {std::fmod(7.6 - 0.05 * t + 19.0, 19.0), 7.1, 8.0 + 0.03 * t};
  return p;
}

void expectSame(const Solver& a, const Solver& b, int step) {
  const SolverConfig& c = a.config();
  for (int z = 0; z < c.nz; ++z)
    for (int y = 0; y < c.ny; ++y)
      for (int x = 0; x < c.nx; ++x) {
        const CellState u = a.cell(x, y, z), v = b.cell(x, y, z);
        ASSERT_EQ(u.density, v.density) << "step " << step << " cell " << x << "," << y << "," << z;
        ASSERT_EQ(u.velocity.x, v.velocity.x) << "step " << step;
        ASSERT_EQ(u.velocity.y, v.velocity.y) << "step " << step;
        ASSERT_EQ(u.velocity.z, v.velocity.z) << "step " << step;
      }
  ASSERT_EQ(a.particleForce().size(), b.particleForce().size());
  for (std::size_t p = 0; p < a.particleForce().size(); ++p)
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(a.particleForce()[p][k], b.particleForce()[p][k]) << "step " << step << " particle " << p;
      ASSERT_EQ(a.particleTorque()[p][k], b.particleTorque()[p][k]) << "step " << step;
    }
  for (int k = 0; k < 3; ++k)
    ASSERT_EQ(a.wallForce()[k], b.wallForce()[k]) << "step " << step;
  ASSERT_EQ(a.fluidMass(), b.fluidMass()) << "step " << step;
  ASSERT_EQ(a.pendingMass(), b.pendingMass()) << "step " << step; // the refill ledger (Solver.hpp)
}

void runBoth(const Scene& sc) {
  for (KernelVariant v : {KernelVariant::InPlace, KernelVariant::InPlacePrefetch}) {
    auto two = make(sc, KernelVariant::SplitPrefetch);
    auto one = make(sc, v);
    double moved = 0.0;
    for (int t = 0; t < 41; ++t) {
      two->setParticles(spheres(t));
      one->setParticles(spheres(t));
      two->step();
      one->step();
      expectSame(*two, *one, t);
      if (::testing::Test::HasFatalFailure())
        return;
      moved = std::max(moved, one->maxSpeed());
    }
    EXPECT_GT(moved, 1e-3); // the flow is not trivial
    EXPECT_GT(one->geometry().particleLinks().size(), 100u);
  }
}

TEST(LbmInPlace, EqualsTwoLatticePeriodicBouzidi) {
  runBoth({});
}
TEST(LbmInPlace, EqualsTwoLatticeWallsAndPressurePlanesLadd) {
  runBoth({.law = BoundaryLaw::Ladd, .open = true});
}
TEST(LbmInPlace, EqualsTwoLatticeFloatBgk) {
  runBoth({.precision = Precision::Float, .collision = Collision::Bgk, .open = true});
}

// The layout itself: after a shifted step, P(x, i) sits at A(x + c_i, i); after a local step at
// A(x, ibar). A marked population of one cell, streamed at rest equilibrium, must appear in the
// neighbour along c_i (the pull of StreamCollide.hpp moves it the same way).
// The regularised operator (issue 12) runs in the in-place kernel through the same policy
// interface and gives the two-lattice bits.
TEST(LbmInPlace, EqualsTwoLatticeRegularised) {
  runBoth({.collision = Collision::Regularised});
}

TEST(LbmInPlace, StreamingMovesPopulationsAlongTheirVelocity) {
  const GridShape g = GridShape::make(8, 6, 5, sizeof(double));
  const auto coll = BgkCollision<double>::fromTau(1.0, 0.0);
  SweepBuffers<double> buf;
  for (int step = 0; step < 2; ++step)
    for (int i = 1; i < d3q19::Q; ++i) {
      InPlaceField<double> f(g);
      for (int k = 0; k < step; ++k)
        sweepInPlace(f, coll, NoForce{}, buf, false); // equilibrium stays put; flips the layout
      f.at(g.index(2, 2, 2), i) += 1e-3;
      sweepInPlace(f, coll, NoForce{}, buf, false);
      const int x = (2 + d3q19::cx[i] + 8) % 8, y = (2 + d3q19::cy[i] + 6) % 6,
                z = (2 + d3q19::cz[i] + 5) % 5;
      double excess = 0;
      for (int k = 0; k < d3q19::Q; ++k)
        excess += f.at(g.index(x, y, z), k) - d3q19::w[k];
      EXPECT_NEAR(excess, 1e-3, 1e-15) << "direction " << i << " after " << step << " steps";
    }
}

} // namespace
