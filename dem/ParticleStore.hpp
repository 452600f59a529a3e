// ParticleStore: the particle arrays of dem::Simulation, one array per quantity (structure of
// arrays), in an internal order that dem::NeighbourList re-sorts by cell at every build (cache
// locality). sceneIndex maps an internal slot to its index in Scene::particles.
//
// Where the rest of the engine lives:
//   NeighbourList.*   cell sort, half neighbour list, periodic images (reorders this store)
//   ContactKernel.*   pair and wall contact loops, contact history (dem/contact/*.hpp laws)
//   Integrator.*      velocity-Verlet kicks and drift, body forces (gravity, external)
//   Simulation.*      owns all of them; a step is a named, timed list of stages
// Optional fields are empty until a model asks for them (memory follows the physics):
//   externalForce/externalTorque (scene order): enableExternalLoads(), by a FluidModel or a caller;
//   wallSpring (internal order, [slot * wallSpringCount + wall]): enableWallSprings(), by the
//   contact kernel when sliding friction acts against walls.
// Ownership: a plain value owned by dem::Simulation; kernels take it by reference for one call.
#pragma once

#include "dem/Scene.hpp"
#include "dem/Vec3.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <tuple>
#include <vector>

namespace dem {

struct ParticleStore {
  // Fills the arrays from the scene (scene order; fixed particles get zero inverse mass and inertia,
  // so they feel forces but never move, and zero velocities).
  explicit ParticleStore(const Scene& scene);

  std::size_t size() const { return position.size(); }
  // Permutes every internal-order array: the new slot i takes old slot order[i].
  void reorder(std::span<const int> order);
  // Allocates the optional fields (zero-filled); a second call keeps the values.
  void enableExternalLoads();
  bool hasExternalLoads() const { return !externalForce.empty(); }
  void enableWallSprings(std::size_t wallCount);
  double kineticEnergy() const; // J, translational + rotational, moving particles only

  // Internal order (SI).
  std::vector<Vec3> position;                // m (wrapped into the periodic box only at a neighbour build)
  std::vector<Vec3> velocity;                // m/s
  std::vector<Vec3> angularVelocity;         // rad/s
  std::vector<Vec3> force;                   // N, accumulated during one force evaluation
  std::vector<Vec3> torque;                  // N m
  std::vector<double> radius, mass, inertia; // m, kg, kg m^2 (sphere: 2/5 m R^2)
  std::vector<double> inverseMass, inverseInertia; // 0 for fixed particles
  std::vector<int> material;                       // index into Scene::materials
  std::vector<std::uint32_t> sceneIndex;           // scene index of internal slot i

  // Optional, scene order: external force (N) and torque (N m), see Simulation::externalForce().
  std::vector<Vec3> externalForce, externalTorque;
  // Optional, internal order: tangential spring of each particle-wall contact (contact history).
  std::vector<Vec3> wallSpring;
  std::size_t wallSpringCount = 0;

private:
  // Scratch arrays of reorder(), one per element type (swapped with the reordered array).
  std::tuple<std::vector<Vec3>, std::vector<double>, std::vector<int>, std::vector<std::uint32_t>>
      permuteScratch_;
};

} // namespace dem
