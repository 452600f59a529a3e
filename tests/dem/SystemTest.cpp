// Many-particle tests of the DEM engine: energy conservation, the settled bed, threads, the fluid
// hook, the effect list and stage timers, the scene checks, and the instability diagnostics. Each test states
// its reference.
#include "dem/PackingGenerator.hpp"
#include "dem/Simulation.hpp"
#include "tests/dem/DemTestScenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace {

using dem::Vec3;
using demtest::bead;
using demtest::sphere;

constexpr double kR = 1e-3;

dem::Scene fromPacking(const dem::Packing& p, const dem::Material& m) {
  dem::Scene s;
  s.domain.box = p.box;
  s.domain.periodic = p.periodic;
  s.materials.push_back(m);
  s.effects.hertzMindlin = dem::HertzMindlinEffect{};
  s.run.rayleighFraction = 0.2;
  for (std::size_t i = 0; i < p.size(); ++i)
    s.particles.push_back(sphere(p.centre[i], p.radius[i]));
  return s;
}

// Energy drift without damping. Reference: an elastic Hertz gas conserves E = kinetic + elastic
// energy exactly; velocity-Verlet is symplectic, so the error stays bounded (O(dt^2) while in
// contact) instead of drifting. Tolerance 1e-4 relative over thousands of contacts (issue 2).
TEST(EnergyConservation, ElasticGasInPeriodicBoxDriftsBelow1e4) {
  const dem::Box box{{0, 0, 0}, {0.016, 0.016, 0.016}};
  const dem::Packing p = dem::randomPacking(box, {true, true, true}, 0.8, kR, 0.2, 3); // ~190 spheres
  dem::Scene s = fromPacking(p, bead(1.0, 0.0, 0.0));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss(0.0, 0.1);
  for (auto& q : s.particles)
    q.velocity = {gauss(rng), gauss(rng), gauss(rng)};
  s.run.rayleighFraction = 0.05;
  // The Gaussian tail gives rare impacts near 1 m/s (overlap ~7% of R): still elastic Hertz, so the
  // instability guard is raised for this test only.
  dem::SimulationOptions options;
  options.maxOverlapFraction = 0.15;
  dem::Simulation sim(s, options);
  const double e0 = sim.kineticEnergy() + sim.elasticEnergy();
  double contactSteps = 0.0, worst = 0.0;
  const double mStar = 0.5 * 2500.0 * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double tc = dem::hertzContactTime(mStar, 0.5 * kR, demtest::effectiveModulus(s.materials[0]), 0.2);
  for (int chunk = 0; chunk < 40; ++chunk) {
    for (int k = 0; k < 500; ++k) {
      sim.step();
      contactSteps += static_cast<double>(sim.contactCount());
    }
    worst = std::max(worst, std::abs(sim.kineticEnergy() + sim.elasticEnergy() - e0) / e0);
  }
  const double collisions = contactSteps * sim.timeStep() / tc; // contact durations elapsed
  EXPECT_GT(collisions, 1000.0) << "too few contacts for the drift test to mean anything";
  EXPECT_LT(worst, 1e-4) << "collisions " << collisions;
  ::testing::Test::RecordProperty("collisions", std::to_string(collisions));
  ::testing::Test::RecordProperty("max_relative_energy_error", std::to_string(worst));
}

// Porosity of the slab zLo..zHi: exact sphere-slab intersection volumes (periodic x, y).
double slabPorosity(const dem::Simulation& sim, double area, double zLo, double zHi) {
  double solid = 0.0;
  const auto x = sim.positions();
  const auto r = sim.radii();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const double a = std::max(zLo, x[i].z - r[i]), b = std::min(zHi, x[i].z + r[i]);
    if (b <= a)
      continue;
    // integral of pi (r^2 - (z - zc)^2) dz
    const auto prim = [&](double z) {
      const double u = z - x[i].z;
      return std::numbers::pi * (r[i] * r[i] * u - u * u * u / 3.0);
    };
    solid += prim(b) - prim(a);
  }
  return 1.0 - solid / (area * (zHi - zLo));
}

