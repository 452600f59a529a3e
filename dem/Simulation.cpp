// Simulation: implementation of the DEM engine declared in Simulation.hpp.
//
// Storage: packed arrays per quantity (x, v, w, f, t as Vec3; r, 1/m, 1/I, m, I, material, scene id),
// in an internal order that is re-sorted by cell at every neighbour-list build (cache locality);
// the accessors gather scene order on demand.
// Neighbour search: linked cells of edge >= cutoff = 2 R_max + vdW cut-off + skin; a half list
// (each pair once, 13-cell half stencil plus own cell) in CSR form, with the periodic image of each
// pair (code into 27 shift vectors) and, with sliding friction, the tangential spring (contact
// history) stored next to the pair. Positions are wrapped into the box only at a build, so the image
// codes stay valid until the next one; a build happens when a particle has moved more than half the
// skin since the last. History is carried over by matching pairs through their pre-build indices.
// Time integration: velocity-Verlet, translation and rotation (spheres: isotropic inertia 2/5 m R^2).
// Force loop: OpenMP over particle ranges balanced by pair count; thread 0 adds into the force
// arrays, thread k > 0 into its own buffer, summed afterwards (no atomics, no races).
// Effects: the pair and wall kernels are templates on <friction, rolling, van der Waals>; the one
// matching Scene::effects is chosen in the constructor and called through a member pointer.
#include "dem/Simulation.hpp"

#include "dem/ContactLaws.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace dem {

namespace {

using Clock = std::chrono::steady_clock;

struct ScopedTimer {
  double& total;
  Clock::time_point start = Clock::now();
  explicit ScopedTimer(double& t) : total(t) {}
  ~ScopedTimer() { total += std::chrono::duration<double>(Clock::now() - start).count(); }
};

std::string percent(double fraction) {
  std::ostringstream s;
  s.precision(3);
  s << 100.0 * fraction << "%";
  return s.str();
}

const char* axisName(int k) {
  return k == 0 ? "x" : (k == 1 ? "y" : "z");
}

} // namespace

struct Simulation::Impl {
  using PassFn = void (Impl::*)();
  // Per list entry, computed at each build (they depend only on the pair and dt).
  struct EntryConstants {
    double rStar;      // R_i R_j / (R_i + R_j)
    double mStar;      // 1 / (1/m_i + 1/m_j)
    double rollingCap; // 1 / (dt (1/I_i + 1/I_j)): rolling torque per |w| that stops w in one step
  };

  Scene scene;
  SimulationOptions options;
  std::size_t n = 0;
  int threads = 1;
  double dt = 0.0;
  double time = 0.0;
  std::size_t steps = 0;

  // Particles, internal order.
  std::vector<Vec3> x, v, w, f, t, xBuild;
  std::vector<double> r, invMass, invInertia, mass, inertia;
  std::vector<int> material;
  std::vector<std::uint32_t> id;     // scene index of internal slot i
  std::vector<std::uint32_t> slotOf; // internal slot of scene index

  // External force/torque, scene order.
  std::vector<Vec3> externalF, externalT, previousF, previousT;
  bool externalActive = false;

  // Effects.
  Vec3 gravity;
  bool hasGravity = false, hasContact = false, hasFriction = false, hasRolling = false, hasVdw = false;
  double hamaker = 0.0, hMin = 0.0, hCut = 0.0;
  int nMaterials = 0;
  std::vector<MaterialPair> pairTable; // [mi * nMaterials + mj]
  std::vector<MaterialPair> wallTable; // [wall * nMaterials + m]
  std::vector<Vec3> wallPoint, wallNormal;

  // Domain and cells.
  Vec3 lo, len;
  std::array<bool, 3> periodic{};
  double skin = 0.0, cutoff = 0.0;
  std::array<int, 3> cells{1, 1, 1};
  Vec3 gridLo, cellEdge;
  std::array<Vec3, 27> shiftTable{};
  std::vector<int> cellOf, cellStart, order, scratchIdx;
  // Scratch arrays for the reordering, one per element type (swapped with the reordered array).
  std::tuple<std::vector<Vec3>, std::vector<double>, std::vector<int>, std::vector<std::uint32_t>>
      permuteScratch;

  // Half neighbour list (CSR) and contact history.
  std::vector<std::uint32_t> nbrStart, nbrJ, oldStart, oldJ;
  std::vector<std::uint8_t> nbrShift;
  std::vector<Vec3> history, oldHistory, wallHistory; // wallHistory[i * walls + k]
  std::vector<EntryConstants> entryConstants;
  std::vector<std::uint32_t> candidates;                 // per-thread scratch of the pair kernel
  std::vector<std::uint8_t> contactFlag, oldContactFlag; // per entry: spring valid (in contact)
  std::vector<std::uint8_t> flagScratch;                 // per-thread scratch of the pair kernel
  std::size_t candidateStride = 0;
  std::vector<std::size_t> threadBegin;
  std::vector<std::vector<Vec3>> bufferF, bufferT;

  // Diagnostics of the last force evaluation.
  std::size_t contacts = 0;
  double maxOverlap = -std::numeric_limits<double>::infinity();
  std::size_t builds = 0;
  double maxDisplacement2 = 0.0;
  double wallNeighbour = 0.0, wallContact = 0.0, wallWalls = 0.0, wallIntegration = 0.0, wallFluid = 0.0;

  // Fluid coupling.
  std::unique_ptr<FluidModel> fluid;
  std::size_t fluidEvery = 1, fluidCounter = 0;

  // Kernels chosen once.
  PassFn pairPass = nullptr;
  PassFn wallPass = nullptr;
  PassFn startPass = nullptr;

  // Scene-order caches for the accessors.
  mutable std::size_t cacheStamp = std::numeric_limits<std::size_t>::max();
  mutable std::vector<Vec3> cx, cv, cw, cf, ct;
  mutable std::vector<double> cr, cm;
  mutable std::vector<int> cmat;
  std::size_t version = 0; // bumped whenever internal state changes

  Impl(const Scene& s, const SimulationOptions& o);
  void validate() const;
  void chooseKernels();
  void wrapAndSort();
  void buildList();
  void rebuild();
  void computeForces();
  void initBodyForces();
  double elasticEnergy() const;
  void reduceBuffers();
  void step();
  void checkOverlap();
  [[noreturn]] void throwNonFinite();
  void refreshCache() const;

