// LBM unit tests: lattice constants, the kernel variants agreeing bit for bit, equilibrium as a
// fixed point, mass conservation to round-off, and the mapping's links.
#include "lbm/D3Q19.hpp"
#include "lbm/Lattice.hpp"
#include "lbm/LbmFluidModel.hpp"
#include "lbm/Solver.hpp"
#include "lbm/StreamCollide.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <sstream>

namespace {

using namespace lbm;

TEST(LbmLattice, WeightsAndIsotropy) {
  double s = 0, sx = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < d3q19::Q; ++i) {
    s += d3q19::w[i];
    sx += d3q19::w[i] * d3q19::cx[i];
    sxx += d3q19::w[i] * d3q19::cx[i] * d3q19::cx[i];
    sxy += d3q19::w[i] * d3q19::cx[i] * d3q19::cy[i];
    const int o = d3q19::opposite(i);
    EXPECT_EQ(d3q19::cx[o], -d3q19::cx[i]);
    EXPECT_EQ(d3q19::cy[o], -d3q19::cy[i]);
    EXPECT_EQ(d3q19::cz[o], -d3q19::cz[i]);
  }
  EXPECT_NEAR(s, 1.0, 1e-15);
  EXPECT_NEAR(sx, 0.0, 1e-15);
  EXPECT_NEAR(sxx, d3q19::cs2, 1e-15);
  EXPECT_NEAR(sxy, 0.0, 1e-15);
}

template <class Real_T> void randomFill(PdfField<Real_T>& f, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  const GridShape& g = f.shape();
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x)
        for (int i = 0; i < d3q19::Q; ++i)
          f.pop(i)[g.index(x, y, z)] = Real_T(d3q19::w[i] * (1.0 + u(rng)));
}

template <class Real_T> void variantsAgree() {
  const GridShape g = GridShape::make(13, 7, 5, sizeof(Real_T)); // odd sizes: wrap and padding
  PdfField<Real_T> src(g), a(g), b(g), c(g), d(g);
  randomFill(src, 1);
  SweepBuffers<Real_T> buf;
  const auto coll = TrtCollision<Real_T>::fromTau(0.7, 3.0 / 16.0);
  const UniformForce<Real_T> force{Real_T(1e-5), Real_T(-2e-5), Real_T(3e-5)};
  sweep(KernelVariant::Direct, src, a, coll, force, buf);
  sweep(KernelVariant::Split, src, b, coll, force, buf);
  sweep(KernelVariant::Fused, src, c, coll, force, buf);
  sweep(KernelVariant::SplitPrefetch, src, d, coll, force, buf);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x)
        for (int i = 0; i < d3q19::Q; ++i) {
          const std::size_t k = g.index(x, y, z);
          ASSERT_EQ(a.pop(i)[k], b.pop(i)[k]);
          ASSERT_EQ(a.pop(i)[k], c.pop(i)[k]);
          ASSERT_EQ(a.pop(i)[k], d.pop(i)[k]);
        }
  // Pull semantics: with omega = 0 (tau -> infinity is not allowed, so check the streaming of a
  // marked population through the Split kernel at equilibrium instead): mass is conserved.
  double m0 = 0, m1 = 0;
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x)
        for (int i = 0; i < d3q19::Q; ++i) {
          m0 += src.pop(i)[g.index(x, y, z)];
          m1 += b.pop(i)[g.index(x, y, z)];
        }
  EXPECT_NEAR(m1, m0, 1e-12 * m0 * (sizeof(Real_T) == 8 ? 1.0 : 1e6));
}

TEST(LbmKernel, VariantsAgreeDouble) {
  variantsAgree<double>();
}
TEST(LbmKernel, VariantsAgreeFloat) {
  variantsAgree<float>();
}

TEST(LbmKernel, StreamingMovesPopulationsAlongTheirVelocity) {
  const GridShape g = GridShape::make(8, 6, 5, sizeof(double));
  PdfField<double> src(g), dst(g);
  // A rest-equilibrium lattice with one excess population per direction at (2,2,2): after one
  // step the excess of direction i is at (2,2,2) + c_i (collision at tau = 1 would mix it, so
  // check conservation of the per-cell sum at the target cells against a reference sweep).
  SweepBuffers<double> buf;
  const auto coll = BgkCollision<double>::fromTau(1.0, 0.0);
  for (int i = 1; i < d3q19::Q; ++i) {
    PdfField<double> s(g), d(g);
    s.pop(i)[g.index(2, 2, 2)] += 1e-3;
    sweep(KernelVariant::Split, s, d, coll, NoForce{}, buf);
    const int x = (2 + d3q19::cx[i] + 8) % 8, y = (2 + d3q19::cy[i] + 6) % 6, z = (2 + d3q19::cz[i] + 5) % 5;
    double excess = 0;
    for (int k = 0; k < d3q19::Q; ++k)
      excess += d.pop(k)[g.index(x, y, z)] - d3q19::w[k];
    EXPECT_NEAR(excess, 1e-3, 1e-15) << "direction " << i;
  }
}

