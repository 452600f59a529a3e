// Integrator: velocity-Verlet time integration of the particle store, translation and rotation
// (spheres: isotropic inertia 2/5 m R^2), with the body forces (gravity, the external force and
// torque of a FluidModel or a caller) written into the force arrays as each evaluation starts.
// The gravity/external variant of the kick-drift loop is chosen once (chooseBodyForces), never
// tested inside the loop. Fixed particles have zero inverse mass and inertia, so they never move.
// The engine's other parts: dem/ParticleStore.hpp.
#pragma once

#include "dem/ParticleStore.hpp"
#include "dem/ThreadRanges.hpp"
#include "dem/Vec3.hpp"

#include <cstddef>
#include <optional>

namespace dem {

class Integrator {
public:
  Integrator(double timeStep, int threads, std::optional<Vec3> gravity);

  // Picks the kick-drift loop for the body forces that act: gravity (fixed at construction) and
  // the store's external loads (call again once they are enabled).
  void chooseBodyForces(bool externalLoads);
  // First half of the step: v += F/m dt/2, w += T/I dt/2, x += v dt; then the force and torque
  // arrays start over from the body forces of the new step. Returns the largest squared
  // displacement since positionsAtBuild. Throws dem::InstabilityError naming the particle and
  // `step` if the state is no longer finite.
  double kickDrift(ParticleStore& store, const Vec3* positionsAtBuild, std::size_t step) {
    return (this->*kickDrift_)(store, positionsAtBuild, step);
  }
  // Second half: v += F/m dt/2, w += T/I dt/2 with the forces of the new positions.
  void kick(ParticleStore& store);
  // Sets the force and torque arrays to the body forces alone (before the first evaluation).
  void setBodyForces(ParticleStore& store) const;
  double timeStep() const { return dt_; }

private:
  using KickDriftFn = double (Integrator::*)(ParticleStore&, const Vec3*, std::size_t);
  template <bool Gravity_T, bool External_T>
  double kickDriftWith(ParticleStore& store, const Vec3* positionsAtBuild, std::size_t step);

  double dt_;
  int threads_;
  bool hasGravity_;
  Vec3 gravity_;
  KickDriftFn kickDrift_ = nullptr;
  ThreadSlots<double> maxDisplacement2_, finiteCheck_;
};

} // namespace dem
