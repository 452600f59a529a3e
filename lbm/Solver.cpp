// Solver: see Solver.hpp for the design and the order of one step.
#include "lbm/Solver.hpp"

#include "dem/Stopwatch.hpp"
#include "lbm/Halo.hpp"
#include "lbm/RegularisedCollision.hpp"
#include "lbm/Storage.hpp"
#include "lbm/SurfaceBounce.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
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

inline double equilibrium(int i, double rho, const dem::Vec3& u) {
  const double cu = cx[i] * u.x + cy[i] * u.y + cz[i] * u.z;
  return w[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * dem::norm2(u));
}

// Adds a force and a torque to a particle's six accumulators (fx, fy, fz, tx, ty, tz).
inline void addForceAndTorque(double* a, const dem::Vec3& f, const dem::Vec3& t) {
  a[0] += f.x;
  a[1] += f.y;
  a[2] += f.z;
  a[3] += t.x;
  a[4] += t.y;
  a[5] += t.z;
}

dem::Vec3 velocityVector(int i) {
  return {double(cx[i]), double(cy[i]), double(cz[i])};
}

template <class Real_T, template <class> class Coll_T, template <class> class Storage_T>
class SolverImpl final : public Solver {
  using Slot = typename Storage_T<Real_T>::Slot; // *slot: P(c, i) as Real_T (Storage.hpp)
  using CSlot = typename Storage_T<Real_T>::CSlot;

public:
  explicit SolverImpl(const SolverConfig& config)
      : Solver(config), f_(shape_), coll_(Coll_T<Real_T>::fromTau(config.tau, config.magic)) {}

  void initialise(const std::function<CellState(int, int, int)>& field) override {
    for (int z = 0; z < shape_.nz; ++z)
      for (int y = 0; y < shape_.ny; ++y)
        for (int x = 0; x < shape_.nx; ++x) {
          const CellState s = field(x, y, z);
          Slot p[Q];
          f_.cellSlots(shape_.index(x, y, z), p);
          for (int i = 0; i < Q; ++i)
            *p[i] = Real_T(equilibrium(i, s.density, s.velocity));
        }
  }

  double pendingMass() const override {
    double m = 0.0;
    for (double v : pendingMass_)
      m += v;
    return m;
  }
  double bounceBackMassShift() const override { return bounceMassShift_; }

  void mapParticles() override {
    force_.assign(spheres_.size(), dem::Vec3{});
    torque_.assign(spheres_.size(), dem::Vec3{});
    remap(false); // a new geometry, not a motion: no ledger (Solver.hpp)
  }

  void step() override {
    force_.assign(spheres_.size(), dem::Vec3{});
    torque_.assign(spheres_.size(), dem::Vec3{});
    wallForce_ = {};
    dem::Stopwatch stage(dem::Stopwatch::Clocks::Wall);
    profile_.start();
    if (comm_) {
      if (remapEachStep_)
        throw std::logic_error("lbm: moving particles are not decomposed into slabs (issue 13)");
      exchangeHalo();
      haloSeconds_ += stage.lapSeconds();
      profile_.lap(Stage::Halo);
    }
    if (remapEachStep_)
      remap(true);
    mappingSeconds_ += stage.lapSeconds();
    if (geometry_.surfaceLinksValid()) {
      bounceBackSurface();
    } else {
      bounceBack(geometry_.particleLinks(), true);
      profile_.lap(Stage::BounceParticles);
    }
    bounceBack(geometry_.wallLinks(), false);
    if (comm_ && sumForcesEachStep_)
      sumForcesOverRanks();
    bounceSeconds_ += stage.lapSeconds();
    profile_.lap(Stage::BounceWalls);
    if (forced_) {
      const UniformForce<Real_T> g{Real_T(bodyForce_.x), Real_T(bodyForce_.y), Real_T(bodyForce_.z)};
      f_.sweep(config_.kernel, coll_, g, buffers_);
    } else {
      f_.sweep(config_.kernel, coll_, NoForce{}, buffers_);
    }
    sweepSeconds_ += stage.lapSeconds();
    profile_.lap(Stage::Sweep);
    for (const OpenPlane& p : openPlanes_)
      applyOpenPlane(p);
    ++steps_;
    openSeconds_ += stage.lapSeconds();
    profile_.lap(Stage::Open);
  }

