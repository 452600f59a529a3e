// Statistics: see Statistics.hpp for the methods and their sources.
#include "harness/comparison/Statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace harness::comparison::stats {
namespace {

void requireFinite(std::span<const double> v, const char* where) {
  if (v.empty())
    throw std::invalid_argument(std::string(where) + ": empty sample");
  for (double x : v)
    if (!std::isfinite(x))
      throw std::invalid_argument(std::string(where) + ": non-finite value in the sample");
}

void requireLevel(double level, const char* where) {
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument(std::string(where) + ": level must be in (0, 1), got " +
                                std::to_string(level));
}

double sortedQuantile(const std::vector<double>& s, double p) {
  const double h = p * static_cast<double>(s.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, s.size() - 1);
  return s[lo] + (h - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

// Continued fraction of I_x(a, b) (A&S 26.5.8), modified Lentz; converges for x < (a+1)/(a+b+2).
double betaFraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  constexpr double eps = 1e-15;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  d = std::fabs(d) < tiny ? tiny : d;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    for (int step = 0; step < 2; ++step) {
      d = 1.0 + num * d;
      d = std::fabs(d) < tiny ? tiny : d;
      c = 1.0 + num / c;
      c = std::fabs(c) < tiny ? tiny : c;
      d = 1.0 / d;
      const double delta = c * d;
      f *= delta;
      if (step == 1 && std::fabs(delta - 1.0) < eps)
        return f;
      num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    }
  }
  return f;
}

} // namespace

std::vector<std::size_t> resample(std::size_t n, std::mt19937_64& rng) {
  std::vector<std::size_t> idx(n);
  for (auto& i : idx)
    i = static_cast<std::size_t>(rng() % n);
  return idx;
}

std::vector<std::size_t> resampleBlocks(std::size_t n, std::size_t block, std::mt19937_64& rng) {
  if (block < 1 || n < 1)
    throw std::invalid_argument("stats::resampleBlocks: n and block must be >= 1");
  std::vector<std::size_t> idx;
  idx.reserve(n);
  while (idx.size() < n) {
    const auto start = static_cast<std::size_t>(rng() % n);
    for (std::size_t k = 0; k < block && idx.size() < n; ++k)
      idx.push_back((start + k) % n);
  }
  return idx;
}

Interval bootstrap(double point, const std::function<double(std::mt19937_64&)>& statistic,
                   const BootstrapOptions& options) {
  requireLevel(options.level, "stats::bootstrap");
  if (options.draws < 10)
    throw std::invalid_argument("stats::bootstrap: at least 10 draws, got " + std::to_string(options.draws));
  std::mt19937_64 rng(options.seed);
  std::vector<double> draws;
  draws.reserve(static_cast<std::size_t>(options.draws));
  for (int k = 0; k < options.draws; ++k) {
    const double v = statistic(rng);
    if (std::isfinite(v))
      draws.push_back(v);
  }
  if (draws.empty())
    throw std::invalid_argument("stats::bootstrap: the statistic was not finite on any draw");
  std::sort(draws.begin(), draws.end());
  const double tail = 0.5 * (1.0 - options.level);
  return Interval{point, sortedQuantile(draws, tail), sortedQuantile(draws, 1.0 - tail)};
}

Interval bootstrapMean(std::span<const double> values, const BootstrapOptions& options) {
  requireFinite(values, "stats::bootstrapMean");
  const std::vector<double> v(values.begin(), values.end());
  return bootstrap(
      mean(values),
      [&v](std::mt19937_64& rng) {
        double s = 0.0;
        for (std::size_t i : resample(v.size(), rng))
          s += v[i];
        return s / static_cast<double>(v.size());
      },
      options);
}

double quantile(std::span<const double> values, double p) {
  requireFinite(values, "stats::quantile");
  if (!(p >= 0.0 && p <= 1.0))
    throw std::invalid_argument("stats::quantile: p must be in [0, 1], got " + std::to_string(p));
  std::vector<double> s(values.begin(), values.end());
  std::sort(s.begin(), s.end());
  return sortedQuantile(s, p);
}

double mean(std::span<const double> values) {
  requireFinite(values, "stats::mean");
  double s = 0.0;
  for (double x : values)
    s += x;
  return s / static_cast<double>(values.size());
}

double standardDeviation(std::span<const double> values) {
  const double m = mean(values);
  double s = 0.0;
  for (double x : values)
    s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(values.size()));
}

double freedmanDiaconisWidth(std::span<const double> values) {
  requireFinite(values, "stats::freedmanDiaconisWidth");
  std::vector<double> s(values.begin(), values.end());
  std::sort(s.begin(), s.end());
  const double iqr = sortedQuantile(s, 0.75) - sortedQuantile(s, 0.25);
  return 2.0 * iqr * std::pow(static_cast<double>(s.size()), -1.0 / 3.0);
}

std::vector<double> freedmanDiaconisEdges(std::span<const double> a, std::span<const double> b,
                                          std::size_t maxBins) {
  requireFinite(a, "stats::freedmanDiaconisEdges (first sample)");
  requireFinite(b, "stats::freedmanDiaconisEdges (second sample)");
  if (maxBins < 1)
    throw std::invalid_argument("stats::freedmanDiaconisEdges: maxBins must be >= 1");
  const auto [amin, amax] = std::minmax_element(a.begin(), a.end());
  const auto [bmin, bmax] = std::minmax_element(b.begin(), b.end());
  const double lo = std::min(*amin, *bmin), hi = std::max(*amax, *bmax);
  const double ha = freedmanDiaconisWidth(a), hb = freedmanDiaconisWidth(b);
  double h = std::numeric_limits<double>::infinity();
  if (ha > 0.0)
    h = std::min(h, ha);
  if (hb > 0.0)
    h = std::min(h, hb);
  const double range = hi - lo;
  std::size_t bins = 1;
  if (range > 0.0 && std::isfinite(h))
    bins = std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(range / h)), 1, maxBins);
  // Widen by half a bin each side (none for a degenerate range: a unit-width bin around it).
  const double width = range > 0.0 ? range / static_cast<double>(bins) : 1.0;
  const double start = lo - 0.5 * width;
  const double step = range > 0.0 ? (range + width) / static_cast<double>(bins) : 1.0;
  std::vector<double> edges(bins + 1);
  for (std::size_t i = 0; i <= bins; ++i)
    edges[i] = start + step * static_cast<double>(i);
  return edges;
}

