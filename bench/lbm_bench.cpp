// LBM benchmarks (design.md): BM_StreamCopy (memory bandwidth, counter GBps) and BM_Lbm/<n>/<threads>
// (D3Q19 TRT double, fully periodic n^3, one full solver step per iteration with the production
// kernel, the default of lbm::SolverConfig; counters MLUPS, roofline_fraction, lattice_MiB). Each runs on 1
// and 2 OpenMP threads (second argument).
//
// Bytes per lattice update, stated honestly: 2 x 19 x 8 = 304 B in double (each population read
// once and written once; no write-allocate, the kernel writes with non-temporal stores), 152 B in
// float. The copy kernel is measured the same way: non-temporal stores, 16 B per copied double
// (read + write), so the ratio compares like with like. BM_StreamCopy also reports GBps_plain, the
// copy with ordinary stores (whose write-allocate traffic it does not count, as STREAM does not).
// roofline_fraction = MLUPS x 304 B / GBps of a copy pass run inside the same benchmark, same
// threads, so the ratio holds on a shared machine.
//
// BM_LbmKernel/<variant>/<n>/<threads> compares the kernel variants of lbm/StreamCollide.hpp
// (0 Direct, 1 Split, 2 Fused, 3 SplitPrefetch: two lattices) and lbm/InPlaceStream.hpp (4 InPlace,
// 5 InPlacePrefetch: one lattice, AA pattern) for docs/lbm.md, 'Kernel variants'. The in-place
// kernels move the same 304 B per update in double (each population read and written back once,
// no write-allocate: the lines were just read), so the same roofline applies.
//
// BM_LbmMovingParticles/<cells per diameter>/<threads>: the lattice of the periodic 7.5 d cell
// (suite periodic-cell) with its 403 spheres (eps = 0.5, dem::randomPacking) all moving, one full
// coupled step per iteration (re-map with covering/refilling, Bouzidi bounce-back and momentum
// exchange with the sandwiched-node damping, sweep), as lbm::LbmFluidModel runs it. Counters:
// MLUPS over all cells, MFLUPS over the fluid cells (the lattice stores and sweeps every cell, so
// MFLUPS = MLUPS x porosity of the lattice), the share of each component, particle_links,
// fluid_cells, rss_MiB (the process's resident memory after the run: the lattice, the geometry and
// the links, plus the fixture copy buffers of earlier benchmarks in the same run, 1 GiB, if BM_Lbm
// ran before).
// It shows what moving particles cost on top of the bare lattice of BM_Lbm. POREBENCH_LBM_KERNEL=<n>
// runs it with another kernel (the numbers of BM_LbmKernel), e.g. 3 for the two-lattice SplitPrefetch;
// POREBENCH_LBM_MAPPING=surface|shell|full picks the re-mapping scheme (lbm::MappingScheme; surface is
// the default), POREBENCH_LBM_PRECISION=double|float|single the storage, POREBENCH_LBM_COUPLED=previous
// the previous coupled kernels (Solver::setFastCoupling(false)) for old/new in one run. Per sub-stage
// of the step (lbm/StageProfile.hpp: geometry, cover_refill, ledger, bounce_particles, force_sum,
// bounce_walls, sweep): ms_<stage> (wall) and ms_<stage>_cpu (process CPU, all threads) per step,
// step_ms_cpu, and coupled_over_sweep_cpu = step CPU / sweep CPU (the target figure).
//
// The machine is shared: besides the wall-clock counters (the contract) every benchmark reports
// *_cpu counters computed from the process CPU time divided by the thread count, the rate the
// threads reached while they were running. Under heavy load the wall figures mostly measure the
// scheduler; the cpu figures (copy and lattice alike) stay comparable. Record `uptime` with any
// figure.
#include "dem/PackingGenerator.hpp"
#include "dem/Stopwatch.hpp"
#include "lbm/Solver.hpp"
#include "lbm/StreamCollide.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <immintrin.h>
#include <string>

namespace {

struct Rate {
  double wall = 0.0, cpu = 0.0;
};

// Best-of-`reps` copy bandwidth in GB/s (16 B per element) with non-temporal (or plain) stores.
Rate copyBandwidth(std::size_t n, int reps, bool nonTemporal) {
  static std::unique_ptr<double[], lbm::AlignedFree> a, b;
  static std::size_t size = 0;
  if (size < n) {
    a = lbm::allocateAligned<double>(n);
    b = lbm::allocateAligned<double>(n);
    size = n;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = 1.0;
      b[i] = 0.0;
    }
  }
  Rate best;
  const int threads = omp_get_max_threads();
  for (int r = 0; r < reps; ++r) {
    const dem::Stopwatch stopwatch;
    double* __restrict dst = b.get();
    const double* __restrict src = a.get();
    if (nonTemporal) {
#pragma omp parallel
      {
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; i += 8)
          _mm512_stream_pd(dst + i, _mm512_load_pd(src + i));
        _mm_sfence();
      }
    } else {
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        dst[i] = src[i];
    }
    const double s = stopwatch.wallSeconds();
    const double c = stopwatch.cpuSeconds() / threads;
    best.wall = std::max(best.wall, 16.0 * double(n) / s / 1e9);
    best.cpu = std::max(best.cpu, 16.0 * double(n) / c / 1e9);
    benchmark::DoNotOptimize(dst[n / 2]);
  }
  return best;
}