  CellState cell(int x, int y, int z) const override { return stateOf(shape_.index(x, y, z)); }

  // Sums and updates over the fluid cells walk the flat cell index (row padding is never fluid).
  double fluidMass() const override {
    double m = 0.0;
    const auto& own = geometry_.owners();
    const long long c0 = ownedCellBegin(), n = ownedCellEnd();
#pragma omp parallel for reduction(+ : m) schedule(static) if (shape_.cells >= parallelCells)
    for (long long c = c0; c < n; ++c)
      if (own[c] == Geometry::Fluid) {
        CSlot p[Q];
        f_.cellSlots(c, p);
        for (int i = 0; i < Q; ++i)
          m += double(*p[i]);
      }
    return m;
  }

  dem::Vec3 fluidMomentum() const override {
    double jx = 0, jy = 0, jz = 0;
    const auto& own = geometry_.owners();
    const long long c0 = ownedCellBegin(), n = ownedCellEnd();
#pragma omp parallel for reduction(+ : jx, jy, jz) schedule(static) if (shape_.cells >= parallelCells)
    for (long long c = c0; c < n; ++c) {
      if (own[c] != Geometry::Fluid)
        continue;
      const CellState s = stateOf(c);
      jx += s.density * s.velocity.x;
      jy += s.density * s.velocity.y;
      jz += s.density * s.velocity.z;
    }
    return {jx, jy, jz};
  }

  double maxSpeed() const override {
    double m = 0.0;
    const auto& own = geometry_.owners();
    const long long c0 = ownedCellBegin(), n = ownedCellEnd();
#pragma omp parallel for reduction(max : m) schedule(static) if (shape_.cells >= parallelCells)
    for (long long c = c0; c < n; ++c)
      if (own[c] == Geometry::Fluid)
        m = std::max(m, dem::norm(stateOf(c).velocity));
    return m;
  }

  void checkHealth(double limit) const override {
    const auto& own = geometry_.owners();
    for (int z = zBegin_; z < zEnd_; ++z)
      for (int y = 0; y < shape_.ny; ++y)
        for (int x = 0; x < shape_.nx; ++x) {
          const std::size_t c = shape_.index(x, y, z);
          if (own[c] != Geometry::Fluid)
            continue;
          const CellState s = stateOf(c);
          const double u = dem::norm(s.velocity);
          if (std::isfinite(s.density) && s.density > 0.0 && std::isfinite(u) && u <= limit)
            continue;
          std::ostringstream m;
          m << "lbm: the run diverged at step " << steps_ << ", cell (" << x << ", " << y << ", " << z
            << "): density " << s.density << ", |u| = " << u << " lu (Mach " << u / std::sqrt(cs2)
            << ", limit |u| = " << limit << ")" << linksOf(c) << ". Likely fix: ";
          if (!std::isfinite(u) || !std::isfinite(s.density))
            m << "raise tau (now " << config_.tau << ") or the resolution, or lower the driving velocity";
          else
            m << "lower the flow velocity (Mach > 0.1 breaks the incompressible limit), or raise tau (now "
              << config_.tau << ") so the same SI flow runs at a smaller lattice velocity";
          throw DivergenceError(m.str());
        }
  }

private:
  long long ownedCellBegin() const {
    return static_cast<long long>(shape_.index(0, 0, zBegin_));
  }
  long long ownedCellEnd() const {
    return static_cast<long long>(shape_.index(0, 0, zEnd_));
  }