  template <class Body> void forEachRange(Body&& body);
  template <bool Gravity, bool External> void startKernel();
  void finishKick();
  template <bool Friction, bool Rolling, bool Vdw> void pairKernel();
  template <bool Friction, bool Rolling, bool Vdw> void wallKernel();
  template <bool Friction, bool Rolling, bool Vdw>
  void pairRange(std::size_t begin, std::size_t end, Vec3* fOut, Vec3* tOut, std::size_t& nContacts,
                 double& worst);
};

Simulation::Impl::Impl(const Scene& s, const SimulationOptions& o) : scene(s), options(o) {
  validate();
  n = scene.particles.size();
  threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  // Below ~1000 particles per thread the fork/join of each step costs more than it saves.
  threads = std::clamp(threads, 1, std::max(1, static_cast<int>(scene.particles.size() / 1000)));
  lo = scene.domain.box.lo;
  len = scene.domain.box.size();
  periodic = scene.domain.periodic;
  nMaterials = static_cast<int>(scene.materials.size());

  const Effects& e = scene.effects;
  hasGravity = e.gravity.has_value();
  if (hasGravity)
    gravity = e.gravity->acceleration;
  hasContact = e.hertzMindlin.has_value();
  hasFriction = e.slidingFriction.has_value();
  hasRolling = e.rollingFriction.has_value();
  hasVdw = e.vanDerWaals.has_value();
  if (hasVdw) {
    hamaker = e.vanDerWaals->hamaker;
    hMin = e.vanDerWaals->minSeparation;
    hCut = e.vanDerWaals->cutoff;
  }

  pairTable.resize(static_cast<std::size_t>(nMaterials * nMaterials));
  for (int a = 0; a < nMaterials; ++a)
    for (int b = 0; b < nMaterials; ++b)
      pairTable[static_cast<std::size_t>(a * nMaterials + b)] = makeMaterialPair(
          scene.materials[static_cast<std::size_t>(a)], scene.materials[static_cast<std::size_t>(b)]);
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const PlaneWall& wall = scene.walls[k];
    wallPoint.push_back(wall.point);
    wallNormal.push_back(wall.normal / norm(wall.normal));
    for (int m = 0; m < nMaterials; ++m)
      wallTable.push_back(makeMaterialPair(scene.materials[static_cast<std::size_t>(wall.material)],
                                           scene.materials[static_cast<std::size_t>(m)]));
  }

  x.resize(n);
  v.resize(n);
  w.resize(n);
  f.assign(n, Vec3{});
  t.assign(n, Vec3{});
  r.resize(n);
  invMass.resize(n);
  invInertia.resize(n);
  mass.resize(n);
  inertia.resize(n);
  material.resize(n);
  id.resize(n);
  slotOf.resize(n);
  double rMax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleInit& p = scene.particles[i];
    const Material& m = scene.materials[static_cast<std::size_t>(p.material)];
    x[i] = p.position;
    r[i] = p.radius;
    mass[i] = m.density * 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius;
    inertia[i] = 0.4 * mass[i] * p.radius * p.radius;
    // Fixed particles: zero inverse mass and inertia, so they feel forces but never move.
    invMass[i] = p.fixed ? 0.0 : 1.0 / mass[i];
    invInertia[i] = p.fixed ? 0.0 : 1.0 / inertia[i];
    v[i] = p.fixed ? Vec3{} : p.velocity;
    w[i] = p.fixed ? Vec3{} : p.angularVelocity;
    material[i] = p.material;
    id[i] = static_cast<std::uint32_t>(i);
    rMax = std::max(rMax, p.radius);
  }
  externalF.assign(n, Vec3{});
  externalT.assign(n, Vec3{});
  if (hasFriction && !scene.walls.empty())
    wallHistory.assign(n * scene.walls.size(), Vec3{});

  dt = scene.run.timeStep ? *scene.run.timeStep : *scene.run.rayleighFraction * sceneRayleighTimeStep(scene);
  skin = options.skinFraction * rMax;
  cutoff = 2.0 * rMax + (hasVdw ? hCut : 0.0) + skin;
  for (int k = 0; k < 3; ++k) {
    if (periodic[k] && len[k] < 2.0 * cutoff) {
      std::ostringstream msg;
      msg << "periodic axis " << axisName(k) << ": the box length " << len[k]
          << " m must be at least twice the interaction range (largest diameter + van der Waals cut-off + "
             "Verlet skin) = "
          << 2.0 * cutoff << " m: enlarge domain.box along " << axisName(k) << " or make it non-periodic";
      throw std::invalid_argument(msg.str());
    }
  }
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c)
        shiftTable[static_cast<std::size_t>((a + 1) * 9 + (b + 1) * 3 + (c + 1))] =
            Vec3{a * len.x, b * len.y, c * len.z};
  if (threads > 1) {
    bufferF.assign(static_cast<std::size_t>(threads - 1), std::vector<Vec3>(n));
    bufferT.assign(static_cast<std::size_t>(threads - 1), std::vector<Vec3>(n));
  }
  chooseKernels();
  rebuild();
  initBodyForces();
  computeForces();
  checkOverlap();
}

void Simulation::Impl::initBodyForces() {
  for (std::size_t i = 0; i < n; ++i) {
    f[i] = hasGravity ? gravity * mass[i] : Vec3{};
    t[i] = Vec3{};
    if (externalActive) {
      f[i] += externalF[id[i]];
      t[i] += externalT[id[i]];
    }
  }
}

