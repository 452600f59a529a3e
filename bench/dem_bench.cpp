// DEM benchmarks. BM_DemSettling/<particles>: the reference bed of issue 2 item 7 — spheres of
// R = 1 mm, 2500 kg/m^3, E = 1e7 Pa, nu = 0.3, e = 0.5, mu_s = 0.5, mu_r = 0.1; box 40 x 40 mm
// periodic in x and y with a floor at z = 0; inserted at solid fraction 0.25 (dem::loosePacking);
// dt = 0.2 Rayleigh step; timed over the first 10 000 steps of settling (set-up excluded: the
// packing is built before the loop and the Simulation constructed under PauseTiming; one iteration
// is the 10 000 steps). For more particles the box grows in x and y at the same insertion height,
// so the bed depth stays the same. Threads: OMP_NUM_THREADS (counter `threads`).
//
// Sample runs:
//   OMP_NUM_THREADS=1 build-dem/bench/porebench_bench --benchmark_filter=BM_DemSettling
//   OMP_NUM_THREADS=2 build-dem/bench/porebench_bench --benchmark_filter=BM_DemSettling/3500
#include "dem/PackingGenerator.hpp"
#include "dem/Simulation.hpp"
#include "dem/Stopwatch.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <numbers>

namespace {

dem::Scene settlingScene(int particles) {
  const double r = 1e-3;
  const double side = 0.04 * std::sqrt(particles / 3500.0);
  const double solid = particles * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double height = solid / (0.25 * side * side); // 36.65 mm for every size
  const dem::Box region{{0, 0, 0}, {side, side, height}};
  dem::Scene s;
  s.domain.box = {{0, 0, 0}, {side, side, region.hi.z}};
  s.domain.periodic = {true, true, false};
  dem::Material m;
  m.name = "bead";
  m.density = 2500.0;
  m.youngModulus = 1e7;
  m.poissonRatio = 0.3;
  m.restitution = 0.5;
  m.slidingFriction = 0.5;
  m.rollingFriction = 0.1;
  s.materials.push_back(m);
  dem::PlaneWall floor;
  floor.name = "floor";
  floor.normal = {0, 0, 1};
  s.walls.push_back(floor);
  s.effects.gravity = dem::GravityEffect{};
  s.effects.hertzMindlin = dem::HertzMindlinEffect{};
  s.effects.slidingFriction = dem::SlidingFrictionEffect{};
  s.effects.rollingFriction = dem::RollingFrictionEffect{};
  s.run.rayleighFraction = 0.2;
  const dem::Packing p = dem::loosePacking(region, {true, true, false}, r, 0.0, 42, 0.25);
  for (std::size_t i = 0; i < p.size(); ++i) {
    dem::ParticleInit pi;
    pi.position = p.centre[i];
    pi.radius = p.radius[i];
    s.particles.push_back(pi);
  }
  return s;
}

void BM_DemSettling(benchmark::State& state) {
  const dem::Scene scene = settlingScene(static_cast<int>(state.range(0)));
  constexpr int kSteps = 10000;
  double seconds = 0.0;
  std::size_t builds = 0, contacts = 0;
  double cpuSeconds = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    dem::Simulation sim(scene);
    state.ResumeTiming();
    const dem::Stopwatch stopwatch;
    for (int s = 0; s < kSteps; ++s)
      sim.step();
    cpuSeconds += stopwatch.cpuSeconds();
    seconds += stopwatch.wallSeconds();
    builds = sim.neighbourListBuilds();
    contacts = sim.contactCount();
    benchmark::DoNotOptimize(sim.kineticEnergy());
  }
  const double particleSteps = static_cast<double>(scene.particles.size()) * kSteps * state.iterations();
  state.counters["particle_steps_per_s"] = particleSteps / seconds; // wall clock
  // Process CPU time (all threads): on a loaded machine this is the load-robust single-thread figure.
  state.counters["particle_steps_per_cpu_s"] = particleSteps / cpuSeconds;
  state.counters["particles"] = static_cast<double>(scene.particles.size());
  state.counters["threads"] = omp_get_max_threads();
  state.counters["list_builds"] = static_cast<double>(builds);
  state.counters["contacts_at_end"] = static_cast<double>(contacts);
}

BENCHMARK(BM_DemSettling)->Arg(3500)->Arg(30000)->Unit(benchmark::kSecond);

} // namespace