  // The halo exchange of Decomposition.hpp (lbm/Halo.hpp).
  void exchangeHalo() {
    exchangeSlabHalos(f_, shape_, *comm_, commPeriodic_, halo_);
  }

  // For a divergence message: the particle links of fluid cell c (owner, direction, q) and the
  // owners' lattice speeds, or that the cell has none.
  std::string linksOf(std::size_t c) const {
    std::ostringstream m;
    int n = 0;
    for (const Link& l : geometry_.particleLinks()) {
      if (l.fluid != c || n >= 6)
        continue;
      m << (n++ == 0 ? "; its particle links: " : ", ") << "particle " << l.owner << " dir " << int(l.dir)
        << " q " << l.q;
      if (l.owner >= 0 && static_cast<std::size_t>(l.owner) < spheres_.size())
        m << " (|v| " << dem::norm(spheres_[l.owner].velocity) << " lu)";
    }
    return n == 0 ? std::string("; no particle links") : m.str();
  }

  CellState stateOf(std::size_t c) const {
    double rho = 0, jx = 0, jy = 0, jz = 0;
    CSlot p[Q];
    f_.cellSlots(c, p);
    for (int i = 0; i < Q; ++i) {
      const double f = double(*p[i]);
      rho += f;
      jx += cx[i] * f;
      jy += cy[i] * f;
      jz += cz[i] * f;
    }
    // Post-collision populations carry the full Guo force; the physical momentum has half.
    jx -= 0.5 * bodyForce_.x;
    jy -= 0.5 * bodyForce_.y;
    jz -= 0.5 * bodyForce_.z;
    return {rho, {jx / rho, jy / rho, jz / rho}};
  }

  dem::Vec3 wallVelocity(std::int32_t p, const dem::Vec3& arm) const {
    const LatticeSphere& s = spheres_[p];
    return s.velocity + dem::cross(s.angularVelocity, arm);
  }

