// Tests of the reference closed forms and tables in reference/: each against values derived by hand
// (physics.md [DERIVED] numbers, the paper's tables) or against an independent computation (the
// Hertz collision integrated numerically). Tolerances are the rounding of the quoted digits unless
// stated otherwise.
#include "reference/beetstra/beetstra.hpp"
#include "reference/brenner/brenner.hpp"
#include "reference/di_felice/di_felice.hpp"
#include "reference/ergun/ergun.hpp"
#include "reference/hertz/hertz.hpp"
#include "reference/kozeny_carman/kozeny_carman.hpp"
#include "reference/mehta_hawley/mehta_hawley.hpp"
#include "reference/rayleigh/rayleigh.hpp"
#include "reference/rong/rong.hpp"
#include "reference/tenneti/tenneti.hpp"
#include "reference/umb_correlation/umb_correlation.hpp"
#include "reference/van_der_waals/van_der_waals.hpp"
#include "reference/wen_yu/wen_yu.hpp"
#include "reference/zick_homsy/zick_homsy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

constexpr double kAirViscosity = 1.8e-5; // Pa s (physics.md section 4)
constexpr double kAirDensity = 1.2;      // kg/m^3
constexpr double kG = 9.81;

} // namespace

// --- Zick & Homsy ---------------------------------------------------------------------------------

TEST(ZickHomsy, InterpolationReturnsTableAtNodes) {
  for (const auto& row : reference::zick_homsy::kSimpleCubic)
    EXPECT_NEAR(reference::zick_homsy::dragK(row.phi), row.k, 1e-12 * row.k) << "phi = " << row.phi;
}

TEST(ZickHomsy, SeriesMatchesTableInDiluteRange) {
  // physics.md 3.2: the series agrees with Table 2 to < 0.1 % for phi <= 0.125.
  for (const auto& row : reference::zick_homsy::kSimpleCubic) {
    if (row.phi > 0.125)
      continue;
    EXPECT_NEAR(reference::zick_homsy::sanganiAcrivosK(row.phi), row.k, 1e-3 * row.k) << "phi = " << row.phi;
  }
  // [DERIVED] column of physics.md: K_series(0.216) = 7.383, K_series(0.45) = 22.7 (series fails there).
  EXPECT_NEAR(reference::zick_homsy::sanganiAcrivosK(0.216), 7.383, 0.0005);
  EXPECT_NEAR(reference::zick_homsy::sanganiAcrivosK(0.45), 22.7, 0.05);
  // Dilute limit: 1/K = 0.8251 at phi = 0.001 (pystokes, physics.md 3.2).
  EXPECT_NEAR(1.0 / reference::zick_homsy::dragK(0.001), 0.8251, 5e-4);
}

TEST(ZickHomsy, InterpolationIsMonotoneAndBetweenNodes) {
  double previous = 0.0;
  for (double phi = 0.005; phi <= 0.5236; phi += 0.005) {
    const double k = reference::zick_homsy::dragK(phi);
    EXPECT_GT(k, previous) << "phi = " << phi;
    previous = k;
  }
  // Between 0.027 and 0.125 the interpolant stays within 0.2 % of the series (itself accurate to
  // 0.1 % there).
  for (double phi = 0.03; phi < 0.125; phi += 0.01)
    EXPECT_NEAR(reference::zick_homsy::dragK(phi), reference::zick_homsy::sanganiAcrivosK(phi),
                0.002 * reference::zick_homsy::sanganiAcrivosK(phi))
        << "phi = " << phi;
}

TEST(ZickHomsy, LeaveOneOutInterpolationError) {
  // Each interior row predicted from the table without it (twice the spacing): within 3 %, the bound
  // quoted in zick_homsy.hpp; the error at the real spacing is smaller.
  const auto& t = reference::zick_homsy::kSimpleCubic;
  for (std::size_t skip = 1; skip + 1 < t.size(); ++skip) {
    std::vector<reference::zick_homsy::Row> reduced;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (i != skip)
        reduced.push_back(t[i]);
    EXPECT_NEAR(reference::zick_homsy::interpolateK(reduced, t[skip].phi), t[skip].k, 0.03 * t[skip].k)
        << "phi = " << t[skip].phi;
  }
}

