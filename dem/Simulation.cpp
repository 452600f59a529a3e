// Simulation: the engine's owner (design in Simulation.hpp). Here: the scene checks, the
// construction of the parts (ParticleStore, ContactKernel, Integrator, NeighbourList), the stage
// list of a step with its timers, the fluid exchange, and the scene-order accessors.
#include "dem/Simulation.hpp"

#include "dem/ContactKernel.hpp"
#include "dem/Error.hpp"
#include "dem/Integrator.hpp"
#include "dem/NeighbourList.hpp"
#include "dem/ParticleStore.hpp"
#include "dem/Stopwatch.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace dem {

namespace {

const char* axisName(int k) {
  return k == 0 ? "x" : (k == 1 ? "y" : "z");
}

// The scene reader (harness/SceneReader) checks the scene once, when it reads it; what it checks is
// asserted here (debug builds), what no reader checks is verified (always).
const Scene& checkedScene(const Scene& scene, const SimulationOptions& options) {
  const auto problem = [](const std::string& what) { return "dem::Simulation: " + what; };
  const Effects& e = scene.effects;
  DEM_ASSERT(!scene.materials.empty(), problem("the scene has no materials"));
  for (const Material& m : scene.materials) {
    DEM_ASSERT(m.density > 0.0 && m.youngModulus > 0.0,
               problem("material '" + m.name + "': density and Young's modulus must be positive"));
    DEM_ASSERT(m.poissonRatio > 0.0 && m.poissonRatio < 0.5,
               problem("material '" + m.name + "': Poisson ratio must be in (0, 0.5)"));
    // The reader asks for restitution only when hertz_mindlin is listed (else it stays 0).
    DEM_ASSERT(!e.hertzMindlin || (m.restitution > 0.0 && m.restitution <= 1.0),
               problem("material '" + m.name + "': restitution must be in (0, 1]"));
    DEM_ASSERT(m.slidingFriction >= 0.0 && m.rollingFriction >= 0.0,
               problem("material '" + m.name + "': friction coefficients must be non-negative"));
  }
  const int nm = static_cast<int>(scene.materials.size());
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const ParticleInit& p = scene.particles[i];
    DEM_ASSERT(p.material >= 0 && p.material < nm,
               problem("particle " + std::to_string(i) + ": material index " + std::to_string(p.material) +
                       " is not in [0, " + std::to_string(nm) + ")"));
    DEM_ASSERT(p.radius > 0.0, problem("particle " + std::to_string(i) + ": radius must be positive"));
    DEM_ASSERT(std::isfinite(norm2(p.position)) && std::isfinite(norm2(p.velocity)) &&
                   std::isfinite(norm2(p.angularVelocity)),
               problem("particle " + std::to_string(i) + ": position and velocities must be finite"));
  }
  for (const PlaneWall& wall : scene.walls) {
    DEM_ASSERT(wall.material >= 0 && wall.material < nm,
               problem("wall '" + wall.name + "': material index out of range"));
    DEM_ASSERT(norm(wall.normal) > 0.0, problem("wall '" + wall.name + "': the normal must be non-zero"));
  }
  DEM_ASSERT(scene.run.timeStep || scene.run.rayleighFraction,
             problem("run control sets neither a time step nor a Rayleigh fraction"));
  DEM_ASSERT(!scene.run.timeStep || *scene.run.timeStep > 0.0, problem("run.time_step must be positive"));
  DEM_ASSERT(!scene.run.rayleighFraction ||
                 (*scene.run.rayleighFraction > 0.0 && *scene.run.rayleighFraction <= 1.0),
             problem("run.rayleigh_fraction must be in (0, 1]"));
  DEM_ASSERT(e.hertzMindlin || !(e.slidingFriction || e.rollingFriction || e.vanDerWaals),
             problem("sliding_friction, rolling_friction and van_der_waals act at contacts: list "
                     "hertz_mindlin too"));
  DEM_ASSERT(
      !e.vanDerWaals || (e.vanDerWaals->hamaker > 0.0 && e.vanDerWaals->minSeparation > 0.0 &&
                         e.vanDerWaals->cutoff > e.vanDerWaals->minSeparation),
      problem("van_der_waals: hamaker and min_separation must be positive and cutoff > min_separation"));
  for (int k = 0; k < 3; ++k)
    DEM_ASSERT(!scene.domain.periodic[k] || scene.domain.box.size()[k] > 0.0,
               problem(std::string("periodic axis ") + axisName(k) + " has a non-positive box length"));