Trend trend(std::span<const double> x, std::span<const double> y, double level, bool correctAutocorrelation) {
  requireFinite(x, "stats::trend (x)");
  requireFinite(y, "stats::trend (y)");
  requireLevel(level, "stats::trend");
  if (x.size() != y.size() || x.size() < 3)
    throw std::invalid_argument("stats::trend: x and y must have the same size, at least 3");
  const double n = static_cast<double>(x.size());
  const double mx = mean(x), my = mean(y);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0))
    throw std::invalid_argument("stats::trend: x values are all equal");
  Trend t;
  t.slope = sxy / sxx;
  t.intercept = my - t.slope * mx;
  std::vector<double> res(x.size());
  double ssr = 0.0, lag = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    res[i] = y[i] - t.intercept - t.slope * x[i];
    ssr += res[i] * res[i];
    if (i > 0)
      lag += res[i] * res[i - 1];
  }
  t.residualLag1 = ssr > 0.0 ? lag / ssr : 0.0;
  t.effectiveSamples = n;
  if (correctAutocorrelation && t.residualLag1 > 0.0)
    t.effectiveSamples = n * (1.0 - t.residualLag1) / (1.0 + t.residualLag1);
  if (t.effectiveSamples <= 3.0) {
    t.lo = -std::numeric_limits<double>::infinity();
    t.hi = std::numeric_limits<double>::infinity();
    t.flat = true;
    t.resolved = false;
    return t;
  }
  const double se = std::sqrt(ssr / (n - 2.0) / sxx) * std::sqrt((n - 2.0) / (t.effectiveSamples - 2.0));
  const double q = studentTQuantile(0.5 + 0.5 * level, t.effectiveSamples - 2.0);
  t.lo = t.slope - q * se;
  t.hi = t.slope + q * se;
  t.flat = t.lo <= 0.0 && 0.0 <= t.hi;
  return t;
}

double incompleteBeta(double a, double b, double x) {
  if (!(a > 0.0 && b > 0.0) || !(x >= 0.0 && x <= 1.0))
    throw std::invalid_argument("stats::incompleteBeta: needs a, b > 0 and x in [0, 1]");
  if (x == 0.0 || x == 1.0)
    return x;
  const double lnFront =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  // Symmetry I_x(a, b) = 1 - I_{1-x}(b, a) where the fraction converges slowly (A&S 26.5.8 note).
  if (x < (a + 1.0) / (a + b + 2.0))
    return std::exp(lnFront) * betaFraction(a, b, x) / a;
  return 1.0 - std::exp(lnFront) * betaFraction(b, a, 1.0 - x) / b;
}

// A&S 26.7.1: P(T <= t) = 1 - I_{dof/(dof+t^2)}(dof/2, 1/2) / 2 for t >= 0.
double studentTCdf(double t, double dof) {
  if (!(dof > 0.0) || std::isnan(t))
    throw std::invalid_argument("stats::studentTCdf: needs dof > 0 and a number t");
  const double tail = 0.5 * incompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

double studentTQuantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0))
    throw std::invalid_argument("stats::studentTQuantile: needs p in (0, 1) and dof > 0");
  if (p < 0.5)
    return -studentTQuantile(1.0 - p, dof);
  double lo = 0.0, hi = 1.0;
  while (studentTCdf(hi, dof) < p)
    hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Autocorrelation autocorrelation(const std::vector<std::vector<double>>& series) {
  if (series.size() < 2 || series.front().empty())
    throw std::invalid_argument("stats::autocorrelation: needs at least 2 samples of at least 1 particle");
  const std::size_t nt = series.size(), np = series.front().size();
  std::vector<std::vector<double>> d(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    if (series[t].size() != np)
      throw std::invalid_argument("stats::autocorrelation: every sample must hold the same particles");
    requireFinite(series[t], "stats::autocorrelation");
    const double m = mean(series[t]);
    d[t].resize(np);
    for (std::size_t i = 0; i < np; ++i)
      d[t][i] = series[t][i] - m;
  }
  Autocorrelation a;
  const std::size_t maxLag = nt - 1;
  a.function.assign(maxLag + 1, 0.0);
  for (std::size_t k = 0; k <= maxLag; ++k) {
    double s = 0.0;
    for (std::size_t t = 0; t + k < nt; ++t)
      for (std::size_t i = 0; i < np; ++i)
        s += d[t][i] * d[t + k][i];
    a.function[k] = s / static_cast<double>(nt - k);
  }
  const double c0 = a.function[0];
  for (double& c : a.function)
    c = c0 > 0.0 ? c / c0 : 0.0;
  a.lag1 = a.function[1];
  const double threshold = std::exp(-1.0);
  a.decorrelationLags = static_cast<double>(nt);
  for (std::size_t k = 1; k <= maxLag; ++k)
    if (a.function[k] < threshold) {
      const double c1 = a.function[k - 1], c2 = a.function[k];
      a.decorrelationLags = static_cast<double>(k - 1) + (c1 - threshold) / (c1 - c2);
      a.resolved = true;
      break;
    }
  return a;
}

} // namespace harness::comparison::stats
