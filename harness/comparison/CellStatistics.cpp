// CellStatistics: see CellStatistics.hpp for the resampling, the noise floor and the state criteria.
#include "harness/comparison/CellStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace harness::comparison {
namespace {

using Snapshots = std::vector<std::vector<double>>;

// v' = (v - <v>)/<v> of the concatenation of the chosen snapshots, <v> their own mean, or `mean`
// when given (the split halves keep the whole run's mean, so a drift of the mean shows).
std::vector<double> vprime(const Snapshots& s, const std::vector<std::size_t>& pick, double mean = 0.0) {
  std::vector<double> v;
  for (std::size_t k : pick)
    v.insert(v.end(), s[k].begin(), s[k].end());
  if (mean == 0.0)
    return metrics::normalisedFluctuation(v);
  for (double& x : v)
    x = (x - mean) / mean;
  return v;
}

std::vector<std::size_t> range(std::size_t from, std::size_t to) {
  std::vector<std::size_t> r;
  for (std::size_t i = from; i < to; ++i)
    r.push_back(i);
  return r;
}

MetricEstimate estimate(double value, const std::function<double(std::mt19937_64&)>& draw,
                        const StatisticsOptions& o) {
  const stats::Interval iv = stats::bootstrap(value, draw, o.bootstrap);
  MetricEstimate m;
  m.value = value;
  m.lo = iv.lo;
  m.hi = iv.hi;
  return m;
}

void setFloor(MetricEstimate& m, double floor) {
  m.noiseFloor = floor;
  m.distinguishable = m.lo > floor;
}

double meanOf(const std::vector<double>& v, const std::vector<std::size_t>& pick) {
  double s = 0.0;
  for (std::size_t k : pick)
    s += v[k];
  return s / static_cast<double>(pick.size());
}

} // namespace

std::string RunState::state() const {
  const std::string motion = drifting ? "drifting" : undetermined ? "trend undetermined" : "";
  if (jammed)
    return motion.empty() ? "jammed" : "jammed, " + motion;
  return motion.empty() ? "mobile" : motion;
}

double crossingTime(const CellParameters& cell, const FlowPoint& flow) {
  return cell.diameter * cell.porosity / flow.superficialSlip;
}

std::vector<std::vector<double>> snapshots(const RunResult& r) {
  if (r.samples == 0 || r.vzRelative.size() % r.samples != 0)
    throw std::invalid_argument("CellStatistics: the window of " + r.method +
                                " has no samples or a particle count that changes between samples");
  const std::size_t n = r.vzRelative.size() / r.samples;
  Snapshots s(r.samples);
  for (std::size_t k = 0; k < r.samples; ++k)
    s[k].assign(r.vzRelative.begin() + static_cast<std::ptrdiff_t>(k * n),
                r.vzRelative.begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
  return s;
}

RunState diagnose(const RunResult& r, const CellParameters& cell, const FlowPoint& flow,
                  const StatisticsOptions& o) {
  if (r.samples < 4)
    throw std::invalid_argument("CellStatistics::diagnose: " + r.method + " has " +
                                std::to_string(r.samples) + " window samples, at least 4 needed");
  const Snapshots snap = snapshots(r);
  RunState st;
  const double tc = crossingTime(cell, flow);
  st.sampleInterval =
      r.samples > 1 ? (r.sampleTime.back() - r.sampleTime.front()) / static_cast<double>(r.samples - 1) : 0.0;
  st.autocorrelation = stats::autocorrelation(snap);
  st.decorrelationTime = st.autocorrelation.decorrelationLags * st.sampleInterval;
  st.decorrelationCrossings = st.decorrelationTime / tc;
  st.windowCrossings = static_cast<double>(r.samples) * st.sampleInterval / tc;
  st.settleCrossings = r.settleTime / tc;
  st.blockLength = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(st.autocorrelation.decorrelationLags)), 1, r.samples / 2);
  const std::size_t n = r.samples, block = st.blockLength;

  const auto blockMean = [&](const std::vector<double>& series) {
    return [&series, n, block](std::mt19937_64& rng) {
      return meanOf(series, stats::resampleBlocks(n, block, rng));
    };
  };
  st.meanSlip = estimate(stats::mean(r.sampleSlip), blockMean(r.sampleSlip), o);
  st.coordination = estimate(stats::mean(r.sampleCoordination), blockMean(r.sampleCoordination), o);
  st.contactShare = estimate(stats::mean(r.sampleContactShare), blockMean(r.sampleContactShare), o);
  const double permScale = flow.viscosity * cell.porosity / cell.driveGradient();
  st.apparentPermeability = estimate(
      r.apparentPermeability,
      [&](std::mt19937_64& rng) {
        return permScale * std::fabs(meanOf(r.sampleSlip, stats::resampleBlocks(n, block, rng)));
      },
      o);
  st.vprimeStd = estimate(
      stats::standardDeviation(metrics::normalisedFluctuation(r.vzRelative)),
      [&](std::mt19937_64& rng) {
        return stats::standardDeviation(vprime(snap, stats::resampleBlocks(n, block, rng)));
      },
      o);
  st.slipTrend = stats::trend(r.sampleTime, r.sampleSlip);
  st.rmsTrend = stats::trend(r.sampleTime, r.sampleRms);
  st.drifting = !st.slipTrend.flat || !st.rmsTrend.flat;
  st.undetermined = !st.slipTrend.resolved || !st.rmsTrend.resolved;
  st.jammed = st.coordination.value >= o.jamCoordination;
  for (const auto& [k, v] : r.diagnostics)
    if (k == "mass_change_fraction") // lbm::LbmFluidModel since issue 12 (the boundary keeps the mass)
      st.massChange = v;
  return st;
}