TEST(ZickHomsy, PermeabilityAndRangeChecks) {
  // k/d^2 = 1/(18 phi K): touching SC spheres 1/(18 * 0.5236 * 42.1) = 2.520e-3.
  EXPECT_NEAR(reference::zick_homsy::permeabilityOverD2(0.5236), 2.520e-3, 1e-6);
  EXPECT_NEAR(reference::zick_homsy::radiusOverCell(reference::zick_homsy::kPhiMaxSimpleCubic), 0.5, 1e-12);
  EXPECT_NO_THROW(reference::zick_homsy::dragK(reference::zick_homsy::kPhiMaxSimpleCubic));
  EXPECT_THROW(reference::zick_homsy::dragK(0.0), std::invalid_argument);
  EXPECT_THROW(reference::zick_homsy::dragK(0.6), std::invalid_argument);
}

// --- Carman-Kozeny and Ergun ----------------------------------------------------------------------

TEST(KozenyCarman, HandValues) {
  // eps = 0.4: 0.064 / (180 * 0.36) = 9.8765e-4.
  EXPECT_NEAR(reference::kozeny_carman::permeabilityOverD2(0.4), 9.8765e-4, 1e-8);
  // As drag: 10 phi / eps^3 at SC touching, 48.43 (physics.md 3.2 last column).
  EXPECT_NEAR(reference::kozeny_carman::dragK(1.0 - 0.5236), 48.43, 0.005);
  // Darcy consistency: mu U / k.
  EXPECT_NEAR(reference::kozeny_carman::pressureGradient(0.01, 0.4, 1e-3, 1e-3),
              1e-3 * 0.01 / (1e-6 * 9.8765432e-4), 1e-3);
  EXPECT_THROW(reference::kozeny_carman::permeabilityOverD2(1.0), std::invalid_argument);
}

TEST(MehtaHawley, HandValuesAndLimits) {
  // D/d = 10, eps = 0.4: M = 1 + (2/3) 0.1 / 0.6 = 1.1111.
  EXPECT_NEAR(reference::mehta_hawley::wallFactor(1e-3, 1e-2, 0.4), 1.0 + 1.0 / 9.0, 1e-12);
  EXPECT_NEAR(reference::mehta_hawley::wallFactor(1e-3, 1e3, 0.4), 1.0 + 1.0 / 0.9e6, 1e-12); // wide column
  EXPECT_NEAR(reference::mehta_hawley::rectangleHydraulicDiameter(2.0, 2.0), 2.0, 1e-15);     // square: side
  EXPECT_THROW(reference::mehta_hawley::wallFactor(1e-3, 0.0, 0.4), std::invalid_argument);
  EXPECT_THROW(reference::mehta_hawley::wallFactor(1e-3, 1e-2, 1.0), std::invalid_argument);
}

TEST(Ergun, MinimumFluidisationMatchesPhysicsSection4) {
  // physics.md section 4 [DERIVED]: 2.6 mm, 2500 kg/m^3 in air: 1.25, 1.36, 1.53 m/s at
  // eps = 0.40, 0.42, 0.45, and 1.29 m/s at eps = 0.407.
  const double d = 2.6e-3, rho = 2500.0;
  auto umf = [&](double eps) {
    return reference::ergun::minimumFluidisationVelocity(eps, d, rho, kAirDensity, kAirViscosity, kG);
  };
  EXPECT_NEAR(umf(0.40), 1.25, 0.005);
  EXPECT_NEAR(umf(0.42), 1.36, 0.005);
  EXPECT_NEAR(umf(0.45), 1.53, 0.005);
  EXPECT_NEAR(umf(0.407), 1.29, 0.005);
  // At u_mf the Ergun gradient equals the buoyant weight gradient (definition of the root).
  const double u = umf(0.41);
  EXPECT_NEAR(reference::ergun::pressureGradient(u, 0.41, d, kAirViscosity, kAirDensity).total(),
              reference::ergun::buoyantWeightGradient(0.41, rho, kAirDensity, kG), 1e-6);
}

