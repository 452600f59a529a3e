// Metrics: deviation measures between two samples of a quantity (e.g. the particle velocity
// fluctuations of DEM-PNM and DEM-LBM, issue 5) and between a value and its reference.
//
// - Histograms on common bins: both samples are binned on the same uniform edges, so bin masses are
//   comparable; density integrates to 1 over the edges.
// - Hellinger distance H between two binned distributions, H^2 = 1 - sum_i sqrt(p_i q_i) with p, q the
//   bin probability masses (0 <= H <= 1). It depends on the binning; state the bins with the number.
// - Kolmogorov-Smirnov two-sample statistic D = sup_x |F_a(x) - F_b(x)|, exact on the empirical
//   CDFs (sorted samples, ties handled), no binning.
// - Wasserstein-1 W1 = integral |F_a(x) - F_b(x)| dx, exact on the empirical CDFs (any sample sizes),
//   in the units of the samples.
// - Relative error |value - reference| / |reference|.
// - Richardson extrapolation of a resolution series to infinite resolution (Roache 1998).
// All functions are pure; bad input (empty samples, NaN, mismatched bins, zero reference) throws
// std::invalid_argument naming the function and the problem.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace harness::metrics {

struct Histogram {
  std::vector<double> edges;   // size bins + 1, increasing
  std::vector<double> counts;  // size bins, samples in [edges[i], edges[i+1]) (last bin closed)
  std::vector<double> density; // counts / (total * width): a PDF estimate
  std::size_t outside = 0;     // samples outside [edges.front(), edges.back()], not counted
  double total() const;        // sum of counts
};

// Uniform edges covering both samples: [min, max] of their union, widened by half a bin each side so
// that no sample sits on an outer edge. Throws if both are empty or contain non-finite values.
std::vector<double> commonEdges(std::span<const double> a, std::span<const double> b, std::size_t bins);

// Histogram of `samples` on `edges` (size >= 2, strictly increasing).
Histogram histogram(std::span<const double> samples, std::span<const double> edges);

// Hellinger distance from two vectors of bin masses (non-negative, each normalised here to sum 1).
double hellingerFromMasses(std::span<const double> p, std::span<const double> q);
// Hellinger distance of two histograms on identical edges.
double hellinger(const Histogram& p, const Histogram& q);
// Convenience: both samples on commonEdges(a, b, bins).
double hellinger(std::span<const double> a, std::span<const double> b, std::size_t bins);

// Two-sample Kolmogorov-Smirnov statistic, exact.
double kolmogorovSmirnov(std::span<const double> a, std::span<const double> b);

// Wasserstein-1 distance between the empirical distributions, exact.
double wasserstein1(std::span<const double> a, std::span<const double> b);

// |value - reference| / |reference|; throws if reference is 0 or either is not finite.
double relativeError(double value, double reference);

// The paper's fluctuating velocity v' = (v - <v>) / <v> (section 3.1), <v> the sample mean.
// Throws if the mean is 0.
std::vector<double> normalisedFluctuation(std::span<const double> v);

// Richardson extrapolation of the three finest values of a resolution series, modelled as
// f(N) = f_inf + C N^-p (Roache 1998, Verification and Validation in Computational Science and
// Engineering, ch. 5, with non-constant refinement ratios): the observed order p solves
// (f1 - f2)/(f2 - f3) = (N1^-p - N2^-p)/(N2^-p - N3^-p) (bisection on [0.3, 4]). nullopt when the
// series is not in the asymptotic range (the two differences change sign, or no p in range fits).
// `resolution` increasing, the same size as `value`, at least 3.
struct Extrapolation {
  double value = 0.0; // f_inf
  double order = 0.0; // p
};
std::optional<Extrapolation> richardson(std::span<const double> resolution, std::span<const double> value);

} // namespace harness::metrics