void Simulation::Impl::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("dem::Simulation: " + what); };
  if (scene.materials.empty())
    fail("the scene has no materials");
  for (const Material& m : scene.materials) {
    if (!(m.density > 0.0) || !(m.youngModulus > 0.0))
      fail("material '" + m.name + "': density and Young's modulus must be positive");
    if (!(m.poissonRatio > 0.0 && m.poissonRatio < 0.5))
      fail("material '" + m.name + "': Poisson ratio must be in (0, 0.5)");
    if (!(m.restitution > 0.0 && m.restitution <= 1.0))
      fail("material '" + m.name + "': restitution must be in (0, 1]");
    if (m.slidingFriction < 0.0 || m.rollingFriction < 0.0)
      fail("material '" + m.name + "': friction coefficients must be non-negative");
  }
  const int nm = static_cast<int>(scene.materials.size());
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const ParticleInit& p = scene.particles[i];
    if (p.material < 0 || p.material >= nm)
      fail("particle " + std::to_string(i) + ": material index " + std::to_string(p.material) +
           " is not in [0, " + std::to_string(nm) + ")");
    if (!(p.radius > 0.0))
      fail("particle " + std::to_string(i) + ": radius must be positive");
    if (!std::isfinite(norm2(p.position)) || !std::isfinite(norm2(p.velocity)) ||
        !std::isfinite(norm2(p.angularVelocity)))
      fail("particle " + std::to_string(i) + ": position and velocities must be finite");
  }
  for (const PlaneWall& wall : scene.walls) {
    if (wall.material < 0 || wall.material >= nm)
      fail("wall '" + wall.name + "': material index out of range");
    if (!(norm(wall.normal) > 0.0))
      fail("wall '" + wall.name + "': the normal must be non-zero");
  }
  if (scene.particles.empty())
    fail("the scene has no particles");
  if (!scene.run.timeStep && !scene.run.rayleighFraction)
    fail("run control sets neither a time step nor a Rayleigh fraction");
  if (scene.run.timeStep && !(*scene.run.timeStep > 0.0))
    fail("run.time_step must be positive");
  if (scene.run.rayleighFraction &&
      !(*scene.run.rayleighFraction > 0.0 && *scene.run.rayleighFraction <= 1.0))
    fail("run.rayleigh_fraction must be in (0, 1]");
  const Effects& e = scene.effects;
  if (!e.hertzMindlin && (e.slidingFriction || e.rollingFriction || e.vanDerWaals))
    fail("sliding_friction, rolling_friction and van_der_waals act at contacts: list hertz_mindlin too");
  if (e.rollingFriction && !e.slidingFriction)
    fail("rolling_friction without sliding_friction: list sliding_friction too (rolling needs tangential "
         "grip)");
  if (e.vanDerWaals) {
    const VanDerWaalsEffect& vdw = *e.vanDerWaals;
    if (!(vdw.hamaker > 0.0) || !(vdw.minSeparation > 0.0) || !(vdw.cutoff > vdw.minSeparation))
      fail("van_der_waals: hamaker and min_separation must be positive and cutoff > min_separation");
  }
  for (int k = 0; k < 3; ++k)
    if (scene.domain.periodic[k] && !(scene.domain.box.size()[k] > 0.0))
      fail(std::string("periodic axis ") + axisName(k) + " has a non-positive box length");
  if (!(options.skinFraction > 0.0) || !(options.maxOverlapFraction > 0.0))
    fail("SimulationOptions: skinFraction and maxOverlapFraction must be positive");
}

void Simulation::Impl::chooseKernels() {
  // 3 flags -> 8 instantiations; chosen once here, never tested inside a loop.
  static constexpr PassFn pairKernels[8] = {
      &Impl::pairKernel<false, false, false>, &Impl::pairKernel<false, false, true>,
      &Impl::pairKernel<false, true, false>,  &Impl::pairKernel<false, true, true>,
      &Impl::pairKernel<true, false, false>,  &Impl::pairKernel<true, false, true>,
      &Impl::pairKernel<true, true, false>,   &Impl::pairKernel<true, true, true>};
  static constexpr PassFn wallKernels[8] = {
      &Impl::wallKernel<false, false, false>, &Impl::wallKernel<false, false, true>,
      &Impl::wallKernel<false, true, false>,  &Impl::wallKernel<false, true, true>,
      &Impl::wallKernel<true, false, false>,  &Impl::wallKernel<true, false, true>,
      &Impl::wallKernel<true, true, false>,   &Impl::wallKernel<true, true, true>};
  const int key = (hasFriction ? 4 : 0) + (hasRolling ? 2 : 0) + (hasVdw ? 1 : 0);
  pairPass = hasContact ? pairKernels[key] : nullptr;
  wallPass = hasContact && !scene.walls.empty() ? wallKernels[key] : nullptr;
  static constexpr PassFn startKernels[4] = {&Impl::startKernel<false, false>,
                                             &Impl::startKernel<false, true>, &Impl::startKernel<true, false>,
                                             &Impl::startKernel<true, true>};
  startPass = startKernels[(hasGravity ? 2 : 0) + (externalActive ? 1 : 0)];
}

// Wraps positions into the periodic box, bins particles into cells and reorders all per-particle
// arrays by cell (counting sort). Leaves cellStart for buildList and `order` = old slot of new slot.
void Simulation::Impl::wrapAndSort() {
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      if (periodic[k])
        x[i][k] -= len[k] * std::floor((x[i][k] - lo[k]) / len[k]);
  // Grid: the periodic box on periodic axes, the particles' bounding box on the others.
  Vec3 gLo = lo, gHi = lo + len;
  for (int k = 0; k < 3; ++k) {
    if (periodic[k])
      continue;
    double a = std::numeric_limits<double>::infinity(), b = -a;
    for (std::size_t i = 0; i < n; ++i) {
      a = std::min(a, x[i][k]);
      b = std::max(b, x[i][k]);
    }
    gLo[k] = a;
    gHi[k] = b;
  }
  for (int k = 0; k < 3; ++k) {
    const double extent = gHi[k] - gLo[k];
    cells[k] = std::max(1, static_cast<int>(extent / cutoff));
    // Bound the grid for sparse scenes: at most ~ 2 n^(1/3) + 1 cells per wall-bounded axis beyond need.
    if (!periodic[k])
      cells[k] = std::min(cells[k], 4 * static_cast<int>(std::cbrt(double(n))) + 4);
    cellEdge[k] = extent > 0.0 ? extent / cells[k] : cutoff;
  }
  gridLo = gLo;
  const std::size_t nCells = static_cast<std::size_t>(cells[0]) * cells[1] * cells[2];
  cellOf.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>((x[i][k] - gridLo[k]) / cellEdge[k]), 0, cells[k] - 1);
    cellOf[i] = (c[0] * cells[1] + c[1]) * cells[2] + c[2];
  }
  cellStart.assign(nCells + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    ++cellStart[static_cast<std::size_t>(cellOf[i]) + 1];
  for (std::size_t c = 0; c < nCells; ++c)
    cellStart[c + 1] += cellStart[c];
  order.resize(n);
  scratchIdx.assign(cellStart.begin(), cellStart.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    order[static_cast<std::size_t>(scratchIdx[static_cast<std::size_t>(cellOf[i])]++)] = static_cast<int>(i);
  const auto permute = [&](auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    auto& tmp = std::get<std::vector<T>>(permuteScratch);
    tmp.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      tmp[i] = a[static_cast<std::size_t>(order[i])];
    a.swap(tmp);
  };
  permute(x);
  permute(v);
  permute(w);
  permute(f);
  permute(t);
  permute(r);
  permute(invMass);
  permute(invInertia);
  permute(mass);
  permute(inertia);
  permute(material);
  permute(id);
  permute(cellOf);
  if (!wallHistory.empty()) {
    const std::size_t nw = scene.walls.size();
    auto tmp = wallHistory;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < nw; ++k)
        wallHistory[i * nw + k] = tmp[static_cast<std::size_t>(order[i]) * nw + k];
  }
  for (std::size_t i = 0; i < n; ++i)
    slotOf[id[i]] = static_cast<std::uint32_t>(i);
}

