// Metrics: see Metrics.hpp for definitions. Sorting-based metrics copy and sort their inputs once,
// O((n + m) log(n + m)); histograms are O(n log bins).
#include "harness/Metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace harness::metrics {
namespace {

void requireFinite(std::span<const double> x, const char* where) {
  for (double v : x)
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string(where) + ": sample contains a non-finite value");
}

std::vector<double> sortedCopy(std::span<const double> x, const char* where) {
  if (x.empty())
    throw std::invalid_argument(std::string(where) + ": empty sample");
  requireFinite(x, where);
  std::vector<double> s(x.begin(), x.end());
  std::sort(s.begin(), s.end());
  return s;
}

// Walks the union of the two sorted samples in increasing order; at each distinct value x (all ties
// consumed) calls f(x, F_a(x), F_b(x)) with the right-continuous empirical CDFs.
template <class F> void walkCdfs(const std::vector<double>& a, const std::vector<double>& b, F&& f) {
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    double x;
    if (j >= b.size() || (i < a.size() && a[i] <= b[j]))
      x = a[i];
    else
      x = b[j];
    while (i < a.size() && a[i] == x)
      ++i;
    while (j < b.size() && b[j] == x)
      ++j;
    f(x, static_cast<double>(i) / na, static_cast<double>(j) / nb);
  }
}

} // namespace

double Histogram::total() const {
  return std::accumulate(counts.begin(), counts.end(), 0.0);
}

std::vector<double> commonEdges(std::span<const double> a, std::span<const double> b, std::size_t bins) {
  if (bins == 0)
    throw std::invalid_argument("metrics::commonEdges: bins must be >= 1");
  if (a.empty() && b.empty())
    throw std::invalid_argument("metrics::commonEdges: both samples are empty");
  requireFinite(a, "metrics::commonEdges");
  requireFinite(b, "metrics::commonEdges");
  double lo = INFINITY, hi = -INFINITY;
  for (double v : a)
    lo = std::min(lo, v), hi = std::max(hi, v);
  for (double v : b)
    lo = std::min(lo, v), hi = std::max(hi, v);
  double width = (hi - lo) / static_cast<double>(bins);
  if (width == 0.0)
    width = std::max(1e-12, std::fabs(lo) * 1e-9); // all samples equal
  lo -= 0.5 * width;
  hi += 0.5 * width;
  const double step = (hi - lo) / static_cast<double>(bins);
  std::vector<double> edges(bins + 1);
  for (std::size_t k = 0; k <= bins; ++k)
    edges[k] = lo + step * static_cast<double>(k);
  edges.back() = hi;
  return edges;
}

Histogram histogram(std::span<const double> samples, std::span<const double> edges) {
  if (edges.size() < 2)
    throw std::invalid_argument("metrics::histogram: need at least 2 edges");
  for (std::size_t k = 1; k < edges.size(); ++k)
    if (!(edges[k] > edges[k - 1]))
      throw std::invalid_argument("metrics::histogram: edges must be strictly increasing (edge " +
                                  std::to_string(k) + ")");
  requireFinite(samples, "metrics::histogram");
  Histogram h;
  h.edges.assign(edges.begin(), edges.end());
  const std::size_t bins = edges.size() - 1;
  h.counts.assign(bins, 0.0);
  for (double v : samples) {
    if (v < edges.front() || v > edges.back()) {
      ++h.outside;
      continue;
    }
    auto it = std::upper_bound(edges.begin(), edges.end(), v);
    std::size_t k = static_cast<std::size_t>(it - edges.begin());
    k = k == 0 ? 0 : k - 1;
    if (k >= bins)
      k = bins - 1; // v == last edge: last bin is closed
    h.counts[k] += 1.0;
  }
  const double total = h.total();
  h.density.assign(bins, 0.0);
  if (total > 0.0)
    for (std::size_t k = 0; k < bins; ++k)
      h.density[k] = h.counts[k] / (total * (edges[k + 1] - edges[k]));
  return h;
}

