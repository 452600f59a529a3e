// Single-contact tests of the DEM engine against closed forms. Each test states its reference.
#include "dem/Simulation.hpp"
#include "dem/contact/VanDerWaals.hpp"
#include "tests/dem/DemTestScenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using dem::Vec3;
using demtest::bead;
using demtest::contactScene;
using demtest::sphere;

constexpr double kR = 1e-3;

double sphereMass(const dem::Material& m, double r) {
  return m.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// Steps until a contact has started and ended (or maxSteps), returns the steps spent in contact.
std::size_t runThroughContact(dem::Simulation& sim, std::size_t maxSteps = 200000) {
  std::size_t inContact = 0;
  bool started = false;
  for (std::size_t s = 0; s < maxSteps; ++s) {
    sim.step();
    if (sim.contactCount() > 0) {
      started = true;
      ++inContact;
    } else if (started) {
      break;
    }
  }
  return inContact;
}

// Head-on restitution, reference: the set coefficient e (the Tsuji damping gives an
// impact-speed-independent e, dem/contact/HertzNormal.hpp). Tolerance 2% (issue 2): the integrator's O(dt)
// error at 0.05 of the Rayleigh step is well below that.
class HeadOnRestitution : public ::testing::TestWithParam<double> {};

TEST_P(HeadOnRestitution, PairMatchesSetCoefficient) {
  const double e = GetParam();
  dem::Scene s = contactScene(bead(e));
  // Relative speed 0.5 m/s: peak overlap 4% of R (energy balance), below the 5% instability limit.
  s.particles.push_back(sphere({-1.1 * kR, 0, 0}, kR, {0.25, 0, 0}));
  s.particles.push_back(sphere({1.1 * kR, 0, 0}, kR, {-0.25, 0, 0}));
  dem::Simulation sim(s);
  ASSERT_GT(runThroughContact(sim), 10u);
  const auto v = sim.velocities();
  const double measured = (v[1].x - v[0].x) / 0.5;
  ::testing::Test::RecordProperty("measured_e", std::to_string(measured));
  EXPECT_NEAR(measured, e, 0.02 * e);
  EXPECT_NEAR(v[0].x + v[1].x, 0.0, 1e-12); // momentum
}

TEST_P(HeadOnRestitution, SphereOnWallMatchesSetCoefficient) {
  const double e = GetParam();
  dem::Scene s = contactScene(bead(e));
  s.walls.push_back(demtest::floorWall(0.0));
  s.particles.push_back(sphere({0, 0, 1.05 * kR}, kR, {0, 0, -0.3}));
  dem::Simulation sim(s);
  ASSERT_GT(runThroughContact(sim), 10u);
  ::testing::Test::RecordProperty("measured_e", std::to_string(sim.velocities()[0].z / 0.3));
  EXPECT_NEAR(sim.velocities()[0].z / 0.3, e, 0.02 * e);
}

INSTANTIATE_TEST_SUITE_P(Coefficients, HeadOnRestitution, ::testing::Values(0.3, 0.7, 0.95));

// Hertz contact duration of an elastic head-on impact, reference: t_c = 2.8683 (m*^2/(R* E*^2 v))^{1/5}
// (Johnson 1985 §11.4; dem::hertzContactTime derives the constant). Time step t_c/400, so counting
// steps resolves t_c to 0.5%; tolerance 2% (issue 2).
TEST(HertzContact, DurationMatchesAnalytic) {
  const dem::Material m = bead(1.0);
  for (double speed : {0.05, 0.5}) { // peak overlaps 0.6% and 4% of R
    const double mStar = 0.5 * sphereMass(m, kR), rStar = 0.5 * kR;
    const double tc = dem::hertzContactTime(mStar, rStar, demtest::effectiveModulus(m), speed);
    dem::Scene s = contactScene(m);
    s.run.rayleighFraction.reset();
    s.run.timeStep = tc / 400.0;
    s.particles.push_back(sphere({-1.0001 * kR, 0, 0}, kR, {0.5 * speed, 0, 0}));
    s.particles.push_back(sphere({1.0001 * kR, 0, 0}, kR, {-0.5 * speed, 0, 0}));
    dem::Simulation sim(s);
    const double measured = static_cast<double>(runThroughContact(sim)) * sim.timeStep();
    EXPECT_NEAR(measured, tc, 0.02 * tc) << "impact speed " << speed;
    ::testing::Test::RecordProperty("tc_ratio_v" + std::to_string(speed), std::to_string(measured / tc));
    // Elastic: the rebound speed equals the impact speed (no damping for e = 1).
    EXPECT_NEAR(sim.velocities()[1].x - sim.velocities()[0].x, speed, 1e-3 * speed);
  }
}

// Hertz peak overlap, reference: delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5} (energy balance,
// Johnson 1985 §11.4). Tolerance 1%: sampled every t_c/400 near the flat maximum.
TEST(HertzContact, PeakOverlapMatchesEnergyBalance) {
  const dem::Material m = bead(1.0);
  const double speed = 0.5;
  const double mStar = 0.5 * sphereMass(m, kR), rStar = 0.5 * kR;
  const double eStar = demtest::effectiveModulus(m);
  const double dmax = std::pow(15.0 * mStar * speed * speed / (16.0 * eStar * std::sqrt(rStar)), 0.4);
  dem::Scene s = contactScene(m);
  s.run.rayleighFraction.reset();
  s.run.timeStep = dem::hertzContactTime(mStar, rStar, eStar, speed) / 400.0;
  s.particles.push_back(sphere({-1.0001 * kR, 0, 0}, kR, {0.5 * speed, 0, 0}));
  s.particles.push_back(sphere({1.0001 * kR, 0, 0}, kR, {-0.5 * speed, 0, 0}));
  dem::Simulation sim(s);
  double peak = 0.0;
  for (int i = 0; i < 2000; ++i) {
    sim.step();
    const auto x = sim.positions();
    peak = std::max(peak, 2.0 * kR - (x[1].x - x[0].x));
  }
  EXPECT_NEAR(peak, dmax, 0.01 * dmax);
}

// Oblique impact on a wall (no gravity). Reference: rigid-body impulse theory with Coulomb friction
// (Maw, Barnes & Fawcett 1976, Wear 38:101; Thornton 1997 [MEM]): with psi = v_t / (mu_s (1 + e) v_n)
// the sphere slides throughout if psi >= 7/2 (solid sphere, I = 2/5 m R^2), and then exactly
// Delta v_t = mu_s (1 + e) v_n and Delta(omega R) = 5/2 mu_s (1 + e) v_n. Below that it sticks for
// part of the contact: the normalised tangential impulse J = Delta v_t / (mu_s (1 + e) v_n) is below 1
// (the rigid-body value is psi / 3.5; the Mindlin spring makes the contact point oscillate, so the
// elastic value differs, as Maw et al. show). Tolerance 2% in the sliding regime (issue 2); e = 0.9
// keeps the tensile tail of the damped normal force (which carries no friction) below 0.3% of the
// normal impulse. The stick regime is checked by J < 0.9 and the tangential restitution of the
// contact point, beta_t = -(v_t' - omega' R) / v_t, lying in (-1, 1).
TEST(ObliqueImpact, StickSlipTransitionOfTangentialImpulse) {
  const double e = 0.9, mu = 0.3, vn = 0.3;
  for (double psi : {0.5, 1.0, 3.6, 5.0, 8.0}) {
    dem::Scene s = contactScene(bead(e, mu, 0.0));
    s.effects.slidingFriction = dem::SlidingFrictionEffect{};
    s.walls.push_back(demtest::floorWall(0.0));
    const double vt = psi * mu * (1.0 + e) * vn;
    s.particles.push_back(sphere({0, 0, 1.01 * kR}, kR, {vt, 0, -vn}));
    dem::Simulation sim(s);
    runThroughContact(sim);
    const Vec3 v = sim.velocities()[0];
    const Vec3 w = sim.angularVelocities()[0];
    const double impulse = (vt - v.x) / (mu * (1.0 + e) * vn);
    const double spin = w.y * kR / (mu * (1.0 + e) * vn); // omega_y > 0 for +x sliding on a floor
    const double betaT = -(v.x - w.y * kR) / vt;
    EXPECT_NEAR(v.z / vn, e, 0.02 * e) << "psi " << psi;
    ::testing::Test::RecordProperty("psi_" + std::to_string(psi) + "_impulse", std::to_string(impulse));
    ::testing::Test::RecordProperty("psi_" + std::to_string(psi) + "_beta_t", std::to_string(betaT));
    if (psi >= 3.5) {
      EXPECT_NEAR(impulse, 1.0, 0.02) << "sliding, psi " << psi;
      EXPECT_NEAR(spin, 2.5, 0.05) << "sliding, psi " << psi;
      EXPECT_NEAR(betaT, -(1.0 - 3.5 / psi), 0.02) << "sliding, psi " << psi; // still sliding forward
    } else {
      EXPECT_LT(impulse, 0.9) << "sticking, psi " << psi;
      EXPECT_GT(betaT, -1.0) << "psi " << psi;
      EXPECT_LT(betaT, 1.0) << "psi " << psi;
    }
  }
}

// Rolling resistance: a sphere rolling without slip on a floor under gravity. Reference: with the
// constant rolling torque mu_r R |F_n| (R* = R against a plane) and I = 2/5 m R^2, the equations
// m a = -F_t, I alpha = F_t R - mu_r R m g, a = alpha R give a = -(5/7) mu_r g. Tolerance 2% on the
// deceleration (fit over 20 ms of rolling).
TEST(RollingFriction, SphereOnPlaneDeceleratesAtFiveSeventhsMuRG) {
  const double muR = 0.1, g = 9.81, v0 = 0.2;
  dem::Scene s = contactScene(bead(0.5, 0.5, muR));
  s.effects.slidingFriction = dem::SlidingFrictionEffect{};
  s.effects.rollingFriction = dem::RollingFrictionEffect{};
  s.effects.gravity = dem::GravityEffect{{0, 0, -g}};
  s.walls.push_back(demtest::floorWall(0.0));
  const dem::Material m = s.materials[0];
  // Start at the static overlap m g = (4/3) E* sqrt(R) delta^{3/2}, rolling (omega_y = v0 / R).
  const double delta =
      std::pow(sphereMass(m, kR) * g / (4.0 / 3.0 * demtest::effectiveModulus(m) * std::sqrt(kR)), 2.0 / 3.0);
  s.particles.push_back(sphere({0, 0, kR - delta}, kR, {v0, 0, 0}, {0, v0 / kR, 0}));
  dem::Simulation sim(s);
  sim.runFor(0.005); // let the normal oscillation settle
  const double t0 = sim.time(), u0 = sim.velocities()[0].x;
  sim.runFor(0.02);
  const double decel = (u0 - sim.velocities()[0].x) / (sim.time() - t0);
  EXPECT_NEAR(decel, 5.0 / 7.0 * muR * g, 0.02 * 5.0 / 7.0 * muR * g);
  // Still rolling without slip: contact-point velocity v - omega R ~ 0.
  EXPECT_NEAR(sim.velocities()[0].x - sim.angularVelocities()[0].y * kR, 0.0, 1e-3 * v0);
}

TEST(RollingFriction, SphereComesToRestAndStays) {
  dem::Scene s = contactScene(bead(0.5, 0.5, 0.1));
  s.effects.slidingFriction = dem::SlidingFrictionEffect{};
  s.effects.rollingFriction = dem::RollingFrictionEffect{};
  s.effects.gravity = dem::GravityEffect{};
  s.walls.push_back(demtest::floorWall(0.0));
  s.particles.push_back(sphere({0, 0, 0.999 * kR}, kR, {0.02, 0, 0}, {0, 20.0, 0}));
  dem::Simulation sim(s);
  sim.runFor(0.1); // v0 / (5/7 mu_r g) = 0.029 s to stop
  EXPECT_LT(std::abs(sim.velocities()[0].x), 1e-5);
  EXPECT_LT(std::abs(sim.angularVelocities()[0].y), 1e-2);
}

// Van der Waals, reference: the paper's Eq. 3 (Hamaker 1937). The closed form is evaluated here
// independently of dem::vanDerWaalsSphereSphere; the force the engine applies to a pair of spheres at
// that separation (read back through forces() at t = 0) must match to round-off (1e-10).
double eq3(double H, double ri, double rj, double h) {
  const double num = 64.0 * std::pow(ri, 3) * std::pow(rj, 3) * (h + ri + rj);
  const double den = std::pow(h * h + 2 * ri * h + 2 * rj * h, 2) *
                     std::pow(h * h + 2 * ri * h + 2 * rj * h + 4 * ri * rj, 2);
  return H / 6.0 * num / den;
}

TEST(VanDerWaals, EngineForceMatchesEq3AtSeveralSeparations) {
  const double H = 6.5e-21, ri = 48e-6, rj = 30e-6, hMin = 1e-9, hCut = 5e-6;
  for (double h : {2e-9, 1e-8, 1e-7, 1e-6, 4e-6}) {
    dem::Scene s = contactScene(bead(0.5, 0.2, 0.01), 1e-3);
    s.effects.vanDerWaals = dem::VanDerWaalsEffect{H, hMin, hCut};
    s.particles.push_back(sphere({0, 0, 0}, ri));
    s.particles.back().fixed = true;
    s.particles.push_back(sphere({ri + rj + h, 0, 0}, rj));
    dem::Simulation sim(s);
    const double expected = eq3(H, ri, rj, h);
    // Round-off only: the engine evaluates the same expression in another order.
    EXPECT_NEAR(-sim.forces()[1].x, expected, 1e-10 * expected) << "h " << h; // attractive: towards -x
    EXPECT_NEAR(sim.forces()[0].x, expected, 1e-10 * expected) << "h " << h;
  }
}

TEST(VanDerWaals, SaturatesAtMinimumSeparationAndVanishesBeyondCutoff) {
  const double H = 6.5e-21, r = 48e-6, hMin = 1e-9, hCut = 5e-6;
  const double fMax = eq3(H, r, r, hMin);
  for (double h : {5e-10, 1e-10, -1e-8}) { // below h_min and in contact
    EXPECT_EQ(dem::vanDerWaalsSphereSphere(H, r, r, std::max(h, hMin)), fMax);
    dem::Scene s = contactScene(bead(0.5, 0.2, 0.01), 1e-3);
    s.effects.vanDerWaals = dem::VanDerWaalsEffect{H, hMin, hCut};
    s.particles.push_back(sphere({0, 0, 0}, r));
    s.particles.back().fixed = true;
    s.particles.push_back(sphere({2 * r + h, 0, 0}, r));
    dem::Simulation sim(s);
    // Remove the Hertz part (present for h < 0) using the law itself: F_total = F_hertz - F_vdw.
    const double overlap = std::max(-h, 0.0);
    const double hertz =
        4.0 / 3.0 * demtest::effectiveModulus(s.materials[0]) * std::sqrt(0.5 * r) * std::pow(overlap, 1.5);
    EXPECT_NEAR(sim.forces()[1].x, hertz - fMax, 1e-9 * fMax) << "h " << h;
  }
  dem::Scene s = contactScene(bead(0.5, 0.2, 0.01), 1e-3);
  s.effects.vanDerWaals = dem::VanDerWaalsEffect{H, hMin, hCut};
  s.particles.push_back(sphere({0, 0, 0}, r));
  s.particles.push_back(sphere({2 * r + 1.01 * hCut, 0, 0}, r));
  dem::Simulation sim(s);
  EXPECT_EQ(sim.forces()[1].x, 0.0);
}

TEST(VanDerWaals, EqualSphereAndSmallGapLimits) {
  const double H = 6.5e-21, r = 48e-6;
  for (double h : {1e-9, 1e-7, 1e-5}) {
    // Equal spheres [DERIVED, physics.md §1.1]: F = (H/6) 64 R^6 / (h^2 (h + 4R)^2 (h + 2R)^3).
    const double equal =
        H / 6.0 * 64.0 * std::pow(r, 6) / (h * h * std::pow(h + 4 * r, 2) * std::pow(h + 2 * r, 3));
    EXPECT_NEAR(dem::vanDerWaalsSphereSphere(H, r, r, h), equal, 1e-12 * equal);
  }
  // h << R: F -> H R / (12 h^2), the paper's F_coh^max = H_a d / (24 h_min^2); relative error O(h/R).
  const double h = 1e-9;
  EXPECT_NEAR(dem::vanDerWaalsSphereSphere(H, r, r, h), H * r / (12 * h * h), 1e-4 * H * r / (12 * h * h));
  // Sphere-plane is the R_j -> infinity limit of Eq. 3.
  EXPECT_NEAR(dem::vanDerWaalsSpherePlane(H, r, 1e-7), eq3(H, r, 1e3, 1e-7), 1e-6 * eq3(H, r, 1e3, 1e-7));
}

// Pair contact with sliding and rolling friction: linear momentum and angular momentum about the
// origin, sum m x x v + I w, are conserved (reference: Newton's third law for forces, and the pair
// torques R_i n x F_t, R_j n x F_t plus the opposite rolling torques cancel the moment of the
// contact forces). Checks the torque signs of the pair kernel. Tolerance 1e-9 of the initial scale.
TEST(PairContact, FrictionalObliqueImpactConservesMomentumAndAngularMomentum) {
  dem::Scene s = contactScene(bead(0.5, 0.5, 0.1));
  s.effects.slidingFriction = dem::SlidingFrictionEffect{};
  s.effects.rollingFriction = dem::RollingFrictionEffect{};
  s.particles.push_back(sphere({-1.05 * kR, -0.3 * kR, 0}, kR, {0.2, 0.05, 0}, {0, 0, 40}));
  s.particles.push_back(sphere({1.05 * kR, 0.3 * kR, 0.1 * kR}, 0.8 * kR, {-0.2, 0, 0.03}, {-20, 10, 0}));
  dem::Simulation sim(s);
  const auto momenta = [&](Vec3& p, Vec3& l) {
    p = {};
    l = {};
    for (std::size_t i = 0; i < 2; ++i) {
      const double m = sim.masses()[i], r = sim.radii()[i];
      p += sim.velocities()[i] * m;
      l +=
          cross(sim.positions()[i], sim.velocities()[i] * m) + sim.angularVelocities()[i] * (0.4 * m * r * r);
    }
  };
  Vec3 p0, l0, p1, l1;
  momenta(p0, l0);
  ASSERT_GT(runThroughContact(sim), 10u);
  momenta(p1, l1);
  const double pScale = sim.masses()[0] * 0.2, lScale = pScale * kR;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(p1[k], p0[k], 1e-9 * pScale);
    EXPECT_NEAR(l1[k], l0[k], 1e-9 * lScale);
  }
  // Friction acted: spins changed.
  EXPECT_GT(norm(sim.angularVelocities()[0] - Vec3{0, 0, 40}), 1.0);
}

