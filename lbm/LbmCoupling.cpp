// LbmCoupling.cpp: the coupled DEM-LBM exchange (design in LbmCoupling.hpp).
#include "lbm/LbmCoupling.hpp"

#include "lbm/Solver.hpp"
#include "lbm/Units.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lbm {
namespace {

double cellSize(const LbmCouplingOptions& o) {
  if (!(o.diameter > 0.0) || !(o.resolution > 2.0))
    throw std::invalid_argument("LbmCoupling: diameter must be > 0 and resolution (cells per diameter) > 2");
  const double lx = o.box.size().x;
  if (!(lx > 0.0))
    throw std::invalid_argument("LbmCoupling: the box must have a positive size");
  return lx / std::max(1.0, std::round(lx * o.resolution / o.diameter));
}

} // namespace

double LbmCoupling::timeStepFor(const LbmCouplingOptions& o) {
  if (!(o.viscosity > 0.0) || !(o.density > 0.0))
    throw std::invalid_argument("LbmCoupling: viscosity and density must be > 0");
  return Units(cellSize(o), o.tau, o.viscosity / o.density, o.density).dt();
}

LbmCoupling::LbmCoupling(const LbmCouplingOptions& options) : options_(options) {
  const double dx = cellSize(options);
  units_ = std::make_unique<Units>(dx, options.tau, options.viscosity / options.density, options.density);
  const dem::Vec3 l = options.box.size();
  for (int a = 0; a < 3; ++a) {
    cells_[a] = static_cast<int>(std::lround(l[a] / dx));
    if (cells_[a] < 1 || std::abs(cells_[a] * dx - l[a]) > 1e-6 * l[a]) {
      std::ostringstream m;
      m << "LbmCoupling: box side "
        << "xyz"[a] << " = " << l[a] << " m is not a whole number of cells of " << dx
        << " m; choose the resolution so that every side is a multiple of the cell size";
      throw std::invalid_argument(m.str());
    }
  }
  SolverConfig cfg;
  cfg.nx = cells_[0];
  cfg.ny = cells_[1];
  cfg.nz = cells_[2];
  cfg.periodic = {true, true, true};
  cfg.collision = options.collision;
  cfg.precision = options.precision;
  cfg.boundaryLaw = options.boundaryLaw;
  cfg.tau = options.tau;
  cfg.magic = options.magic;
  solver_ = Solver::create(cfg);
  solver_->geometry().buildWallLinks();
  dem::Vec3 g;
  for (int a = 0; a < 3; ++a)
    g[a] = units_->forceDensityToLattice(options.bodyForce[a]);
  solver_->setBodyForce(g);
  solver_->initialise([](int, int, int) { return CellState{1.0, {}}; });
  solver_->setRemapEachStep(true);
}

LbmCoupling::~LbmCoupling() = default;

double LbmCoupling::fluidTimeStep() const {
  return units_->dt();
}

void LbmCoupling::exchange(const dem::ParticleStateView& state, std::span<dem::Vec3> force,
                           std::span<dem::Vec3> torque) {
  const std::size_t n = state.position.size();
  const double dx = units_->dx();
  std::vector<LatticeSphere> spheres(n);
  for (std::size_t p = 0; p < n; ++p) {
    for (int a = 0; a < 3; ++a)
      spheres[p].centre[a] = (state.position[p][a] - options_.box.lo[a]) / dx - 0.5;
    spheres[p].radius = state.radius[p] / dx;
    spheres[p].velocity = state.velocity[p] * (1.0 / units_->velocityToSi(1.0));
    spheres[p].angularVelocity = state.angularVelocity[p] * units_->dt();
  }
  solver_->setParticles(std::move(spheres));
  if (steps_ == 0)
    solver_->mapParticles();
  solver_->step();
  ++steps_;
  if (steps_ % options_.healthEvery == 0) {
    try {
      solver_->checkHealth(options_.maxLatticeSpeed);
    } catch (const std::exception& e) {
      std::ostringstream m;
      m << "LbmCoupling: step " << steps_ << " (t = " << state.time << " s): " << e.what()
        << "; raise tau or the resolution, or lower the Reynolds number";
      throw DivergenceError(m.str());
    }
    maxMach_ = std::max(maxMach_, Units::mach(solver_->maxSpeed()));
  }
  const auto& f = solver_->particleForce();
  const auto& t = solver_->particleTorque();
  for (std::size_t p = 0; p < n; ++p) {
    force[p] = f[p] * units_->forceToSi(1.0);
    torque[p] = t[p] * units_->torqueToSi(1.0);
    if (options_.addGradientForce) {
      const double vp = 4.0 / 3.0 * M_PI * state.radius[p] * state.radius[p] * state.radius[p];
      force[p] += options_.bodyForce * vp;
    }
  }
}

dem::Vec3 LbmCoupling::meanFluidVelocity() const {
  const double m = solver_->fluidMass();
  const dem::Vec3 j = solver_->fluidMomentum();
  return j * (units_->velocityToSi(1.0) / m);
}

std::vector<std::pair<std::string, double>> LbmCoupling::componentWallSeconds() const {
  return solver_->componentSeconds();
}

std::vector<std::pair<std::string, double>> LbmCoupling::diagnostics() const {
  return {{"tau", options_.tau},
          {"cells_per_diameter", options_.diameter / units_->dx()},
          {"nx", static_cast<double>(cells_[0])},
          {"lbm_steps", static_cast<double>(steps_)},
          {"dt_s", units_->dt()},
          {"mach_max_sampled", maxMach_},
          {"particle_links", static_cast<double>(solver_->geometry().particleLinks().size())}};
}

} // namespace lbm
