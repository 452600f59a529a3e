// LBM benchmarks (design.md): BM_StreamCopy (memory bandwidth, counter GBps) and BM_Lbm/<n>/<threads>
// (D3Q19 TRT double, fully periodic n^3, one full solver step per iteration with the production
// kernel SplitPrefetch; counters MLUPS and roofline_fraction). Each runs on 1 and 2 OpenMP threads (second
// argument).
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
// (0 Direct, 1 Split, 2 Fused, 3 SplitPrefetch) for the notes.
//
// The machine is shared: besides the wall-clock counters (the contract) every benchmark reports
// *_cpu counters computed from the process CPU time divided by the thread count, the rate the
// threads reached while they were running. Under heavy load the wall figures mostly measure the
// scheduler; the cpu figures (copy and lattice alike) stay comparable. Record `uptime` with any
// figure.
#include "lbm/Solver.hpp"
#include "lbm/StreamCollide.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <immintrin.h>

namespace {

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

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
    const double c0 = processCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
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
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double c = (processCpuSeconds() - c0) / threads;
    best.wall = std::max(best.wall, 16.0 * double(n) / s / 1e9);
    best.cpu = std::max(best.cpu, 16.0 * double(n) / c / 1e9);
    benchmark::DoNotOptimize(dst[n / 2]);
  }
  return best;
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

void runLattice(benchmark::State& state, lbm::KernelVariant variant, int n, int threads) {
  omp_set_num_threads(threads);
  if (const char* e = std::getenv("POREBENCH_LBM_CHUNK_BYTES")) // tuning experiments only
    lbm::chunkBufferBytes() = std::strtoul(e, nullptr, 10);
  lbm::SolverConfig c;
  c.nx = c.ny = c.nz = n;
  c.tau = 0.8;
  c.kernel = variant;
  auto solver = lbm::Solver::create(c);
  solver->initialise([](int x, int y, int z) {
    return lbm::CellState{1.0,
                          {0.01 * std::sin(0.1 * y), 0.01 * std::cos(0.1 * z), 0.01 * std::sin(0.1 * x)}};
  });
  solver->step(); // warm-up: first touch of the thread buffers
  const Rate copy = copyBandwidth(copyElemsInFixture, 3, true);
  double seconds = 0.0;
  const double c0 = processCpuSeconds();
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    solver->step();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double cpu = (processCpuSeconds() - c0) / threads;
  const double updates = double(n) * n * n * double(state.iterations());
  const double mlups = updates / seconds / 1e6, mlupsCpu = updates / cpu / 1e6;
  constexpr double bytesPerUpdate = 2.0 * 19.0 * 8.0;
  state.counters["MLUPS"] = mlups;
  state.counters["GBps_copy"] = copy.wall;
  state.counters["roofline_fraction"] = mlups * bytesPerUpdate / (copy.wall * 1e3);
  state.counters["MLUPS_cpu"] = mlupsCpu;
  state.counters["roofline_fraction_cpu"] = mlupsCpu * bytesPerUpdate / (copy.cpu * 1e3);
  state.counters["threads"] = double(threads);
}

void BM_Lbm(benchmark::State& state) {
  runLattice(state, lbm::KernelVariant::Split, static_cast<int>(state.range(0)),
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

void BM_LbmKernel(benchmark::State& state) {
  runLattice(state, static_cast<lbm::KernelVariant>(state.range(0)), static_cast<int>(state.range(1)),
             static_cast<int>(state.range(2)));
}
BENCHMARK(BM_LbmKernel)
    ->ArgsProduct({{0, 1, 2, 3}, {128}, {1, 2}})
    ->MinTime(2.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace
