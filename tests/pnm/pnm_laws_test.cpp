// Throat laws as named choices (dempnm/Conductance.hpp, issue 11): the Thompson-Fogler shape factor,
// the two registered inertial laws, and the wall condition of the hydraulic radius (slip as YADE's
// FlowEngine, no-slip).
#include "dempnm/Conductance.hpp"
#include "dempnm/FlowNetwork.hpp"
#include "dempnm/Permeability.hpp"
#include "reference/kozeny_carman/kozeny_carman.hpp"
#include "reference/mehta_hawley/mehta_hawley.hpp"
#include "tests/pnm/PnmTestPackings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace {

using dempnm::PnmOptions;

TEST(PnmLaws, ShapeFactorDividesTheThompsonFoglerConductanceOnly) {
  const auto p = pnmtest::randomBed(0.42, 250, {true, true, true}, 21);
  PnmOptions o;
  o.shapeFactor = 1.0;
  const double k1 = dempnm::computePermeability(p, o).permeability_m2;
  o.shapeFactor = 2.0;
  EXPECT_NEAR(dempnm::computePermeability(p, o).permeability_m2 / k1, 0.5, 1e-10);
  o.conductance = "chareyre_hydraulic_radius";
  const double c2 = dempnm::computePermeability(p, o).permeability_m2;
  o.shapeFactor = 1.0;
  EXPECT_EQ(dempnm::computePermeability(p, o).permeability_m2, c2);
  o.shapeFactor.reset();
  EXPECT_EQ(dempnm::computePermeability(p, o).permeability_m2, c2);
}

// With no shape_factor set, each law takes its C_s fitted against the converged LBM
// (reference/lbm_shape_factor): k is then k(C_s = 1) / C_s, and setting C_s still overrides it.
TEST(PnmLaws, UnsetShapeFactorIsTheLawsCalibratedOne) {
  const auto p = pnmtest::randomBed(0.42, 250, {true, true, true}, 21);
  EXPECT_EQ(dempnm::conductanceLaw("thompson_fogler").calibratedShapeFactor, 0.7007);
  EXPECT_EQ(dempnm::conductanceLaw("thompson_fogler_series").calibratedShapeFactor, 1.1769);
  for (const char* law : {"thompson_fogler", "thompson_fogler_series"}) {
    PnmOptions o;
    o.conductance = law;
    EXPECT_FALSE(o.shapeFactor.has_value());
    const double kDefault = dempnm::computePermeability(p, o).permeability_m2;
    o.shapeFactor = 1.0;
    const double k1 = dempnm::computePermeability(p, o).permeability_m2;
    EXPECT_NEAR(kDefault / k1, 1.0 / dempnm::conductanceLaw(law).calibratedShapeFactor, 1e-10) << law;
    EXPECT_NE(kDefault, k1) << law;
  }
}

TEST(PnmLaws, InertialLawsMatchTheirFormulas) {
  dempnm::ThroatGeometry w;
  w.fluidArea = 1e-6;
  w.length = 2e-3;
  const double rho = 1000.0;
  const dempnm::ThroatLaw law{1e-9, std::sqrt(4.0 * w.fluidArea / std::numbers::pi)};
  // Paper Eq. 5: rho L U^2 / (2 D*) with U = q / A_f.
  const double b5 = dempnm::inertialLaw("paper_eq5").function(w, law, 1e-9, 1e-9, rho);
  EXPECT_NEAR(b5, rho * w.length / (2.0 * law.inertialDiameter * w.fluidArea * w.fluidArea), 1e-9 * b5);
  // Constriction: K = 0.42 (1 - s) + (1 - s)^2 with s = A_f / (pi D_p^2 / 4), D_p from the smaller pore.
  const double vSmall = 1e-9, dp = std::cbrt(6.0 * vSmall / std::numbers::pi);
  const double s = w.fluidArea / (0.25 * std::numbers::pi * dp * dp);
  ASSERT_LT(s, 1.0);
  const double k = 0.42 * (1.0 - s) + (1.0 - s) * (1.0 - s);
  const double bc = dempnm::inertialLaw("constriction").function(w, law, 1e-6, vSmall, rho);
  EXPECT_NEAR(bc, k * rho / (2.0 * w.fluidArea * w.fluidArea), 1e-9 * bc);
  // No loss where the window is as wide as the pore (facets inside one pore body).
  EXPECT_EQ(dempnm::inertialLaw("constriction").function(w, law, 1e-12, 1e-12, rho), 0.0);
  EXPECT_THROW(dempnm::inertialLaw("ergun"), std::invalid_argument);
}

TEST(PnmLaws, ConstrictionLawIsWeakerThanEq5AndVanishesAtLowRe) {
  auto p = pnmtest::randomBed(0.42, 300, {true, true, false}, 5);
  p.density = 1.2;
  p.viscosity = 1.8e-5;
  PnmOptions o;
  o.pressureDrop = 200.0; // Re_p of order 100 for these 1 mm spheres in air
  const double qViscous = dempnm::computePermeability(p, o).flow_rate_m3_s;
  o.inertial = true;
  const double qEq5 = dempnm::computePermeability(p, o).flow_rate_m3_s;
  o.inertialLaw = "constriction";
  const double qC = dempnm::computePermeability(p, o).flow_rate_m3_s;
  EXPECT_LT(qEq5, qC);
  EXPECT_LT(qC, qViscous);
  o.pressureDrop = 1e-6; // creeping flow: the inertial part is negligible
  const double qLow = dempnm::computePermeability(p, o).flow_rate_m3_s;
  o.inertial = false;
  EXPECT_NEAR(qLow / dempnm::computePermeability(p, o).flow_rate_m3_s, 1.0, 1e-6);
}

// inertial_factor C_I scales b of the inertial law: both laws' b is proportional to rho, so C_I = 4
// must give the flow of 4 rho with C_I = 1, and C_I = 0 the viscous flow.
TEST(PnmLaws, InertialFactorScalesTheInertialCoefficient) {
  auto p = pnmtest::randomBed(0.42, 300, {true, true, false}, 5);
  p.density = 1.2;
  p.viscosity = 1.8e-5;
  PnmOptions o;
  o.pressureDrop = 200.0;
  const double qViscous = dempnm::computePermeability(p, o).flow_rate_m3_s;
  o.inertial = true;
  for (const char* law : {"paper_eq5", "constriction"}) {
    o.inertialLaw = law;
    o.inertialFactor = 0.0;
    EXPECT_NEAR(dempnm::computePermeability(p, o).flow_rate_m3_s / qViscous, 1.0, 1e-9) << law;
    o.inertialFactor = 4.0;
    const double q4 = dempnm::computePermeability(p, o).flow_rate_m3_s;
    o.inertialFactor = 1.0;
    auto dense = p;
    dense.density = 4.0 * p.density;
    EXPECT_NEAR(dempnm::computePermeability(dense, o).flow_rate_m3_s / q4, 1.0, 1e-8) << law;
    EXPECT_LT(q4, qViscous) << law;
  }
  o.inertialFactor = -1.0;
  EXPECT_THROW(dempnm::computePermeability(p, o), std::invalid_argument);
}

TEST(PnmLaws, SlipWallsChangeOnlyTheHydraulicRadiusAtWalls) {
  auto walled = pnmtest::randomBed(0.44, 300, {true, true, true}, 3);
  walled.packing.periodic = {false, false, false};
  const auto periodic = pnmtest::randomBed(0.44, 250, {true, true, true}, 21);
  for (const char* law : {"thompson_fogler", "chareyre_hydraulic_radius"}) {
    PnmOptions noSlip, slip;
    noSlip.conductance = slip.conductance = law;
    slip.walls = "slip";
    const auto a = dempnm::computePermeability(walled, noSlip);
    const auto b = dempnm::computePermeability(walled, slip);
    EXPECT_LT(b.force_balance_rel_error, 1e-8) << law;
    if (std::string(law) == "thompson_fogler")
      EXPECT_EQ(a.permeability_m2, b.permeability_m2); // TF does not use R_h
    else
      EXPECT_GT(std::abs(b.permeability_m2 / a.permeability_m2 - 1.0), 1e-3) << law;
    // No walls: the condition changes nothing.
    EXPECT_EQ(dempnm::computePermeability(periodic, noSlip).permeability_m2,
              dempnm::computePermeability(periodic, slip).permeability_m2)
        << law;
  }
  PnmOptions bad;
  bad.walls = "free";
  EXPECT_THROW(dempnm::computePermeability(walled, bad), std::invalid_argument);
}

// A walled column whose spheres are generated inside every face (none is cut, so the box porosity is
// the packing's), flow along z, walls on x and y: the network against Kozeny-Carman corrected for
// the wall by Mehta & Hawley 1969 (reference/mehta_hawley, [MEM]). Band +-40 % for thompson_fogler,
// as for the periodic random packings (pnm_validation_test: KC's constant, size spread, small
// samples), since TF does not see the wall condition; the Chareyre law is printed for both walls.
TEST(PnmLaws, WalledColumnAgainstKozenyCarmanWithTheMehtaHawleyWallFactor) {
  const double r = 0.5e-3, eps = 0.47; // walls loosen the layers next to them: 0.44 jams
  const int n = 400;
  const double side = std::cbrt(n * 4.0 / 3.0 * std::numbers::pi * r * r * r * (1.0 + 0.04) / (1.0 - eps));
  dem::PermeabilityProblem p;
  p.packing = dem::randomPacking(dem::Box{{0, 0, 0}, {side, side, side}}, {false, false, false}, eps, r, 0.2,
                                 9, dem::RandomPackingOptions{0.02, 0.0, 400000});
  p.viscosity = 1e-3;
  p.axis = 2;
  double d = 0.0;
  for (std::size_t i = 0; i < p.packing.size(); ++i) {
    d += 2.0 * p.packing.radius[i];
    for (int a = 0; a < 3; ++a) {
      ASSERT_GE(p.packing.centre[i][a] - p.packing.radius[i], -1e-9 * side) << "sphere " << i << " cut";
      ASSERT_LE(p.packing.centre[i][a] + p.packing.radius[i], side * (1.0 + 1e-9))
          << "sphere " << i << " cut";
    }
  }
  d /= static_cast<double>(p.packing.size());
  for (const char* law : {"thompson_fogler", "chareyre_hydraulic_radius"})
    for (const char* walls : {"no-slip", "slip"}) {
      PnmOptions o;
      o.conductance = law;
      o.walls = walls;
      const auto res = dempnm::computePermeability(p, o);
      EXPECT_NEAR(res.porosity, dem::porosity(p.packing), 1e-6)
          << "spheres are not cut, porosity is the packing's";
      const double m = reference::mehta_hawley::wallFactor(
          d, reference::mehta_hawley::rectangleHydraulicDiameter(side, side), res.porosity);
      const double kRef = reference::kozeny_carman::permeability(d, res.porosity) / (m * m);
      const double ratio = res.permeability_m2 / kRef;
      std::printf("walled column eps=%.4f D/d=%.2f M=%.4f %s %s k/k_KC,MH=%.4f (k/k_KC=%.4f)\n", res.porosity,
                  side / d, m, law, walls, ratio, ratio / (m * m));
      if (std::string(law) == "thompson_fogler") {
        EXPECT_NEAR(ratio, 1.0, 0.4) << walls;
      }
    }
}

} // namespace