// Settled bed of frictional spheres. Reference range: a poured (random loose) packing of
// frictional equal spheres has porosity about 0.40-0.45 (Scott 1960, Nature 188:908, poured 0.39-
// 0.41 for steel balls; Silbert et al. 2002, Phys. Rev. E 65:031304, and Onoda & Liniger 1990,
// Phys. Rev. Lett. 64:2727: random loose packing 0.445 porosity as friction grows; friction
// mu_s = 0.5 and rolling resistance 0.1 put this bed towards the loose end). The bulk is measured
// between 2 d above the floor and 2 d below the surface (wall and surface layers excluded).
// Accepted range 0.38-0.47: the quoted span widened by the spread of a 1000-sphere sample.
TEST(SettledBed, FrictionalSpheresReachPouredPorosity) {
  const double side = 0.016;
  const dem::Box region{{0, 0, 0}, {side, side, 0.05}};
  dem::Packing p = dem::loosePacking(region, {true, true, false}, kR, 0.0, 9, 0.25);
  dem::Scene s = fromPacking(p, bead(0.5, 0.5, 0.1));
  s.effects.gravity = dem::GravityEffect{};
  s.effects.slidingFriction = dem::SlidingFrictionEffect{};
  s.effects.rollingFriction = dem::RollingFrictionEffect{};
  s.walls.push_back(demtest::floorWall(0.0));
  dem::Simulation sim(s);
  sim.runFor(0.35);
  double top = 0.0;
  for (const Vec3& q : sim.positions())
    top = std::max(top, q.z);
  // Settled: mean speed well below the free-fall speed over one diameter.
  const double mass = sim.masses()[0];
  const double meanSpeed = std::sqrt(2.0 * sim.kineticEnergy() / (mass * static_cast<double>(sim.size())));
  EXPECT_LT(meanSpeed, 0.02 * std::sqrt(2.0 * 9.81 * 2.0 * kR));
  const double porosity = slabPorosity(sim, side * side, 4.0 * kR, top - 4.0 * kR);
  ::testing::Test::RecordProperty("bulk_porosity", std::to_string(porosity));
  ::testing::Test::RecordProperty("bed_top_m", std::to_string(top));
  EXPECT_GT(porosity, 0.38);
  EXPECT_LT(porosity, 0.47);
}

// Two threads give the same trajectory as one, to round-off (the sum order differs).
TEST(Threads, TwoThreadsMatchOneThread) {
  const dem::Box region{{0, 0, 0}, {0.03, 0.03, 0.03}};
  dem::Packing p = dem::loosePacking(region, {true, true, false}, kR, 0.1, 4, 0.35);
  ASSERT_GE(p.size(), 2000u);
  dem::Scene s = fromPacking(p, bead(0.5, 0.5, 0.1));
  s.effects.gravity = dem::GravityEffect{};
  s.effects.slidingFriction = dem::SlidingFrictionEffect{};
  s.effects.rollingFriction = dem::RollingFrictionEffect{};
  s.walls.push_back(demtest::floorWall(0.0));
  std::mt19937_64 rng(2);
  std::normal_distribution<double> gauss(0.0, 0.1);
  for (auto& q : s.particles)
    q.velocity = {gauss(rng), gauss(rng), gauss(rng)};
  dem::SimulationOptions one, two;
  one.threads = 1;
  two.threads = 2;
  dem::Simulation a(s, one), b(s, two);
  for (int k = 0; k < 100; ++k) {
    a.step();
    b.step();
  }
  EXPECT_GT(a.contactCount(), 100u);
  EXPECT_EQ(a.contactCount(), b.contactCount());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, norm(a.velocities()[i] - b.velocities()[i]));
  EXPECT_LT(worst, 1e-9);
}

// Scene order survives the internal re-sorting; positions are wrapped into the periodic box;
// fixed particles do not move.
TEST(Particles, IdentityWrappingAndFixedParticles) {
  dem::Scene s = demtest::contactScene(bead(0.5), 0.01);
  s.domain.periodic = {true, true, true};
  s.effects.gravity = dem::GravityEffect{{1.0, 0.0, 0.0}};
  for (int i = 0; i < 20; ++i) // a 5 x 4 grid of 4 mm spacing, radii 0.5-0.69 mm
    s.particles.push_back(sphere({-0.009 + 0.004 * (i % 5), -0.008 + 0.004 * (i / 5), 0.0},
                                 kR * (0.5 + 0.01 * i), {0.3 * std::cos(i), 0.2, 0.1}));
  s.particles[7].fixed = true;
  const Vec3 fixedAt = s.particles[7].position;
  dem::Simulation sim(s);
  sim.runFor(0.2);
  EXPECT_GT(sim.neighbourListBuilds(), 5u);
  for (int i = 0; i < 20; ++i) {
    EXPECT_DOUBLE_EQ(sim.radii()[static_cast<std::size_t>(i)], kR * (0.5 + 0.01 * i));
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(sim.positions()[static_cast<std::size_t>(i)][k], -0.01);
      EXPECT_LT(sim.positions()[static_cast<std::size_t>(i)][k], 0.01);
    }
  }
  EXPECT_EQ(sim.positions()[7].x, fixedAt.x);
  EXPECT_EQ(norm(sim.velocities()[7]), 0.0);
}

