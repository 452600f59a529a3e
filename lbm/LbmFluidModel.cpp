// LbmFluidModel: see LbmFluidModel.hpp.
#include "lbm/LbmFluidModel.hpp"

#include "lbm/FieldSample.hpp"
#include "lbm/Lattice.hpp"
#include "lbm/Lubrication.hpp"
#include "lbm/Solver.hpp"
#include "lbm/Units.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace lbm {

LbmFluidModel::LbmFluidModel(const LbmFluidConfig& c, std::ostream* log) : config_(c) {
  if (!(c.density > 0.0) || !(c.viscosity > 0.0))
    throw std::invalid_argument("lbm: fluid density and viscosity must be > 0");
  if (!(c.maxMassChange > 0.0))
    throw std::invalid_argument("lbm: max_mass_change must be > 0");
  if (!(c.maxLatticeSpeed > 0.0) || !(c.healthEvery > 0))
    throw std::invalid_argument("lbm: the health check needs maxLatticeSpeed > 0 and healthEvery > 0");
  const Lattice lattice = makeLattice(c.box, c.periodic, c.diameter, c.options.resolution, c.resolutionKey);
  const double dx = lattice.dx;
  const std::array<int, 3>& cells = lattice.cells;
  for (int a = 0; a < 3; ++a) {
    cells_[a] = cells[a];
    offset_[a] = lattice.offset[a];
  }
  units_ = std::make_unique<Units>(dx, c.options.tau, c.viscosity / c.density, c.density);
  if (log)
    *log << units_->describe(c.diameter, c.expectedSpeed, c.viscosity / c.density) << " ("
         << toString(c.options.collision) << ", " << toString(c.options.boundaryLaw) << ", "
         << toString(c.options.precision) << ", lattice " << cells[0] << " x " << cells[1] << " x "
         << cells[2] << ")\n";
  units_->checkStability(c.options.collision, c.expectedSpeed,
                         c.tauKey + ", " + c.resolutionKey + " or " + c.speedKey);

  SolverConfig cfg;
  cfg.nx = cells[0];
  cfg.ny = cells[1];
  cfg.nz = cells[2];
  cfg.periodic = c.periodic;
  cfg.collision = c.options.collision;
  cfg.precision = c.options.precision;
  cfg.boundaryLaw = c.options.boundaryLaw;
  cfg.tau = c.options.tau;
  cfg.magic = c.options.magic;
  solver_ = Solver::create(cfg);
  for (int a = 0; a < 3; ++a) {
    if (c.periodic[a])
      continue;
    for (int z = 0; z < cells[2]; ++z)
      for (int y = 0; y < cells[1]; ++y)
        for (int x = 0; x < cells[0]; ++x) {
          const int k = a == 0 ? x : (a == 1 ? y : z);
          if (k == 0 || k == cells[a] - 1)
            solver_->geometry().setStatic(x, y, z, Geometry::Wall);
        }
  }
  solver_->geometry().buildWallLinks();
  dem::Vec3 g;
  for (int a = 0; a < 3; ++a)
    g[a] = units_->forceDensityToLattice(c.bodyForce[a]);
  solver_->setBodyForce(g);
  solver_->initialise([](int, int, int) { return CellState{1.0, {}}; });
  solver_->setRemapEachStep(true);
}

LbmFluidModel::~LbmFluidModel() = default;

double LbmFluidModel::fluidTimeStep() const {
  return units_->dt();
}