TEST(LbmMass, ConservedToRoundOffInPeriodicBox) {
  for (Precision prec : {Precision::Double, Precision::Float, Precision::Single}) {
    SolverConfig c;
    c.nx = 16;
    c.ny = 12;
    c.nz = 10;
    c.precision = prec;
    c.tau = 0.6;
    auto s = Solver::create(c);
    s->geometry().buildWallLinks();
    s->setBodyForce({1e-5, 0, 0});
    s->initialise([](int x, int y, int z) {
      return CellState{1.0 + 0.01 * std::sin(0.4 * x + 0.3 * y + 0.7 * z),
                       {0.02 * std::sin(0.5 * y), 0.01 * std::cos(0.3 * z), 0.01 * std::sin(0.2 * x)}};
    });
    const double m0 = s->fluidMass();
    for (int k = 0; k < 200; ++k)
      s->step();
    const double m1 = s->fluidMass();
    // Round-off: each step adds O(eps) per population; 200 steps, 36k populations summed. Single
    // stores f_i - w_i (|f_i - w_i| <~ 0.05 w_i here), so its round-off is 0.05 x float's.
    const double eps = prec == Precision::Double ? 1e-16 : (prec == Precision::Float ? 6e-8 : 3e-9);
    std::printf("mass drift (%s): %.3e relative\n", toString(prec).c_str(), std::abs(m1 - m0) / m0);
    EXPECT_LT(std::abs(m1 - m0) / m0, 200 * 50 * eps);
  }
}

TEST(LbmMapping, SphereLinksAcrossPeriodicBoundary) {
  SolverConfig c;
  c.nx = c.ny = c.nz = 16;
  auto s = Solver::create(c);
  // Sphere centred on a corner: its nodes are split over all eight corners of the box.
  s->setParticles({LatticeSphere{{-0.3, 15.6, 0.2}, 3.2, {}, {}}});
  s->mapParticles();
  std::size_t cells = 0;
  for (std::int32_t o : s->geometry().owners())
    cells += (o == 0);
  // Same sphere in the middle of the box covers the same number of nodes.
  auto s2 = Solver::create(c);
  s2->setParticles({LatticeSphere{{7.7, 7.6, 8.2}, 3.2, {}, {}}});
  s2->mapParticles();
  std::size_t cells2 = 0;
  for (std::int32_t o : s2->geometry().owners())
    cells2 += (o == 0);
  EXPECT_EQ(cells, cells2);
  EXPECT_EQ(s->geometry().particleLinks().size(), s2->geometry().particleLinks().size());
  // Every link's wall point lies on the sphere (Bouzidi q from the exact crossing).
  for (const Link& l : s->geometry().particleLinks())
    EXPECT_NEAR(dem::norm(l.arm), 3.2, 1e-5);
}

} // namespace

namespace {

lbm::LbmFluidConfig sphereCell(double speed) {
  lbm::LbmFluidConfig c;
  const double d = 1e-3;
  c.box = {{0, 0, 0}, {1.5 * d, 1.5 * d, 1.5 * d}};
  c.density = 1000;
  c.viscosity = 1e-3;
  c.diameter = d;
  c.expectedSpeed = speed;
  c.options.resolution = 8;
  return c;
}

TEST(LbmFluidModel, LogsDerivedNumbersAndRejectsMachAbove01) {
  std::ostringstream log;
  lbm::LbmFluidModel ok(sphereCell(1e-4), &log);
  EXPECT_NE(log.str().find("tau = 1"), std::string::npos);
  EXPECT_NE(log.str().find("cells per diameter = 8"), std::string::npos);
  EXPECT_NE(log.str().find("Mach"), std::string::npos);
  EXPECT_NE(log.str().find("Re = "), std::string::npos);
  try {
    lbm::LbmFluidModel bad(sphereCell(1.0), nullptr);
    FAIL() << "Mach > 0.1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("[lbm] tau"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[lbm] resolution"), std::string::npos);
  }
  auto c = sphereCell(1e-4);
  c.options.collision = lbm::Collision::Bgk;
  c.options.tau = 3.0;
  EXPECT_THROW(lbm::LbmFluidModel(c, nullptr), std::invalid_argument);
}