TEST(Ergun, TermsByHand) {
  // eps = 0.4, d = 1 mm, mu = 1e-3, rho = 1000, U = 0.01: viscous 150*1e-3*0.36*0.01/(0.064*1e-6)
  // = 8437.5 Pa/m; inertial 1.75*1000*0.6*1e-4/(0.064*1e-3) = 1640.625 Pa/m.
  const auto g = reference::ergun::pressureGradient(0.01, 0.4, 1e-3, 1e-3, 1000.0);
  EXPECT_NEAR(g.viscous, 8437.5, 1e-6);
  EXPECT_NEAR(g.inertial, 1640.625, 1e-6);
  // Ergun's viscous part is Carman-Kozeny with 150 instead of 180.
  EXPECT_NEAR(g.viscous * 180.0 / 150.0, reference::kozeny_carman::pressureGradient(0.01, 0.4, 1e-3, 1e-3),
              1e-6);
}

// --- Wen & Yu -------------------------------------------------------------------------------------

TEST(WenYu, TableOfPhysicsSection4) {
  // physics.md section 4 [DERIVED] table of u_mf (m/s), air, mu = 1.8e-5, rho_f = 1.2, g = 9.81.
  const double diameters[] = {1.0e-3, 1.5e-3, 2.0e-3, 2.5e-3, 3.0e-3, 4.0e-3};
  const double densities[] = {1000, 1500, 2000, 2500, 2650, 3000, 4000};
  const double table[6][7] = {
      {0.262, 0.364, 0.455, 0.538, 0.562, 0.615, 0.755}, {0.446, 0.592, 0.718, 0.831, 0.862, 0.933, 1.117},
      {0.602, 0.779, 0.929, 1.063, 1.100, 1.184, 1.400}, {0.733, 0.934, 1.105, 1.255, 1.298, 1.392, 1.635},
      {0.845, 1.068, 1.256, 1.422, 1.468, 1.572, 1.839}, {1.035, 1.293, 1.512, 1.704, 1.758, 1.878, 2.187}};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 7; ++j)
      EXPECT_NEAR(reference::wen_yu::minimumFluidisationVelocity(diameters[i], densities[j], kAirDensity,
                                                                 kAirViscosity, kG),
                  table[i][j], 0.0006)
          << "d = " << diameters[i] << ", rho_p = " << densities[j];
}

TEST(WenYu, PairsGivingThePapersValue) {
  // physics.md section 4: 2.60 mm at 2500 kg/m^3 gives 1.29 m/s with Ar = 1.6e6, Re_mf = 224.
  const double ar = reference::wen_yu::archimedes(2.6e-3, 2500, kAirDensity, kAirViscosity, kG);
  EXPECT_NEAR(ar, 1.6e6, 0.05e6);
  EXPECT_NEAR(reference::wen_yu::reynoldsMf(ar), 224.0, 0.5);
  EXPECT_NEAR(reference::wen_yu::minimumFluidisationVelocity(2.6e-3, 2500, kAirDensity, kAirViscosity, kG),
              1.29, 0.005);
  // Stokes limit: Re_mf -> 0.0408 Ar / (2 * 33.7) = Ar / 1652 (1650 quoted).
  EXPECT_NEAR(reference::wen_yu::reynoldsMf(1.0) * 1652.0, 1.0, 1e-3);
  EXPECT_THROW(reference::wen_yu::archimedes(1e-3, 1.0, 1.2, 1.8e-5), std::invalid_argument);
}

// --- Drag correlations ----------------------------------------------------------------------------

TEST(Beetstra, TableOfPhysicsSection34) {
  // physics.md 3.4 [DERIVED]: F(phi, Re = 0.01) and F(phi, Re = 100).
  EXPECT_NEAR(reference::beetstra::dragF(0.2, 0.01), 4.19, 0.005);
  EXPECT_NEAR(reference::beetstra::dragF(0.4, 0.01), 11.81, 0.005);
  EXPECT_NEAR(reference::beetstra::dragF(0.6, 0.01), 37.85, 0.005);
  EXPECT_NEAR(reference::beetstra::dragF(0.2, 100), 12.95, 0.005);
  EXPECT_NEAR(reference::beetstra::dragF(0.4, 100), 30.74, 0.005);
  EXPECT_NEAR(reference::beetstra::dragF(0.6, 100), 89.79, 0.005);
  // Stokes part by hand at phi = 0.4: 10*0.4/0.36 + 0.36*(1 + 1.5*sqrt(0.4)) = 11.1111 + 0.70153.
  EXPECT_NEAR(reference::beetstra::dragF(0.4, 0.0), 11.81264, 1e-5);
}