void Simulation::Impl::buildList() {
  const bool keepHistory = hasFriction;
  std::swap(nbrStart, oldStart);
  std::swap(nbrJ, oldJ);
  if (keepHistory) {
    std::swap(history, oldHistory);
    std::swap(contactFlag, oldContactFlag);
  }
  nbrStart.assign(n + 1, 0);
  nbrJ.clear();
  nbrShift.clear();
  const double cut2 = cutoff * cutoff;
  // Half stencil: own cell (j > i) plus 13 of the 26 neighbours.
  static constexpr int stencil[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {-1, -1, 1},
                                         {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1},
                                         {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
  // Cells in order; particles are sorted by cell, so cell c holds slots [cellStart[c], cellStart[c+1]).
  struct Neighbour {
    int first, last;
    Vec3 shift;
    std::uint8_t code;
  };
  std::array<Neighbour, 13> around{};
  for (int cx = 0; cx < cells[0]; ++cx)
    for (int cy = 0; cy < cells[1]; ++cy)
      for (int cz = 0; cz < cells[2]; ++cz) {
        const std::size_t c = static_cast<std::size_t>((cx * cells[1] + cy) * cells[2] + cz);
        const int first = cellStart[c], last = cellStart[c + 1];
        if (first == last)
          continue;
        int count = 0;
        for (const auto& s : stencil) {
          int q[3] = {cx + s[0], cy + s[1], cz + s[2]};
          int code[3] = {1, 1, 1};
          bool inside = true;
          for (int k = 0; k < 3; ++k) {
            if (q[k] < 0 || q[k] >= cells[k]) {
              if (!periodic[k]) {
                inside = false;
                break;
              }
              // Neighbour across the periodic face: its image sits one box length away.
              code[k] = q[k] < 0 ? 0 : 2;
              q[k] = q[k] < 0 ? q[k] + cells[k] : q[k] - cells[k];
            }
          }
          if (!inside)
            continue;
          const std::size_t qc = static_cast<std::size_t>((q[0] * cells[1] + q[1]) * cells[2] + q[2]);
          if (cellStart[qc] == cellStart[qc + 1])
            continue;
          const std::uint8_t sc = static_cast<std::uint8_t>(code[0] * 9 + code[1] * 3 + code[2]);
          around[static_cast<std::size_t>(count++)] = {cellStart[qc], cellStart[qc + 1], shiftTable[sc], sc};
        }
        for (int i = first; i < last; ++i) {
          const std::size_t iu = static_cast<std::size_t>(i);
          const Vec3 xi = x[iu];
          const bool iFixed = invMass[iu] == 0.0;
          for (int j = i + 1; j < last; ++j) {
            const std::size_t ju = static_cast<std::size_t>(j);
            if (norm2(x[ju] - xi) < cut2 && !(iFixed && invMass[ju] == 0.0)) {
              nbrJ.push_back(static_cast<std::uint32_t>(j));
              nbrShift.push_back(13);
            }
          }
          for (int a = 0; a < count; ++a) {
            const Neighbour& nb = around[static_cast<std::size_t>(a)];
            const Vec3 xis = xi - nb.shift;
            for (int j = nb.first; j < nb.last; ++j) {
              const std::size_t ju = static_cast<std::size_t>(j);
              if (norm2(x[ju] - xis) < cut2 && !(iFixed && invMass[ju] == 0.0)) {
                nbrJ.push_back(static_cast<std::uint32_t>(j));
                nbrShift.push_back(nb.code);
              }
            }
          }
          nbrStart[iu + 1] = static_cast<std::uint32_t>(nbrJ.size());
        }
      }
  if (keepHistory) {
    // Carry the tangential springs over: a pair may now be listed under the other particle
    // (then the spring, defined as the displacement of j relative to i, changes sign).
    history.assign(nbrJ.size(), Vec3{});
    contactFlag.assign(nbrJ.size(), 0);
    if (!oldStart.empty()) {
      const auto findOld = [&](std::uint32_t a, std::uint32_t b, Vec3& out) {
        for (std::uint32_t k = oldStart[a]; k < oldStart[a + 1]; ++k)
          if (oldJ[k] == b) {
            out = oldHistory[k];
            return oldContactFlag[k] != 0;
          }
        return false;
      };
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t oi = static_cast<std::uint32_t>(order[i]);
        for (std::uint32_t k = nbrStart[i]; k < nbrStart[i + 1]; ++k) {
          const std::uint32_t oj = static_cast<std::uint32_t>(order[nbrJ[k]]);
          Vec3 h;
          if (findOld(oi, oj, h)) {
            history[k] = h;
            contactFlag[k] = 1;
          } else if (findOld(oj, oi, h)) {
            history[k] = -h;
            contactFlag[k] = 1;
          }
        }
      }
    }
  }
  entryConstants.resize(nbrJ.size());
  std::size_t longest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    longest = std::max<std::size_t>(longest, nbrStart[i + 1] - nbrStart[i]);
    for (std::uint32_t k = nbrStart[i]; k < nbrStart[i + 1]; ++k) {
      const std::size_t j = nbrJ[k];
      entryConstants[k] = {r[i] * r[j] / (r[i] + r[j]), 1.0 / (invMass[i] + invMass[j]),
                           1.0 / (dt * (invInertia[i] + invInertia[j]))};
    }
  }
  candidateStride = longest + 8;
  candidates.resize(candidateStride * static_cast<std::size_t>(threads));
  flagScratch.resize(candidateStride * static_cast<std::size_t>(threads));
  // Balance threads by pair count.
  threadBegin.assign(static_cast<std::size_t>(threads) + 1, n);
  threadBegin[0] = 0;
  for (int th = 1; th < threads; ++th) {
    const std::uint32_t target = static_cast<std::uint32_t>(nbrJ.size() * static_cast<std::size_t>(th) /
                                                            static_cast<std::size_t>(threads));
    threadBegin[static_cast<std::size_t>(th)] = static_cast<std::size_t>(
        std::lower_bound(nbrStart.begin(), nbrStart.end() - 1, target) - nbrStart.begin());
  }
}