// Resident memory of the process (VmRSS of /proc/self/status), MiB; 0 where unreadable.
double residentMiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0)
      return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  return 0.0;
}

constexpr std::size_t copyElems = std::size_t(1) << 26;          // 2 x 512 MiB, far beyond the caches
constexpr std::size_t copyElemsInFixture = std::size_t(1) << 25; // 2 x 256 MiB short pass

void BM_StreamCopy(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Rate best;
  for (auto _ : state) {
    const Rate r = copyBandwidth(copyElems, 1, true);
    best.wall = std::max(best.wall, r.wall);
    best.cpu = std::max(best.cpu, r.cpu);
  }
  state.counters["GBps"] = best.wall;
  state.counters["GBps_cpu"] = best.cpu;
  state.counters["GBps_plain"] = copyBandwidth(copyElems, 3, false).wall;
  state.counters["threads"] = double(state.range(0));
}
BENCHMARK(BM_StreamCopy)->Arg(1)->Arg(2)->Iterations(10)->Unit(benchmark::kMillisecond)->UseRealTime();

void runLattice(benchmark::State& state, lbm::KernelVariant variant, int n, int threads,
                lbm::Precision precision = lbm::Precision::Double) {
  omp_set_num_threads(threads);
  if (const char* e = std::getenv("POREBENCH_LBM_CHUNK_BYTES")) // tuning experiments only
    lbm::chunkBufferBytes() = std::strtoul(e, nullptr, 10);
  lbm::SolverConfig c;
  c.nx = c.ny = c.nz = n;
  c.tau = 0.8;
  c.kernel = variant;
  c.precision = precision;
  auto solver = lbm::Solver::create(c);
  solver->initialise([](int x, int y, int z) {
    return lbm::CellState{1.0,
                          {0.01 * std::sin(0.1 * y), 0.01 * std::cos(0.1 * z), 0.01 * std::sin(0.1 * x)}};
  });
  solver->step(); // warm-up: first touch of the thread buffers
  const Rate copy = copyBandwidth(copyElemsInFixture, 3, true);
  double seconds = 0.0;
  const dem::Stopwatch run; // CPU over the whole loop: one CPU-clock read per step would cost 3.4 us
  for (auto _ : state) {
    const dem::Stopwatch step(dem::Stopwatch::Clocks::Wall);
    solver->step();
    seconds += step.wallSeconds();
  }
  const double cpu = run.cpuSeconds() / threads;
  const double updates = double(n) * n * n * double(state.iterations());
  const double mlups = updates / seconds / 1e6, mlupsCpu = updates / cpu / 1e6;
  const double valueBytes = precision == lbm::Precision::Double ? 8.0 : 4.0;
  const double bytesPerUpdate = 2.0 * 19.0 * valueBytes;
  state.counters["MLUPS"] = mlups;
  state.counters["GBps_copy"] = copy.wall;
  state.counters["roofline_fraction"] = mlups * bytesPerUpdate / (copy.wall * 1e3);
  state.counters["MLUPS_cpu"] = mlupsCpu;
  state.counters["roofline_fraction_cpu"] = mlupsCpu * bytesPerUpdate / (copy.cpu * 1e3);
  state.counters["threads"] = double(threads);
  state.counters["lattice_MiB"] =
      double(lbm::isInPlace(variant) || precision == lbm::Precision::Single ? 1 : 2) * 19.0 * valueBytes *
      double(n) * n * n / 1048576.0;
}

