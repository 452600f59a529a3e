// The sub-grid lubrication correction (lbm/Lubrication.hpp) against its closed forms, without a
// lattice: the squeeze and tangential coefficients of Jeffrey and Onishi 1984 / Brenner 1961
// (reference/brenner), no force between co-translating spheres, Galilean invariance, continuity at
// the cut-offs, the wall as the infinite-sphere limit, the implicit step that never reverses the
// relative motion, Newton's third law and the cell list against all pairs. Tolerances are round-off
// (1e-12) except where a limit is taken (stated at the check).
#include "lbm/Lubrication.hpp"
#include "reference/brenner/brenner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using dem::Vec3;
using lbm::LubricationConfig;
using lbm::LubricationSphere;

LubricationConfig config() {
  LubricationConfig c;
  c.viscosity = 1.0 / 6.0; // tau = 1
  c.cells = {40, 40, 40};
  c.periodic = {true, true, true};
  return c;
}

LubricationSphere sphere(Vec3 x, double a, Vec3 v = {}, double m = 0.0) {
  LubricationSphere s;
  s.centre = x;
  s.radius = a;
  s.velocity = v;
  s.mass = m;
  return s;
}

TEST(Lubrication, NormalCorrectionIsTheSqueezeTermMinusItsValueAtTheCutoff) {
  const LubricationConfig c = config();
  const double mu = c.viscosity;
  for (auto [a1, a2] : {std::pair{4.0, 4.0}, std::pair{4.0, 8.0}, std::pair{3.0, 5.5}})
    for (double h : {0.05, 0.2, 0.5}) {
      const double asymptote = reference::brenner::squeezeForcePerMuV(a1, a2, h) * mu;
      const double atCutoff = reference::brenner::squeezeForcePerMuV(a1, a2, c.normalCutoff) * mu;
      EXPECT_NEAR(lbm::normalLubricationCoefficient(a1, a2, h, c), asymptote - atCutoff, 1e-12 * asymptote);
    }
  // Equal spheres: 6 pi mu (a/2)^2 / h = 3/2 pi mu a^2 / h, the Brenner / Cox-Brenner squeeze term.
  const double a = 4.0, h = 0.1;
  EXPECT_NEAR(lbm::normalLubricationCoefficient(a, a, h, c) +
                  1.5 * M_PI * c.viscosity * a * a / c.normalCutoff,
              1.5 * M_PI * c.viscosity * a * a / h, 1e-12);
}

TEST(Lubrication, TangentialCoefficientIsJeffreyOnishiAndSymmetric) {
  const LubricationConfig c = config();
  const double h = 0.05;
  // Equal spheres: 6 pi mu a (1/6) ln(h_c/h); a plane wall: 6 pi mu a (8/15) ln(h_c/h).
  EXPECT_NEAR(lbm::tangentialLubricationCoefficient(4.0, 4.0, h, c),
              6.0 * M_PI * c.viscosity * 4.0 / 6.0 * std::log(c.tangentialCutoff / h), 1e-12);
  EXPECT_NEAR(lbm::tangentialLubricationCoefficient(4.0, 0.0, h, c),
              6.0 * M_PI * c.viscosity * 4.0 * 8.0 / 15.0 * std::log(c.tangentialCutoff / h), 1e-12);
  EXPECT_NEAR(lbm::tangentialLubricationCoefficient(3.0, 7.0, h, c),
              lbm::tangentialLubricationCoefficient(7.0, 3.0, h, c), 1e-12);
}

TEST(Lubrication, WallIsTheLimitOfAnInfiniteSphere) {
  const LubricationConfig c = config();
  const double h = 0.1, big = 1e7; // relative deviation ~ a / big
  EXPECT_NEAR(lbm::normalLubricationCoefficient(4.0, big, h, c) /
                  lbm::normalLubricationCoefficient(4.0, 0.0, h, c),
              1.0, 1e-5);
  EXPECT_NEAR(lbm::tangentialLubricationCoefficient(4.0, big, h, c) /
                  lbm::tangentialLubricationCoefficient(4.0, 0.0, h, c),
              1.0, 1e-5);
}