void LbmFluidModel::exchange(const dem::ParticleStateView& state, std::span<dem::Vec3> force,
                             std::span<dem::Vec3> torque) {
  const std::size_t n = state.position.size();
  std::vector<LatticeSphere> spheres(n);
  const double toLu = 1.0 / units_->velocityToSi(1.0);
  for (std::size_t p = 0; p < n; ++p) {
    for (int a = 0; a < 3; ++a)
      spheres[p].centre[a] = units_->lengthToLattice(state.position[p][a] - config_.box.lo[a]) - offset_[a];
    spheres[p].radius = units_->lengthToLattice(state.radius[p]);
    spheres[p].velocity = state.velocity[p] * toLu;
    spheres[p].angularVelocity = state.angularVelocity[p] * units_->dt();
  }
  std::vector<LubricationSphere> lubricated;
  if (config_.lubrication) {
    const double massToLu = 1.0 / (config_.density * std::pow(units_->dx(), 3));
    lubricated.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      lubricated[p].centre = spheres[p].centre;
      lubricated[p].radius = spheres[p].radius;
      lubricated[p].velocity = spheres[p].velocity;
      lubricated[p].angularVelocity = spheres[p].angularVelocity;
      lubricated[p].mass = p < state.mass.size() ? state.mass[p] * massToLu : 0.0;
    }
  }
  if (steps_ == 0 && config_.developFlowMaxSteps > 0) {
    std::vector<LatticeSphere> atRest = spheres;
    for (LatticeSphere& s : atRest)
      s.velocity = s.angularVelocity = {};
    developFlow(std::move(atRest), state.time);
  }
  solver_->setParticles(std::move(spheres));
  if (steps_ == 0) {
    solver_->mapParticles(); // the initial covering is not a force
    referenceMass_ = solver_->fluidMass();
  }
  solver_->step();
  ++steps_;
  if (steps_ % config_.healthEvery == 0) {
    checkMass(state.time);
    try {
      solver_->checkHealth(config_.maxLatticeSpeed);
    } catch (const DivergenceError& e) {
      std::ostringstream m;
      m << e.what() << " [coupled DEM-LBM, t = " << state.time << " s" << resolutionHint() << "]";
      throw DivergenceError(m.str());
    }
    maxMachSeen_ = std::max(maxMachSeen_, Units::mach(solver_->maxSpeed()));
  }
  const auto& f = solver_->particleForce();
  const auto& t = solver_->particleTorque();
  const bool average = config_.averageForceOverTwoSteps;
  if (average && previousForce_.size() != n) {
    previousForce_ = f; // first step: nothing to average with
    previousTorque_ = t;
  }
  std::vector<dem::Vec3> lubForce(config_.lubrication ? n : 0), lubTorque(config_.lubrication ? n : 0);
  if (config_.lubrication) {
    LubricationConfig lc;
    lc.normalCutoff = config_.lubricationNormalCutoff;
    lc.tangentialCutoff = config_.lubricationTangentialCutoff;
    lc.minGapFraction = config_.lubricationMinGap;
    lc.viscosity = units_->latticeViscosity();
    lc.cells = {cells_[0], cells_[1], cells_[2]};
    lc.periodic = config_.periodic;
    const LubricationStats st = addLubrication(lubricated, lc, lubForce, lubTorque);
    lubricationPairsMax_ = std::max(lubricationPairsMax_, st.pairs);
    lubricationPairSteps_ += st.pairs;
    lubricationMinGap_ = std::min(lubricationMinGap_, st.minGap);
  }
  for (std::size_t p = 0; p < n; ++p) {
    dem::Vec3 fl = f[p], tl = t[p];
    if (average) {
      fl = 0.5 * (f[p] + previousForce_[p]);
      tl = 0.5 * (t[p] + previousTorque_[p]);
      previousForce_[p] = f[p];
      previousTorque_[p] = t[p];
    }
    if (config_.lubrication) {
      fl += lubForce[p];
      tl += lubTorque[p];
      lubricationForceAbs_ += dem::norm(lubForce[p]);
      hydroForceAbs_ += dem::norm(fl);
    }
    force[p] = fl * units_->forceToSi(1.0);
    torque[p] = tl * units_->torqueToSi(1.0);
    if (config_.addGradientForce) {
      const double r = state.radius[p];
      force[p] += config_.bodyForce * (4.0 / 3.0 * M_PI * r * r * r);
    }
  }
}

void LbmFluidModel::checkMass(double time) {
  const double change = solver_->fluidMass() / referenceMass_ - 1.0;
  maxMassChangeSeen_ = std::max(maxMassChangeSeen_, std::fabs(change));
  if (std::fabs(change) <= config_.maxMassChange)
    return;
  std::ostringstream m;
  m << "lbm: the fluid mass changed by " << 100.0 * change << " % (limit " << 100.0 * config_.maxMassChange
    << " %) at step " << steps_ << ", t = " << time << " s; the refill ledger holds "
    << 100.0 * solver_->pendingMass() / referenceMass_
    << " % of it. Likely fix: the particles cover and uncover more lattice nodes per step than the "
       "refilling can give back (raise "
    << config_.resolutionKey << " or lower the particle speed), or the fluid is compressed (lower the flow "
    << "velocity: Mach " << maxMachSeen_ << ")";
  throw DivergenceError(m.str());
}

// Flows through packings run locally several times faster than their mean; in the periodic cell
// the runs were stable with a lattice cell Reynolds number u dx / nu of the expected speed up to
// 0.27 (Re = 1 at 8 cells per diameter) and diverged from 2.6 (Re = 10) up (README, periodic-cell).
std::string LbmFluidModel::resolutionHint() const {
  const double cellReynolds = units_->velocityToLattice(config_.expectedSpeed) / units_->latticeViscosity();
  if (!(cellReynolds > 1.0))
    return {};
  std::ostringstream m;
  m << "; the expected speed gives a lattice cell Reynolds number u dx/nu = " << cellReynolds
    << " (> 1: the pore-scale flow is under-resolved, lowering the speed does not change it); raise "
    << config_.resolutionKey;
  return m.str();
}

