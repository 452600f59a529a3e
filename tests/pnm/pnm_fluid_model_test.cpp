// PnmFluidModel (dempnm/PnmFluidModel.hpp): the velocity term of the coupled pore network.
// The particle velocity enters only through dV_i/dt = sum_j A_ij n_ij . vbar_ij (the paper's
// three-particle mean velocity at a throat, Eq. 4). Two properties that must hold exactly:
// - Galilean invariance: a uniform translation of every particle changes no pore volume, so the
//   forces equal those of the resting bed (tolerance 1e-9 relative: round-off of the sparse solve);
// - resistance: one particle moving up through a resting bed squeezes the pores ahead of it, so the
//   fluid force on it along z drops (it must decrease; no magnitude is claimed).
// The diagnostics of issue 16 item 5 (they change no force): the fixed-bed flux, the outlet flux
// from the pore balance, the force jump per re-tessellation, and the paper's sum q = 0 form.
#include "dem/PackingGenerator.hpp"
#include "dempnm/PnmFluidModel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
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

dempnm::PnmFluidConfig configFor(const Bed& b) {
  dempnm::PnmFluidConfig o;
  o.box = b.packing.box;
  o.periodic = {true, true, false};
  o.viscosity = 0.1;
  o.density = 1000.0;
  o.fluidTimeStep = 1e-3;
  o.initialPressureDrop = 100.0;
  o.boundaryDrag = false;
  return o;
}

std::vector<dem::Vec3> forcesFor(const Bed& b, const std::vector<dem::Vec3>& velocity,
                                 const dempnm::PnmFluidConfig& o) {
  dempnm::PnmFluidModel model(o);
  std::vector<dem::Vec3> f(b.packing.size()), t(b.packing.size());
  const dem::ParticleStateView view{b.packing.centre, velocity, b.omega, b.packing.radius, 0.0};
  model.exchange(view, f, t);
  return f;
}

std::vector<dem::Vec3> forcesFor(const Bed& b, const std::vector<dem::Vec3>& velocity) {
  return forcesFor(b, velocity, configFor(b));
}

double diagnostic(const dempnm::PnmFluidModel& m, const std::string& key) {
  for (const auto& [k, v] : m.diagnostics())
    if (k == key)
      return v;
  ADD_FAILURE() << "no diagnostic " << key;
  return 0.0;
}

