// Speed changes of the pore network (issue 11, item 5) leave its results unchanged: the factor
// CHOLMOD computes serially at one thread is the multi-thread one bit for bit, and a rebuild's
// permeability, pressures and forces do not depend on the thread count; the hydraulic radius is
// computed only for a law that reads it, and leaving it out changes no other geometry.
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

// thompson_fogler does not read R_h, so the network skips its pyramids (third session): every other
// facet and pore quantity is the same bit for bit, and chareyre_hydraulic_radius still gets R_h.
TEST(PnmSpeed, HydraulicRadiusOnlyWhenTheLawReadsIt) {
  const dem::PermeabilityProblem p = walledBed();
  dempnm::PnmOptions chareyre;
  chareyre.conductance = "chareyre_hydraulic_radius";
  const dempnm::FlowNetwork tf(p, dempnm::PnmOptions{}), ch(p, chareyre);
  const auto& a = tf.geometry().throats;
  const auto& b = ch.geometry().throats;
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0, withRadius = 0, withoutRadius = 0;
  for (std::size_t t = 0; t < a.size(); ++t) {
    differ += a[t].fluidArea != b[t].fluidArea || a[t].totalArea != b[t].totalArea ||
                      a[t].length != b[t].length || a[t].wettedPerimeter != b[t].wettedPerimeter ||
                      a[t].sectorAngle != b[t].sectorAngle || a[t].solidShare != b[t].solidShare ||
                      a[t].perimeterShare != b[t].perimeterShare
                  ? 1
                  : 0;
    withoutRadius += a[t].hydraulicRadius != 0.0 || a[t].pyramidVoid != 0.0 ? 1 : 0;
    withRadius += b[t].hydraulicRadius > 0.0 ? 1 : 0;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(withoutRadius, 0u) << "R_h computed for thompson_fogler";
  EXPECT_GT(withRadius, a.size() / 2) << "chareyre_hydraulic_radius lost its R_h";
  const auto& pa = tf.geometry().pores;
  const auto& pb = ch.geometry().pores;
  ASSERT_EQ(pa.size(), pb.size());
  differ = 0;
  for (std::size_t i = 0; i < pa.size(); ++i)
    differ += pa[i].volume != pb[i].volume || pa[i].voidVolume != pb[i].voidVolume ? 1 : 0;
  EXPECT_EQ(differ, 0u);
}

} // namespace