// A contact across a periodic face equals the same contact in the interior, to round-off.
TEST(Periodic, ContactAcrossBoundaryEqualsInteriorContact) {
  const auto run = [](double xOffset, bool periodicX) {
    dem::Scene s = contactScene(bead(0.5, 0.5, 0.1));
    s.effects.slidingFriction = dem::SlidingFrictionEffect{};
    s.effects.rollingFriction = dem::RollingFrictionEffect{};
    s.domain.box = {{0, -0.01, -0.01}, {0.02, 0.01, 0.01}};
    s.domain.periodic = {periodicX, false, false};
    auto wrap = [&](double xx) { return xx - 0.02 * std::floor(xx / 0.02); };
    s.particles.push_back(sphere({wrap(xOffset - 0.99 * kR), 0, 0}, kR, {0.2, 0.1, 0}, {0, 0, 30}));
    s.particles.push_back(sphere({wrap(xOffset + 0.99 * kR), 0.2 * kR, 0}, kR, {-0.2, 0, 0.05}, {10, 0, 0}));
    dem::Simulation sim(s);
    sim.runFor(2e-4);
    return std::make_pair(sim.velocities()[0], sim.angularVelocities()[1]);
  };
  const auto interior = run(0.01, false);
  const auto across = run(0.0, true);
  EXPECT_GT(std::abs(interior.first.x - 0.2), 1e-3); // a real contact happened
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(across.first[k], interior.first[k], 1e-9 * (1.0 + std::abs(interior.first[k])));
    EXPECT_NEAR(across.second[k], interior.second[k], 1e-9 * (1.0 + std::abs(interior.second[k])));
  }
}

} // namespace