TEST(LbmFluidModel, FixedSphereForceBalancesTheBodyForceInSi) {
  // One sphere fixed in a periodic cell, body force G: at steady state F_MEM + G V_p = G V_cell
  // (all SI). 1 % after 600 steps (the Darcy time k/nu is ~30 steps here): the mapped solid
  // volume differs from 4/3 pi a^3 by a few per cent at 8 cells per diameter, and G V_p uses the
  // exact volume while the lattice drives only its fluid nodes.
  auto c = sphereCell(1e-4);
  c.bodyForce = {0, 0, 1.0};
  lbm::LbmFluidModel m(c, nullptr);
  std::vector<dem::Vec3> pos{{0.75e-3, 0.75e-3, 0.75e-3}}, vel(1), omega(1), f(1), t(1);
  std::vector<double> rad{0.5e-3};
  dem::ParticleStateView v{pos, vel, omega, rad, 0.0};
  for (int k = 0; k < 600; ++k)
    m.exchange(v, f, t);
  const double cell = std::pow(1.5e-3, 3);
  std::printf("fluid model: F_z %.4e N vs G V_cell %.4e N, dt %.3e s\n", f[0].z, 1.0 * cell,
              m.fluidTimeStep());
  EXPECT_NEAR(f[0].z / (1.0 * cell), 1.0, 0.01);
  EXPECT_NEAR(m.fluidTimeStep(), (1.0 / 6.0) * std::pow(1e-3 / 8, 2) / 1e-6, 1e-12);
}

TEST(LbmFluidModel, DevelopedFlowStartsTheCoupledRunAtTheSteadyForce) {
  // developFlowMaxSteps > 0: the first exchange first runs the lattice with the sphere held at
  // rest until the mean fluid speed settles (relative change < 1e-3 per 50 steps), so the very
  // first force handed to the DEM is already the steady one, F_MEM + G V_p = G V_cell (1 %, as in
  // FixedSphereForceBalancesTheBodyForceInSi); without it the first force is that of a fluid at
  // rest, far from it.
  auto c = sphereCell(1e-4);
  c.bodyForce = {0, 0, 1.0};
  std::vector<dem::Vec3> pos{{0.75e-3, 0.75e-3, 0.75e-3}}, vel(1), omega(1), f(1), t(1);
  std::vector<double> rad{0.5e-3};
  const dem::ParticleStateView v{pos, vel, omega, rad, 0.0};
  const double cell = std::pow(1.5e-3, 3);
  c.developFlowMaxSteps = 5000;
  lbm::LbmFluidModel developed(c, nullptr);
  developed.exchange(v, f, t);
  EXPECT_NEAR(f[0].z / (1.0 * cell), 1.0, 0.01);
  std::map<std::string, double> diag;
  for (const auto& [k, x] : developed.diagnostics())
    diag[k] = x;
  EXPECT_EQ(diag.at("develop_flow_converged"), 1.0);
  EXPECT_GT(diag.at("develop_flow_steps"), 50.0);
  EXPECT_LT(diag.at("develop_flow_steps"), 5000.0);
  c.developFlowMaxSteps = 0;
  lbm::LbmFluidModel fromRest(c, nullptr);
  fromRest.exchange(v, f, t);
  EXPECT_LT(f[0].z / (1.0 * cell), 0.5);
}

// The ramp in drive times (developFlowRampRelaxations, issue 16): T = rho_f u / |G| is the relaxation
// time of the fluid's mean momentum (LbmFluidModel.hpp), 38 lattice steps here. A ramp of 3 T must
// reach the developed state of the fixed 1000-step ramp, mean speed and force balance to 2e-3 (twice
// the stage's tolerance of 1e-3 per 50 steps: each start is within it of the steady state), in fewer
// than half the steps; the force balance sum F_MEM / (G V_f) - 1 is ~0 at steady state (1e-2: the
// momentum exchange of the curved Bouzidi boundary is not exactly conservative).
TEST(LbmFluidModel, ShortRampInDriveTimesReachesTheDevelopedStateOfTheLongRamp) {
  auto c = sphereCell(1e-4);
  c.bodyForce = {0, 0, 1.0};
  c.developFlowMaxSteps = 5000;
  std::vector<dem::Vec3> pos{{0.75e-3, 0.75e-3, 0.75e-3}}, vel(1), omega(1), f(1), t(1);
  std::vector<double> rad{0.5e-3};
  const dem::ParticleStateView v{pos, vel, omega, rad, 0.0};
  const auto developed = [&](double relaxations) {
    c.developFlowRampRelaxations = relaxations;
    lbm::LbmFluidModel m(c, nullptr);
    m.exchange(v, f, t);
    std::map<std::string, double> d;
    for (const auto& [k, x] : m.diagnostics())
      d[k] = x;
    d["dt"] = m.fluidTimeStep();
    return d;
  };
  auto longRamp = developed(0.0), shortRamp = developed(3.0);
  EXPECT_EQ(longRamp.at("develop_flow_ramp_steps"), 1000.0);
  const double driveTime = c.density * c.expectedSpeed / 1.0;
  EXPECT_EQ(shortRamp.at("develop_flow_ramp_steps"), std::llround(3.0 * driveTime / shortRamp.at("dt")));
  EXPECT_EQ(shortRamp.at("develop_flow_converged"), 1.0);
  EXPECT_LT(shortRamp.at("develop_flow_steps"), 0.5 * longRamp.at("develop_flow_steps"));
  EXPECT_NEAR(shortRamp.at("develop_flow_mean_speed_m_s") / longRamp.at("develop_flow_mean_speed_m_s"), 1.0,
              2e-3);
  EXPECT_NEAR(shortRamp.at("develop_flow_force_balance"), longRamp.at("develop_flow_force_balance"), 2e-3);
  EXPECT_LT(std::abs(longRamp.at("develop_flow_force_balance")), 1e-2);
}