void BM_Lbm(benchmark::State& state) {
  runLattice(state, lbm::SolverConfig{}.kernel, static_cast<int>(state.range(0)),
             static_cast<int>(state.range(1)));
}
BENCHMARK(BM_Lbm)
    ->Args({64, 1})
    ->Args({64, 2})
    ->Args({128, 1})
    ->Args({128, 2})
    ->MinTime(2.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_LbmMovingParticles(benchmark::State& state) {
  const double cellsPerDiameter = static_cast<double>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  const double d = 1.0, side = 7.5 * d;
  const dem::Packing packing =
      dem::randomPacking({{0, 0, 0}, {side, side, side}}, {true, true, true}, 0.5, 0.5 * d, 0.0, 20190343);
  const int n = static_cast<int>(std::lround(side * cellsPerDiameter));
  const double dx = side / n;
  lbm::SolverConfig c;
  c.nx = c.ny = c.nz = n;
  c.tau = 0.6;
  c.magic = 0.25;
  c.boundaryLaw = lbm::BoundaryLaw::Bouzidi;
  if (const char* e = std::getenv("POREBENCH_LBM_KERNEL")) // comparisons only: a KernelVariant number
    c.kernel = static_cast<lbm::KernelVariant>(std::atoi(e));
  if (const char* e = std::getenv("POREBENCH_LBM_PRECISION")) // comparisons only: double, float, single
    c.precision = lbm::precisionFromName(e);
  if (const char* e = std::getenv("POREBENCH_LBM_MAPPING")) { // comparisons only: surface, shell, full
    const std::string m = e;
    c.mapping = m == "full" ? lbm::MappingScheme::Full
                            : (m == "shell" ? lbm::MappingScheme::Shell : lbm::MappingScheme::Surface);
  }
  auto solver = lbm::Solver::create(c);
  if (const char* e = std::getenv("POREBENCH_LBM_COUPLED")) // comparisons only: previous, fast
    solver->setFastCoupling(std::string(e) != "previous");
  solver->geometry().buildWallLinks();
  solver->setRemapEachStep(true);
  solver->setBodyForce({0.0, 0.0, 1e-5});
  solver->initialise([](int, int, int) { return lbm::CellState{1.0, {}}; });
  std::vector<lbm::LatticeSphere> spheres(packing.size());
  for (std::size_t p = 0; p < spheres.size(); ++p) {
    spheres[p].radius = packing.radius[p] / dx;
    spheres[p].velocity = {0.002 * std::sin(1.0 * p), 0.002 * std::cos(2.0 * p), 0.004 * std::sin(3.0 * p)};
    spheres[p].angularVelocity = {0.0, 0.001, 0.0};
  }
  long t = 0;
  const auto place = [&] {
    for (std::size_t p = 0; p < spheres.size(); ++p)
      for (int a = 0; a < 3; ++a)
        spheres[p].centre[a] =
            std::fmod(packing.centre[p][a] / dx - 0.5 + spheres[p].velocity[a] * t + 10.0 * n, n);
    solver->setParticles(spheres);
    ++t;
  };
  place();
  solver->mapParticles();
  solver->step();
  solver->stageProfile().enable(true);
  const auto before = solver->componentSeconds();
  const auto stagesBefore = solver->stageProfile().times();
  double seconds = 0.0, cpuSeconds = 0.0;
  for (auto _ : state) {
    place();
    const dem::Stopwatch step;
    solver->step();
    seconds += step.wallSeconds();
    cpuSeconds += step.cpuSeconds();
  }
  const auto after = solver->componentSeconds();
  const auto stagesAfter = solver->stageProfile().times();
  const double steps = double(state.iterations());
  state.counters["MLUPS"] = double(n) * n * n * steps / seconds / 1e6;
  for (std::size_t k = 0; k < after.size(); ++k)
    state.counters["share_" + after[k].first] = (after[k].second - before[k].second) / seconds;
  // Per sub-stage (StageProfile.hpp): ms per step, wall and process CPU (all threads), and the
  // coupled step over the sweep in CPU time (coupled_over_sweep_cpu, the target figure).
  double sweepCpu = 0.0;
  for (std::size_t k = 0; k < stagesAfter.size(); ++k) {
    const auto& [name, t] = stagesAfter[k];
    const double wall = t.wall - stagesBefore[k].second.wall, cpu = t.cpu - stagesBefore[k].second.cpu;
    if (name == "halo" || name == "open")
      continue;
    state.counters["ms_" + name] = 1e3 * wall / steps;
    state.counters["ms_" + name + "_cpu"] = 1e3 * cpu / steps;
    if (name == "sweep")
      sweepCpu = cpu;
  }
  state.counters["step_ms_cpu"] = 1e3 * cpuSeconds / steps;
  state.counters["coupled_over_sweep_cpu"] = sweepCpu > 0.0 ? cpuSeconds / sweepCpu : 0.0;
  state.counters["particle_links"] = double(solver->geometry().particleLinkCount());
  const double fluidCells = double(solver->geometry().fluidCellCount());
  state.counters["fluid_cells"] = fluidCells;
  state.counters["MFLUPS"] = fluidCells * double(state.iterations()) / seconds / 1e6;
  state.counters["rss_MiB"] = residentMiB();
  state.counters["threads"] = double(threads);
}
BENCHMARK(BM_LbmMovingParticles)
    ->Args({8, 1})
    ->Args({8, 2})
    ->Args({16, 1})
    ->Args({16, 2})
    ->Args({24, 2})
    ->MinTime(2.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// BM_LbmPrecision/<0 double, 1 float, 2 single>/<n>/<threads>: the default kernel with the
// populations in double, float (float arithmetic) or single (float storage of f_i - w_i, double
// arithmetic; lbm/Storage.hpp). roofline_fraction counts 2 x 19 x 4 B per update for the last two.
void BM_LbmPrecision(benchmark::State& state) {
  runLattice(state, lbm::SolverConfig{}.kernel, static_cast<int>(state.range(1)),
             static_cast<int>(state.range(2)), static_cast<lbm::Precision>(state.range(0)));
}
BENCHMARK(BM_LbmPrecision)
    ->ArgsProduct({{0, 1, 2}, {128}, {2}})
    ->MinTime(2.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_LbmKernel(benchmark::State& state) {
  runLattice(state, static_cast<lbm::KernelVariant>(state.range(0)), static_cast<int>(state.range(1)),
             static_cast<int>(state.range(2)));
}
BENCHMARK(BM_LbmKernel)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5}, {128}, {1, 2}})
    ->MinTime(2.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace
