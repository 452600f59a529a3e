// Speed changes of the pore network (issue 11, item 5) leave its results unchanged: the factor
// CHOLMOD computes serially at one thread is the multi-thread one bit for bit, and a rebuild's
// permeability, pressures and forces do not depend on the thread count.
#include "dempnm/FlowNetwork.hpp"
#include "tests/pnm/PnmTestPackings.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <vector>

namespace {

struct Snapshot {
  double k = 0.0;
  std::vector<double> pressure;
  std::vector<dem::Vec3> force;
};

Snapshot rebuildWith(const dem::PermeabilityProblem& p, int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  dempnm::FlowNetwork net(p, dempnm::PnmOptions{});
  net.solve(1.0);
  net.computeForces();
  omp_set_num_threads(saved);
  Snapshot s;
  s.k = net.permeability();
  s.pressure = net.porePressure();
  s.force = net.particleForces();
  return s;
}

dem::PermeabilityProblem walledBed() {
  dem::PermeabilityProblem p = pnmtest::randomBed(0.40, 3000, {true, true, true}, 5);
  p.packing.periodic = {false, false, false};
  return p;
}

int processThreads() {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/task"))
    ++n;
  return n;
}

// At one thread nothing starts a thread: libgomp keeps its pool after a region, so a CHOLMOD
// region with its own thread count would leave threads behind. ctest runs each test in its own
// process, so the count starts at 1.
TEST(PnmSpeed, OneThreadRebuildStartsNoThread) {
  const int before = processThreads();
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  {
    dempnm::FlowNetwork net(walledBed(), dempnm::PnmOptions{});
    net.solve(1.0);
    net.solve(2.0);
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(processThreads(), before);
}

// 3 000 spheres in a walled box, rebuilt at one and at four threads: the same bits.
TEST(PnmSpeed, OneThreadFactorIsTheMultiThreadFactorBitForBit) {
  const dem::PermeabilityProblem p = walledBed();
  const Snapshot one = rebuildWith(p, 1), four = rebuildWith(p, 4);
  EXPECT_GT(one.k, 0.0);
  EXPECT_EQ(one.k, four.k);
  ASSERT_EQ(one.pressure.size(), four.pressure.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < one.pressure.size(); ++i)
    differ += one.pressure[i] != four.pressure[i] ? 1 : 0;
  EXPECT_EQ(differ, 0u) << "pores whose pressure depends on the thread count";
  ASSERT_EQ(one.force.size(), four.force.size());
  differ = 0;
  for (std::size_t i = 0; i < one.force.size(); ++i)
    differ += one.force[i].x != four.force[i].x || one.force[i].y != four.force[i].y ||
                      one.force[i].z != four.force[i].z
                  ? 1
                  : 0;
  EXPECT_EQ(differ, 0u) << "particles whose force depends on the thread count";
}

} // namespace
