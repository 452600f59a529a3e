// Tests of harness/Metrics against closed forms: Hellinger distance of two Gaussians, KS and W1 of
// shifted distributions, disjoint and identical samples, and hand-worked small samples.
// Gaussian samples are deterministic quantile samples x_i = mu + sigma Phi^-1((i + 1/2)/n), so the
// only error is the binning (Hellinger) or the O(1/n) discreteness of the empirical CDF (KS, W1).
#include "harness/Metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

double normalCdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

double normalQuantile(double p) {
  double lo = -12.0, hi = 12.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (normalCdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<double> gaussianQuantiles(double mu, double sigma, int n) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i)
    x[i] = mu + sigma * normalQuantile((i + 0.5) / n);
  return x;
}

// Hellinger^2 of N(mu1, s1^2) and N(mu2, s2^2): 1 - sqrt(2 s1 s2/(s1^2 + s2^2))
// exp(-(mu1-mu2)^2/(4(s1^2+s2^2))).
double gaussianHellinger(double mu1, double s1, double mu2, double s2) {
  const double ss = s1 * s1 + s2 * s2;
  return std::sqrt(1.0 - std::sqrt(2.0 * s1 * s2 / ss) * std::exp(-(mu1 - mu2) * (mu1 - mu2) / (4.0 * ss)));
}

} // namespace

namespace m = harness::metrics;

TEST(Metrics, HellingerOfTwoGaussiansFromBinMasses) {
  // Exact bin masses of the two normals on common bins: the only error is the discretisation,
  // which is < 1e-3 with 400 bins over +-8 sigma.
  const double mu1 = 0.0, s1 = 1.0, mu2 = 0.7, s2 = 1.5;
  const int bins = 400;
  std::vector<double> p(bins), q(bins);
  const double lo = -12.0, hi = 13.0, w = (hi - lo) / bins;
  for (int k = 0; k < bins; ++k) {
    const double a = lo + k * w, b = a + w;
    p[k] = normalCdf((b - mu1) / s1) - normalCdf((a - mu1) / s1);
    q[k] = normalCdf((b - mu2) / s2) - normalCdf((a - mu2) / s2);
  }
  EXPECT_NEAR(m::hellingerFromMasses(p, q), gaussianHellinger(mu1, s1, mu2, s2), 1e-3);
}

TEST(Metrics, HellingerOfTwoGaussianSamples) {
  // From samples on commonEdges, 100 bins, 200k quantile samples each: within 0.01 of the closed form
  // (the binning of the sample range, not noise, dominates).
  const auto a = gaussianQuantiles(0.0, 1.0, 200000);
  const auto b = gaussianQuantiles(1.0, 1.0, 200000);
  EXPECT_NEAR(m::hellinger(a, b, 100), gaussianHellinger(0.0, 1.0, 1.0, 1.0), 0.01);
  const auto c = gaussianQuantiles(0.0, 2.0, 200000);
  EXPECT_NEAR(m::hellinger(a, c, 100), gaussianHellinger(0.0, 1.0, 0.0, 2.0), 0.01);
  EXPECT_NEAR(m::hellinger(a, a, 50), 0.0, 1e-7);
}

TEST(Metrics, HellingerOfDisjointIsOne) {
  const std::vector<double> a{0.0, 0.1, 0.2}, b{5.0, 5.1};
  EXPECT_NEAR(m::hellinger(a, b, 10), 1.0, 1e-12);
}

TEST(Metrics, WassersteinOfShiftedIsTheShift) {
  const auto a = gaussianQuantiles(0.0, 1.0, 5000);
  auto b = a;
  for (double& x : b)
    x += 0.37;
  EXPECT_NEAR(m::wasserstein1(a, b), 0.37, 1e-12);
  EXPECT_NEAR(m::wasserstein1(b, a), 0.37, 1e-12);
  EXPECT_NEAR(m::wasserstein1(a, a), 0.0, 1e-15);
}

