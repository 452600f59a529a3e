// Permeability: fixed-bed permeability with the D3Q19 solver (see Permeability.hpp).
//
// Lattice layout (lbm/Lattice.hpp, n_a cells across the box on axis a): a periodic axis wraps; on a
// non-periodic axis nodes 0 and n_a + 1 are no-slip wall layers, or, on the flow axis, pressure
// planes (inlet rho_in, outlet rho_out).
// Driving is sized from a Carman-Kozeny estimate so that Re = U_s d / nu is about
// options.reynolds (Stokes regime; the result is independent of the magnitude there).
#include "lbm/Permeability.hpp"

#include "dem/Stopwatch.hpp"
#include "lbm/Decomposition.hpp"
#include "lbm/FieldSample.hpp"
#include "lbm/Lattice.hpp"
#include "lbm/Solver.hpp"
#include "lbm/Units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <span>
#include <sstream>
#include <stdexcept>

namespace lbm {

namespace {

void validate(const dem::PermeabilityProblem& p, const LbmOptions& o) {
  if (p.axis < 0 || p.axis > 2)
    throw std::invalid_argument("lbm permeability: axis must be 0, 1 or 2 (x, y, z)");
  if (!(p.viscosity > 0.0) || !(p.density > 0.0))
    throw std::invalid_argument("lbm permeability: viscosity and density must be > 0");
  if (p.packing.size() == 0)
    throw std::invalid_argument("lbm permeability: the packing has no spheres");
  if (!(o.tolerance > 0.0) || o.checkInterval < 1 || o.maxSteps < 1)
    throw std::invalid_argument("lbm permeability: tolerance must be > 0, checkInterval and maxSteps >= 1");
  if (!o.fluxControl && (!(o.reynolds > 0.0) || o.reynolds > 1.0))
    throw std::invalid_argument("lbm permeability: reynolds must be in (0, 1] (Stokes regime)");
  if (o.fluxControl && (!(o.reynolds > 0.0) || o.reynolds > 1000.0))
    throw std::invalid_argument("lbm drag: reynolds must be in (0, 1000] under flux control");
  if (o.fluxControl && (!(o.fluxTolerance > 0.0) || !p.packing.periodic[p.axis]))
    throw std::invalid_argument(
        "lbm flux control: needs a periodic flow axis (--periodic) and fluxTolerance > 0");
  for (double r : p.packing.radius)
    if (!(r > 0.0))
      throw std::invalid_argument("lbm permeability: every sphere radius must be > 0");
}

} // namespace

dem::PermeabilityResult computePermeability(const dem::PermeabilityProblem& problem,
                                            const LbmOptions& options) {
  const dem::Stopwatch stopwatch(dem::Stopwatch::Clocks::Wall);
  validate(problem, options);
  const dem::Packing& pk = problem.packing;
  const int axis = problem.axis;
  double dMean = 0.0;
  for (double r : pk.radius)
    dMean += 2.0 * r;
  dMean /= static_cast<double>(pk.size());

  const Lattice lattice = makeLattice(pk.box, pk.periodic, dMean, options.resolution, "--resolution");
  const double dx = lattice.dx;
  const std::array<int, 3>& n = lattice.interior;
  const std::array<int, 3>& cells = lattice.cells;
  const std::array<double, 3>& offset = lattice.offset;

  // Stability up front (physics.md 5.6: Mach <= 0.1, tau in the collision's stable range), as
  // LbmFluidModel does: the requested Re fixes the superficial speed U_s = Re nu / d (lu), and the
  // mean interstitial speed U_s / eps (eps from the sphere volumes, clamped like the driving
  // estimate below) is a lower bound on the peak. An open column may drive slower (its density
  // drop is capped), so this is the speed asked for, not a bound on the one reached.
  const Units units(dx, options.tau, problem.viscosity / problem.density, problem.density);
  {
    double solid = 0.0;
    for (double r : pk.radius)
      solid += 4.0 / 3.0 * M_PI * r * r * r;
    const double epsNominal = std::clamp(1.0 - solid / pk.box.volume(), 0.05, 1.0);
    const double usRequested = options.reynolds * units.latticeViscosity() / (dMean / dx);
    units.checkStability(options.collision, units.velocityToSi(usRequested / epsNominal),
                         "LbmOptions tau, resolution (--resolution) or reynolds (the driving: "
                         "U_s = Re nu / d)");
  }

  // Slab decomposition (Decomposition.hpp): this rank holds the global z planes [z0, z0 + planes)
  // as its local planes 1 .. planes and one halo plane on each side; local plane z is global plane
  // z + zOff. One rank: the whole lattice, no halo.
  const Communicator* comm = options.comm && options.comm->size() > 1 ? options.comm : nullptr;
  Slab slab{0, cells[2]};
  if (comm) {
    slab = slabOf(cells[2], comm->rank(), comm->size());
    if (slab.planes < 2)
      throw std::invalid_argument(
          "lbm permeability: " + std::to_string(comm->size()) + " ranks split the " +
          std::to_string(cells[2]) +
          " z planes into slabs of fewer than 2; use fewer ranks or raise --resolution");
    if (options.fields)
      throw std::invalid_argument("lbm permeability: --out (the views) needs one rank; run without mpirun");
  }
  const int halo = comm ? 1 : 0;
  const int zOff = slab.z0 - halo;
  const int nzLocal = slab.planes + 2 * halo;
  const int zOwnedLo = halo, zOwnedHi = nzLocal - halo; // owned local planes [lo, hi)
  const std::array<int, 3> local = {cells[0], cells[1], nzLocal};
  // Global plane of local plane z, wrapped on a periodic z (a halo across the end of a walled z
  // axis lies off the lattice: < 0 or >= cells[2]).
  auto globalZ = [&](int z) {
    const int g = z + zOff;
    return pk.periodic[2] ? (g % cells[2] + cells[2]) % cells[2] : g;
  };
  // Sums over ranks (in rank order): no-op on one rank.
  auto sumRanks = [&](std::span<double> v) {
    if (comm)
      comm->sumOrdered(v);
  };

  SolverConfig cfg;
  cfg.nx = cells[0];
  cfg.ny = cells[1];
  cfg.nz = nzLocal;
  cfg.periodic = pk.periodic;
  if (comm) {
    cfg.periodic[2] = false; // the halos stand for the neighbours (the sweep wraps in memory)
    cfg.mapping = MappingScheme::Full;
  }
  cfg.collision = options.collision;
  cfg.precision = options.precision;
  cfg.boundaryLaw = options.boundaryLaw;
  cfg.tau = options.tau;
  cfg.magic = options.magic;
  if (options.threads > 0)
    omp_set_num_threads(options.threads);
  auto solver = Solver::create(cfg);
  Geometry& geo = solver->geometry();
  if (comm) {
    geo.setZWindow({zOff, pk.periodic[2] ? cells[2] : 0, zOwnedLo, zOwnedHi});
    solver->setDecomposition(comm, pk.periodic[2], false); // the forces are read once, at the end
  }
  const bool open = !pk.periodic[axis];
  if (open) {
    OpenPlane in;
    in.axis = axis;
    in.index = 0;
    in.inwardStep = 1;
    OpenPlane out = in;
    out.index = cells[axis] - 1;
    out.inwardStep = -1;
    for (OpenPlane p : {in, out}) {
      if (axis == 2)
        p.index -= zOff; // a local plane; a halo copy of an open plane is only marked
      if (axis != 2 || (p.index >= zOwnedLo && p.index < zOwnedHi))
        solver->addOpenPlane(p);
      else if (p.index >= 0 && p.index < nzLocal)
        for (int y = 0; y < cells[1]; ++y)
          for (int x = 0; x < cells[0]; ++x)
            geo.setStatic(x, y, p.index, Geometry::Open);
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (pk.periodic[a] || a == axis)
      continue;
    for (int z = 0; z < nzLocal; ++z)
      for (int y = 0; y < cells[1]; ++y)
        for (int x = 0; x < cells[0]; ++x) {
          const int k = a == 0 ? x : (a == 1 ? y : globalZ(z));
          if (k <= 0 || k >= cells[a] - 1)
            geo.setStatic(x, y, z, Geometry::Wall);
        }
  }
  for (int z = 0; z < nzLocal; ++z) // a halo off a walled or open z axis: no cell of the problem
    if (globalZ(z) < 0 || globalZ(z) >= cells[2])
      for (int y = 0; y < cells[1]; ++y)
        for (int x = 0; x < cells[0]; ++x)
          geo.setStatic(x, y, z, Geometry::Wall);
  geo.buildWallLinks();

  std::vector<LatticeSphere> spheres(pk.size());
  for (std::size_t p = 0; p < pk.size(); ++p) {
    for (int a = 0; a < 3; ++a)
      spheres[p].centre[a] = (pk.centre[p][a] - pk.box.lo[a]) / dx - offset[a];
    spheres[p].radius = pk.radius[p] / dx;
  }
  solver->setParticles(spheres);
  const dem::Stopwatch mapStopwatch(dem::Stopwatch::Clocks::Wall);
  solver->mapParticles();
  const double mapSeconds = mapStopwatch.wallSeconds();

  // Interior (box) cells and fluid fraction.
  const int lo[3] = {pk.periodic[0] ? 0 : 1, pk.periodic[1] ? 0 : 1, pk.periodic[2] ? 0 : 1};
  const long long boxCells = static_cast<long long>(n[0]) * n[1] * n[2];
  // The owned local planes that are box planes (this rank's share of lo[2] .. lo[2] + n[2]).
  std::vector<int> boxPlanes;
  for (int z = zOwnedLo; z < zOwnedHi; ++z)
    if (globalZ(z) >= lo[2] && globalZ(z) < lo[2] + n[2])
      boxPlanes.push_back(z);
  long long fluidCells = 0, solidCells = 0;
  {
    double counts[2] = {0.0, 0.0};
    for (int z : boxPlanes)
      for (int y = lo[1]; y < lo[1] + n[1]; ++y)
        for (int x = lo[0]; x < lo[0] + n[0]; ++x) {
          const std::int32_t o = geo.owner(solver->geometry().shape().index(x, y, z));
          counts[0] += (o == Geometry::Fluid);
          counts[1] += (o >= 0);
        }
    sumRanks(counts);
    fluidCells = std::llround(counts[0]);
    solidCells = std::llround(counts[1]);
  }
  const double porosity = static_cast<double>(fluidCells) / static_cast<double>(boxCells);
  if (fluidCells == 0)
    throw std::invalid_argument(
        "lbm permeability: no fluid cell left at this resolution; raise --resolution");

  // Driving from a Carman-Kozeny estimate k ~ eps^3 d^2 / (180 (1 - eps)^2).
  const double nu = units.latticeViscosity();
  const double dLu = dMean / dx;
  const double epsC = std::clamp(porosity, 0.05, 0.999);
  const double kEst = epsC * epsC * epsC * dLu * dLu / (180.0 * (1.0 - epsC) * (1.0 - epsC));
  const double uTarget = options.reynolds * nu / dLu;
  const double gradTarget = uTarget * nu / kEst; // lu pressure gradient
  const double length = open ? static_cast<double>(n[axis] + 1) : static_cast<double>(n[axis]);
  if (open) {
    const double drho = std::min(3.0 * gradTarget * length, 0.02);
    solver->initialise([&](int x, int y, int z) {
      const int k = axis == 0 ? x : (axis == 1 ? y : globalZ(z));
      return CellState{1.0 + drho * (0.5 - double(k) / double(cells[axis] - 1)), {}};
    });
    solver->setOpenDensities(1.0 + 0.5 * drho, 1.0 - 0.5 * drho);
  } else {
    dem::Vec3 g;
    g[axis] = gradTarget;
    solver->setBodyForce(g);
    solver->initialise([](int, int, int) { return CellState{1.0, {}}; });
  }

  // Superficial velocity along the axis: mean over the box cells, zero in solids, scaled by the mean
  // fluid density (rho0 = 1). Bouzidi's interpolated bounce-back does not conserve mass: in a
  // periodic box the fluid mass grows linearly, in proportion to the flow (random packing, 27
  // spheres, 8 cells/d, Re 0.01: +7e-7 per step, docs/lbm.md), and U_s = j / rho falls with
  // it, so U_s alone never settles. The mass flux rho U_s is steady, and with mu = rho nu Darcy's
  // k = mu U_s / G = nu (rho U_s) / G. Ladd conserves mass: rho = 1 to round-off, no change.
  auto superficial = [&]() {
    double v[3] = {0.0, 0.0, 0.0}; // sum of u_axis, mass, count
    for (int z : boxPlanes)
      for (int y = lo[1]; y < lo[1] + n[1]; ++y)
        for (int x = lo[0]; x < lo[0] + n[0]; ++x)
          if (geo.owner(geo.shape().index(x, y, z)) == Geometry::Fluid) {
            const CellState c = solver->cell(x, y, z);
            v[0] += c.velocity[axis];
            v[1] += c.density;
            v[2] += 1.0;
          }
    sumRanks(v);
    return v[0] / static_cast<double>(boxCells) * (v[1] / v[2]);
  };
  // Flux control (LbmOptions::fluxControl): quasi-steady threshold on the change of U_s per interval.
  constexpr double kQuasiSteady = 1e-4;
  int driveUpdates = 0;
  double uPrev = 0.0, us = 0.0;
  double lastChange = std::numeric_limits<double>::infinity(); // |dU_s| / |U_s| over the last interval
  bool converged = false;
  long long steps = 0;
  if (options.progress)
    *options.progress << "lbm drag progress: tau " << options.tau << ", U_target " << uTarget << " lu, "
                      << cells[0] << "x" << cells[1] << "x" << cells[2] << " cells, up to "
                      << options.maxSteps << " steps" << std::endl;
  while (steps < options.maxSteps) {
    for (int s = 0; s < options.checkInterval; ++s)
      solver->step();
    steps += options.checkInterval;
    solver->checkHealth(0.3);
    us = superficial();
    if (steps > options.checkInterval) {
      lastChange = std::abs(us - uPrev) / std::abs(us);
      const double miss = options.fluxControl ? std::abs(us - uTarget) / uTarget : 0.0;
      const bool onTarget = miss <= options.fluxTolerance;
      if (std::abs(us - uPrev) <= options.tolerance * std::abs(us) && onTarget) {
        converged = true;
        break;
      }
      if (options.fluxControl && !onTarget && lastChange <= std::max(kQuasiSteady, options.tolerance) &&
          us > 0.0) {
        dem::Vec3 g = solver->bodyForce();
        g[axis] *= uTarget / us;
        solver->setBodyForce(g);
        ++driveUpdates;
      }
    }
    if (options.progress && (steps / options.checkInterval) % std::max(1, options.progressEvery) == 0)
      *options.progress << "lbm drag progress: step " << steps << ", U_s / U_target "
                        << (uTarget > 0.0 ? us / uTarget : 0.0) << ", last relative change " << lastChange
                        << ", drive updates " << driveUpdates << ", body force " << solver->bodyForce()[axis]
                        << " lu" << std::endl;
    uPrev = us;
  }
  if (!converged) {
    std::ostringstream m;
    m << "lbm permeability: not converged after " << steps << " steps (relative change of U_s " << lastChange
      << " over the last " << options.checkInterval << " steps > tolerance " << options.tolerance
      << (options.fluxControl
              ? "; flux control: U_s " + std::to_string(us) + " lu, target " + std::to_string(uTarget) + " lu"
              : std::string())
      << "); raise maxSteps, raise tau (faster diffusion per step) or lower the resolution";
    throw std::runtime_error(m.str());
  }

  // Pressure gradient (lu) and force balance.
  double grad = 0.0, dpBox = 0.0, balance = 0.0;
  solver->sumForcesOverRanks();
  dem::Vec3 fSum = solver->wallForce();
  for (const dem::Vec3& f : solver->particleForce())
    fSum += f;
  const double area = static_cast<double>(boxCells) / n[axis];
  if (!open) {
    grad = solver->bodyForce()[axis];
    dpBox = grad * n[axis];
    // Fluid-node forcing: the solids carry g * N_fluid by momentum exchange; adding the mean
    // gradient's share on the solid volume (g * N_solid) gives the total, dP A = g V.
    const double total = fSum[axis] + grad * static_cast<double>(solidCells);
    balance = std::abs(total - dpBox * area) / (dpBox * area);
  } else {
    auto planeDensity = [&](int k) {
      double sc[2] = {0.0, 0.0}; // this rank's owned cells of the plane: density sum, count
      for (int v = 0; v < local[(axis + 2) % 3]; ++v)
        for (int u = 0; u < local[(axis + 1) % 3]; ++u) {
          int p[3];
          p[axis] = axis == 2 ? k - zOff : k;
          p[(axis + 1) % 3] = u;
          p[(axis + 2) % 3] = v;
          if (p[2] < zOwnedLo || p[2] >= zOwnedHi)
            continue;
          const std::int32_t o = geo.owner(geo.shape().index(p[0], p[1], p[2]));
          if (o == Geometry::Fluid || o == Geometry::Open) {
            sc[0] += solver->cell(p[0], p[1], p[2]).density;
            sc[1] += 1.0;
          }
        }
      sumRanks(sc);
      return sc[1] > 0.0 ? sc[0] / sc[1] : 1.0;
    };
    grad = (planeDensity(1) - planeDensity(n[axis])) / 3.0 / static_cast<double>(n[axis] - 1);
    dpBox = grad * n[axis];
    const double dpPlanes = (planeDensity(0) - planeDensity(cells[axis] - 1)) / 3.0;
    balance = std::abs(fSum[axis] - dpPlanes * area) / std::abs(dpPlanes * area);
  }
  if (!(grad > 0.0) || !(us > 0.0))
    throw std::runtime_error("lbm permeability: no net flow along the axis (blocked packing?)");
  const double kLu = nu * us / grad;
  double maxSpeedAndLinks[2] = {solver->maxSpeed(), double(geo.particleLinkCount())};
  if (comm) {
    comm->maxAll(std::span<double>(maxSpeedAndLinks, 1));
    comm->sumOrdered(std::span<double>(maxSpeedAndLinks + 1, 1));
  }

  dem::PermeabilityResult r;
  r.permeability_m2 = units.areaToSi(kLu);
  r.k_over_d2 = kLu / (dLu * dLu);
  r.porosity = porosity;
  r.pressure_drop_pa = units.pressureToSi(dpBox);
  r.flow_rate_m3_s = units.velocityToSi(us) * units.areaToSi(area);
  r.force_balance_rel_error = balance;
  r.component_wall_s = solver->componentSeconds();
  r.component_wall_s[0].second += mapSeconds;
  r.diagnostics = {
      {"tau", options.tau},           {"magic", options.collision == Collision::Trt ? options.magic : 0.0},
      {"cells_per_diameter", dLu},    {"nx", double(cells[0])},
      {"ny", double(cells[1])},       {"nz", double(cells[2])},
      {"steps", double(steps)},       {"mach_max", Units::mach(maxSpeedAndLinks[0])},
      {"reynolds", us * dLu / nu},    {"superficial_velocity_lu", us},
      {"pressure_gradient_lu", grad}, {"particle_links", maxSpeedAndLinks[1]}};
  if (comm)
    r.diagnostics.emplace_back("ranks", double(comm->size()));
  if (options.fluxControl)
    r.diagnostics.emplace_back("drive_updates", double(driveUpdates));
  if (options.fields)
    *options.fields = sampleFields(*solver, lattice, units, pk.box.lo, options.fieldStride);
  r.wall_s = stopwatch.wallSeconds();
  return r;
}

} // namespace lbm
