// Statistics: the pure pieces the periodic-cell comparison (issue 16) uses to tell a difference
// between the methods from sampling noise. No simulation types: samples are plain vectors, the
// snapshots of a run (one v' per particle per sample time) are the resampling unit.
//
// - Percentile bootstrap (Efron & Tibshirani 1993, An Introduction to the Bootstrap, ch. 13): the
//   statistic is recomputed on `draws` resamples; the 95 % interval is the 2.5 and 97.5 %
//   percentiles of the draws. The generator is std::mt19937_64 with a fixed seed, and indices are
//   drawn as rng() % n (the modulo bias is below 2^-40 for n < 2^24), so the interval is the same on
//   every platform. The caller decides what is resampled (here whole snapshots: the particles of
//   one sample time are correlated through the fluid, so resampling single values would give too
//   narrow an interval).
// - Quantiles: linear interpolation between order statistics (Hyndman & Fan 1996, type 7).
// - Freedman & Diaconis 1981 bin width h = 2 IQR n^(-1/3); for two samples on common edges the
//   finer of the two widths over the range of their union, capped at `maxBins` (the narrow PDF of a
//   rigid cell then gets bins of its own width instead of one of 40 equal bins).
// - Trend test: ordinary least squares slope of y against x with its two-sided interval from the
//   Student t distribution (the standard regression result, e.g. Montgomery & Runger, Applied
//   Statistics, 11-4); `flat` when the interval contains zero. The residuals of a time series are
//   autocorrelated, which makes the plain interval too narrow (a wandering mean reads as a trend):
//   with the correction on, the lag-1 autocorrelation r1 of the residuals gives an effective sample
//   size n_eff = n (1 - r1) / (1 + r1) for r1 > 0, the standard error is scaled by
//   sqrt((n - 2) / (n_eff - 2)) and the t quantile taken at n_eff - 2 degrees of freedom (Santer et
//   al. 2000, J. Geophys. Res. 105, 7337, Eqs. 3-6); n_eff <= 3 gives an unbounded interval and
//   `resolved` false: the series is too short or too smooth to show either a trend or its absence
//   (a steady criterion must then keep waiting, not accept). A slope "not distinguishable from
//   zero" is absence of evidence: a short noisy series passes whatever it does, so the steady
//   criterion uses steadyWithin, which also bounds the change the interval allows (an equivalence
//   test, two one-sided tests in the sense of Schuirmann 1987).
// - Student t quantile from the regularised incomplete beta function I_x(a, b) (continued fraction,
//   modified Lentz; Abramowitz & Stegun 26.5.8 and 26.7.1), inverted by bisection.
// - Autocorrelation of a set of per-particle series (deviations from the snapshot mean), averaged
//   over particles: C(k) = [sum_i sum_t d_i(t) d_i(t+k) / (n_t - k)] / [sum_i sum_t d_i(t)^2 / n_t]
//   (the estimator normalised per pair, so a frozen array, each particle keeping its offset, gives
//   C = 1 at every lag; the 1/n_t-normalised one would let it "decorrelate" at 0.63 n_t). The decorrelation
//   time is the first lag where C falls below 1/e, linearly interpolated, in sample spacings; where it never
//   falls, the series length and `resolved` false.
// Bad input (empty or too short samples, non-finite values, a level outside (0, 1)) throws
// std::invalid_argument naming the function and the problem.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <span>
#include <vector>

namespace harness::comparison::stats {

struct Interval {
  double value = 0.0; // the statistic on the full sample
  double lo = 0.0, hi = 0.0;
  bool contains(double x) const { return lo <= x && x <= hi; }
};

struct BootstrapOptions {
  int draws = 400;
  std::uint64_t seed = 20261220;
  double level = 0.95;
};

// n indices drawn with replacement from [0, n).
std::vector<std::size_t> resample(std::size_t n, std::mt19937_64& rng);
// Circular block bootstrap (Politis & Romano 1992): n indices from blocks of `block` consecutive
// indices (mod n) with uniformly drawn starts; block 1 is resample().
std::vector<std::size_t> resampleBlocks(std::size_t n, std::size_t block, std::mt19937_64& rng);

// Percentile interval of `statistic`: value = statistic(identity draw is not used; `point` is the
// full-sample value), each draw calls statistic(rng) which resamples what it needs from rng.
Interval bootstrap(double point, const std::function<double(std::mt19937_64&)>& statistic,
                   const BootstrapOptions& options = {});

// Percentile interval of a sample mean, resampling the values themselves.
Interval bootstrapMean(std::span<const double> values, const BootstrapOptions& options = {});

// Type-7 quantile, p in [0, 1].
double quantile(std::span<const double> values, double p);
double mean(std::span<const double> values);
double standardDeviation(std::span<const double> values); // population (1/n)

// Freedman-Diaconis width 2 IQR n^(-1/3); 0 when the IQR is 0.
double freedmanDiaconisWidth(std::span<const double> values);
// Common uniform edges over [min, max] of the union: width = the smaller positive FD width of the
// two samples, at least 1 and at most maxBins bins. The edges are widened by half a bin each side.
std::vector<double> freedmanDiaconisEdges(std::span<const double> a, std::span<const double> b,
                                          std::size_t maxBins = 512);

struct Trend {
  double slope = 0.0; // dy/dx
  double lo = 0.0, hi = 0.0;
  double intercept = 0.0;
  double residualLag1 = 0.0;     // r1 of the residuals
  double effectiveSamples = 0.0; // n_eff (n without the correction or for r1 <= 0)
  bool flat = false;             // the interval contains 0
  bool resolved = true;          // the interval is bounded (n_eff > 3)
  bool steady() const { return resolved && flat; }
  // Equivalence form (the slope shown small, not merely not shown large): steady() and the whole
  // interval implies a change over `span` of at most tolerance x |mean|.
  bool steadyWithin(double span, double mean, double tolerance) const {
    return steady() && std::max(std::fabs(lo), std::fabs(hi)) * span <= tolerance * std::fabs(mean);
  }
};
// OLS slope with its `level` interval; at least 3 points, x not all equal.
Trend trend(std::span<const double> x, std::span<const double> y, double level = 0.95,
            bool correctAutocorrelation = true);

// Student t distribution: CDF and the quantile (p in (0, 1), dof > 0).
double studentTCdf(double t, double dof);
double studentTQuantile(double p, double dof);
// Regularised incomplete beta I_x(a, b), x in [0, 1].
double incompleteBeta(double a, double b, double x);

struct Autocorrelation {
  double lag1 = 0.0;              // C(1)
  double decorrelationLags = 0.0; // first lag with C < 1/e (interpolated), in sample spacings
  bool resolved = false;          // C fell below 1/e within the series
  std::vector<double> function;   // C(0..maxLag)
};
// `series[t][i]`: the value of particle i at sample t (every row the same size, >= 2 rows). The
// mean of each row is removed first (the snapshot mean: a collective drift is not a fluctuation).
Autocorrelation autocorrelation(const std::vector<std::vector<double>>& series);

} // namespace harness::comparison::stats