TEST(Lubrication, ForceIsContinuousAndZeroAtTheCutoffs) {
  const LubricationConfig c = config();
  const double a = 4.0, eps = 1e-9;
  const double inside = lbm::normalLubricationCoefficient(a, a, c.normalCutoff - eps, c);
  const double scale = lbm::normalLubricationCoefficient(a, a, 0.5 * c.normalCutoff, c);
  EXPECT_GT(inside, 0.0);
  EXPECT_LT(inside, 1e-7 * scale); // linear in eps: ~ eps / h_c
  EXPECT_EQ(lbm::normalLubricationCoefficient(a, a, c.normalCutoff + eps, c), 0.0);
  const double tInside = lbm::tangentialLubricationCoefficient(a, a, c.tangentialCutoff - eps, c);
  EXPECT_LT(tInside, 1e-7 * lbm::tangentialLubricationCoefficient(a, a, 0.5 * c.tangentialCutoff, c));
  EXPECT_EQ(lbm::tangentialLubricationCoefficient(a, a, c.tangentialCutoff + eps, c), 0.0);
}

TEST(Lubrication, CoTranslatingSpheresFeelNoForceAndForcesAreGalileanInvariant) {
  LubricationConfig c = config();
  const double a = 4.0;
  const Vec3 x1{10.0, 10.0, 10.0}, x2{10.0 + 2 * a + 0.2, 10.3, 9.8};
  const Vec3 common{0.013, -0.02, 0.007};
  std::vector<Vec3> f(2), t(2);
  {
    const std::vector<LubricationSphere> s{sphere(x1, a, common), sphere(x2, a, common)};
    const lbm::LubricationStats st = lbm::addLubrication(s, c, f, t);
    EXPECT_EQ(st.pairs, 1);
    EXPECT_EQ(dem::norm(f[0]) + dem::norm(f[1]) + dem::norm(t[0]) + dem::norm(t[1]), 0.0);
  }
  // The same relative motion in a frame moving with `common`: the same forces (1e-12 relative; the
  // issue asks 1e-3 of the LBM damping it replaces).
  const Vec3 rel{-0.01, 0.004, 0.002};
  std::vector<Vec3> fa(2), ta(2), fb(2), tb(2);
  const std::vector<LubricationSphere> rest{sphere(x1, a), sphere(x2, a, rel)};
  const std::vector<LubricationSphere> moving{sphere(x1, a, common), sphere(x2, a, rel + common)};
  lbm::addLubrication(rest, c, fa, ta);
  lbm::addLubrication(moving, c, fb, tb);
  ASSERT_GT(dem::norm(fa[0]), 0.0);
  for (int p = 0; p < 2; ++p) {
    EXPECT_LT(dem::norm(fa[p] - fb[p]), 1e-12 * dem::norm(fa[0]));
    EXPECT_LT(dem::norm(ta[p] - tb[p]), 1e-12 * dem::norm(fa[0]) * a);
  }
  // Closing spheres are pushed apart, equal and opposite.
  EXPECT_LT(fa[0].x, 0.0);
  EXPECT_LT(dem::norm(fa[0] + fa[1]), 1e-15);
}

