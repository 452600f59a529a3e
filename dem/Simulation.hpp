// Simulation: the DEM engine. Owns the particles of one dem::Scene, builds exactly the effects
// the scene lists (Scene::effects), and advances them with velocity-Verlet.
//
// Design. The engine is split by data ownership; Simulation owns one of each:
//   ParticleStore.*    particle arrays (structure of arrays, internal cell order), optional fields
//   NeighbourList.*    cell sort, half neighbour list, periodic images
//   ContactKernel.*    pair and wall contact loops and their contact history; the laws are the
//                      pure functions of contact/ (HertzNormal, MindlinTangential,
//                      RollingResistance, VanDerWaals), shared by both loops
//   Integrator.*       velocity-Verlet kicks and drift, body forces (gravity, external)
//   Simulation.*       this file: scene checks, the stage list of a step, scene-order accessors
//   Error.hpp          DEM_VERIFY (always on) and DEM_ASSERT (debug builds)
// - Particle index i everywhere in this API is the particle's index in Scene::particles and
//   stays the same for the whole run (internal storage is reordered for cache locality; the
//   accessors always present scene order).
// - Forces: Hertz-Mindlin normal and tangential contact with restitution damping, Coulomb
//   sliding, rolling resistance, van der Waals (paper Eq. 3), gravity, plane walls, periodic
//   boundaries, a per-particle external force/torque written by a FluidModel (or by the caller).
//   The contact loops are instantiated for the listed effects only; dispatch happens once, outside
//   the loops.
// - A step is a named, timed list of stages, composed when the simulation is built (and again
//   when a fluid model is set); a stage whose effect is absent is not listed:
//     fluid_exchange    FluidModel::exchange when one is due (only with a fluid model)
//     kick_drift        half kick, drift, body forces of the new step (Integrator)
//     neighbour_update  cell sort and list rebuild when a particle moved more than half the skin
//     pair_contacts     particle-particle contacts (hertz_mindlin)
//     wall_contacts     particle-wall contacts (hertz_mindlin and walls)
//     kick              second half kick (Integrator)
// - Coupling (paper Fig. 2, explicit sequential): if a FluidModel is set, step() calls
//   FluidModel::exchange() every round(fluidTimeStep / timeStep) DEM steps (at least 1); the
//   external force/torque it writes is held constant in between.
// - Instability: step() throws dem::InstabilityError (NaN/inf state, overlap above
//   SimulationOptions::maxOverlapFraction of the smaller radius).
// Lifetime: spans returned by the accessors stay valid until the next non-const call.
#pragma once