  void remap(bool motion) {
    if (config_.mapping == MappingScheme::Surface && motion)
      geometry_.trackParticles(spheres_, config_.boundaryLaw);
    else if (config_.mapping == MappingScheme::Surface)
      geometry_.mapSurfaceInFull(spheres_, config_.boundaryLaw);
    else if (config_.mapping == MappingScheme::Shell)
      geometry_.updateParticles(spheres_, config_.boundaryLaw);
    else
      geometry_.mapParticles(spheres_, config_.boundaryLaw);
    if (motion)
      profile_.lap(Stage::Geometry);
    // Covered: the node's fluid momentum goes to the particle (Aidun, Lu and Ding 1998), and its
    // mass to the particle's ledger (pendingMass_), to be given back where the particle uncovers.
    const std::size_t np = spheres_.size();
    pendingMass_.resize(np, 0.0);
    for (const Geometry::Change& ch : geometry_.covered()) {
      const CellState s = stateOf(ch.cell);
      const dem::Vec3 j = s.velocity * s.density;
      force_[ch.particle] += j;
      torque_[ch.particle] += dem::cross(ch.arm, j);
      if (motion)
        pendingMass_[ch.particle] += s.density;
    }
    // Uncovered: refill with f_eq(rho, wall velocity), rho the mean density of the old fluid
    // neighbours plus the particle's ledger share, and take that momentum from the particle
    // (docs/lbm.md, 'Mass': the mass a particle covered at its front comes back at its rear).
    const auto& unc = geometry_.uncovered();
    std::vector<std::uint32_t> fresh;
    fresh.reserve(unc.size());
    for (const auto& ch : unc)
      fresh.push_back(ch.cell);
    std::sort(fresh.begin(), fresh.end());
    std::vector<double> rhoMean(unc.size(), 1.0);
    std::vector<double> refilled(np, 0.0), count(np, 0.0);
    const auto owned = [&](std::int32_t p) { return p >= 0 && static_cast<std::size_t>(p) < np; };
    for (std::size_t k = 0; k < unc.size(); ++k) {
      const std::uint32_t c = unc[k].cell;
      const int x = static_cast<int>(c % shape_.sx);
      const int y = static_cast<int>((c / shape_.sx) % shape_.ny);
      const int z = static_cast<int>(c / (static_cast<std::size_t>(shape_.sx) * shape_.ny));
      double sum = 0.0;
      int n = 0;
      for (int i = 1; i < Q; ++i) {
        std::uint32_t nb;
        if (!geometry_.neighbour(x, y, z, i, nb) || geometry_.owner(nb) != Geometry::Fluid ||
            std::binary_search(fresh.begin(), fresh.end(), nb))
          continue;
        sum += stateOf(nb).density;
        ++n;
      }
      if (n > 0)
        rhoMean[k] = sum / n;
      if (owned(unc[k].particle)) {
        refilled[unc[k].particle] += rhoMean[k];
        count[unc[k].particle] += 1.0;
      }
    }
    // Share of the ledger per refilled node, limited to refillShareLimit in density so that a
    // large debt is paid over several steps instead of as a pressure spike.
    std::vector<double> share(np, 0.0);
    for (std::size_t p = 0; p < np; ++p) {
      if (count[p] == 0.0 || !motion)
        continue;
      share[p] = std::clamp((pendingMass_[p] - refilled[p]) / count[p], -refillShareLimit, refillShareLimit);
      pendingMass_[p] -= refilled[p] + share[p] * count[p];
    }
    for (std::size_t k = 0; k < unc.size(); ++k) {
      const auto& ch = unc[k];
      dem::Vec3 u;
      double rho = rhoMean[k];
      if (owned(ch.particle)) {
        u = wallVelocity(ch.particle, ch.arm);
        rho += share[ch.particle];
      }
      Slot slot[Q];
      f_.cellSlots(ch.cell, slot);
      for (int i = 0; i < Q; ++i)
        *slot[i] = Real_T(equilibrium(i, rho, u));
      if (owned(ch.particle)) {
        const dem::Vec3 j = u * rho;
        force_[ch.particle] -= j;
        torque_[ch.particle] -= dem::cross(ch.arm, j);
      }
    }
    if (motion) {
      profile_.lap(Stage::CoverRefill);
      spreadLedger();
      profile_.lap(Stage::Ledger);
    } else {
      pendingMass_.assign(np, 0.0);
    }
  }

  // A ledger beyond ledgerSpreadThreshold node masses (the refill share could not pay it back: the
  // covered front nodes are denser than the refilled rear ones) is spread over the fluid nodes of
  // the particle's links, w_i delta per population (mass only, no momentum), so it stays bounded.
  void spreadLedger() {
    const std::size_t np = spheres_.size();
    bool any = false;
    for (double m : pendingMass_)
      any = any || std::fabs(m) > ledgerSpreadThreshold;
    if (!any)
      return;
    if (geometry_.surfaceLinksValid()) {
      spreadLedgerSurface();
      return;
    }
    const std::vector<Link>& links = geometry_.particleLinks();
    std::vector<double> count(np, 0.0);
    for (const Link& l : links)
      count[l.owner] += 1.0;
    std::vector<double> delta(np, 0.0);
    for (std::size_t p = 0; p < np; ++p)
      if (std::fabs(pendingMass_[p]) > ledgerSpreadThreshold && count[p] > 0.0) {
        delta[p] = pendingMass_[p] / count[p];
        pendingMass_[p] = 0.0;
        ++ledgerSpreads_;
      }
    for (const Link& l : links)
      if (delta[l.owner] != 0.0) {
        Slot slot[Q];
        f_.cellSlots(l.fluid, slot);
        for (int i = 0; i < Q; ++i)
          *slot[i] += Real_T(w[i] * delta[l.owner]);
      }
  }