// Only listed effects act: without sliding friction a sphere slides on the floor without losing
// tangential speed or gaining spin; without gravity nothing falls.
TEST(Effects, AbsentEffectsDoNotAct) {
  dem::Scene s = demtest::contactScene(bead(0.5));
  s.walls.push_back(demtest::floorWall(0.0));
  s.effects.gravity = dem::GravityEffect{};
  s.particles.push_back(sphere({0, 0, 0.999 * kR}, kR, {0.1, 0, 0}));
  dem::Simulation sim(s);
  sim.runFor(0.01);
  EXPECT_NEAR(sim.velocities()[0].x, 0.1, 1e-12);
  EXPECT_EQ(norm(sim.angularVelocities()[0]), 0.0);
  EXPECT_EQ(sim.activeEffects(), (std::vector<std::string>{"gravity", "hertz_mindlin"}));

  dem::Scene free = demtest::contactScene(bead(0.5));
  free.particles.push_back(sphere({0, 0, 0}, kR, {0, 0, 0.01}));
  dem::Simulation drift(free);
  drift.runFor(0.01);
  EXPECT_DOUBLE_EQ(drift.velocities()[0].z, 0.01);
  const auto phases = drift.effectWallSeconds();
  ASSERT_EQ(phases.size(), 4u);
  EXPECT_EQ(phases[0].first, "neighbour_search");
  EXPECT_EQ(phases[1].first, "contact");
  EXPECT_GT(phases[3].second, 0.0);
  // The step's stages: no walls, no fluid model, so no wall or fluid stage; "integration" is the
  // sum of the two integrator stages.
  const auto stages = drift.stageWallSeconds();
  std::vector<std::string> names;
  for (const auto& [name, seconds] : stages)
    names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"kick_drift", "neighbour_update", "pair_contacts", "kick"}));
  EXPECT_DOUBLE_EQ(phases[3].second, stages[0].second + stages[3].second);
}

TEST(Effects, NamesInCanonicalOrder) {
  dem::Effects e;
  EXPECT_TRUE(e.names().empty());
  e.vanDerWaals = dem::VanDerWaalsEffect{};
  e.gravity = dem::GravityEffect{};
  e.hertzMindlin = dem::HertzMindlinEffect{};
  e.slidingFriction = dem::SlidingFrictionEffect{};
  e.rollingFriction = dem::RollingFrictionEffect{};
  EXPECT_EQ(e.names(), (std::vector<std::string>{"gravity", "hertz_mindlin", "sliding_friction",
                                                 "rolling_friction", "van_der_waals"}));
}