  DEM_VERIFY(!scene.particles.empty(), problem("the scene has no particles"));
  DEM_VERIFY(!e.rollingFriction || e.slidingFriction,
             problem("rolling_friction without sliding_friction: list sliding_friction too (rolling needs "
                     "tangential grip)"));
  DEM_VERIFY(options.skinFraction > 0.0 && options.maxOverlapFraction > 0.0,
             problem("SimulationOptions: skinFraction and maxOverlapFraction must be positive"));
  return scene;
}

int threadCount(const Scene& scene, const SimulationOptions& options) {
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  // Below ~1000 particles per thread the fork/join of each step costs more than it saves.
  return std::clamp(threads, 1, std::max(1, static_cast<int>(scene.particles.size() / 1000)));
}

double timeStepOf(const Scene& scene) {
  return scene.run.timeStep ? *scene.run.timeStep
                            : *scene.run.rayleighFraction * sceneRayleighTimeStep(scene);
}

// Cells of edge >= the interaction range (largest diameter + van der Waals cut-off) + the Verlet skin.
NeighbourList makeNeighbourList(const Scene& scene, const SimulationOptions& options,
                                double reachBeyondContact) {
  double rMax = 0.0;
  for (const ParticleInit& p : scene.particles)
    rMax = std::max(rMax, p.radius);
  const double skin = options.skinFraction * rMax;
  const double cutoff = 2.0 * rMax + reachBeyondContact + skin;
  const PeriodicBox box(scene.domain.box, scene.domain.periodic);
  for (int k = 0; k < 3; ++k)
    DEM_VERIFY(
        !box.periodic[k] || box.length[k] >= 2.0 * cutoff,
        "periodic axis " << axisName(k) << ": the box length " << box.length[k]
                         << " m must be at least twice the interaction range (largest diameter + van der "
                            "Waals cut-off + Verlet skin) = "
                         << 2.0 * cutoff << " m: enlarge domain.box along " << axisName(k)
                         << " or make it non-periodic");
  return NeighbourList(box, cutoff, skin);
}

} // namespace

struct Simulation::Impl {
  // The stages of a step (Simulation.hpp); stepStages lists those the scene needs, in order.
  enum Stage : std::size_t {
    FluidExchange,
    KickDrift,
    NeighbourUpdate,
    PairContacts,
    WallContacts,
    Kick,
    kStages
  };
  struct StageInfo {
    const char* name;
    const char* effectKey; // the key of effectWallSeconds() it counts towards
    void (Impl::*run)();
  };
  static const StageInfo& stageInfo(Stage stage);

  Scene scene;
  SimulationOptions options;
  int threads;
  double dt;
  double time = 0.0;
  std::size_t steps = 0;

  ParticleStore store;
  ContactKernel contact;
  Integrator integrator;
  NeighbourList neighbours;

  // Fluid coupling.
  std::unique_ptr<FluidModel> fluid;
  std::size_t fluidEvery = 1, fluidCounter = 0;
  std::vector<Vec3> previousExternalForce, previousExternalTorque;

  std::vector<Stage> stepStages;
  std::array<double, kStages> stageSeconds{};
  Stopwatch clock;

  // Scene-order copies for the accessors, refreshed when `version` moved on.
  mutable std::size_t cacheStamp = std::numeric_limits<std::size_t>::max();
  mutable std::vector<Vec3> cx, cv, cw, cf, ct;
  mutable std::vector<double> cr, cm;
  mutable std::vector<int> cmat;
  std::size_t version = 0; // bumped whenever internal state changes

  Impl(const Scene& s, const SimulationOptions& o)
      : scene(checkedScene(s, o)), options(o), threads(threadCount(scene, options)), dt(timeStepOf(scene)),
        store(scene), contact(scene, dt, threads, store),
        integrator(dt, threads,
                   scene.effects.gravity ? std::optional<Vec3>(scene.effects.gravity->acceleration)
                                         : std::nullopt),
        neighbours(makeNeighbourList(scene, options, contact.reachBeyondContact())) {
    composeStep();
    // The first evaluation: sort and list (rebuildDue() before the first build), then the forces.
    runTimed(NeighbourUpdate);
    integrator.setBodyForces(store);
    if (contact.hasPairs())
      runTimed(PairContacts);
    if (contact.hasWalls())
      runTimed(WallContacts);
    contact.checkOverlap(store, neighbours, steps, options.maxOverlapFraction);
  }

