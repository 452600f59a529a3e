// PnmFluidModel (dempnm/PnmFluidModel.hpp): the velocity term of the coupled pore network.
// The particle velocity enters only through dV_i/dt = sum_j A_ij n_ij . vbar_ij (the paper's
// three-particle mean velocity at a throat, Eq. 4). Two properties that must hold exactly:
// - Galilean invariance: a uniform translation of every particle changes no pore volume, so the
//   forces equal those of the resting bed (tolerance 1e-9 relative: round-off of the sparse solve);
// - resistance: one particle moving up through a resting bed squeezes the pores ahead of it, so the
//   fluid force on it along z drops (it must decrease; no magnitude is claimed).
#include "dem/PackingGenerator.hpp"
#include "dempnm/PnmFluidModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

struct Bed {
  dem::Packing packing;
  std::vector<dem::Vec3> omega;
};

Bed makeBed() {
  Bed b;
  const double l = 0.04;
  b.packing = dem::randomPacking(dem::Box{{0, 0, 0}, {l, l, l}}, {true, true, false}, 0.5, 0.005, 0.0, 7);
  b.omega.assign(b.packing.size(), dem::Vec3{});
  return b;
}

std::vector<dem::Vec3> forcesFor(const Bed& b, const std::vector<dem::Vec3>& velocity) {
  dempnm::PnmFluidConfig o;
  o.box = b.packing.box;
  o.periodic = {true, true, false};
  o.viscosity = 0.1;
  o.density = 1000.0;
  o.fluidTimeStep = 1e-3;
  o.initialPressureDrop = 100.0;
  o.boundaryDrag = false;
  dempnm::PnmFluidModel model(o);
  std::vector<dem::Vec3> f(b.packing.size()), t(b.packing.size());
  const dem::ParticleStateView view{b.packing.centre, velocity, b.omega, b.packing.radius, 0.0};
  model.exchange(view, f, t);
  return f;
}

TEST(PnmFluidModel, UniformTranslationChangesNoForce) {
  const Bed b = makeBed();
  const auto f0 = forcesFor(b, std::vector<dem::Vec3>(b.packing.size()));
  const auto f1 = forcesFor(b, std::vector<dem::Vec3>(b.packing.size(), dem::Vec3{0.003, -0.002, 0.01}));
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < f0.size(); ++i) {
    scale = std::max(scale, dem::norm(f0[i]));
    diff = std::max(diff, dem::norm(f1[i] - f0[i]));
  }
  EXPECT_LT(diff, 1e-9 * scale);
}

TEST(PnmFluidModel, MovingParticleFeelsResistance) {
  const Bed b = makeBed();
  // An interior particle (away from the inlet and outlet faces).
  std::size_t k = 0;
  for (std::size_t i = 0; i < b.packing.size(); ++i)
    if (std::abs(b.packing.centre[i].z - 0.02) < std::abs(b.packing.centre[k].z - 0.02))
      k = i;
  std::vector<dem::Vec3> v(b.packing.size());
  const auto f0 = forcesFor(b, v);
  v[k] = dem::Vec3{0.0, 0.0, 0.01};
  const auto f1 = forcesFor(b, v);
  EXPECT_LT(f1[k].z, f0[k].z);
}

} // namespace