double hellingerFromMasses(std::span<const double> p, std::span<const double> q) {
  if (p.size() != q.size() || p.empty())
    throw std::invalid_argument("metrics::hellinger: mass vectors must be non-empty and of equal size (" +
                                std::to_string(p.size()) + " vs " + std::to_string(q.size()) + ")");
  double sp = 0.0, sq = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!(p[k] >= 0.0) || !(q[k] >= 0.0))
      throw std::invalid_argument("metrics::hellinger: masses must be finite and >= 0");
    sp += p[k];
    sq += q[k];
  }
  if (!(sp > 0.0) || !(sq > 0.0))
    throw std::invalid_argument("metrics::hellinger: a distribution has zero mass");
  double bc = 0.0; // Bhattacharyya coefficient
  for (std::size_t k = 0; k < p.size(); ++k)
    bc += std::sqrt(p[k] / sp * q[k] / sq);
  return std::sqrt(std::max(0.0, 1.0 - bc));
}

double hellinger(const Histogram& p, const Histogram& q) {
  if (p.edges != q.edges)
    throw std::invalid_argument("metrics::hellinger: histograms are on different edges");
  return hellingerFromMasses(p.counts, q.counts);
}

double hellinger(std::span<const double> a, std::span<const double> b, std::size_t bins) {
  if (a.empty() || b.empty())
    throw std::invalid_argument("metrics::hellinger: empty sample");
  const std::vector<double> edges = commonEdges(a, b, bins);
  return hellinger(histogram(a, edges), histogram(b, edges));
}

double kolmogorovSmirnov(std::span<const double> a, std::span<const double> b) {
  const std::vector<double> sa = sortedCopy(a, "metrics::kolmogorovSmirnov");
  const std::vector<double> sb = sortedCopy(b, "metrics::kolmogorovSmirnov");
  double d = 0.0;
  walkCdfs(sa, sb, [&](double, double fa, double fb) { d = std::max(d, std::fabs(fa - fb)); });
  return d;
}

double wasserstein1(std::span<const double> a, std::span<const double> b) {
  const std::vector<double> sa = sortedCopy(a, "metrics::wasserstein1");
  const std::vector<double> sb = sortedCopy(b, "metrics::wasserstein1");
  double w = 0.0, xPrev = 0.0, gap = 0.0;
  bool first = true;
  // Between consecutive distinct values the CDF difference is constant.
  walkCdfs(sa, sb, [&](double x, double fa, double fb) {
    if (!first)
      w += gap * (x - xPrev);
    first = false;
    xPrev = x;
    gap = std::fabs(fa - fb);
  });
  return w;
}

double relativeError(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference))
    throw std::invalid_argument("metrics::relativeError: value and reference must be finite");
  if (reference == 0.0)
    throw std::invalid_argument("metrics::relativeError: reference is 0; use an absolute error");
  return std::fabs(value - reference) / std::fabs(reference);
}

std::vector<double> normalisedFluctuation(std::span<const double> v) {
  if (v.empty())
    throw std::invalid_argument("metrics::normalisedFluctuation: empty sample");
  requireFinite(v, "metrics::normalisedFluctuation");
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  if (mean == 0.0)
    throw std::invalid_argument("metrics::normalisedFluctuation: mean is 0, (v - <v>)/<v> is undefined");
  std::vector<double> out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    out[k] = (v[k] - mean) / mean;
  return out;
}

std::optional<Extrapolation> richardson(std::span<const double> n, std::span<const double> f) {
  if (n.size() != f.size() || n.size() < 3)
    throw std::invalid_argument("richardson: needs at least 3 resolutions with one value each");
  const std::size_t m = n.size();
  const double n1 = n[m - 3], n2 = n[m - 2], n3 = n[m - 1];
  if (!(n1 > 0.0 && n1 < n2 && n2 < n3))
    throw std::invalid_argument("richardson: resolutions must be positive and increasing");
  const double d12 = f[m - 3] - f[m - 2], d23 = f[m - 2] - f[m - 1];
  if (!(d12 * d23 > 0.0))
    return std::nullopt;
  const double target = d12 / d23;
  const auto mismatch = [&](double p) {
    return (std::pow(n1, -p) - std::pow(n2, -p)) / (std::pow(n2, -p) - std::pow(n3, -p)) - target;
  };
  double lo = 0.3, hi = 4.0;
  if (mismatch(lo) * mismatch(hi) > 0.0)
    return std::nullopt;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mismatch(lo) * mismatch(mid) <= 0.0 ? hi : lo) = mid;
  }
  const double p = 0.5 * (lo + hi);
  const double c = d23 / (std::pow(n2, -p) - std::pow(n3, -p));
  return Extrapolation{f[m - 1] - c * std::pow(n3, -p), p};
}

} // namespace harness::metrics
