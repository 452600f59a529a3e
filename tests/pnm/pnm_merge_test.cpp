// Merged pores and windows (dempnm/PoreMerge.hpp, issue 11):
// - SC arrays: the co-spherical cells of one cube are one pore, the two triangles of a square
//   face one window (counts checked exactly for a periodic 2 x 2 x 2 array: 8 pores, 24 windows);
// - "none" reproduces the unmerged network (every cell a pore, every facet a window);
// - the -dV/dt term of the paper's Eq. 4 enters the merged balance: sum of the window fluxes of a
//   merged pore = - sum of its cells' dV/dt, for SC (coincident) and random packings
//   (inscribed_overlap), and the merge is rebuilt with a new FlowNetwork (re-tessellation) and kept
//   by updatePositions;
// - mass and force balance hold with merging.
#include "dempnm/FlowNetwork.hpp"
#include "dempnm/Permeability.hpp"
#include "tests/pnm/PnmTestPackings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace {

using dempnm::FlowNetwork;
using dempnm::PnmOptions;
using pnmtest::diagnostic;

PnmOptions withMerge(const char* mode, double overlap = 1.0) {
  PnmOptions o;
  o.poreMerge = mode;
  o.mergeOverlap = overlap;
  return o;
}

// max over merged pores with a free pressure of |sum window fluxes + sum cell dV/dt| / |Q|.
double mergedBalanceError(const FlowNetwork& net, const std::vector<double>& rate) {
  const auto& m = net.merged();
  std::vector<double> balance(m.poreCount, 0.0);
  std::vector<char> fixed(m.poreCount, 0);
  for (std::size_t c = 0; c < rate.size(); ++c) {
    balance[m.poreOf[c]] += rate[c];
    for (int s : net.tessellation().pores[c].site)
      if (net.tessellation().sites[s].face >= 0)
        fixed[m.poreOf[c]] = 1; // inlet/outlet pores are Dirichlet
  }
  for (std::size_t t = 0; t < net.tessellation().throats.size(); ++t) {
    const int w = m.windowOf[t];
    if (w < 0)
      continue;
    const auto& win = m.windows[w];
    const double q = m.windowSign[t] * net.throatFlux()[t];
    if (win.pore[0] == win.pore[1])
      continue;
    balance[win.pore[0]] += q;
    balance[win.pore[1]] -= q;
  }
  double worst = 0.0;
  for (int i = 0; i < m.poreCount; ++i)
    if (!fixed[i])
      worst = std::max(worst, std::abs(balance[i]));
  return worst / std::abs(net.flowRate());
}

std::vector<double> randomRates(std::size_t n, double scale, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> r(n);
  for (double& x : r)
    x = scale * u(rng);
  return r;
}

TEST(PnmMerge, SimpleCubicCubesAreOnePoreAndSquareFacesOneWindow) {
  const auto p = pnmtest::simpleCubic(0.343, 2);
  FlowNetwork merged(p, withMerge("coincident"));
  EXPECT_EQ(merged.merged().poreCount, 8);        // one pore per cube of the periodic 2x2x2 array
  EXPECT_EQ(merged.merged().windows.size(), 24u); // 3 faces per cube
  FlowNetwork plain(p, withMerge("none"));
  EXPECT_EQ(plain.merged().poreCount, static_cast<int>(plain.tessellation().pores.size()));
  EXPECT_EQ(plain.merged().windows.size(), plain.tessellation().throats.size());
  EXPECT_EQ(plain.merged().mergedCells, 0);
  EXPECT_GT(plain.tessellation().pores.size(), 8u * 4u); // the split the merge undoes
}

TEST(PnmMerge, NoneIsTheUnmergedNetworkBitForBitOnARandomBed) {
  // A random packing has no coincident power centres: coincident == none, exactly, for both laws
  // (so the Chareyre-law agreement with YADE, which does not merge, is untouched).
  const auto p = pnmtest::randomBed(0.42, 250, {true, true, true}, 21);
  for (const char* law : {"thompson_fogler", "chareyre_hydraulic_radius"}) {
    PnmOptions none = withMerge("none"), coincident = withMerge("coincident");
    none.conductance = coincident.conductance = law;
    const auto a = dempnm::computePermeability(p, none);
    const auto b = dempnm::computePermeability(p, coincident);
    EXPECT_EQ(diagnostic(b, "merged_cells"), 0.0) << law;
    EXPECT_EQ(a.permeability_m2, b.permeability_m2) << law;
  }
}

TEST(PnmMerge, MergedBalanceCarriesTheVolumeRate) {
  struct Case {
    dem::PermeabilityProblem problem;
    PnmOptions options;
    const char* name;
  };
  auto sc = pnmtest::simpleCubic(0.343, 3);
  sc.packing.periodic = {true, true, false}; // inlet/outlet along z, so the rates can drain
  const Case cases[] = {{sc, withMerge("coincident"), "SC coincident"},
                        {pnmtest::randomBed(0.44, 250, {true, true, false}, 41),
                         withMerge("inscribed_overlap"), "random inscribed_overlap"}};
  for (const Case& c : cases) {
    FlowNetwork net(c.problem, c.options);
    ASSERT_GT(net.merged().mergedCells, 0) << c.name;
    net.solve(1.0);
    const double q0 = net.flowRate();
    const auto rate = randomRates(net.tessellation().pores.size(), 1e-3 * q0, 3);
    net.solve(1.0, rate);
    EXPECT_LT(net.massResidualRelative(), 1e-10) << c.name;
    EXPECT_LT(mergedBalanceError(net, rate), 1e-9) << c.name;
    net.computeForces();
    EXPECT_LT(net.forceBalanceRelativeError(), 1e-8) << c.name;
    // Same topology, moved particles: the grouping is kept and the balance still holds.
    auto moved = c.problem.packing.centre;
    for (auto& x : moved)
      x.z += 1e-3 * c.problem.packing.radius[0];
    const int groups = net.merged().poreCount;
    net.updatePositions(moved);
    EXPECT_EQ(net.merged().poreCount, groups) << c.name;
    net.solve(1.0, rate);
    EXPECT_LT(mergedBalanceError(net, rate), 1e-9) << c.name;
  }
}

TEST(PnmMerge, InscribedOverlapMergesMoreAsTheOverlapFractionGrows) {
  const auto p = pnmtest::randomBed(0.40, 250, {true, true, true}, 11);
  int previous = -1;
  for (double f : {0.25, 0.5, 1.0}) {
    const auto r = dempnm::computePermeability(p, withMerge("inscribed_overlap", f));
    const int cells = static_cast<int>(diagnostic(r, "merged_cells"));
    EXPECT_GT(cells, previous) << f;
    EXPECT_LT(r.force_balance_rel_error, 1e-8) << f;
    EXPECT_LT(diagnostic(r, "mass_residual_rel"), 1e-10) << f;
    previous = cells;
  }
}

TEST(PnmMerge, UnknownModeIsRejectedNamingTheChoices) {
  const auto p = pnmtest::simpleCubic(0.343, 2);
  try {
    dempnm::computePermeability(p, withMerge("bodies"));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("coincident"), std::string::npos) << e.what();
  }
}

} // namespace