// Backward Euler per pair: over one step the impulse never exceeds the one that stops the relative
// motion (m_red |V|), however small the gap; the explicit force C V exceeds it at the floor here
// (C dt / m_red = 1.8 for a = 4 lu, particle density 2.5, tau = 1).
TEST(Lubrication, ImplicitStepNeverReversesTheRelativeVelocity) {
  const LubricationConfig c = config();
  const double a = 4.0, m = 4.0 / 3.0 * M_PI * a * a * a * 2.5; // particle 2.5 x the fluid density
  for (double h : {0.3, 0.01, -0.5}) {                          // overlap: floored at h_min
    const LubricationSphere s1 = sphere({0, 0, 0}, a, {0.01, 0.0, 0.0}, m);
    const LubricationSphere s2 = sphere({2 * a + h, 0, 0}, a, {-0.01, 0.0, 0.0}, m);
    const lbm::PairLubrication f = lbm::pairLubrication(s1, s2, {1.0, 0.0, 0.0}, h, 1.0, c);
    const double relativeSpeed = 0.02, reducedMass = 0.5 * m;
    EXPECT_LT(std::fabs(f.force1.x), reducedMass * relativeSpeed) << "h = " << h;
    EXPECT_LT(f.force1.x, 0.0);
  }
  // The explicit force at the floor, for comparison: C V >> m_red V / dt.
  const double cn = lbm::normalLubricationCoefficient(a, a, 0.0, c);
  EXPECT_GT(cn * 0.02, 1.0 * 0.5 * m * 0.02);
}

TEST(Lubrication, SphereApproachingAWallIsPushedBackAndTheCellListFindsEveryPair) {
  LubricationConfig c = config();
  c.periodic = {true, true, false};
  const double a = 4.0;
  // Lower wall plane at z = 0.5: gap 0.2, approaching at 0.01.
  std::vector<LubricationSphere> one{sphere({10, 10, 0.5 + a + 0.2}, a, {0.0, 0.0, -0.01})};
  std::vector<Vec3> f(1), t(1);
  lbm::addLubrication(one, c, f, t);
  EXPECT_NEAR(f[0].z, lbm::normalLubricationCoefficient(a, 0.0, 0.2, c) * 0.01, 1e-12 * f[0].z);

  // 300 spheres in a 80^3 box (cell list, 7 bins per axis) against the same spheres in all pairs.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  LubricationConfig big = config();
  big.cells = {80, 80, 80};
  big.periodic = {true, false, true};
  std::vector<LubricationSphere> s;
  for (int k = 0; k < 300; ++k)
    s.push_back(sphere({80 * u(rng), 2 + 76 * u(rng), 80 * u(rng)}, 2.0 + 2.0 * u(rng),
                       {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}));
  big.normalCutoff = big.tangentialCutoff = 3.0; // many pairs inside
  std::vector<Vec3> fc(s.size()), tc(s.size()), fb(s.size()), tb(s.size());
  const lbm::LubricationStats st = lbm::addLubrication(s, big, fc, tc);
  EXPECT_GT(st.pairs, 20);
  long long pairs = 0;
  for (std::size_t p = 0; p < s.size(); ++p) {
    for (std::size_t q = p + 1; q < s.size(); ++q) {
      Vec3 d = s[q].centre - s[p].centre;
      d.x -= 80 * std::round(d.x / 80);
      d.z -= 80 * std::round(d.z / 80);
      const double h = dem::norm(d) - s[p].radius - s[q].radius;
      if (!(h < 3.0) || !(h > 0.0)) // overlapping pairs: the DEM contact's
        continue;
      ++pairs;
      const lbm::PairLubrication pl = lbm::pairLubrication(s[p], s[q], d / dem::norm(d), h, 1.0, big);
      fb[p] += pl.force1;
      fb[q] -= pl.force1;
    }
    for (int side = 0; side < 2; ++side) {
      const double h = side == 0 ? s[p].centre.y - 0.5 - s[p].radius : 78.5 - s[p].centre.y - s[p].radius;
      if (h < 3.0 && h > 0.0) {
        ++pairs;
        fb[p] +=
            lbm::pairLubrication(s[p], LubricationSphere{}, {0.0, side == 0 ? -1.0 : 1.0, 0.0}, h, 1.0, big)
                .force1;
      }
    }
  }
  EXPECT_EQ(st.pairs, pairs);
  for (std::size_t p = 0; p < s.size(); ++p)
    EXPECT_LT(dem::norm(fc[p] - fb[p]), 1e-12 * (1.0 + dem::norm(fb[p]))) << "sphere " << p;
}

} // namespace