  void composeStep() {
    stepStages.clear();
    if (fluid)
      stepStages.push_back(FluidExchange);
    stepStages.push_back(KickDrift);
    stepStages.push_back(NeighbourUpdate);
    if (contact.hasPairs())
      stepStages.push_back(PairContacts);
    if (contact.hasWalls())
      stepStages.push_back(WallContacts);
    stepStages.push_back(Kick);
  }

  void runTimed(Stage stage) {
    const double start = clock.wallSeconds();
    (this->*stageInfo(stage).run)();
    stageSeconds[stage] += clock.wallSeconds() - start;
  }

  void step() {
    double lap = clock.wallSeconds();
    for (const Stage stage : stepStages) {
      (this->*stageInfo(stage).run)();
      const double now = clock.wallSeconds();
      stageSeconds[stage] += now - lap;
      lap = now;
    }
    time += dt;
    ++steps;
    ++version;
    contact.checkOverlap(store, neighbours, steps, options.maxOverlapFraction);
  }

  // Stages.
  void exchangeWithFluid() {
    if (fluidCounter % fluidEvery == 0) {
      refreshCache();
      previousExternalForce = store.externalForce;
      previousExternalTorque = store.externalTorque;
      ParticleStateView view{cx, cv, cw, cr, time, cm};
      fluid->exchange(view, store.externalForce, store.externalTorque);
      // The new force already acts in this step's first half kick (force holds the old one).
      for (std::size_t i = 0; i < store.size(); ++i) {
        const std::uint32_t s = store.sceneIndex[i];
        store.force[i] += store.externalForce[s] - previousExternalForce[s];
        store.torque[i] += store.externalTorque[s] - previousExternalTorque[s];
      }
    }
    ++fluidCounter;
  }
  void kickDrift() {
    neighbours.noteDisplacement(integrator.kickDrift(store, neighbours.positionsAtBuild(), steps));
  }
  void updateNeighbours() {
    if (!neighbours.rebuildDue())
      return;
    // Body forces were just written into force/torque; they travel with the particles through the sort.
    neighbours.rebuild(store, contact.hasPairs());
    if (contact.hasPairs())
      contact.adoptList(neighbours, store);
    ++version;
  }
  void pairContacts() { contact.pairForces(store, neighbours); }
  void wallContacts() { contact.wallForces(store); }
  void kick() { integrator.kick(store); }

  void enableExternalLoads() {
    if (store.hasExternalLoads())
      return;
    store.enableExternalLoads();
    integrator.chooseBodyForces(true);
  }

  void refreshCache() const {
    if (cacheStamp == version)
      return;
    const std::size_t n = store.size();
    cx.resize(n);
    cv.resize(n);
    cw.resize(n);
    cf.resize(n);
    ct.resize(n);
    cr.resize(n);
    cm.resize(n);
    cmat.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t s = store.sceneIndex[i];
      Vec3 p = store.position[i];
      neighbours.box().wrap(p);
      cx[s] = p;
      cv[s] = store.velocity[i];
      cw[s] = store.angularVelocity[i];
      cf[s] = store.force[i];
      ct[s] = store.torque[i];
      cr[s] = store.radius[i];
      cm[s] = store.mass[i];
      cmat[s] = store.material[i];
    }
    cacheStamp = version;
  }
};

const Simulation::Impl::StageInfo& Simulation::Impl::stageInfo(Stage stage) {
  static constexpr StageInfo table[kStages] = {
      {"fluid_exchange", "fluid", &Impl::exchangeWithFluid},
      {"kick_drift", "integration", &Impl::kickDrift},
      {"neighbour_update", "neighbour_search", &Impl::updateNeighbours},
      {"pair_contacts", "contact", &Impl::pairContacts},
      {"wall_contacts", "walls", &Impl::wallContacts},
      {"kick", "integration", &Impl::kick},
  };
  return table[stage];
}

// --- public interface ---

Simulation::Simulation(const Scene& scene, const SimulationOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::step() {
  impl_->step();
}

void Simulation::runFor(double seconds, const std::function<void(const Simulation&)>& onOutput,
                        double outputInterval) {
  const double dt = impl_->dt;
  const std::size_t total = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(seconds / dt)));
  const std::size_t every =
      outputInterval > 0.0
          ? std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(outputInterval / dt)))
          : 0;
  for (std::size_t s = 1; s <= total; ++s) {
    impl_->step();
    if (onOutput && ((every > 0 && s % every == 0) || s == total))
      onOutput(*this);
  }
}

void Simulation::run(const std::function<void(const Simulation&)>& onOutput) {
  runFor(impl_->scene.run.duration, onOutput, impl_->scene.run.outputInterval);
}