TEST(Tenneti, LowReynoldsAgainstBeetstra) {
  // physics.md 3.1 [DERIVED]: eps * F_TGS(0.4, Re -> 0) = 10.9 against F_BVK = 11.8.
  EXPECT_NEAR(reference::tenneti::dragF(0.4, 0.0), 10.87, 0.005);
  // Single sphere limit: F_isol = 1 + 0.15 Re^0.687.
  EXPECT_NEAR(reference::tenneti::totalForceF(0.0, 10.0), 1.0 + 0.15 * std::pow(10.0, 0.687), 1e-12);
}

TEST(DiFeliceRong, ExponentsOfPhysicsSection36) {
  // physics.md 3.6 [DERIVED]: chi(10) = 3.13, beta(0.4, 10) = 3.16, beta(0.8, 10) = 3.36.
  EXPECT_NEAR(reference::di_felice::chi(10.0), 3.13, 0.005);
  EXPECT_NEAR(reference::rong::beta(0.4, 10.0), 3.16, 0.005);
  EXPECT_NEAR(reference::rong::beta(0.8, 10.0), 3.36, 0.005);
  // The Gaussian peaks at log10 Re = 1.5: chi = 3.7 - 0.65 exactly.
  EXPECT_NEAR(reference::di_felice::chi(std::pow(10.0, 1.5)), 3.05, 1e-12);
}

TEST(DiFeliceRong, ForceAndDimensionlessFormAgree) {
  // F_d / (3 pi mu d eps W) must equal dragF(eps, Re) with Re = rho eps W d / mu.
  const double eps = 0.45, w = 0.3, d = 2e-3, mu = 1.8e-5, rho = 1.2;
  const double re = rho * eps * w * d / mu;
  const double scale = 3.0 * M_PI * mu * d * eps * w;
  EXPECT_NEAR(reference::di_felice::dragForce(eps, w, d, mu, rho) / scale,
              reference::di_felice::dragF(eps, re), 1e-12 * reference::di_felice::dragF(eps, re));
  EXPECT_NEAR(reference::rong::dragForce(eps, w, d, mu, rho) / scale, reference::rong::dragF(eps, re),
              1e-12 * reference::rong::dragF(eps, re));
  // Dilute single sphere (eps = 1): Dallavalle drag, C_d0 Re / 24.
  EXPECT_NEAR(reference::di_felice::dragF(1.0, 10.0),
              reference::di_felice::dragCoefficient(10.0) * 10.0 / 24.0, 1e-12);
  EXPECT_THROW(reference::di_felice::dragF(0.4, 0.0), std::invalid_argument);
}

// --- Hertz contact --------------------------------------------------------------------------------

TEST(Hertz, ContactDurationConstant) {
  // 2 I (5/4)^(2/5) (3/4)^(2/5) = 2.868 (m*^2/(R* E*^2 v))^(1/5) [DERIVED, physics.md 1.2].
  const double m = 1e-5, r = 1e-3, e = 1e7, v = 1.0;
  const double tc = reference::hertz::contactDuration(m, r, e, v);
  EXPECT_NEAR(tc / std::pow(m * m / (r * e * e * v), 0.2), 2.868, 0.001);
}

TEST(Hertz, ElasticCollisionIntegratedNumerically) {
  const double m = 1e-5, r = 1e-3, e = 1e7, v = 0.5;
  const auto c = reference::hertz::simulateCollision(m, r, e, 0.0, v);
  EXPECT_NEAR(c.restitution, 1.0, 1e-6);
  EXPECT_NEAR(c.duration, reference::hertz::contactDuration(m, r, e, v),
              1e-4 * reference::hertz::contactDuration(m, r, e, v));
  EXPECT_NEAR(c.maxOverlap, reference::hertz::maxOverlap(m, r, e, v), 1e-6 * c.maxOverlap);
}