  // spreadLedger over the compact lists: the same mass per node, only the spheres over the
  // threshold. With fastCoupling_ a fluid node with k links to the sphere gets k delta w_i once
  // (one pass counts the links per node in linksAtNode_, the next adds and clears), not delta w_i
  // k times: k-fold fewer scattered updates of its 19 populations, the same mass to round-off.
  void spreadLedgerSurface() {
    const auto& lists = geometry_.surfaceLinks();
    if (fastCoupling_)
      linksAtNode_.resize(shape_.cells, 0);
    for (std::size_t p = 0; p < lists.size(); ++p) {
      if (!(std::fabs(pendingMass_[p]) > ledgerSpreadThreshold) || lists[p].empty())
        continue;
      const double delta = pendingMass_[p] / double(lists[p].size());
      pendingMass_[p] = 0.0;
      ++ledgerSpreads_;
      if (!fastCoupling_) {
        for (const SurfaceLink& l : lists[p])
          addToNode(l.fluid, delta);
        continue;
      }
      for (const SurfaceLink& l : lists[p]) // at most 18 links per node and sphere
        ++linksAtNode_[l.fluid];
      for (const SurfaceLink& l : lists[p]) {
        const unsigned k = linksAtNode_[l.fluid];
        if (k == 0)
          continue;
        linksAtNode_[l.fluid] = 0;
        addToNode(l.fluid, double(k) * delta);
      }
    }
  }
  void addToNode(std::uint32_t cell, double mass) {
    Slot slot[Q];
    f_.cellSlots(cell, slot);
    for (int i = 0; i < Q; ++i)
      *slot[i] += Real_T(w[i] * mass);
  }

  // Step 2 of Solver.hpp under the Surface scheme (SurfaceBounce.hpp): one sphere per thread.
  void bounceBackSurface() {
    switch (f_.linkLayout()) {
    case LinkLayout::Plain:
      return bounceSurfaceIn<LinkLayout::Plain>();
    case LinkLayout::Swapped:
      return bounceSurfaceIn<LinkLayout::Swapped>();
    case LinkLayout::Streamed:
      return bounceSurfaceIn<LinkLayout::Streamed>();
    }
  }
  template <LinkLayout L> void bounceSurfaceIn() {
    const auto& lists = geometry_.surfaceLinks();
    const long long np = static_cast<long long>(std::min(lists.size(), spheres_.size()));
    const int n[3] = {shape_.nx, shape_.ny, shape_.nz};
    const std::array<bool, 3> periodic = config_.periodic;
    const bool ladd = config_.boundaryLaw == BoundaryLaw::Ladd;
    auto* base = f_.base();
    const std::size_t ps = f_.popStride();
    exchange_.assign(static_cast<std::size_t>(np), SphereExchange{});
    const std::size_t links = geometry_.particleLinkCount();
#pragma omp parallel for schedule(dynamic, 4) if (links >= 50000)
    for (long long p = 0; p < np; ++p)
      exchange_[p] =
          bounceSphere<L, Storage_T<Real_T>::shifted>(base, ps, lists[p], spheres_[p], n, periodic, ladd);
    profile_.lap(Stage::BounceParticles);
    for (long long p = 0; p < np; ++p) {
      force_[p] += exchange_[p].force;
      torque_[p] += exchange_[p].torque;
      bounceMassShift_ += std::fabs(exchange_[p].massChange);
    }
    profile_.lap(Stage::ForceSum);
  }