TEST(Metrics, WassersteinUnequalSizesByHand) {
  // F_a steps 1/2 at 0 and 1; F_b steps 1 at 0.5: |F_a - F_b| = 1/2 on [0, 1): W1 = 0.5.
  const std::vector<double> a{0.0, 1.0}, b{0.5};
  EXPECT_NEAR(m::wasserstein1(a, b), 0.5, 1e-15);
  // Point masses: W1(delta_x, delta_y) = |x - y|.
  EXPECT_NEAR(m::wasserstein1(std::vector<double>{2.0}, std::vector<double>{-1.5}), 3.5, 1e-15);
  // Gaussians of different width: W1(N(0,1), N(0,s^2)) = |s - 1| sqrt(2/pi).
  const auto g1 = gaussianQuantiles(0.0, 1.0, 20000), g2 = gaussianQuantiles(0.0, 2.0, 30000);
  EXPECT_NEAR(m::wasserstein1(g1, g2), std::sqrt(2.0 / M_PI), 2e-3);
}

TEST(Metrics, KolmogorovSmirnov) {
  const std::vector<double> a{0.0, 0.1, 0.2}, b{5.0, 5.1};
  EXPECT_DOUBLE_EQ(m::kolmogorovSmirnov(a, b), 1.0); // disjoint
  EXPECT_DOUBLE_EQ(m::kolmogorovSmirnov(a, a), 0.0);
  // Ties across samples: a = {1, 1, 2}, b = {1, 2, 2}: at 1: |2/3 - 1/3| = 1/3.
  EXPECT_NEAR(m::kolmogorovSmirnov(std::vector<double>{1, 1, 2}, std::vector<double>{1, 2, 2}), 1.0 / 3.0,
              1e-15);
  // Shifted normals, equal sigma: D = 2 Phi(delta / (2 sigma)) - 1.
  const auto g1 = gaussianQuantiles(0.0, 1.0, 20000), g2 = gaussianQuantiles(0.5, 1.0, 20000);
  EXPECT_NEAR(m::kolmogorovSmirnov(g1, g2), 2.0 * normalCdf(0.25) - 1.0, 2e-4);
}

TEST(Metrics, HistogramDensityIntegratesToOne) {
  const auto a = gaussianQuantiles(0.0, 1.0, 1000);
  const auto edges = m::commonEdges(a, std::vector<double>{}, 20);
  const auto h = m::histogram(a, edges);
  double integral = 0.0;
  for (std::size_t k = 0; k < h.density.size(); ++k)
    integral += h.density[k] * (edges[k + 1] - edges[k]);
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_EQ(h.outside, 0u);
  EXPECT_DOUBLE_EQ(h.total(), 1000.0);
  const auto narrow = m::histogram(a, std::vector<double>{-1.0, 0.0, 1.0});
  EXPECT_EQ(narrow.outside + static_cast<std::size_t>(narrow.total()), 1000u);
}

TEST(Metrics, RelativeErrorAndFluctuation) {
  EXPECT_DOUBLE_EQ(m::relativeError(1.1, 1.0), 0.10000000000000009);
  EXPECT_DOUBLE_EQ(m::relativeError(-3.0, -2.0), 0.5);
  EXPECT_THROW(m::relativeError(1.0, 0.0), std::invalid_argument);
  const auto f = m::normalisedFluctuation(std::vector<double>{1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(f[0], -0.5);
  EXPECT_DOUBLE_EQ(f[2], 0.5);
}

TEST(Metrics, BadInputThrows) {
  const std::vector<double> empty, one{1.0}, nan{1.0, std::nan("")};
  EXPECT_THROW(m::kolmogorovSmirnov(empty, one), std::invalid_argument);
  EXPECT_THROW(m::wasserstein1(nan, one), std::invalid_argument);
  EXPECT_THROW(m::histogram(one, std::vector<double>{1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(m::hellingerFromMasses(std::vector<double>{1.0}, std::vector<double>{1.0, 0.0}),
               std::invalid_argument);
}
