// ExpandedBedStability: "the bed stabilises" (paper section 3.2: porosity and pressure drop
// "stabilise" after 0.5 s, the contacts reach a stationary state) decided against the run's own
// noise, for the expanded-bed suite. Declared in ExpandedBedParts.hpp.
//
// The paper's word means that no drift is left and what remains is fluctuation about a level. A
// fixed bound on max - min over the window mixes the two: it fails a bed at rest whose samples
// scatter more than the bound (the 1 s Table 1 run: porosity spread 0.018, dP/(W/A) 0.126, with
// +-0.06 between neighbouring samples). Here the scatter is reported and the drift is judged:
// - the OLS slope of y against t over the window with its 95 % interval, corrected for the lag-1
//   autocorrelation of the residuals (n_eff = n (1 - r1) / (1 + r1); Santer et al. 2000,
//   J. Geophys. Res. 105, 7337; harness/comparison/Statistics.hpp, stats::trend);
// - stable = the interval contains zero (no drift shown) and bounds the drift over the window,
//   max(|lo|, |hi|) x span, by `tolerance` (an equivalence test, Schuirmann 1987: a short or smooth
//   series whose interval is wide does not pass by default);
// - the suite reads three outcomes: stable (pass), a drift shown (fail: the interval excludes 0),
//   unresolved (no drift shown but the interval wider than the tolerance: the window is too short or
//   too noisy to say either; reported, neither pass nor fail);
// - the window mean with its interval from the same n_eff (t quantile at n_eff - 1 dof) is the level
//   the bed settles to.
#include "harness/comparison/Statistics.hpp"
#include "harness/suites/ExpandedBedParts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace harness::expanded_bed {

namespace stats = harness::comparison::stats;

WindowStability windowStability(const std::vector<double>& t, const std::vector<double>& y,
                                double tolerance) {
  if (t.size() != y.size() || t.size() < 3)
    throw std::invalid_argument("windowStability: needs at least 3 samples (t and y of one size)");
  WindowStability s;
  s.samples = t.size();
  s.span = t.back() - t.front();
  s.mean = stats::mean(y);
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  s.scatter = *hi - *lo;
  s.sd = stats::standardDeviation(y);
  const stats::Trend tr = stats::trend(t, y, 0.95, true);
  s.slope = tr.slope;
  s.slopeLo = tr.lo;
  s.slopeHi = tr.hi;
  s.effectiveSamples = tr.effectiveSamples;
  s.driftBound = tr.resolved ? std::max(std::abs(tr.lo), std::abs(tr.hi)) * s.span : INFINITY;
  const double n = static_cast<double>(s.samples), sampleSd = s.sd * std::sqrt(n / (n - 1.0));
  s.meanHalfWidth = tr.effectiveSamples > 2.0 ? stats::studentTQuantile(0.975, tr.effectiveSamples - 1.0) *
                                                    sampleSd / std::sqrt(tr.effectiveSamples)
                                              : INFINITY;
  s.noDrift = tr.steady();
  s.stable = s.noDrift && s.driftBound <= tolerance;
  return s;
}

} // namespace harness::expanded_bed