void LbmFluidModel::developFlow(std::vector<LatticeSphere> atRest, double time) {
  solver_->setParticles(std::move(atRest));
  solver_->mapParticles();
  solver_->setRemapEachStep(false);
  double previous = 0.0;
  const int every = 50;
  const dem::Vec3 drive = solver_->bodyForce();
  const double driveTime = config_.density * config_.expectedSpeed / dem::norm(config_.bodyForce); // s
  const long long ramp =
      config_.developFlowRampRelaxations > 0.0 && driveTime > 0.0 && std::isfinite(driveTime)
          ? std::max<long long>(1,
                                std::llround(config_.developFlowRampRelaxations * driveTime / units_->dt()))
          : std::max<long long>(1, config_.developFlowRampSteps);
  developRampSteps_ = ramp;
  const double drive2 = dem::dot(drive, drive);
  const auto balance = [&] { // sum F_MEM . G / (|G|^2 N_fluid) - 1, lattice units
    dem::Vec3 sum;
    for (const dem::Vec3& f : solver_->particleForce())
      sum += f;
    const double fluid = static_cast<double>(solver_->geometry().fluidCellCount());
    return drive2 > 0.0 ? dem::dot(sum, drive) / (drive2 * fluid) - 1.0 : 0.0;
  };
  double lastBalance = 0.0;
  for (long long k = 1; k <= config_.developFlowMaxSteps; ++k) {
    solver_->setBodyForce(drive * std::min(1.0, static_cast<double>(k) / static_cast<double>(ramp)));
    solver_->step();
    ++developSteps_;
    const double b = balance();
    developForceBalance_ = 0.5 * (b + lastBalance); // the two-step mean (period-2 modes, header)
    lastBalance = b;
    if (k % every != 0)
      continue;
    try {
      solver_->checkHealth(config_.maxLatticeSpeed);
    } catch (const DivergenceError& e) {
      std::ostringstream m;
      m << e.what() << " [developing the flow through the initial packing at rest, t = " << time << " s"
        << resolutionHint() << "]";
      throw DivergenceError(m.str());
    }
    const double u = dem::norm(solver_->fluidMomentum()) / solver_->fluidMass();
    if (k > ramp && std::fabs(u - previous) <= config_.developFlowTolerance * std::fabs(u)) {
      developConverged_ = true;
      break;
    }
    previous = u;
  }
  developMeanSpeed_ = dem::norm(meanFluidVelocity());
  solver_->setBodyForce(drive);
  solver_->setRemapEachStep(true);
}

std::vector<std::pair<std::string, double>> LbmFluidModel::componentWallSeconds() const {
  return solver_->componentSeconds();
}

dem::Vec3 LbmFluidModel::fluidMomentum() const {
  const double scale = config_.density * std::pow(units_->dx(), 3) * units_->velocityToSi(1.0);
  return solver_->fluidMomentum() * scale;
}

double LbmFluidModel::fluidMass() const {
  return solver_->fluidMass() * config_.density * std::pow(units_->dx(), 3);
}

} // namespace lbm

namespace lbm {

dem::Vec3 LbmFluidModel::meanFluidVelocity() const {
  return solver_->fluidMomentum() * (units_->velocityToSi(1.0) / solver_->fluidMass());
}

std::vector<std::pair<std::string, double>> LbmFluidModel::diagnostics() const {
  return {{"tau", config_.options.tau},
          {"cells_per_diameter", config_.diameter / units_->dx()},
          {"nx", static_cast<double>(cells_[0])},
          {"ny", static_cast<double>(cells_[1])},
          {"nz", static_cast<double>(cells_[2])},
          {"lbm_steps", static_cast<double>(steps_)},
          {"dt_s", units_->dt()},
          {"mach_max_sampled", maxMachSeen_},
          {"particle_links", static_cast<double>(solver_->geometry().particleLinkCount())},
          {"mean_fluid_density_change",
           solver_->fluidMass() / static_cast<double>(solver_->geometry().fluidCellCount()) - 1.0},
          {"mass_change_fraction", referenceMass_ > 0.0 ? solver_->fluidMass() / referenceMass_ - 1.0 : 0.0},
          {"mass_change_max_fraction", maxMassChangeSeen_},
          {"mass_ledger_fraction", referenceMass_ > 0.0 ? solver_->pendingMass() / referenceMass_ : 0.0},
          {"bounce_back_mass_shift_fraction",
           referenceMass_ > 0.0 ? solver_->bounceBackMassShift() / referenceMass_ : 0.0},
          {"develop_flow_steps", static_cast<double>(developSteps_)},
          {"develop_flow_converged", developConverged_ ? 1.0 : 0.0},
          {"develop_flow_ramp_steps", static_cast<double>(developRampSteps_)},
          {"develop_flow_force_balance", developForceBalance_},
          {"develop_flow_mean_speed_m_s", developMeanSpeed_},
          {"lubrication_pairs_max", static_cast<double>(lubricationPairsMax_)},
          {"lubrication_pairs_mean", steps_ > 0 ? static_cast<double>(lubricationPairSteps_) / steps_ : 0.0},
          {"lubrication_min_gap_lu", lubricationMinGap_ < 1e29 ? lubricationMinGap_ : -1.0},
          {"lubrication_force_share", hydroForceAbs_ > 0.0 ? lubricationForceAbs_ / hydroForceAbs_ : 0.0}};
}

FieldSample LbmFluidModel::fieldSample(int stride) const {
  Lattice lattice;
  lattice.dx = units_->dx();
  for (int a = 0; a < 3; ++a) {
    lattice.cells[a] = cells_[a];
    lattice.offset[a] = offset_[a];
  }
  return sampleFields(*solver_, lattice, *units_, config_.box.lo, stride);
}

} // namespace lbm