double maxDifference(const std::vector<dem::Vec3>& a, const std::vector<dem::Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    d = std::max(d, dem::norm(a[i] - b[i]));
  return d;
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

// A dilation v_z = alpha (z - L/2) grows every interior pore: the outlet flux from the pore balance,
// Q_out = Q_in - sum of the interior dV/dt, must equal the network's own count of the flux into the
// outlet pores (its inlet_outlet_flow_mismatch_rel, an independent sum over the outlet throats), and
// the fixed-bed flux must be the flux of the same bed at rest (the sources left out, nothing else).
TEST(PnmFluidModel, FluxDiagnosticsCloseThePoreBalanceAndGiveTheFixedBedFlux) {
  const Bed b = makeBed();
  dempnm::PnmFluidConfig o = configFor(b);
  o.fluxDiagnostics = true;
  std::vector<dem::Vec3> v(b.packing.size()), f(v.size()), t(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = dem::Vec3{0.0, 0.0, 0.5 * (b.packing.centre[i].z - 0.02)};
  dempnm::PnmFluidModel moving(o), resting(o);
  moving.exchange(dem::ParticleStateView{b.packing.centre, v, b.omega, b.packing.radius, 0.0}, f, t);
  const std::vector<dem::Vec3> zero(v.size());
  resting.exchange(dem::ParticleStateView{b.packing.centre, zero, b.omega, b.packing.radius, 0.0}, f, t);
  const double qIn = diagnostic(moving, "mean_flow_rate_m3_s");
  const double qOut = diagnostic(moving, "mean_outlet_flow_rate_m3_s");
  const double mismatch = diagnostic(moving, "last_inlet_outlet_flow_mismatch_rel");
  EXPECT_GT(mismatch, 1e-3); // the dilation makes Q_in and Q_out differ
  EXPECT_NEAR(std::abs(qIn - qOut) / std::abs(qIn), mismatch, 1e-6 * mismatch);
  EXPECT_GT(diagnostic(moving, "mean_interior_pore_volume_rate_m3_s"), 0.0);
  const double qRest = diagnostic(resting, "mean_flow_rate_m3_s");
  EXPECT_NEAR(diagnostic(moving, "mean_fixed_bed_flow_rate_m3_s"), qRest, 1e-10 * std::abs(qRest));
  EXPECT_GT(std::abs(qIn - qRest), 1e-3 * std::abs(qRest)); // the sources do change the flux
}

// The force jump per re-tessellation: none when the particles did not move (the same tessellation),
// one logged per re-tessellation, non-zero after displacements of 0.3 radii (Delaunay flips), and
// the run's forces identical with the diagnostic on and off.
TEST(PnmFluidModel, ForceJumpIsLoggedPerRetessellationAndChangesNoForce) {
  const Bed b = makeBed();
  dempnm::PnmFluidConfig o = configFor(b);
  o.retessellationFraction = 0.0; // every exchange re-tessellates
  const std::vector<dem::Vec3> zero(b.packing.size());
  std::vector<dem::Vec3> f(zero.size()), t(zero.size()), fOff(zero.size());
  const dem::ParticleStateView rest{b.packing.centre, zero, b.omega, b.packing.radius, 0.0};
  o.forceJumpDiagnostics = true;
  dempnm::PnmFluidModel still(o);
  still.exchange(rest, f, t);
  still.exchange(rest, f, t);
  EXPECT_EQ(diagnostic(still, "force_jumps"), 1.0);
  EXPECT_LT(diagnostic(still, "force_jump_rms_max"), 1e-9);

  std::vector<dem::Vec3> moved = b.packing.centre;
  for (std::size_t i = 0; i < moved.size(); ++i) { // deterministic displacements of 0.3 R, inside the box
    const double r = 0.3 * b.packing.radius[i];
    moved[i] += dem::Vec3{r * std::sin(1.7 * i), r * std::cos(2.3 * i), 0.0};
  }
  const dem::ParticleStateView after{moved, zero, b.omega, b.packing.radius, 1e-3};
  dempnm::PnmFluidModel on(o);
  on.exchange(rest, f, t);
  on.exchange(after, f, t);
  o.forceJumpDiagnostics = false;
  dempnm::PnmFluidModel off(o);
  off.exchange(rest, fOff, t);
  off.exchange(after, fOff, t);
  EXPECT_EQ(diagnostic(on, "force_jumps"), 1.0);
  EXPECT_EQ(diagnostic(on, "force_jump_unsolved"), 0.0);
  EXPECT_GT(diagnostic(on, "force_jump_rms_max"), 1e-3);
  EXPECT_TRUE(std::isfinite(diagnostic(on, "force_jump_total_z_max")));
  EXPECT_EQ(maxDifference(f, fOff), 0.0);
}

// The paper's literal pore balance sum_j q_ij = 0: the particle velocities then enter nowhere, so a
// moving particle feels the force of the resting bed (the -dV/dt form gives it a resistance, above).
TEST(PnmFluidModel, PaperSumQZeroIgnoresTheParticleVelocities) {
  const Bed b = makeBed();
  dempnm::PnmFluidConfig o = configFor(b);
  o.volumeChangeSources = false;
  std::vector<dem::Vec3> v(b.packing.size());
  const auto f0 = forcesFor(b, v, o);
  v[b.packing.size() / 2] = dem::Vec3{0.0, 0.0, 0.01};
  double scale = 0.0;
  for (const dem::Vec3& x : f0)
    scale = std::max(scale, dem::norm(x));
  EXPECT_LT(maxDifference(forcesFor(b, v, o), f0), 1e-12 * scale);
  EXPECT_GT(maxDifference(forcesFor(b, v), f0), 1e-6 * scale);
}

} // namespace