  // Mass kept by the particle boundary (docs/lbm.md, 'Mass'). The bounce-back of one particle
  // changes the fluid mass by sum over its links of (b - f_i): Bouzidi's interpolation does not
  // conserve it, and the moving-wall term -6 w_i c_i.u_w sums to zero only on a closed smooth
  // surface, not on the staircase of links, while a rigid surface carries no net flux. So every
  // returning population of particle p is shifted by -delta_p = -(sum (b - f_i)) / links_p, which
  // makes each particle's bounce-back exactly mass-conserving; the shift's momentum,
  // -delta_p (c_i + u_w) per link, stays in the momentum exchange. acc holds 8 values per particle
  // (force, torque, mass change, link count) from bounceBack.
  void conserveMassPerParticle(const std::vector<Link>& links, std::vector<double>& acc) {
    const auto& own = geometry_.owners();
    const std::size_t np = spheres_.size();
    if (np == 0)
      return;
    if (comm_) { // a particle's mass change and link count over every rank's links
      std::vector<double> sums(2 * np);
      for (std::size_t p = 0; p < np; ++p) {
        sums[2 * p] = acc[8 * p + 6];
        sums[2 * p + 1] = acc[8 * p + 7];
      }
      comm_->sumOrdered(sums);
      for (std::size_t p = 0; p < np; ++p) {
        acc[8 * p + 6] = sums[2 * p];
        acc[8 * p + 7] = sums[2 * p + 1];
      }
    }
    if (links.empty())
      return;
    std::vector<double> delta(np, 0.0);
    for (std::size_t p = 0; p < np; ++p) {
      if (acc[8 * p + 7] > 0.0)
        delta[p] = acc[8 * p + 6] / acc[8 * p + 7];
      bounceMassShift_ += std::fabs(acc[8 * p + 6]);
    }
    const long long nl = static_cast<long long>(links.size());
    double* accp = acc.data();
    const std::size_t accn = 8 * np;
#pragma omp parallel for schedule(static) reduction(+ : accp[:accn]) if (nl >= 200000)
    for (long long k = 0; k < nl; ++k) {
      const Link& l = links[k];
      if (own[l.fluid] != Geometry::Fluid)
        continue;
      const double d = delta[l.owner];
      if (d == 0.0)
        continue;
      const int i = l.dir;
      auto&& slot = f_.solidOut(l);
      slot = Real_T(double(slot) - d);
      const dem::Vec3 f = -(velocityVector(i) + wallVelocity(l.owner, l.arm)) * d;
      addForceAndTorque(accp + 8 * l.owner, f, dem::cross(l.arm, f));
    }
  }

  // Step 2 of Solver.hpp: bounced populations into the solid slots, and momentum exchange.
  // Each link writes its own solid slot and reads only fluid slots, so links run in parallel;
  // forces go to per-thread accumulators (OpenMP array reduction) and are summed after.
  void bounceBack(const std::vector<Link>& links, bool particles) {
    const auto& own = geometry_.owners();
    const std::size_t np = particles ? spheres_.size() : 0;
    const long long nl = static_cast<long long>(links.size());
    std::vector<double> acc(8 * np + 3, 0.0); // per particle: force, torque, mass change, links
    double* accp = acc.data();
    const std::size_t accn = acc.size();
#pragma omp parallel for schedule(static) reduction(+ : accp[:accn]) if (nl >= 200000)
    for (long long k = 0; k < nl; ++k) {
      const Link& l = links[k];
      if (own[l.fluid] != Geometry::Fluid)
        continue; // a wall link whose fluid node a particle now covers
      const int i = l.dir;
      const dem::Vec3 c = velocityVector(i);
      dem::Vec3 uw;
      if (particles)
        uw = wallVelocity(l.owner, l.arm);
      const double fi = double(f_.fluidIn(l));
      const double moving = 6.0 * w[i] * dem::dot(c, uw); // 2 w_i rho0 c_i.u_w / cs2, rho0 = 1
      // Explicit fma (2 q is exact): the storage policies must give the same bits, which free
      // contraction of a * b + c does not promise across two instantiations of this loop.
      double b;
      const double q = l.q;
      if (q == 0.5 || (q < 0.5 && l.second == Link::noSecond)) {
        b = fi - moving;
      } else if (q < 0.5) {
        b = std::fma(2.0 * q, fi, std::fma(1.0 - 2.0 * q, double(f_.secondIn(l)), -moving));
      } else {
        const double inv = 1.0 / (2.0 * q);
        b = std::fma(inv, fi, std::fma((2.0 * q - 1.0) * inv, double(f_.fluidOpposite(l)), -(inv * moving)));
      }
      f_.solidOut(l) = Real_T(b);
      if (particles) {
        const dem::Vec3 f = (c - uw) * fi + (c + uw) * b;
        addForceAndTorque(accp + 8 * l.owner, f, dem::cross(l.arm, f));
        accp[8 * l.owner + 6] += b - fi;
        accp[8 * l.owner + 7] += 1.0;
      } else {
        const dem::Vec3 f = c * (fi + b);
        accp[0] += f.x;
        accp[1] += f.y;
        accp[2] += f.z;
      }
    }
    if (particles)
      conserveMassPerParticle(links, acc);
    if (particles) {
      for (std::size_t p = 0; p < np; ++p) {
        force_[p] += dem::Vec3{acc[8 * p], acc[8 * p + 1], acc[8 * p + 2]};
        torque_[p] += dem::Vec3{acc[8 * p + 3], acc[8 * p + 4], acc[8 * p + 5]};
      }
    } else {
      wallForce_ += dem::Vec3{acc[0], acc[1], acc[2]};
    }
  }

