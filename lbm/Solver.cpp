// Solver: see Solver.hpp for the design and the order of one step; the solver itself is the class
// template SolverImpl (SolverImpl.hpp, SolverRefill.hpp), instantiated here by Solver::create.
#include "lbm/Solver.hpp"

#include "lbm/Halo.hpp"
#include "lbm/RegularisedCollision.hpp"
#include "lbm/SolverImpl.hpp"
#include "lbm/Storage.hpp"

#include <stdexcept>
#include <string>

namespace lbm {

using namespace d3q19;

TauRange stableTauRange(Collision c) {
  // BGK: nu = (tau - 1/2)/3 > 0 needs tau > 1/2; above ~2 the bounce-back wall position (and so
  // any permeability) drifts by several per cent (physics.md 5.2, 5.6). TRT with fixed Lambda
  // keeps the steady solution tau-independent; tau -> 1/2 is limited by stability at finite
  // Mach, so 0.505 is the documented floor for both.
  if (c == Collision::Bgk)
    return {0.505, 2.0};
  // Regularised: only the hydrodynamic moments survive the collision, so the floor is the one of
  // the fixed Re = 100 cell it was added for (stability case lbm_tau_0505_re100_regularised);
  // the upper bound as BGK (same single rate, same wall drift).
  if (c == Collision::Regularised)
    return {0.5005, 2.0};
  return {0.505, 5.0};
}

Solver::Solver(const SolverConfig& config)
    : config_(config),
      shape_(GridShape::make(config.nx, config.ny, config.nz,
                             config.precision == Precision::Double ? sizeof(double) : sizeof(float))),
      geometry_(shape_, config.periodic), zEnd_(config.nz) {}

void Solver::setDecomposition(const Communicator* comm, bool periodicZ, bool sumForcesEachStep) {
  if (comm && config_.mapping != MappingScheme::Full)
    throw std::invalid_argument("lbm: the slab decomposition needs the Full mapping scheme");
  if (comm && config_.nz < 4)
    throw std::invalid_argument("lbm: a slab needs at least 2 planes besides its 2 halos");
  comm_ = comm;
  commPeriodic_ = periodicZ;
  sumForcesEachStep_ = sumForcesEachStep;
  zBegin_ = comm ? 1 : 0;
  zEnd_ = comm ? config_.nz - 1 : config_.nz;
}

void Solver::sumForcesOverRanks() {
  if (comm_)
    sumParticleForces(*comm_, force_, torque_, wallForce_);
}

std::vector<std::pair<std::string, double>> Solver::componentSeconds() const {
  std::vector<std::pair<std::string, double>> s{{"mapping", mappingSeconds_},
                                                {"bounce_back", bounceSeconds_},
                                                {"collide_stream", sweepSeconds_},
                                                {"open_boundaries", openSeconds_}};
  if (comm_)
    s.emplace_back("halo_exchange", haloSeconds_);
  return s;
}

void Solver::addOpenPlane(const OpenPlane& plane) {
  openPlanes_.push_back(plane);
  const int n[3] = {shape_.nx, shape_.ny, shape_.nz};
  const int a = plane.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  for (int v = 0; v < n[c]; ++v)
    for (int u = 0; u < n[b]; ++u) {
      int p[3];
      p[a] = plane.index;
      p[b] = u;
      p[c] = v;
      geometry_.setStatic(p[0], p[1], p[2], Geometry::Open);
    }
}

namespace {

template <template <class> class Storage_T> std::unique_ptr<Solver> createWith(const SolverConfig& c) {
  const bool dbl = c.precision == Precision::Double;
  if (c.collision == Collision::Trt)
    return dbl ? std::unique_ptr<Solver>(new SolverImpl<double, TrtCollision, Storage_T>(c))
               : std::unique_ptr<Solver>(new SolverImpl<float, TrtCollision, Storage_T>(c));
  if (c.collision == Collision::Regularised)
    return dbl ? std::unique_ptr<Solver>(new SolverImpl<double, RegularisedCollision, Storage_T>(c))
               : std::unique_ptr<Solver>(new SolverImpl<float, RegularisedCollision, Storage_T>(c));
  return dbl ? std::unique_ptr<Solver>(new SolverImpl<double, BgkCollision, Storage_T>(c))
             : std::unique_ptr<Solver>(new SolverImpl<float, BgkCollision, Storage_T>(c));
}

} // namespace

std::unique_ptr<Solver> Solver::create(const SolverConfig& c) {
  const TauRange r = stableTauRange(c.collision);
  if (!(c.tau >= r.lo && c.tau <= r.hi))
    throw std::invalid_argument("lbm: tau = " + std::to_string(c.tau) + " is outside the stable range [" +
                                std::to_string(r.lo) + ", " + std::to_string(r.hi) + "] for " +
                                toString(c.collision) + "; change [lbm] tau");
  if (c.nx < 2 || c.ny < 2 || c.nz < 2)
    throw std::invalid_argument("lbm: lattice must have at least 2 cells per axis");
  if (c.collision == Collision::Trt && !(c.magic > 0.0))
    throw std::invalid_argument("lbm: TRT magic parameter must be > 0 (3/16 or 1/4 are usual)");
  if (c.precision == Precision::Single) { // float storage shifted by w_i, double arithmetic
    if (c.collision == Collision::Trt)
      return std::unique_ptr<Solver>(new SolverImpl<double, TrtCollision, ShiftedInPlaceStorage>(c));
    if (c.collision == Collision::Regularised)
      return std::unique_ptr<Solver>(new SolverImpl<double, RegularisedCollision, ShiftedInPlaceStorage>(c));
    return std::unique_ptr<Solver>(new SolverImpl<double, BgkCollision, ShiftedInPlaceStorage>(c));
  }
  return isInPlace(c.kernel) ? createWith<InPlaceStorage>(c) : createWith<TwoLatticeStorage>(c);
}

} // namespace lbm