void Simulation::Impl::rebuild() {
  ScopedTimer timer(wallNeighbour);
  // `order` maps the new slots to the slots the old list used; the old list is only read below.
  wrapAndSort();
  if (hasContact)
    buildList();
  xBuild = x;
  maxDisplacement2 = 0.0;
  ++builds;
  ++version;
}

template <class Body> void Simulation::Impl::forEachRange(Body&& body) {
  if (threads == 1) {
    body(0, std::size_t{0}, n);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const std::size_t th = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t nt = static_cast<std::size_t>(threads);
    body(th, n * th / nt, n * (th + 1) / nt);
  }
}

template <bool Gravity, bool External> void Simulation::Impl::startKernel() {
  // First half of velocity-Verlet: half kick with the old forces, drift, then the force arrays
  // start from the body forces (gravity, external) of the new step.
  std::array<double, 64> maxD2{}, check{};
  forEachRange([&](std::size_t th, std::size_t begin, std::size_t end) {
    const double h = 0.5 * dt, step = dt;
    const Vec3 g = gravity;
    Vec3* xs = x.data();
    Vec3* vs = v.data();
    Vec3* ws = w.data();
    Vec3* fs = f.data();
    Vec3* ts = t.data();
    const Vec3* xb = xBuild.data();
    const double* im = invMass.data();
    const double* ii = invInertia.data();
    const double* ms = mass.data();
    const std::uint32_t* ids = id.data();
    const Vec3* ef = externalF.data();
    const Vec3* et = externalT.data();
    double localMax = 0.0, localCheck = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3 vi = vs[i] + fs[i] * (im[i] * h);
      const Vec3 wi = ws[i] + ts[i] * (ii[i] * h);
      const Vec3 xi = xs[i] + vi * step;
      vs[i] = vi;
      ws[i] = wi;
      xs[i] = xi;
      const double d2 = norm2(xi - xb[i]);
      localMax = std::max(localMax, d2);
      localCheck += d2 + norm2(wi);
      Vec3 fi{}, ti{};
      if constexpr (Gravity)
        fi = g * ms[i];
      if constexpr (External) {
        fi += ef[ids[i]];
        ti = et[ids[i]];
      }
      fs[i] = fi;
      ts[i] = ti;
    }
    maxD2[th * 8] = localMax;
    check[th * 8] = localCheck;
  });
  double total = 0.0;
  for (int th = 0; th < threads; ++th) {
    maxDisplacement2 = std::max(maxDisplacement2, maxD2[static_cast<std::size_t>(th) * 8]);
    total += check[static_cast<std::size_t>(th) * 8];
  }
  if (!std::isfinite(total))
    throwNonFinite();
}

void Simulation::Impl::finishKick() {
  forEachRange([&](std::size_t, std::size_t begin, std::size_t end) {
    const double h = 0.5 * dt;
    Vec3* vs = v.data();
    Vec3* ws = w.data();
    const Vec3* fs = f.data();
    const Vec3* ts = t.data();
    const double* im = invMass.data();
    const double* ii = invInertia.data();
    for (std::size_t i = begin; i < end; ++i) {
      vs[i] += fs[i] * (im[i] * h);
      ws[i] += ts[i] * (ii[i] * h);
    }
  });
}

