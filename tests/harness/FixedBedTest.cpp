// harness/comparison/FixedBed.hpp: the Richardson extrapolation against a closed-form series, the
// stored LBM drag series (reference/lbm_drag) against the values docs/suites.md states, the
// distinguishability rule, and the drag arrays' solid fraction.
#include "harness/comparison/FixedBed.hpp"

#include "reference/lbm_drag/lbm_drag.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace harness::comparison;

// F(N) = F_inf + C N^-p exactly, at the drag suite's resolutions (refinement ratios 4/3 and 3/2):
// the extrapolation returns F_inf and p, and the floor is |F(24) / F_inf - 1|.
TEST(FixedBed, RichardsonRecoversAClosedFormSeries) {
  for (double p : {1.0, 1.7, 2.0, 3.7})
    for (double c : {-30.0, 12.0}) {
      std::vector<double> n{8, 12, 16, 24}, f;
      for (double x : n)
        f.push_back(20.0 + c * std::pow(x, -p));
      const ConvergedValue e = convergedValue(n, f);
      EXPECT_TRUE(e.monotone);
      EXPECT_NEAR(e.order, p, 1e-8) << p << " " << c;
      EXPECT_NEAR(e.value, 20.0, 1e-9);
      EXPECT_NEAR(e.floor, std::abs(f.back() / 20.0 - 1.0), 1e-12);
    }
}

// A series that turns (not monotone over its three finest members): no order, the finest value and
// the spread of the three as the floor.
TEST(FixedBed, RichardsonRefusesAnOrderForANonMonotoneSeries) {
  const ConvergedValue e = convergedValue({8, 12, 16, 24}, {1.0, 1.2, 1.1, 1.15});
  EXPECT_FALSE(e.monotone);
  EXPECT_EQ(e.order, 0.0);
  EXPECT_EQ(e.value, 1.15);
  EXPECT_NEAR(e.floor, 0.1 / 1.15, 1e-12);
  EXPECT_THROW(convergedValue({8, 12}, {1.0, 1.1}), std::invalid_argument);
}

// The stored series give the Richardson values docs/suites.md and reference/lbm_drag/SOURCE.md quote
// for them (19.14, order 1.7; 6.612, 1.8; 19.19, 1.74; 22.15, 3.7).
TEST(FixedBed, StoredLbmSeriesGiveTheDocumentedRichardsonValues) {
  const auto& s = reference::lbm_drag::series();
  ASSERT_GE(s.size(), 4u);
  const double expected[4][2] = {{19.14, 1.7}, {6.612, 1.8}, {19.19, 1.74}, {22.15, 3.7}};
  for (int i = 0; i < 4; ++i) {
    const ConvergedValue e = convergedValue(s[i].cellsPerDiameter, s[i].drag);
    EXPECT_NEAR(e.value, expected[i][0], 0.006 * expected[i][0]) << i;
    EXPECT_NEAR(e.order, expected[i][1], 0.05) << i;
    EXPECT_GT(e.value, e.finest) << i; // the series rises towards its limit
  }
}

// PNM / LBM - 1 with the interval from the finest run to the extrapolation, and the floor the larger
// of the LBM's convergence error and the PNM's seed spread.
TEST(FixedBedError, DistinguishableOnlyBeyondTheFloor) {
  ConvergedValue lbm;
  lbm.value = 10.0;
  lbm.finest = 9.8;
  lbm.floor = 0.02;
  lbm.monotone = true;
  const FixedBedError far = fixedBedError(15.0, 12.0, lbm, 14.0, 12.0);
  EXPECT_NEAR(far.relLbm, 0.5, 1e-12);
  EXPECT_NEAR(far.relLbmHi, 15.0 / 9.8 - 1.0, 1e-12);
  EXPECT_NEAR(far.relBvk, 0.25, 1e-12);
  EXPECT_NEAR(far.seedSpread, 1.0 / 12.0, 1e-12);
  EXPECT_NEAR(far.floor, 1.0 / 12.0, 1e-12);
  EXPECT_TRUE(far.distinguishable);
  // 1 % above the extrapolation, 3 % above the finest run: inside a 2 % LBM floor at one end.
  const FixedBedError near = fixedBedError(10.1, 12.0, lbm, std::nan(""), 12.0);
  EXPECT_EQ(near.seedSpread, 0.0);
  EXPECT_FALSE(near.distinguishable);
  // Below the reference by more than the floor at both ends.
  EXPECT_TRUE(fixedBedError(9.0, 12.0, lbm, 9.0, 12.0).distinguishable);
  // Without an order the LBM is known to within its floor of the finest value either way.
  lbm.monotone = false;
  lbm.value = lbm.finest;
  const FixedBedError turned = fixedBedError(12.0, 12.0, lbm, std::nan(""), 12.0);
  EXPECT_NEAR(turned.relLbmLo, 12.0 / (9.8 * 1.02) - 1.0, 1e-12);
  EXPECT_NEAR(turned.relLbmHi, 12.0 / (9.8 * 0.98) - 1.0, 1e-12);
}

TEST(FixedBed, DragArrayHasTheNominalSolidFraction) {
  for (double phi : {0.3, 0.5}) {
    const dem::Packing p = dragArray(phi, 20, 0);
    ASSERT_EQ(p.size(), 20u);
    double solid = 0.0;
    for (double r : p.radius)
      solid += 4.0 / 3.0 * M_PI * r * r * r;
    EXPECT_NEAR(solid / p.box.volume(), phi, 1e-12);
    EXPECT_TRUE(p.periodic[0] && p.periodic[1] && p.periodic[2]);
  }
  EXPECT_NE(dragArray(0.3, 20, 0).centre[0][0], dragArray(0.3, 20, 1).centre[0][0]);
}