#include "dem/ContactView.hpp"
#include "dem/FluidModel.hpp"
#include "dem/InstabilityError.hpp"
#include "dem/Packing.hpp"
#include "dem/Scene.hpp"
#include "dem/TimeStep.hpp"
#include "dem/Vec3.hpp"

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace dem {

// Numerical settings that are not physics (the Scene holds the physics).
struct SimulationOptions {
  // Verlet skin as a fraction of the largest radius: the neighbour list is rebuilt only when a
  // particle has moved more than half the skin since the last build.
  double skinFraction = 0.3;
  // Overlap (delta_n / min(R_i, R_j)) beyond which the run is declared unstable.
  double maxOverlapFraction = 0.05;
  // OpenMP threads for the force loop; 0 = the OpenMP default (OMP_NUM_THREADS). Capped at one
  // thread per 1000 particles (smaller systems run on one thread). On a machine shared with other
  // jobs run with OMP_WAIT_POLICY=passive: libgomp's spinning barriers (several per step) then cost a
  // scheduler time slice each (measured 2 threads, 3500 spheres, 2000 steps, load ~17 on 2 cores:
  // 101 s with the default policy, 0.8 s passive, 1.1 s one thread).
  int threads = 0;
};

class Simulation {
public:
  // Expects a scene as the scene reader (harness/SceneReader) validates it: the reader's range
  // checks (materials, particles, walls, time step, effect dependencies) are DEM_ASSERTs here, so
  // debug builds abort on a scene that breaks them and release builds do not check them again.
  // Throws std::invalid_argument (DEM_VERIFY) for what no reader checks: a scene without particles,
  // rolling_friction without sliding_friction, non-positive SimulationOptions, a periodic box
  // shorter than twice the interaction range.
  explicit Simulation(const Scene& scene, const SimulationOptions& options = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // One DEM step of timeStep() seconds (fluid exchange first when one is due).
  void step();
  // Advances by `seconds` (rounded to a whole number of steps, at least one). If outputInterval
  // > 0 and onOutput is set, onOutput(*this) is called every outputInterval of simulated time
  // (rounded to whole steps) and once at the end; with outputInterval <= 0 only at the end.
  void runFor(double seconds, const std::function<void(const Simulation&)>& onOutput = {},
              double outputInterval = 0.0);
  // runFor(scene.run.duration, onOutput, scene.run.outputInterval).
  void run(const std::function<void(const Simulation&)>& onOutput = {});

  double time() const;     // s
  double timeStep() const; // s
  std::size_t stepCount() const;
  std::size_t size() const; // number of particles

  // Particle state in scene order (SI).
  std::span<const Vec3> positions() const;         // m, wrapped into the box along periodic axes
  std::span<const Vec3> velocities() const;        // m/s
  std::span<const Vec3> angularVelocities() const; // rad/s
  std::span<const double> radii() const;           // m
  std::span<const double> masses() const;          // kg
  std::span<const Vec3> forces() const;   // N, total force of the last evaluation (incl. gravity, external)
  std::span<const Vec3> torques() const;  // N m, total torque of the last evaluation
  std::span<const int> materials() const; // index into Scene::materials
  ParticleStateView stateView() const;    // what a FluidModel sees
  Packing packing() const;                // current centres and radii with the domain box

  // Per-particle external force (N) and torque (N m) in scene order. A FluidModel overwrites them
  // at each exchange (at the start of a step, with the state at time(); the new values act from
  // that step's first half kick on). Without one the caller may write them; they act from the
  // next force evaluation (the second half kick of the next step()) until changed.
  std::span<Vec3> externalForce();
  std::span<Vec3> externalTorque();

  // Takes ownership. Pass nullptr to remove. Resets the sub-cycle counter (the next step()
  // exchanges first).
  void setFluidModel(std::unique_ptr<FluidModel> model);
  const FluidModel* fluidModel() const;

  // Active effects, as Scene::effects::names().
  std::vector<std::string> activeEffects() const;
  // Accumulated wall time (s) per phase, always these four in this order: "neighbour_search"
  // (stage neighbour_update), "contact" (pair_contacts: all listed pair effects, fused in one
  // kernel), "walls" (wall_contacts), "integration" (kick_drift + kick, incl. gravity and external
  // force); and when a fluid model is set "fluid" (fluid_exchange) plus "fluid:<component>" from
  // FluidModel::componentWallSeconds().
  std::vector<std::pair<std::string, double>> effectWallSeconds() const;
  // Accumulated wall time (s) per stage of the step, in step order (the stage names above),
  // including the evaluation at construction.
  std::vector<std::pair<std::string, double>> stageWallSeconds() const;

  double kineticEnergy() const; // J, translational + rotational
  // J, Hertz normal elastic energy stored in the current particle-particle and particle-wall
  // contacts, (8/15) E* sqrt(R*) delta^{5/2} each (tangential springs and van der Waals excluded).
  double elasticEnergy() const;
  std::size_t contactCount() const;  // touching particle pairs + particle-wall contacts (last evaluation)
  double maxOverlapFraction() const; // largest delta_n / min(R) over contacts (last evaluation)
  // Every touching pair and particle-wall contact at the current positions, each once, with its
  // elastic normal force (dem/ContactView.hpp); for views, not for the step.
  std::vector<ContactView> contacts() const;
  std::size_t neighbourListBuilds() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace dem