TEST(Hertz, RestitutionFromDampingIsVelocityIndependent) {
  // The closed form beta(e) with the sqrt(S_n m*) dashpot reproduces the restitution of the integrated
  // collision (checked to 1e-4 absolute, the integration error is far smaller), at two impact speeds.
  const double m = 2e-5, r = 1.3e-3, e = 1e7;
  for (double target : {0.1, 0.5, 0.9, 0.99}) {
    const double beta = reference::hertz::betaFromRestitution(target);
    EXPECT_NEAR(reference::hertz::restitutionFromBeta(beta), target, 1e-12);
    for (double v : {0.05, 2.0})
      EXPECT_NEAR(reference::hertz::simulateCollision(m, r, e, beta, v).restitution, target, 1e-4)
          << "e = " << target << ", v = " << v;
  }
  // By hand: ln 0.9 = -0.1053605, sqrt(ln^2 + pi^2) = 3.1433589, beta = -0.0335185; the Yu-group
  // constant c_n = -(sqrt(10)/3) beta = 0.0353315.
  EXPECT_NEAR(reference::hertz::betaFromRestitution(0.9), -0.0335185, 1e-7);
  EXPECT_NEAR(reference::hertz::yuDampingFromRestitution(0.9), 0.0353315, 1e-7);
  EXPECT_NEAR(reference::hertz::restitutionFromYuDamping(reference::hertz::yuDampingFromRestitution(0.3)),
              0.3, 1e-12);
  EXPECT_THROW(reference::hertz::betaFromRestitution(0.0), std::invalid_argument);
}

// --- Van der Waals --------------------------------------------------------------------------------

TEST(VanDerWaals, ReductionsAndLimits) {
  const double ha = 6.5e-21, r = 48e-6;
  for (double h : {1e-9, 1e-7, 1e-5})
    EXPECT_NEAR(reference::van_der_waals::force(h, r, r, ha), reference::van_der_waals::forceEqual(h, r, ha),
                1e-12 * reference::van_der_waals::forceEqual(h, r, ha));
  // h << R: H_a R*/(6 h^2); relative correction O(h/R) ~ 1e-4 here.
  const double h = 1e-9;
  EXPECT_NEAR(reference::van_der_waals::force(h, r, r, ha) /
                  reference::van_der_waals::forceNearContact(h, r / 2, ha),
              1.0, 2e-4);
  // Unequal radii use R* = Ri Rj/(Ri + Rj).
  const double r2 = 3 * r;
  EXPECT_NEAR(reference::van_der_waals::force(h, r, r2, ha) /
                  reference::van_der_waals::forceNearContact(h, r * r2 / (r + r2), ha),
              1.0, 2e-4);
  // The paper's F_coh^max = H_a d/(24 h_min^2) is the equal-sphere near-contact limit at h_min.
  EXPECT_NEAR(reference::van_der_waals::maxCohesionForce(2 * r, ha, h),
              reference::van_der_waals::forceNearContact(h, r / 2, ha), 1e-20);
  // Far field, centre distance 1000 R: London form, correction (1 - (2R/r)^2)^-4 - 1 = 1.6e-5.
  const double dist = 1000 * r;
  EXPECT_NEAR(reference::van_der_waals::force(dist - 2 * r, r, r, ha) /
                  reference::van_der_waals::forceFarField(dist, r, r, ha),
              1.0, 3e-5);
}

TEST(VanDerWaals, MinimumSeparationClamp) {
  const double ha = 6.5e-21, r = 48e-6, hMin = 1e-9, cut = 1e-6;
  const double atMin = reference::van_der_waals::force(hMin, r, r, ha);
  EXPECT_EQ(reference::van_der_waals::clampedForce(0.0, r, r, ha, hMin, cut), atMin);
  EXPECT_EQ(reference::van_der_waals::clampedForce(-1e-7, r, r, ha, hMin, cut), atMin); // overlap
  EXPECT_EQ(reference::van_der_waals::clampedForce(2e-6, r, r, ha, hMin, cut), 0.0);
  EXPECT_TRUE(std::isfinite(atMin));
  EXPECT_THROW(reference::van_der_waals::force(0.0, r, r, ha), std::invalid_argument);
}

// --- Rayleigh step --------------------------------------------------------------------------------

TEST(Rayleigh, PhysicsSection12Example) {
  // R = 1.3 mm, rho = 2600, E = 1e7, nu = 0.3: 1.15e-4 s [DERIVED, physics.md 1.2]; by hand 1.1474e-4.
  EXPECT_NEAR(reference::rayleigh::timeStep(1.3e-3, 2600, 1e7, 0.3), 1.1474e-4, 0.0005e-4);
  EXPECT_THROW(reference::rayleigh::timeStep(1e-3, 2600, 1e7, 0.5), std::invalid_argument);
}