template <bool Friction, bool Rolling, bool Vdw>
void Simulation::Impl::pairRange(std::size_t begin, std::size_t end, Vec3* fOut, Vec3* tOut,
                                 std::size_t& contactsOut, double& worstOut) {
  std::size_t nContacts = 0;
  double worst = -std::numeric_limits<double>::infinity();
  const double hamakerC = hamaker, hMinC = hMin;
  const int nMat = nMaterials;
  const Vec3* shiftOf = shiftTable.data();
  const Vec3* xs = x.data();
  const Vec3* vs = v.data();
  const Vec3* ws = w.data();
  const double* rs = r.data();
  const int* mat = material.data();
  const MaterialPair* table = pairTable.data();
  const std::uint32_t* start = nbrStart.data();
  const std::uint32_t* js = nbrJ.data();
  const std::uint8_t* shifts = nbrShift.data();
  Vec3* hist = Friction ? history.data() : nullptr;
  std::uint8_t* touching = Friction ? contactFlag.data() : nullptr;
  std::uint8_t* wasTouching =
      Friction ? flagScratch.data() + candidateStride * static_cast<std::size_t>(omp_get_thread_num())
               : nullptr;
  const double step = dt;
  const double reachExtra = Vdw ? hCut : 0.0;
  const EntryConstants* constants = entryConstants.data();
  std::uint32_t* cand = candidates.data() + candidateStride * static_cast<std::size_t>(omp_get_thread_num());
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 xi = xs[i], vi = vs[i], wi = ws[i];
    const double ri = rs[i];
    const MaterialPair* row = table + mat[i] * nMat;
    Vec3 fi{}, ti{};
    // Pass 1 (branch-free): select the entries within reach.
    std::uint32_t m = 0;
    for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::uint32_t j = js[k];
      const Vec3 d = xs[j] + shiftOf[shifts[k]] - xi;
      const double reach = ri + rs[j] + reachExtra;
      const bool near = norm2(d) < reach * reach;
      if constexpr (Friction) {
        // Springs are valid only where touching[k] is set; it is cleared here and set again in
        // pass 2 for the pairs still in contact, so separated pairs restart from zero.
        wasTouching[m] = touching[k];
        touching[k] = 0;
      }
      cand[m] = k;
      m += near ? 1u : 0u;
    }
    // Pass 2: the interacting pairs.
    for (std::uint32_t c = 0; c < m; ++c) {
      const std::uint32_t k = cand[c];
      const std::uint32_t j = js[k];
      const Vec3 d = xs[j] + shiftOf[shifts[k]] - xi; // from i to j
      const double d2 = norm2(d);
      const double rj = rs[j];
      const double rsum = ri + rj;
      const double dist = std::sqrt(d2);
      const Vec3 nrm = d * (1.0 / dist);
      const double overlap = rsum - dist;
      Vec3 force{}; // on i
      if constexpr (Vdw) {
        // Paper Eq. 3 with h clamped at h_min (h = h_min in contact); attractive, along +n for i.
        force = nrm * vanDerWaalsSphereSphere(hamakerC, ri, rj, std::max(-overlap, hMinC));
      }
      if (overlap > 0.0) {
        ++nContacts;
        worst = std::max(worst, overlap / std::min(ri, rj));
        const MaterialPair& mp = row[mat[j]];
        const EntryConstants& ec = constants[k];
        const double rStar = ec.rStar;
        const double mStar = ec.mStar;
        const double sq = std::sqrt(rStar * overlap); // sqrt(R* delta)
        const double sqm = std::sqrt(mStar * sq);
        // Relative velocity of j with respect to i at the contact point.
        // Contact point at the middle of the overlap: lever arms R - delta/2 for both spheres, so the
        // moments of the pair forces cancel and angular momentum is conserved exactly.
        const double armI = ri - 0.5 * overlap, armJ = rj - 0.5 * overlap;
        const Vec3 vrel = vs[j] - vi - cross(wi * armI + ws[j] * armJ, nrm);
        const double vn = dot(vrel, nrm);
        const double fn = mp.hertz43E * sq * overlap - mp.normalDamping * sqm * vn; // > 0 repulsive
        force -= nrm * fn;
        const double absFn = std::max(fn, 0.0); // no friction from the tensile damping tail
        if constexpr (Friction) {
          const Vec3 vt = vrel - nrm * vn;
          Vec3 spring = wasTouching[c] ? hist[k] : Vec3{};
          spring -= nrm * dot(spring, nrm); // keep it in the current tangent plane
          spring += vt * step;
          const double kt = mp.shear8G * sq;
          Vec3 ft = spring * kt + vt * (mp.tangentialDamping * sqm); // on i: i is dragged along with j
          const double fMax = mp.slidingFriction * absFn;
          const double fs2 = norm2(spring) * kt * kt;
          if (fs2 > fMax * fMax) {
            spring *= fMax / std::sqrt(fs2);
            ft = spring * kt;
          }
          hist[k] = spring;
          touching[k] = 1;
          force += ft;
          const Vec3 nxf = cross(nrm, ft);
          ti += nxf * armI;
          tOut[j] += nxf * armJ;
        }
        if constexpr (Rolling) {
          Vec3 wr = wi - ws[j];
          wr -= nrm * dot(wr, nrm);
          const double wMag = std::sqrt(norm2(wr));
          const double cap = ec.rollingCap;
          const double c = std::min(mp.rollingFriction * rStar * absFn / std::max(wMag, 1e-300), cap);
          const Vec3 m = wr * c;
          ti -= m;
          tOut[j] += m;
        }
      }
      fi += force;
      fOut[j] -= force;
    }
    fOut[i] += fi;
    tOut[i] += ti;
  }
  contactsOut += nContacts;
  worstOut = std::max(worstOut, worst);
}

template <bool Friction, bool Rolling, bool Vdw> void Simulation::Impl::pairKernel() {
  std::size_t nContacts = 0;
  double worst = -std::numeric_limits<double>::infinity();
  if (threads == 1) {
    pairRange<Friction, Rolling, Vdw>(0, n, f.data(), t.data(), nContacts, worst);
  } else {
#pragma omp parallel num_threads(threads) reduction(+ : nContacts) reduction(max : worst)
    {
      const int th = omp_get_thread_num();
      Vec3* fo = th == 0 ? f.data() : bufferF[static_cast<std::size_t>(th - 1)].data();
      Vec3* to = th == 0 ? t.data() : bufferT[static_cast<std::size_t>(th - 1)].data();
      pairRange<Friction, Rolling, Vdw>(threadBegin[static_cast<std::size_t>(th)],
                                        threadBegin[static_cast<std::size_t>(th) + 1], fo, to, nContacts,
                                        worst);
#pragma omp barrier
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        for (int b = 0; b < threads - 1; ++b) {
          Vec3& bf = bufferF[static_cast<std::size_t>(b)][i];
          Vec3& bt = bufferT[static_cast<std::size_t>(b)][i];
          f[i] += bf;
          t[i] += bt;
          bf = Vec3{};
          bt = Vec3{};
        }
    }
  }
  contacts = nContacts;
  maxOverlap = worst;
}