// The one lattice-sizing rule (lbm/Lattice.hpp): dx from the first periodic axis, n + 2 nodes and
// offset -1/2 on a non-periodic axis, and a periodic side that is not whole cells refused by name.
TEST(LbmLatticeSizing, FirstPeriodicAxisFixesDxAndWallsAddTwoLayers) {
  const dem::Box box{{0.0, 0.0, 0.0}, {0.075, 0.15, 0.1}}; // 7.5 d x 15 d x 10 d, d = 0.01 m
  const Lattice l = makeLattice(box, {true, true, false}, 0.01, 8.1, "[lbm] resolution");
  EXPECT_EQ(l.interior, (std::array<int, 3>{61, 122, 81}));
  EXPECT_EQ(l.cells, (std::array<int, 3>{61, 122, 83}));
  EXPECT_DOUBLE_EQ(l.dx, 0.075 / 61);
  EXPECT_DOUBLE_EQ(l.cellsPerDiameter, 0.01 / (0.075 / 61));
  EXPECT_EQ(l.offset, (std::array<double, 3>{0.5, 0.5, -0.5}));
  EXPECT_DOUBLE_EQ(l.toLattice(0, 0.5 * l.dx, 0.0), 0.0); // periodic node 0 at lo + dx/2
  EXPECT_DOUBLE_EQ(l.toLattice(2, 0.5 * l.dx, 0.0), 1.0); // first fluid node next to the wall layer
  const Lattice open = makeLattice(box, {false, false, false}, 0.01, 8.0, "[lbm] resolution");
  EXPECT_DOUBLE_EQ(open.dx, 0.01 / 8.0); // no periodic axis: the requested resolution as is
  EXPECT_EQ(open.cells, (std::array<int, 3>{62, 122, 82}));
}

TEST(LbmLatticeSizing, PeriodicSideOffByLessThanOnePercentIsRefusedNamingTheKey) {
  // 16 cells across x; y = 16.08 cells: the permeability used to accept this (0.5 % of the side).
  const dem::Box box{{0.0, 0.0, 0.0}, {0.016, 0.01608, 0.016}};
  EXPECT_EQ(makeLattice(box, {true, false, true}, 0.004, 4.0, "--resolution").cells,
            (std::array<int, 3>{16, 18, 16})); // y not periodic: 16 cells and two wall layers
  try {
    makeLattice(box, {true, true, true}, 0.004, 4.0, "--resolution");
    FAIL() << "a periodic side of 16.08 cells accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("periodic side y"), std::string::npos) << m;
    EXPECT_NE(m.find("--resolution"), std::string::npos) << m;
  }
  EXPECT_THROW(makeLattice(box, {true, true, true}, 0.004, 8.0, "--resolution"), std::invalid_argument);
  EXPECT_THROW(makeLattice(box, {true, true, true}, 0.004, 2.0, "--resolution"), std::invalid_argument);
  // Round-off of decimal sides is not a mismatch: 7.5 d at 8 cells per diameter is 60 cells.
  const dem::Box cell{{0.1, 0.2, 0.3}, {0.1 + 7.5 * 0.0123, 0.2 + 7.5 * 0.0123, 0.3 + 7.5 * 0.0123}};
  EXPECT_EQ(makeLattice(cell, {true, true, true}, 0.0123, 8.0, "k").cells, (std::array<int, 3>{60, 60, 60}));
}

} // namespace
