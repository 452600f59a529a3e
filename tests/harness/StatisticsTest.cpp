// harness/comparison/Statistics against closed forms and tabulated values: Student t quantiles
// (tables of Abramowitz & Stegun 26.7 / any statistics text), the incomplete beta at points with
// closed forms, the bootstrap interval of a mean against mean +- 1.96 s / sqrt(n), the
// Freedman-Diaconis width of an evenly spaced sample, the OLS slope and its t interval computed by
// hand, and the autocorrelation of an AR(1) process against phi^k.
#include "harness/comparison/Statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using namespace harness::comparison::stats;

TEST(Statistics, StudentTQuantileMatchesTables) {
  // Two-sided 95 % critical values: dof 1, 2, 10, 30; and the normal limit.
  EXPECT_NEAR(studentTQuantile(0.975, 1.0), 12.7062, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 2.0), 4.3027, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 10.0), 2.2281, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 30.0), 2.0423, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 1e6), 1.9600, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.025, 10.0), -2.2281, 1e-4);
  EXPECT_NEAR(studentTCdf(0.0, 5.0), 0.5, 1e-14);
}

TEST(Statistics, IncompleteBetaClosedForms) {
  // I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1, b) = 1 - (1 - x)^b.
  EXPECT_NEAR(incompleteBeta(1.0, 1.0, 0.3), 0.3, 1e-13);
  EXPECT_NEAR(incompleteBeta(2.5, 1.0, 0.7), std::pow(0.7, 2.5), 1e-13);
  EXPECT_NEAR(incompleteBeta(1.0, 3.0, 0.2), 1.0 - std::pow(0.8, 3.0), 1e-13);
  EXPECT_NEAR(incompleteBeta(1.0, 3.0, 0.9), 1.0 - std::pow(0.1, 3.0), 1e-13);
  EXPECT_THROW(incompleteBeta(0.0, 1.0, 0.5), std::invalid_argument);
}

TEST(Statistics, QuantileIsType7) {
  const std::vector<double> v{4.0, 1.0, 3.0, 2.0};
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
}

TEST(Statistics, BootstrapIntervalOfAMeanMatchesTheNormalTheory) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(3.0, 2.0);
  std::vector<double> v(2000);
  for (double& x : v)
    x = normal(rng);
  const double m = mean(v), se = standardDeviation(v) / std::sqrt(2000.0);
  BootstrapOptions o;
  o.draws = 2000;
  const Interval a = bootstrapMean(v, o);
  EXPECT_DOUBLE_EQ(a.value, m);
  // The percentile half-width estimates 1.96 se; with 2000 draws its Monte Carlo error is ~3 %.
  EXPECT_NEAR(0.5 * (a.hi - a.lo), 1.96 * se, 0.1 * 1.96 * se);
  EXPECT_NEAR(0.5 * (a.hi + a.lo), m, 0.2 * se);
  // Fixed seed: the same interval again.
  const Interval b = bootstrapMean(v, o);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  // A constant sample has a zero-width interval.
  const std::vector<double> c(50, 1.5);
  const Interval ci = bootstrapMean(c);
  EXPECT_DOUBLE_EQ(ci.lo, 1.5);
  EXPECT_DOUBLE_EQ(ci.hi, 1.5);
}

TEST(Statistics, BlockResamplingKeepsRunsOfConsecutiveIndices) {
  std::mt19937_64 rng(5);
  const std::vector<std::size_t> idx = resampleBlocks(20, 4, rng);
  ASSERT_EQ(idx.size(), 20u);
  for (std::size_t b = 0; b < 20; b += 4)
    for (std::size_t k = 1; k < 4; ++k)
      EXPECT_EQ(idx[b + k], (idx[b] + k) % 20);
  EXPECT_THROW(resampleBlocks(5, 0, rng), std::invalid_argument);
}

TEST(Statistics, FreedmanDiaconisWidthOfAnEvenSample) {
  // x_i = i / 1000, i = 0..1000: IQR = 0.5 exactly (type 7), n = 1001.
  std::vector<double> v;
  for (int i = 0; i <= 1000; ++i)
    v.push_back(i / 1000.0);
  EXPECT_NEAR(freedmanDiaconisWidth(v), 2.0 * 0.5 * std::pow(1001.0, -1.0 / 3.0), 1e-12);
  // Two samples: the finer width decides; a sample 10x narrower gets ~10x more bins than alone.
  std::vector<double> narrow;
  for (double x : v)
    narrow.push_back(0.45 + 0.1 * x);
  const std::vector<double> wide = freedmanDiaconisEdges(v, v);
  const std::vector<double> both = freedmanDiaconisEdges(v, narrow);
  EXPECT_EQ(wide.size() - 1, 11u); // width 1 / 10.003: ceil(10.003) = 11 bins
  EXPECT_GE(both.size() - 1, 100u);
  EXPECT_LE(freedmanDiaconisEdges(v, narrow, 50).size() - 1, 50u);
  EXPECT_LT(both.front(), 0.0);
  EXPECT_GT(both.back(), 1.0);
}

TEST(Statistics, TrendSlopeAndIntervalByHand) {
  // y = 1 + 2 x + r with residuals r = (+1, -1, -1, +1) at x = 0..3: OLS slope exactly 2 (the
  // residuals are orthogonal to x - mean), SSR = 4, Sxx = 5, se = sqrt(4 / 2 / 5), t(0.975, 2).
  const std::vector<double> x{0, 1, 2, 3}, y{2, 2, 4, 8};
  const Trend t = trend(x, y);
  EXPECT_NEAR(t.slope, 2.0, 1e-12);
  EXPECT_NEAR(t.intercept, 1.0, 1e-12);
  const double half = 4.302653 * std::sqrt(0.4);
  EXPECT_NEAR(t.hi - t.slope, half, 1e-5);
  EXPECT_TRUE(t.flat); // [2 - 2.72, 2 + 2.72] contains 0: four points do not show the slope
}