template <bool Friction, bool Rolling, bool Vdw> void Simulation::Impl::wallKernel() {
  std::array<std::size_t, 64> nContacts{};
  std::array<double, 64> worst{};
  worst.fill(-std::numeric_limits<double>::infinity());
  forEachRange([&](std::size_t th, std::size_t begin, std::size_t end) {
    const std::size_t nw = wallPoint.size();
    const double reachExtra = Vdw ? hCut : 0.0;
    const double step = dt;
    const Vec3* xs = x.data();
    const Vec3* vs = v.data();
    const Vec3* ws = w.data();
    Vec3* fs = f.data();
    Vec3* ts = t.data();
    const double* rs = r.data();
    const double* im = invMass.data();
    const double* ii = invInertia.data();
    const double* ms = mass.data();
    const int* mat = material.data();
    Vec3* hist = Friction ? wallHistory.data() : nullptr;
    std::size_t localContacts = 0;
    double localWorst = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < nw; ++k) {
      const Vec3 nwk = wallNormal[k], pk = wallPoint[k];
      const Vec3 nrm = -nwk; // from the particle towards the wall
      const MaterialPair* row = wallTable.data() + k * static_cast<std::size_t>(nMaterials);
      for (std::size_t i = begin; i < end; ++i) {
        const double ri = rs[i];
        const double s = dot(xs[i] - pk, nwk); // centre height above the wall
        if (s >= ri + reachExtra || im[i] == 0.0) {
          // Out of reach (or fixed: fixed particles do not touch walls).
          if constexpr (Friction)
            hist[i * nw + k] = Vec3{};
          continue;
        }
        const double overlap = ri - s;
        Vec3 force{};
        if constexpr (Vdw)
          force = nrm * vanDerWaalsSpherePlane(hamaker, ri, std::max(-overlap, hMin));
        if (overlap > 0.0) {
          ++localContacts;
          localWorst = std::max(localWorst, overlap / ri);
          const MaterialPair& mp = row[mat[i]];
          const double sq = std::sqrt(ri * overlap); // R* = R_i against a plane
          const double sqm = std::sqrt(ms[i] * sq);  // m* = m_i
          const Vec3 vi = vs[i], wi = ws[i];
          const Vec3 vrel = -vi - cross(wi * ri, nrm); // wall at rest
          const double vn = dot(vrel, nrm);
          const double fn = mp.hertz43E * sq * overlap - mp.normalDamping * sqm * vn;
          force -= nrm * fn;
          const double absFn = std::max(fn, 0.0); // no friction from the tensile damping tail
          Vec3 torque{};
          if constexpr (Friction) {
            const Vec3 vt = vrel - nrm * vn;
            Vec3 spring = hist[i * nw + k];
            spring -= nrm * dot(spring, nrm);
            spring += vt * step;
            const double kt = mp.shear8G * sq;
            Vec3 ft = spring * kt + vt * (mp.tangentialDamping * sqm);
            const double fMax = mp.slidingFriction * absFn;
            const double fs2 = norm2(spring) * kt * kt;
            if (fs2 > fMax * fMax) {
              spring *= fMax / std::sqrt(fs2);
              ft = spring * kt;
            }
            hist[i * nw + k] = spring;
            force += ft;
            torque = cross(nrm, ft) * ri;
          }
          if constexpr (Rolling) {
            Vec3 wr = wi;
            wr -= nrm * dot(wr, nrm);
            const double wMag = std::sqrt(norm2(wr));
            const double cap = 1.0 / (step * ii[i]);
            const double c = std::min(mp.rollingFriction * ri * absFn / std::max(wMag, 1e-300), cap);
            torque -= wr * c;
          }
          ts[i] += torque;
        } else if constexpr (Friction) {
          hist[i * nw + k] = Vec3{};
        }
        fs[i] += force;
      }
    }
    nContacts[th * 8] = localContacts;
    worst[th * 8] = localWorst;
  });
  for (int th = 0; th < threads; ++th) {
    contacts += nContacts[static_cast<std::size_t>(th) * 8];
    maxOverlap = std::max(maxOverlap, worst[static_cast<std::size_t>(th) * 8]);
  }
}

void Simulation::Impl::computeForces() {
  contacts = 0;
  maxOverlap = -std::numeric_limits<double>::infinity();
  if (pairPass) {
    ScopedTimer timer(wallContact);
    (this->*pairPass)();
  }
  if (wallPass) {
    ScopedTimer timer(wallWalls);
    (this->*wallPass)();
  }
}

void Simulation::Impl::step() {
  if (fluid) {
    if (fluidCounter % fluidEvery == 0) {
      ScopedTimer timer(wallFluid);
      refreshCache();
      previousF = externalF;
      previousT = externalT;
      ParticleStateView view{cx, cv, cw, cr, time};
      fluid->exchange(view, externalF, externalT);
      // The new force already acts in this step's first half kick (f holds the old one).
      for (std::size_t i = 0; i < n; ++i) {
        f[i] += externalF[id[i]] - previousF[id[i]];
        t[i] += externalT[id[i]] - previousT[id[i]];
      }
    }
    ++fluidCounter;
  }
  {
    ScopedTimer timer(wallIntegration);
    (this->*startPass)();
  }
  if (4.0 * maxDisplacement2 > skin * skin) {
    // Body forces were just written into f/t; they travel with the particles through the sort.
    rebuild();
  }
  computeForces();
  {
    ScopedTimer timer(wallIntegration);
    finishKick();
  }
  time += dt;
  ++steps;
  ++version;
  checkOverlap();
}

void Simulation::Impl::checkOverlap() {
  if (maxOverlap <= options.maxOverlapFraction)
    return;
  // Cold path: find the worst contact and name it.
  double worst = -1.0;
  std::size_t a = 0, b = 0;
  std::string with;
  for (std::size_t i = 0; i < n && hasContact; ++i)
    for (std::uint32_t k = nbrStart[i]; k < nbrStart[i + 1]; ++k) {
      const std::size_t j = nbrJ[k];
      const double d = norm(x[j] + shiftTable[nbrShift[k]] - x[i]);
      const double ov = (r[i] + r[j] - d) / std::min(r[i], r[j]);
      if (ov > worst) {
        worst = ov;
        a = i;
        b = j;
        with = "particle " + std::to_string(id[j]);
      }
    }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < wallPoint.size(); ++k) {
      const double ov = (r[i] - dot(x[i] - wallPoint[k], wallNormal[k])) / r[i];
      if (ov > worst && invMass[i] > 0.0) {
        worst = ov;
        a = i;
        b = i;
        with = "wall '" + scene.walls[k].name + "'";
      }
    }
  (void)b;
  std::ostringstream msg;
  msg << "step " << steps << ": particle " << id[a] << " overlap " << percent(worst) << " of radius with "
      << with << " exceeds " << percent(options.maxOverlapFraction)
      << ": reduce run.rayleigh_fraction (or run.time_step) or raise the stiffness (young_modulus)";
  throw InstabilityError(msg.str(), steps, id[a]);
}