double Simulation::time() const {
  return impl_->time;
}
double Simulation::timeStep() const {
  return impl_->dt;
}
std::size_t Simulation::stepCount() const {
  return impl_->steps;
}
std::size_t Simulation::size() const {
  return impl_->store.size();
}

std::span<const Vec3> Simulation::positions() const {
  impl_->refreshCache();
  return impl_->cx;
}
std::span<const Vec3> Simulation::velocities() const {
  impl_->refreshCache();
  return impl_->cv;
}
std::span<const Vec3> Simulation::angularVelocities() const {
  impl_->refreshCache();
  return impl_->cw;
}
std::span<const double> Simulation::radii() const {
  impl_->refreshCache();
  return impl_->cr;
}
std::span<const double> Simulation::masses() const {
  impl_->refreshCache();
  return impl_->cm;
}
std::span<const Vec3> Simulation::forces() const {
  impl_->refreshCache();
  return impl_->cf;
}
std::span<const Vec3> Simulation::torques() const {
  impl_->refreshCache();
  return impl_->ct;
}
std::span<const int> Simulation::materials() const {
  impl_->refreshCache();
  return impl_->cmat;
}

ParticleStateView Simulation::stateView() const {
  impl_->refreshCache();
  return ParticleStateView{impl_->cx, impl_->cv, impl_->cw, impl_->cr, impl_->time, impl_->cm};
}

Packing Simulation::packing() const {
  impl_->refreshCache();
  Packing p;
  p.box = impl_->scene.domain.box;
  p.periodic = impl_->neighbours.box().periodic;
  p.centre = impl_->cx;
  p.radius = impl_->cr;
  return p;
}

std::span<Vec3> Simulation::externalForce() {
  impl_->enableExternalLoads();
  return impl_->store.externalForce;
}

std::span<Vec3> Simulation::externalTorque() {
  impl_->enableExternalLoads();
  return impl_->store.externalTorque;
}

void Simulation::setFluidModel(std::unique_ptr<FluidModel> model) {
  if (model) {
    const double ratio = model->fluidTimeStep() / impl_->dt;
    DEM_VERIFY(ratio > 0.0 && std::isfinite(ratio),
               "setFluidModel: fluid model '" << model->name()
                                              << "' reports a non-positive or non-finite fluidTimeStep()");
    impl_->fluidEvery = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(ratio)));
    impl_->enableExternalLoads();
  }
  impl_->fluid = std::move(model);
  impl_->fluidCounter = 0;
  impl_->composeStep();
}

const FluidModel* Simulation::fluidModel() const {
  return impl_->fluid.get();
}

std::vector<std::string> Simulation::activeEffects() const {
  return impl_->scene.effects.names();
}

std::vector<std::pair<std::string, double>> Simulation::effectWallSeconds() const {
  std::vector<std::pair<std::string, double>> out{
      {"neighbour_search", 0.0}, {"contact", 0.0}, {"walls", 0.0}, {"integration", 0.0}};
  if (impl_->fluid)
    out.emplace_back("fluid", 0.0);
  for (std::size_t s = 0; s < Impl::kStages; ++s) {
    const Impl::StageInfo& info = Impl::stageInfo(static_cast<Impl::Stage>(s));
    for (auto& [key, seconds] : out)
      if (key == info.effectKey)
        seconds += impl_->stageSeconds[s];
  }
  if (impl_->fluid)
    for (auto& [name, s] : impl_->fluid->componentWallSeconds())
      out.emplace_back("fluid:" + name, s);
  return out;
}

std::vector<std::pair<std::string, double>> Simulation::stageWallSeconds() const {
  std::vector<std::pair<std::string, double>> out;
  for (const Impl::Stage stage : impl_->stepStages)
    out.emplace_back(Impl::stageInfo(stage).name, impl_->stageSeconds[stage]);
  return out;
}

double Simulation::kineticEnergy() const {
  return impl_->store.kineticEnergy();
}

double Simulation::elasticEnergy() const {
  return impl_->contact.elasticEnergy(impl_->store, impl_->neighbours);
}

std::vector<ContactView> Simulation::contacts() const {
  return impl_->contact.contacts(impl_->store, impl_->neighbours);
}

std::size_t Simulation::contactCount() const {
  return impl_->contact.contactCount();
}
double Simulation::maxOverlapFraction() const {
  return impl_->contact.maxOverlapFraction();
}
std::size_t Simulation::neighbourListBuilds() const {
  return impl_->neighbours.builds();
}

} // namespace dem