PairComparison compareRuns(const RunResult& test, const RunResult& ref, std::size_t testBlock,
                           std::size_t refBlock, const StatisticsOptions& o) {
  const Snapshots sa = snapshots(test), sb = snapshots(ref);
  const std::size_t na = sa.size(), nb = sb.size();
  if (na < 4 || nb < 4)
    throw std::invalid_argument("CellStatistics::compareRuns: at least 4 window samples per method");
  const std::vector<double> va = metrics::normalisedFluctuation(test.vzRelative);
  const std::vector<double> vb = metrics::normalisedFluctuation(ref.vzRelative);
  const std::vector<double> edges = stats::freedmanDiaconisEdges(va, vb, o.maxBins);
  PairComparison c;
  c.a = metrics::histogram(va, edges);
  c.b = metrics::histogram(vb, edges);

  using Distance = std::function<double(const std::vector<double>&, const std::vector<double>&)>;
  const Distance hellinger = [&edges](const std::vector<double>& x, const std::vector<double>& y) {
    return metrics::hellinger(metrics::histogram(x, edges), metrics::histogram(y, edges));
  };
  const Distance ks = [](const std::vector<double>& x, const std::vector<double>& y) {
    return metrics::kolmogorovSmirnov(x, y);
  };
  const Distance w1 = [](const std::vector<double>& x, const std::vector<double>& y) {
    return metrics::wasserstein1(x, y);
  };
  const double meanA = stats::mean(test.vzRelative), meanB = stats::mean(ref.vzRelative);
  const auto pairEstimate = [&](const Distance& d) {
    MetricEstimate m = estimate(
        d(va, vb),
        [&](std::mt19937_64& rng) {
          const auto ia = stats::resampleBlocks(na, testBlock, rng);
          const auto ib = stats::resampleBlocks(nb, refBlock, rng);
          return d(vprime(sa, ia), vprime(sb, ib));
        },
        o);
    // Noise floor: first against second half of the window of each run, the whole run's mean.
    const double fa = d(vprime(sa, range(0, na / 2), meanA), vprime(sa, range(na / 2, na), meanA));
    const double fb = d(vprime(sb, range(0, nb / 2), meanB), vprime(sb, range(nb / 2, nb), meanB));
    setFloor(m, std::max(fa, fb));
    return m;
  };
  c.hellinger = pairEstimate(hellinger);
  c.ks = pairEstimate(ks);
  c.wasserstein1 = pairEstimate(w1);

  // Relative errors of window means (snapshot series), the same resampling and split halves.
  const auto relative = [&](const std::vector<double>& a, const std::vector<double>& b) {
    MetricEstimate m = estimate(
        metrics::relativeError(std::fabs(stats::mean(a)), std::fabs(stats::mean(b))),
        [&](std::mt19937_64& rng) {
          return metrics::relativeError(std::fabs(meanOf(a, stats::resampleBlocks(na, testBlock, rng))),
                                        std::fabs(meanOf(b, stats::resampleBlocks(nb, refBlock, rng))));
        },
        o);
    const auto half = [](const std::vector<double>& v) {
      const std::size_t h = v.size() / 2;
      return metrics::relativeError(std::fabs(meanOf(v, range(0, h))),
                                    std::fabs(meanOf(v, range(h, v.size()))));
    };
    setFloor(m, std::max(half(a), half(b)));
    return m;
  };
  c.forceRel = relative(test.sampleMeanForce, ref.sampleMeanForce);
  // Apparent permeability per sample, k(t) = mu eps |slip(t)| / G = k_app |slip(t)| / |<slip>|
  // (each run with its own mu: after Re matching the two methods' viscosities differ).
  const auto permeabilitySeries = [](const RunResult& r) {
    std::vector<double> k;
    for (double s : r.sampleSlip)
      k.push_back(r.apparentPermeability * std::fabs(s) / std::fabs(r.meanSlip));
    return k;
  };
  c.permeabilityRel = relative(permeabilitySeries(test), permeabilitySeries(ref));
  return c;
}

SeedFloor seedFloor(const RunResult& a, const RunResult& b, const std::vector<double>& edges) {
  const std::vector<double> va = metrics::normalisedFluctuation(a.vzRelative);
  const std::vector<double> vb = metrics::normalisedFluctuation(b.vzRelative);
  SeedFloor f;
  f.hellinger = metrics::hellinger(metrics::histogram(va, edges), metrics::histogram(vb, edges));
  f.ks = metrics::kolmogorovSmirnov(va, vb);
  f.wasserstein1 = metrics::wasserstein1(va, vb);
  f.forceRel = metrics::relativeError(std::fabs(a.meanForceZ), std::fabs(b.meanForceZ));
  f.permeabilityRel = metrics::relativeError(a.apparentPermeability, b.apparentPermeability);
  return f;
}

SeedFloor largerFloor(const SeedFloor& x, const SeedFloor& y) {
  return {std::max(x.hellinger, y.hellinger), std::max(x.ks, y.ks), std::max(x.wasserstein1, y.wasserstein1),
          std::max(x.forceRel, y.forceRel), std::max(x.permeabilityRel, y.permeabilityRel)};
}

void applySeedFloor(PairComparison& c, const SeedFloor& f) {
  const auto apply = [](MetricEstimate& m, double floor) {
    m.splitHalfFloor = m.noiseFloor;
    m.seedFloor = floor;
    setFloor(m, std::isnan(m.noiseFloor) ? floor : std::max(floor, m.noiseFloor));
  };
  apply(c.hellinger, f.hellinger);
  apply(c.ks, f.ks);
  apply(c.wasserstein1, f.wasserstein1);
  apply(c.forceRel, f.forceRel);
  apply(c.permeabilityRel, f.permeabilityRel);
}

} // namespace harness::comparison
