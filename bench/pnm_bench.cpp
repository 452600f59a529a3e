// Pore-network benchmarks (design.md contract):
//   BM_PnmRebuild/<N>          walled box (inlet/outlet along z, walls on x and y): tessellation +
//                              geometry + conductances + analysis + factorisation + solve + forces
//   BM_PnmRebuildUnmerged/<N>  the same with pore_merge = none (every cell a pore; the merge's cost)
//   BM_PnmResolve/<N>          new pressures (triangular solves, fluxes) on the unchanged network
//   BM_PnmResolveFloat(Periodic)/<N>: the re-solve with pressure_solve = float_refined
//   BM_PnmRebuildPeriodic/<N>, BM_PnmResolvePeriodic/<N>: the same on a fully periodic cell
//                              (pressure jump along z).
// Packings: dem::randomPacking, porosity 0.40, radii +-20 %, generated once per N in a periodic
// cube (the walled variant uses the same spheres in a walled box; spheres may cross the walls).
// Counters: pores, throats, factor nonzeros and the per-component seconds of one rebuild, wall
// (<name>_s) and process CPU (<name>_cpu_s, all threads: Google Benchmark's "CPU" column is the
// main thread's only and misses library threads such as CHOLMOD's); process_cpu_s per iteration.
// Peer: YADE 2023.02a FlowEngine on the same spheres, one thread, measured by
// tools/pnm-vs-yade-speed.sh (docs/pnm.md, 'Speed against YADE'; issue 3 had quoted 1.2 s walled,
// 4.4 s periodic, re-solve ~10 ms). Sample run:
//   build-pnm/bench/porebench_bench --benchmark_filter='BM_Pnm' --benchmark_min_time=1
#include "PnmBenchPacking.hpp"
#include "dem/Stopwatch.hpp"
#include "dempnm/FlowNetwork.hpp"

#include <benchmark/benchmark.h>

#include <map>

namespace {

const dem::PermeabilityProblem& benchProblem(int n, bool periodic) {
  static std::map<std::pair<int, bool>, dem::PermeabilityProblem> cache;
  auto it = cache.find({n, periodic});
  if (it != cache.end())
    return it->second;
  return cache.emplace(std::make_pair(n, periodic), pnmbench::benchProblem(n, periodic)).first->second;
}

void reportNetwork(benchmark::State& state, const dempnm::FlowNetwork& net) {
  int particles = 0;
  for (const dempnm::Site& s : net.tessellation().sites)
    particles += s.particle >= 0 && s.shift == std::array<int, 3>{0, 0, 0} ? 1 : 0;
  state.counters["particles"] = particles;
  state.counters["pores"] = static_cast<double>(net.tessellation().pores.size());
  state.counters["throats"] = static_cast<double>(net.tessellation().throats.size());
  state.counters["factor_nnz"] = static_cast<double>(net.factorNonzeros());
}

void rebuild(benchmark::State& state, bool periodic, const char* merge = "coincident") {
  const auto& p = benchProblem(static_cast<int>(state.range(0)), periodic);
  std::map<std::string, double> seconds, cpuSeconds;
  double k = 0.0, processCpu = 0.0;
  dempnm::PnmOptions options;
  options.poreMerge = merge;
  for (auto _ : state) {
    const double cpu0 = dem::processCpuSeconds();
    dempnm::FlowNetwork net(p, options);
    net.solve(1.0);
    net.computeForces();
    k = net.permeability();
    benchmark::DoNotOptimize(k);
    processCpu += dem::processCpuSeconds() - cpu0;
    for (const auto& [name, s] : net.componentSeconds())
      seconds[name] += s;
    for (const auto& [name, s] : net.componentCpuSeconds())
      cpuSeconds[name] += s;
    reportNetwork(state, net);
  }
  const auto perIteration = [&](double s) { return s / static_cast<double>(state.iterations()); };
  for (const auto& [name, s] : seconds)
    state.counters[name + "_s"] = perIteration(s);
  for (const auto& [name, s] : cpuSeconds)
    state.counters[name + "_cpu_s"] = perIteration(s);
  state.counters["process_cpu_s"] = perIteration(processCpu);
  state.counters["k_over_d2"] = k / (1e-3 * 1e-3);
}

void resolve(benchmark::State& state, bool periodic, const char* pressureSolve = "double",
             double tolerance = 1e-10) {
  const auto& p = benchProblem(static_cast<int>(state.range(0)), periodic);
  dempnm::PnmOptions options;
  options.pressureSolve = pressureSolve;
  options.pressureSolveTolerance = tolerance;
  dempnm::FlowNetwork net(p, options);
  double dp = 1.0, processCpu = 0.0;
  for (auto _ : state) {
    dp += 1.0;
    const double cpu0 = dem::processCpuSeconds();
    net.solve(dp);
    processCpu += dem::processCpuSeconds() - cpu0;
    benchmark::DoNotOptimize(net.flowRate());
  }
  reportNetwork(state, net);
  state.counters["process_cpu_s"] = processCpu / static_cast<double>(state.iterations());
  state.counters["k_over_d2"] = net.permeability() / (1e-3 * 1e-3);
  state.counters["solve_residual"] = net.solveResidual();
  state.counters["refinements"] = net.solveRefinements();
}

void BM_PnmRebuild(benchmark::State& state) {
  rebuild(state, false);
}
// The network before issue 11 (pore_merge = none), for the cost of the merge in one run.
void BM_PnmRebuildUnmerged(benchmark::State& state) {
  rebuild(state, false, "none");
}
void BM_PnmResolve(benchmark::State& state) {
  resolve(state, false);
}
// The same re-solve with a float copy of the factor and one refinement step (pressure_solve =
// float_refined, dempnm/FloatFactor.hpp), for the ratio against BM_PnmResolve in one run.
void BM_PnmResolveFloat(benchmark::State& state) {
  resolve(state, false, "float_refined");
}
void BM_PnmResolveFloatPeriodic(benchmark::State& state) {
  resolve(state, true, "float_refined");
}
// float_refined to a relative residual of 1e-6 (for the cost of the refinement step).
void BM_PnmResolveFloatLoose(benchmark::State& state) {
  resolve(state, false, "float_refined", 1e-6);
}
void BM_PnmRebuildPeriodic(benchmark::State& state) {
  rebuild(state, true);
}
void BM_PnmResolvePeriodic(benchmark::State& state) {
  resolve(state, true);
}

BENCHMARK(BM_PnmRebuild)->Arg(1000)->Arg(8000)->Arg(64000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PnmRebuildUnmerged)->Arg(1000)->Arg(8000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PnmResolve)->Arg(1000)->Arg(8000)->Arg(64000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PnmResolveFloat)->Arg(1000)->Arg(8000)->Arg(64000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PnmResolveFloatLoose)->Arg(8000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PnmResolveFloatPeriodic)->Arg(1000)->Arg(8000)->Arg(64000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PnmRebuildPeriodic)->Arg(1000)->Arg(8000)->Arg(64000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PnmResolvePeriodic)->Arg(1000)->Arg(8000)->Arg(64000)->Unit(benchmark::kMillisecond);

} // namespace
