// The prescribed-flux inlet of the coupled pore network (dempnm/PnmFluidModel, superficial_velocity:
// the paper's Fig. 4 flux control inside the coupled run, section 3.2). Checks against closed forms:
// - a resting bed: the inlet flux is the target to 1e-8 (the secant tolerance), and the pressure drop
//   is Darcy's dP = mu U L / k with k of the same packing from computePermeability (the network is
//   linear, so the two must agree to round-off; 1e-6);
// - a moving bed (pore-volume sources from a non-uniform velocity field): the inlet flux still meets
//   the target to 1e-8, so the control holds what the scene prescribes while the bed moves;
// - both drives at once (target_force and superficial_velocity) are rejected.
#include "dem/PackingGenerator.hpp"
#include "dempnm/Permeability.hpp"
#include "dempnm/PnmFluidModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

dem::Packing bed() {
  const double l = 0.04;
  return dem::randomPacking(dem::Box{{0, 0, 0}, {l, l, l}}, {true, true, false}, 0.5, 0.005, 0.0, 7);
}

dempnm::PnmFluidConfig config(const dem::Packing& p, double u) {
  dempnm::PnmFluidConfig o;
  o.box = p.box;
  o.periodic = {true, true, false};
  o.viscosity = 1.8e-5;
  o.density = 1.25;
  o.fluidTimeStep = 1e-4;
  o.initialPressureDrop = 3.0; // a first guess far from the answer
  o.superficialVelocity = u;
  o.boundaryDrag = false;
  return o;
}

TEST(PnmFluxInlet, RestingBedMeetsTargetAndDarcy) {
  const dem::Packing p = bed();
  const double u = 0.015;
  dempnm::PnmFluidModel model(config(p, u));
  std::vector<dem::Vec3> v(p.size()), w(p.size()), f(p.size()), t(p.size());
  const dem::ParticleStateView view{p.centre, v, w, p.radius, 0.0};
  model.exchange(view, f, t);
  EXPECT_NEAR(model.superficialRelativeVelocity() / u, 1.0, 1e-8);
  dem::PermeabilityProblem problem;
  problem.packing = p;
  problem.viscosity = 1.8e-5;
  const double k = dempnm::computePermeability(problem).permeability_m2;
  const double darcy = 1.8e-5 * u * p.box.size().z / k;
  EXPECT_NEAR(model.pressureDrop() / darcy, 1.0, 1e-6);
  // A second exchange starts from the stored slope and needs fewer solves but meets the target too.
  model.exchange(view, f, t);
  EXPECT_NEAR(model.superficialRelativeVelocity() / u, 1.0, 1e-8);
}

TEST(PnmFluxInlet, MovingBedStillMeetsTarget) {
  const dem::Packing p = bed();
  const double u = 0.015;
  dempnm::PnmFluidModel model(config(p, u));
  std::vector<dem::Vec3> v(p.size()), w(p.size()), f(p.size()), t(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) // a shear-and-squeeze field: pores change volume
    v[i] = dem::Vec3{0.002 * std::sin(100.0 * p.centre[i].z), 0.0, 0.004 * std::cos(150.0 * p.centre[i].x)};
  const dem::ParticleStateView view{p.centre, v, w, p.radius, 0.0};
  model.exchange(view, f, t);
  EXPECT_NEAR(model.superficialRelativeVelocity() / u, 1.0, 1e-8);
  // The pressure drop differs from the resting bed's (the sources act), so the control did work.
  dempnm::PnmFluidModel rest(config(p, u));
  std::vector<dem::Vec3> zero(p.size());
  rest.exchange(dem::ParticleStateView{p.centre, zero, w, p.radius, 0.0}, f, t);
  EXPECT_GT(std::abs(model.pressureDrop() / rest.pressureDrop() - 1.0), 1e-6);
}

TEST(PnmFluxInlet, RejectsTwoDrives) {
  const dem::Packing p = bed();
  auto o = config(p, 0.015);
  o.targetForce = 1.0;
  EXPECT_THROW(dempnm::PnmFluidModel{o}, std::invalid_argument);
}

} // namespace