TEST(Statistics, TrendFlatWhenNoiseDominatesAndNotWhenItDrifts) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x, flat, drift;
  for (int i = 0; i < 40; ++i) {
    x.push_back(i);
    const double e = noise(rng);
    flat.push_back(5.0 + e);
    drift.push_back(5.0 + 0.2 * i + e);
  }
  EXPECT_TRUE(trend(x, flat).flat);
  const Trend d = trend(x, drift);
  EXPECT_FALSE(d.flat);
  EXPECT_TRUE(d.lo < 0.2 && 0.2 < d.hi);
  EXPECT_THROW(trend(std::vector<double>{1, 1, 1}, std::vector<double>{1, 2, 3}), std::invalid_argument);
}

TEST(Statistics, TrendIntervalWidensForAutocorrelatedResiduals) {
  // AR(1) noise, phi = 0.9, no trend: r1 ~ 0.9 gives n_eff ~ n / 19; the corrected interval is
  // several times wider than the plain one (Santer et al. 2000).
  std::mt19937_64 rng(9);
  std::normal_distribution<double> e(0.0, 1.0);
  std::vector<double> x, y;
  double s = 0.0;
  for (int i = 0; i < 200; ++i) {
    s = 0.9 * s + e(rng);
    x.push_back(i);
    y.push_back(s);
  }
  const Trend plain = trend(x, y, 0.95, false), corrected = trend(x, y);
  EXPECT_DOUBLE_EQ(plain.slope, corrected.slope);
  EXPECT_GT(corrected.residualLag1, 0.7);
  EXPECT_NEAR(corrected.effectiveSamples,
              200.0 * (1.0 - corrected.residualLag1) / (1.0 + corrected.residualLag1), 1e-9);
  EXPECT_GT(corrected.hi - corrected.lo, 3.0 * (plain.hi - plain.lo));
  // A smooth saturating curve: the residuals of a line through it are strongly correlated, the
  // interval is wide, and the equivalence form does not accept it as steady within 15 %.
  std::vector<double> xs, ys;
  for (int i = 0; i < 32; ++i) {
    xs.push_back(i);
    ys.push_back(1.0 - std::exp(-i / 8.0));
  }
  const Trend curve = trend(xs, ys);
  EXPECT_GT(curve.residualLag1, 0.7);
  EXPECT_FALSE(curve.steadyWithin(31.0, mean(ys), 0.15));
  // A flat noisy series is steady within 15 % only when the interval is tight enough.
  std::vector<double> noisy;
  for (int i = 0; i < 32; ++i)
    noisy.push_back(1.0 + 0.01 * e(rng));
  EXPECT_TRUE(trend(xs, noisy).steadyWithin(31.0, 1.0, 0.15));
  EXPECT_FALSE(trend(xs, noisy).steadyWithin(31.0, 1.0, 1e-4));
  // False trends over 400 trendless series: the plain test at 95 % rejects far more often than 5 %,
  // the corrected one near the nominal rate (the correction is known to stay slightly liberal).
  int plainFalse = 0, correctedFalse = 0;
  for (int k = 0; k < 400; ++k) {
    double a = e(rng) / std::sqrt(1.0 - 0.81);
    for (double& v : y) {
      a = 0.9 * a + e(rng);
      v = a;
    }
    plainFalse += trend(x, y, 0.95, false).flat ? 0 : 1;
    correctedFalse += trend(x, y).flat ? 0 : 1;
  }
  EXPECT_GT(plainFalse, 200);
  EXPECT_LT(correctedFalse, 60);
}

TEST(Statistics, AutocorrelationOfAnAr1ProcessIsPhiToTheLag) {
  // 200 independent AR(1) series d(t+1) = phi d(t) + e, phi = 0.8: C(k) = phi^k, the 1/e time
  // -1 / ln(phi) = 4.48 lags. White noise: C(1) ~ 0 and a decorrelation time under one lag.
  const double phi = 0.8;
  const std::size_t nt = 400, np = 200;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> e(0.0, 1.0);
  std::vector<std::vector<double>> ar(nt, std::vector<double>(np)), white = ar;
  std::vector<double> state(np);
  for (double& s : state)
    s = e(rng) / std::sqrt(1.0 - phi * phi);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t i = 0; i < np; ++i) {
      state[i] = phi * state[i] + e(rng);
      ar[t][i] = state[i];
      white[t][i] = e(rng);
    }
  const Autocorrelation a = autocorrelation(ar);
  EXPECT_NEAR(a.lag1, phi, 0.02);
  EXPECT_NEAR(a.function[3], phi * phi * phi, 0.03);
  EXPECT_TRUE(a.resolved);
  EXPECT_NEAR(a.decorrelationLags, -1.0 / std::log(phi), 0.4);
  const Autocorrelation w = autocorrelation(white);
  EXPECT_NEAR(w.lag1, 0.0, 0.02);
  EXPECT_LT(w.decorrelationLags, 1.0);
  // A frozen array (every particle keeps its offset) never decorrelates.
  std::vector<std::vector<double>> frozen(10, std::vector<double>{1.0, -1.0, 0.5, -0.5});
  const Autocorrelation f = autocorrelation(frozen);
  EXPECT_FALSE(f.resolved);
  EXPECT_DOUBLE_EQ(f.lag1, 1.0);
}

} // namespace