// --- The paper's u_mb correlation -----------------------------------------------------------------

TEST(UmbCorrelation, GeometryOfPhysicsSection7) {
  // physics.md section 7 [DERIVED]: D/d, L/d, CN at eps = 0.36, 0.40, 0.45, 0.50.
  namespace u = reference::umb_correlation;
  EXPECT_NEAR(u::throatDiameterOverD(0.40), 0.387, 0.0005);
  EXPECT_NEAR(u::throatLengthOverD(0.40), 0.440, 0.0005);
  EXPECT_NEAR(u::coordinationNumber(0.40), 4.41, 0.005);
  EXPECT_NEAR(u::throatDiameterOverD(0.50), 0.487, 0.0005);
  EXPECT_NEAR(u::coordinationNumber(0.36), 5.07, 0.005);
  // Without cohesion u_mb = rho_p g d^2 / (1200 mu) at eps = 0.40 (within the quoted 3 digits).
  const double d = 100e-6, rho = 1440;
  const double noCohesion = u::minimumBubblingVelocity(0.0, d, rho, 0.40);
  EXPECT_NEAR(noCohesion * 1200 * 1.8e-5 / (rho * 9.81 * d * d), 1.0, 0.002);
  EXPECT_THROW(u::minimumBubblingVelocity(1e-21, d, rho, 0.8), std::invalid_argument);
}

TEST(UmbCorrelation, ReproducesTable2WithinTenPercent) {
  // The paper (section 3.3, Fig. 15) calibrated alpha = 0.28, beta = 8.5 on Table 2 and shows the
  // cases within +-10 %. Eq. 11 as printed, with h_min = 1 nm and mu = 1.8e-5 (Table 1), must do so.
  for (const auto& row : reference::umb_correlation::kTable2) {
    const double u = reference::umb_correlation::minimumBubblingVelocity(row.hamaker, row.diameter,
                                                                         row.density, row.epsMb);
    EXPECT_NEAR(u / row.umb, 1.0, 0.10) << "Table 2 case " << row.caseNo << ": predicted " << u * 100
                                        << " cm/s, paper " << row.umb * 100 << " cm/s";
  }
}

TEST(UmbCorrelation, Table3ColumnsAgreeWithinTenPercent) {
  // The paper's Fig. 16 claim on its own Table 3: predicted and simulated u_mb within 10 %. (Eq. 11 as
  // printed does NOT reproduce the u_mb,pred column; see reference/umb_correlation/SOURCE.md.)
  for (const auto& row : reference::umb_correlation::kTable3)
    EXPECT_NEAR(row.umbPredicted / row.umbSimulated, 1.0, 0.10) << "Table 3 case " << row.caseNo;
}

// Brenner 1961 series against their own limits (reference/brenner/SOURCE.md).
TEST(Brenner, SeriesTendToTheFarFieldAndTheNearContactAsymptotes) {
  using namespace reference::brenner;
  const double far = 100.0; // h/a; d/a = 101
  EXPECT_NEAR(lambdaRigidWall(far), 1.0 + 9.0 / 8.0 / (1.0 + far), 2e-4);
  EXPECT_NEAR(lambdaFreeSurface(far), 1.0 + 3.0 / 4.0 / (1.0 + far), 2e-4);
  // Cox-Brenner drops O(h/a ln(a/h)): 0.11 % at h/a = 1/16 (17.544 against 17.526), less below.
  for (double x : {0.0625, 0.01, 0.001})
    EXPECT_NEAR(lambdaRigidWall(x) / coxBrennerWall(x), 1.0, 2e-3) << "h/a = " << x;
  EXPECT_NEAR(lambdaFreeSurface(0.001) / (0.25 / 0.001), 1.0, 0.02);
  // The squeeze term of equal spheres (a* = a/2) at gap 2h, closing at 2U, is 6 pi mu a U a/(4h).
  const double a = 1.0, h = 0.001;
  EXPECT_NEAR(squeezeForcePerMuV(a, a, 2.0 * h) * 2.0 / (6.0 * M_PI * a) / (0.25 * a / h), 1.0, 1e-12);
  EXPECT_THROW(lambdaRigidWall(0.0), std::invalid_argument);
}