std::string constructionError(const dem::Scene& s) {
  try {
    dem::Simulation sim(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

// What no scene reader checks is verified in every build (DEM_VERIFY: std::invalid_argument naming
// the problem).
TEST(Validation, UncheckedInputIsVerified) {
  dem::Scene s = demtest::contactScene(bead(0.5));
  s.particles.push_back(sphere({0, 0, 0}, kR));
  dem::Scene small = s;
  small.domain.box = {{0, 0, 0}, {0.003, 0.01, 0.01}};
  small.domain.periodic = {true, false, false};
  EXPECT_NE(constructionError(small).find("periodic axis x"), std::string::npos);
  dem::Scene rollingOnly = s;
  rollingOnly.effects.rollingFriction = dem::RollingFrictionEffect{};
  EXPECT_NE(constructionError(rollingOnly).find("list sliding_friction too"), std::string::npos);
  dem::Scene empty = s;
  empty.particles.clear();
  EXPECT_NE(constructionError(empty).find("the scene has no particles"), std::string::npos);
}

// What the scene reader checks (tests/harness/SceneReaderTest, CliTest) the engine only asserts:
// debug builds abort with the message, release builds do not check it again.
TEST(ValidationDeathTest, ReaderCheckedInputIsAssertedInDebugBuilds) {
#ifdef NDEBUG
  GTEST_SKIP() << "DEM_ASSERT is compiled out in this (NDEBUG) build";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  dem::Scene s = demtest::contactScene(bead(0.5));
  s.particles.push_back(sphere({0, 0, 0}, kR));
  dem::Scene noContact = s;
  noContact.effects.hertzMindlin.reset();
  noContact.effects.slidingFriction = dem::SlidingFrictionEffect{};
  EXPECT_DEATH(dem::Simulation{noContact}, "list hertz_mindlin too");
  dem::Scene badNu = s;
  badNu.materials[0].poissonRatio = 0.5;
  EXPECT_DEATH(dem::Simulation{badNu}, "Poisson ratio must be in \\(0, 0.5\\)");
  dem::Scene badMat = s;
  badMat.particles[0].material = 3;
  EXPECT_DEATH(dem::Simulation{badMat}, "particle 0: material index 3");
  dem::Scene noStep = s;
  noStep.run.rayleighFraction.reset();
  EXPECT_DEATH(dem::Simulation{noStep}, "neither a time step nor a Rayleigh fraction");
#endif
}

// Instability diagnostics: a time step far above the Rayleigh step lets spheres overlap deeply.
TEST(Instability, OverlapNamesStepParticleAndFix) {
  dem::Scene s = demtest::contactScene(bead(0.5));
  s.run.rayleighFraction = 1.0;
  s.particles.push_back(sphere({-1.05 * kR, 0, 0}, kR, {3.0, 0, 0}));
  s.particles.push_back(sphere({1.05 * kR, 0, 0}, kR, {-3.0, 0, 0}));
  dem::Simulation sim(s);
  try {
    sim.runFor(0.01);
    FAIL() << "no instability reported";
  } catch (const dem::InstabilityError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step " + std::to_string(e.step()) + ": particle "), std::string::npos) << what;
    EXPECT_NE(what.find("of radius with particle"), std::string::npos) << what;
    EXPECT_NE(what.find("exceeds 5%"), std::string::npos) << what;
    EXPECT_NE(what.find("reduce run.rayleigh_fraction"), std::string::npos) << what;
    EXPECT_LT(e.particle(), 2u);
  }
}

TEST(Instability, NonFiniteStateNamesParticle) {
  dem::Scene s = demtest::contactScene(bead(0.5));
  s.particles.push_back(sphere({0, 0, 0}, kR));
  s.particles.push_back(sphere({0.005, 0, 0}, kR));
  dem::Simulation sim(s);
  sim.externalForce()[1] = {std::numeric_limits<double>::quiet_NaN(), 0, 0};
  try {
    sim.runFor(1e-4);
    FAIL() << "NaN not reported";
  } catch (const dem::InstabilityError& e) {
    EXPECT_EQ(e.particle(), 1u);
    EXPECT_NE(std::string(e.what()).find("particle 1 "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}

// Fluid coupling hook: exchange() runs every round(dt_f / dt) steps with scene-order state, and the
// force it writes acts as a constant body force until the next exchange.
class ConstantForceFluid : public dem::FluidModel {
public:
  ConstantForceFluid(double dtf, Vec3 force, int* calls) : dtf_(dtf), force_(force), calls_(calls) {}
  std::string name() const override { return "constant"; }
  double fluidTimeStep() const override { return dtf_; }
  void exchange(const dem::ParticleStateView& state, std::span<Vec3> force, std::span<Vec3> torque) override {
    ++*calls_;
    EXPECT_EQ(state.position.size(), force.size());
    for (std::size_t i = 0; i < force.size(); ++i) {
      force[i] = force_ * static_cast<double>(i + 1);
      torque[i] = Vec3{};
    }
  }
  std::vector<std::pair<std::string, double>> componentWallSeconds() const override {
    return {{"solve", 0.0}};
  }
  Vec3 meanFluidVelocity() const override { return Vec3{}; }
  std::vector<std::pair<std::string, double>> diagnostics() const override { return {}; }

private:
  double dtf_;
  Vec3 force_;
  int* calls_;
};

TEST(FluidHook, ExchangeCadenceAndForceAct) {
  dem::Scene s = demtest::contactScene(bead(0.5));
  s.particles.push_back(sphere({-0.01, 0, 0}, kR));
  s.particles.push_back(sphere({0.01, 0, 0}, kR));
  dem::Simulation sim(s);
  int calls = 0;
  const Vec3 f{0, 0, 1e-6};
  sim.setFluidModel(std::make_unique<ConstantForceFluid>(10.0 * sim.timeStep(), f, &calls));
  for (int k = 0; k < 100; ++k)
    sim.step();
  EXPECT_EQ(calls, 10);
  // v = F t / m for particle 1 (force 2 f): exact for a constant force under velocity-Verlet, as the
  // force of an exchange already acts in the first half kick of its step.
  const double m = sim.masses()[1];
  EXPECT_NEAR(sim.velocities()[1].z, 2.0 * f.z * sim.time() / m, 1e-9 * 2.0 * f.z * sim.time() / m);
  const auto phases = sim.effectWallSeconds();
  EXPECT_EQ(phases.back().first, "fluid:solve");
  EXPECT_EQ(sim.stageWallSeconds().front().first, "fluid_exchange");
}

} // namespace
