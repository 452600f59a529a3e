// Incremental re-mapping of moving spheres (Geometry::updateParticles, lbm/MappingIncremental.cpp)
// against the full re-map (Geometry::mapParticles): two geometries follow the same moving packing;
// after every call the owner of every cell, every particle link (cells, direction, owner, q,
// second node, arm) in order, and the covered and uncovered cells must be equal (==: the same
// predicates on the same arithmetic). Moves of 0.05-0.6 cells per call, periodic wrap, overlapping
// spheres, Bouzidi fractions; one call moves a sphere by 2 cells (the fallback to the full map).
// Tolerance: none, both paths evaluate the same predicates on the same numbers.
#include "dem/PackingGenerator.hpp"
#include "lbm/Mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace lbm;

void expectSameGeometry(const Geometry& a, const Geometry& b, int step) {
  ASSERT_EQ(a.owners(), b.owners()) << "owners, step " << step;
  const auto &la = a.particleLinks(), &lb = b.particleLinks();
  ASSERT_EQ(la.size(), lb.size()) << "links, step " << step;
  for (std::size_t k = 0; k < la.size(); ++k) {
    ASSERT_EQ(la[k].fluid, lb[k].fluid) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].solid, lb[k].solid) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].second, lb[k].second) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].owner, lb[k].owner) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].dir, lb[k].dir) << "link " << k << " step " << step;
    ASSERT_EQ(la[k].q, lb[k].q) << "link " << k << " step " << step;
    for (int d = 0; d < 3; ++d)
      ASSERT_EQ(la[k].arm[d], lb[k].arm[d]) << "link " << k << " step " << step;
  }
  const auto same = [&](const std::vector<Geometry::Change>& ca, const std::vector<Geometry::Change>& cb) {
    ASSERT_EQ(ca.size(), cb.size()) << "covered/uncovered, step " << step;
    for (std::size_t k = 0; k < ca.size(); ++k) {
      ASSERT_EQ(ca[k].cell, cb[k].cell) << "step " << step << " entry " << k << " of " << ca.size()
                                        << (&ca == &a.covered() ? " covered" : " uncovered");
      ASSERT_EQ(ca[k].particle, cb[k].particle) << "step " << step;
      for (int d = 0; d < 3; ++d)
        ASSERT_EQ(ca[k].arm[d], cb[k].arm[d]) << "step " << step;
    }
  };
  same(a.covered(), b.covered());
  same(a.uncovered(), b.uncovered());
}

TEST(LbmIncrementalMapping, EqualsFullRemapOnAMovingPeriodicPacking) {
  const double side = 7.5, cellsPerDiameter = 8.0;
  const dem::Packing packing =
      dem::randomPacking({{0, 0, 0}, {side, side, side}}, {true, true, true}, 0.5, 0.5, 0.0, 20190343);
  const int n = static_cast<int>(std::lround(side * cellsPerDiameter));
  const double dx = side / n;
  const GridShape g = GridShape::make(n, n, n, sizeof(double));
  Geometry full(g, {true, true, true}), incremental(g, {true, true, true});
  std::vector<LatticeSphere> s(packing.size());
  for (std::size_t p = 0; p < s.size(); ++p) {
    s[p].radius = packing.radius[p] / dx;
    for (int a = 0; a < 3; ++a)
      s[p].centre[a] = packing.centre[p][a] / dx - 0.5;
  }
  std::size_t covered = 0, uncovered = 0;
  for (int step = 0; step < 24; ++step) {
    for (std::size_t p = 0; p < s.size(); ++p) {
      const double swing = std::cos(0.7 * step); // back and forth: overlaps stay bounded
      const dem::Vec3 v{0.25 * std::sin(1.0 * p) * swing, 0.25 * std::cos(2.0 * p) * swing,
                        0.25 * std::sin(3.0 * p) * swing};
      for (int a = 0; a < 3; ++a)
        s[p].centre[a] = std::fmod(s[p].centre[a] + v[a] + n, double(n));
    }
    if (step == 12)
      s[5].centre.x = std::fmod(s[5].centre.x + 2.0, double(n)); // more than one cell: full map
    full.mapParticles(s, BoundaryLaw::Bouzidi);
    incremental.updateParticles(s, BoundaryLaw::Bouzidi);
    expectSameGeometry(full, incremental, step);
    if (::testing::Test::HasFatalFailure())
      return;
    covered += full.covered().size();
    uncovered += full.uncovered().size();
  }
  EXPECT_GT(covered, 1000u); // the spheres did move
  EXPECT_GT(uncovered, 1000u);
  const auto [fullMaps, shellMaps] = incremental.mappingCounts();
  EXPECT_GE(fullMaps, 2u); // the first call and the jump of step 12
  EXPECT_GE(shellMaps, 12u) << "the incremental path ran too rarely to be tested";
  std::printf("incremental mapping: %zu full maps, %zu shell updates\n", fullMaps, shellMaps);
}

} // namespace