void Simulation::Impl::throwNonFinite() {
  for (std::size_t i = 0; i < n; ++i) {
    const char* what = nullptr;
    if (!std::isfinite(norm2(x[i])))
      what = "position";
    else if (!std::isfinite(norm2(v[i])))
      what = "velocity";
    else if (!std::isfinite(norm2(w[i])))
      what = "angular velocity";
    else if (!std::isfinite(norm2(f[i])) || !std::isfinite(norm2(t[i])))
      what = "force";
    if (what) {
      std::ostringstream msg;
      msg << "step " << steps << ": particle " << id[i] << " " << what
          << " is not finite (NaN or inf): reduce run.rayleigh_fraction (or run.time_step), or check the "
             "external (fluid) force and the van der Waals min_separation";
      throw InstabilityError(msg.str(), steps, id[i]);
    }
  }
  throw InstabilityError("step " + std::to_string(steps) + ": the state is not finite", steps, 0);
}

void Simulation::Impl::refreshCache() const {
  if (cacheStamp == version)
    return;
  cx.resize(n);
  cv.resize(n);
  cw.resize(n);
  cf.resize(n);
  ct.resize(n);
  cr.resize(n);
  cm.resize(n);
  cmat.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t s = id[i];
    Vec3 p = x[i];
    for (int k = 0; k < 3; ++k)
      if (periodic[k])
        p[k] -= len[k] * std::floor((p[k] - lo[k]) / len[k]);
    cx[s] = p;
    cv[s] = v[i];
    cw[s] = w[i];
    cf[s] = f[i];
    ct[s] = t[i];
    cr[s] = r[i];
    cm[s] = mass[i];
    cmat[s] = material[i];
  }
  cacheStamp = version;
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
  return impl_->n;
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
  return ParticleStateView{impl_->cx, impl_->cv, impl_->cw, impl_->cr, impl_->time};
}

Packing Simulation::packing() const {
  impl_->refreshCache();
  Packing p;
  p.box = impl_->scene.domain.box;
  p.periodic = impl_->periodic;
  p.centre = impl_->cx;
  p.radius = impl_->cr;
  return p;
}

std::span<Vec3> Simulation::externalForce() {
  if (!impl_->externalActive) {
    impl_->externalActive = true;
    impl_->chooseKernels();
  }
  return impl_->externalF;
}

std::span<Vec3> Simulation::externalTorque() {
  if (!impl_->externalActive) {
    impl_->externalActive = true;
    impl_->chooseKernels();
  }
  return impl_->externalT;
}

void Simulation::setFluidModel(std::unique_ptr<FluidModel> model) {
  impl_->fluid = std::move(model);
  impl_->fluidCounter = 0;
  if (impl_->fluid) {
    const double ratio = impl_->fluid->fluidTimeStep() / impl_->dt;
    if (!(ratio > 0.0) || !std::isfinite(ratio))
      throw std::invalid_argument("setFluidModel: fluid model '" + impl_->fluid->name() +
                                  "' reports a non-positive or non-finite fluidTimeStep()");
    impl_->fluidEvery = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(ratio)));
    impl_->externalActive = true;
    impl_->chooseKernels();
  }
}

const FluidModel* Simulation::fluidModel() const {
  return impl_->fluid.get();
}

std::vector<std::string> Simulation::activeEffects() const {
  return impl_->scene.effects.names();
}

std::vector<std::pair<std::string, double>> Simulation::effectWallSeconds() const {
  std::vector<std::pair<std::string, double>> out{{"neighbour_search", impl_->wallNeighbour},
                                                  {"contact", impl_->wallContact},
                                                  {"walls", impl_->wallWalls},
                                                  {"integration", impl_->wallIntegration}};
  if (impl_->fluid) {
    out.emplace_back("fluid", impl_->wallFluid);
    for (auto& [name, s] : impl_->fluid->componentWallSeconds())
      out.emplace_back("fluid:" + name, s);
  }
  return out;
}

double Simulation::kineticEnergy() const {
  const Impl& m = *impl_;
  double e = 0.0;
  for (std::size_t i = 0; i < m.n; ++i)
    if (m.invMass[i] > 0.0)
      e += 0.5 * m.mass[i] * norm2(m.v[i]) + 0.5 * m.inertia[i] * norm2(m.w[i]);
  return e;
}

double Simulation::Impl::elasticEnergy() const {
  // Hertz: integral of (4/3) E* sqrt(R*) delta^{3/2} d(delta) = (2/5) k_n delta^2 with k_n = (4/3) E* sqrt(R*
  // delta).
  double e = 0.0;
  if (!hasContact)
    return 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = nbrStart[i]; k < nbrStart[i + 1]; ++k) {
      const std::size_t j = nbrJ[k];
      const double overlap = r[i] + r[j] - norm(x[j] + shiftTable[nbrShift[k]] - x[i]);
      if (overlap > 0.0) {
        const double rStar = r[i] * r[j] / (r[i] + r[j]);
        const MaterialPair& mp = pairTable[static_cast<std::size_t>(material[i] * nMaterials + material[j])];
        e += 0.4 * mp.hertz43E * std::sqrt(rStar * overlap) * overlap * overlap;
      }
    }
    for (std::size_t k = 0; k < wallPoint.size(); ++k) {
      const double overlap = r[i] - dot(x[i] - wallPoint[k], wallNormal[k]);
      if (overlap > 0.0 && invMass[i] > 0.0) {
        const MaterialPair& mp =
            wallTable[k * static_cast<std::size_t>(nMaterials) + static_cast<std::size_t>(material[i])];
        e += 0.4 * mp.hertz43E * std::sqrt(r[i] * overlap) * overlap * overlap;
      }
    }
  }
  return e;
}

double Simulation::elasticEnergy() const {
  return impl_->elasticEnergy();
}

std::size_t Simulation::contactCount() const {
  return impl_->contacts;
}
double Simulation::maxOverlapFraction() const {
  return impl_->maxOverlap;
}
std::size_t Simulation::neighbourListBuilds() const {
  return impl_->builds;
}

} // namespace dem
