// harness/Metrics: the deviation measures of the periodic-cell comparison against values that follow
// from their definitions (identical samples, disjoint supports, a pure shift, a two-point CDF), and
// the Richardson extrapolation against a synthetic series with a known limit and order.
#include "harness/Metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace harness::metrics;

std::vector<double> uniformSample(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i)
    v.push_back(lo + (hi - lo) * (i + 0.5) / n);
  return v;
}

TEST(Metrics, HellingerIsZeroForIdenticalAndOneForDisjointSamples) {
  const auto a = uniformSample(0.0, 1.0, 1000);
  EXPECT_NEAR(hellinger(a, a, 20), 0.0, 1e-12);
  const auto b = uniformSample(5.0, 6.0, 1000);
  EXPECT_NEAR(hellinger(a, b, 20), 1.0, 1e-12);
}

TEST(Metrics, KolmogorovSmirnovOfShiftedUniformsIsTheShift) {
  // U(0,1) against U(0.3,1.3): sup |F_a - F_b| = 0.3, exact up to the sample spacing.
  const auto a = uniformSample(0.0, 1.0, 2000), b = uniformSample(0.3, 1.3, 2000);
  EXPECT_NEAR(kolmogorovSmirnov(a, a), 0.0, 1e-12);
  EXPECT_NEAR(kolmogorovSmirnov(a, b), 0.3, 1e-3);
}

TEST(Metrics, WassersteinOfAShiftIsTheShiftForAnySampleSizes) {
  const auto a = uniformSample(0.0, 1.0, 1000), b = uniformSample(0.25, 1.25, 400);
  EXPECT_NEAR(wasserstein1(a, b), 0.25, 2e-3);
  // Two-point distributions {0, 1} (equal weights) against {0}: W1 = 0.5 exactly.
  EXPECT_NEAR(wasserstein1(std::vector<double>{0.0, 1.0}, std::vector<double>{0.0}), 0.5, 1e-12);
}

TEST(Metrics, NormalisedFluctuationHasZeroMeanAndRejectsZeroMean) {
  const std::vector<double> v{-1.0, -2.0, -3.0};
  const auto f = normalisedFluctuation(v);
  EXPECT_NEAR(f[0] + f[1] + f[2], 0.0, 1e-15);
  EXPECT_NEAR(f[0], (-1.0 + 2.0) / -2.0, 1e-15); // (v - <v>)/<v> keeps the sign of <v>
  EXPECT_THROW(normalisedFluctuation(std::vector<double>{-1.0, 1.0}), std::invalid_argument);
}

TEST(Metrics, RichardsonRecoversTheLimitAndTheOrder) {
  const std::vector<double> n{6, 8, 12};
  for (double p : {1.0, 1.8, 2.0}) {
    std::vector<double> f;
    for (double x : n)
      f.push_back(0.0028 + 0.05 * std::pow(x, -p));
    const auto e = richardson(n, f);
    ASSERT_TRUE(e.has_value());
    EXPECT_NEAR(e->order, p, 1e-9);
    EXPECT_NEAR(e->value, 0.0028, 1e-12);
  }
  // Not in the asymptotic range: the differences change sign.
  EXPECT_FALSE(richardson(n, std::vector<double>{1.0, 0.9, 0.95}).has_value());
  EXPECT_THROW(richardson(std::vector<double>{8, 6, 12}, std::vector<double>{1, 2, 3}),
               std::invalid_argument);
}

} // namespace