  void applyOpenPlane(const OpenPlane& p) {
    const int n[3] = {shape_.nx, shape_.ny, shape_.nz};
    const int a = p.axis, b = (a + 1) % 3, cAxis = (a + 2) % 3;
#pragma omp parallel for schedule(static) if (shape_.cells >= parallelCells)
    for (int v = 0; v < n[cAxis]; ++v)
      for (int u = 0; u < n[b]; ++u) {
        int q[3];
        q[a] = p.index;
        q[b] = u;
        q[cAxis] = v;
        const std::size_t cell = shape_.index(q[0], q[1], q[2]);
        q[a] = p.index + p.inwardStep;
        const std::size_t in = shape_.index(q[0], q[1], q[2]);
        if (geometry_.owner(cell) != Geometry::Open)
          continue;
        double rho = 0, jx = 0, jy = 0, jz = 0;
        Slot pIn[Q];
        f_.cellSlots(in, pIn);
        for (int i = 0; i < Q; ++i) {
          const double f = double(*pIn[i]);
          rho += f;
          jx += cx[i] * f;
          jy += cy[i] * f;
          jz += cz[i] * f;
        }
        dem::Vec3 uIn{(jx - 0.5 * bodyForce_.x) / rho, (jy - 0.5 * bodyForce_.y) / rho,
                      (jz - 0.5 * bodyForce_.z) / rho};
        if (geometry_.owner(in) != Geometry::Fluid) {
          uIn = {};
          rho = 1.0;
        }
        const double rhoB = p.kind == OpenKind::Pressure ? p.density : rho;
        const dem::Vec3 uB = p.kind == OpenKind::Pressure ? uIn : p.velocity;
        Slot p[Q];
        f_.cellSlots(cell, p);
        for (int i = 0; i < Q; ++i)
          *p[i] = Real_T(equilibrium(i, rhoB, uB));
      }
  }

  static constexpr double refillShareLimit = 0.01;     // density, per refilled node and step
  static constexpr double ledgerSpreadThreshold = 0.5; // node masses (lu)
  Storage_T<Real_T> f_; // the populations P(x, i), post-collision (Storage.hpp)
  Coll_T<Real_T> coll_;
  SweepBuffers<Real_T> buffers_;
  std::vector<double> pendingMass_; // per particle: covered mass not yet refilled (lu)
  std::vector<SphereExchange> exchange_;
  std::vector<std::uint8_t> linksAtNode_; // spreadLedgerSurface's count, zero between calls
  HaloBuffers halo_;
  double bounceMassShift_ = 0.0; // sum over steps and particles of |sum (b - f_i)| (lu)
};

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
