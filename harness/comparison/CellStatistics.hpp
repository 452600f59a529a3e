// CellStatistics: the periodic-cell comparison's metrics with their uncertainty (issue 16 items 3
// and 4), from the RunResult of each method (CoupledRun.hpp) and the pure pieces of
// Statistics.hpp.
//
// Resampling unit: a snapshot (all particles at one sample time). Snapshots are drawn in circular
// blocks (Politis & Romano 1992) of length L = ceil(decorrelation time in samples) of the run, at
// least 1 and at most half the window, so the interval reflects the time correlation of the
// particle velocities (a cell whose particles keep their offsets gets long blocks and wide
// intervals). The two runs of a comparison are resampled independently.
//
// Every metric is reported as value, 95 % percentile interval (fixed seed) and, for the PNM-LBM
// distances and relative errors, a noise floor: the same metric between the first and the second
// half (in time) of the window of the same run, the larger of the two methods' (split halves of
// one run: it needs no extra run; each half has half the samples, so the floor is, if anything,
// larger than the sampling noise of the full windows, and a drift inside the window adds to it). A
// distance is `distinguishable` when the lower end of its interval is above its noise floor.
//
// Histograms use Freedman-Diaconis common edges (Statistics.hpp), at most `maxBins` bins; the
// Hellinger distance is computed on them, KS and Wasserstein-1 on the samples.
//
// State of the cell (issue 16 item 4): over the window, the coordination number Z, the contact
// load share, the autocorrelation of the particle deviations (lag 1 in sample spacings and the 1/e
// decorrelation time, also in particle-crossing times d / U_int), the trend of the slip and of the
// r.m.s. of v_z, and the fluid mass change the model reports. The stated criteria:
// - jammed: window-mean Z >= jamCoordination (4: the isostatic limit of frictional spheres, reached
//   as mu_s -> infinity; Song, Wang & Makse 2008, Nature 453, 629; Silbert 2010, Soft Matter 6,
//   2918: Z_c falls from 6 at mu_s = 0 to ~4.5 at mu_s = 0.3, so 4 is the lowest a jammed frictional
//   packing can have). A sedimenting suspension at porosity 0.5 stays well below.
// - drifting: the slip or the r.m.s. of v_z has a slope distinguishable from zero over the window;
//   `undetermined` when either interval is unbounded (the window too short or too smooth to tell).
// A PDF from either state describes that state, not a quasi-steady suspension; the report says so.
#pragma once

#include "harness/Metrics.hpp"
#include "harness/comparison/CoupledRun.hpp"
#include "harness/comparison/Statistics.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace harness::comparison {

struct StatisticsOptions {
  stats::BootstrapOptions bootstrap;
  std::size_t maxBins = 512;
  double jamCoordination = 4.0;
};

struct MetricEstimate {
  double value = 0.0, lo = 0.0, hi = 0.0;
  double noiseFloor = std::numeric_limits<double>::quiet_NaN(); // NaN: none
  bool distinguishable = true; // lo > noiseFloor (true where there is no floor)
  // Where applySeedFloor set the floor: the split-half and the two-seed floors it took the larger of
  // (NaN: not set).
  double splitHalfFloor = std::numeric_limits<double>::quiet_NaN();
  double seedFloor = std::numeric_limits<double>::quiet_NaN();
};

struct RunState {
  MetricEstimate meanSlip, vprimeStd, apparentPermeability, coordination, contactShare;
  stats::Autocorrelation autocorrelation;
  double sampleInterval = 0.0;         // s
  double decorrelationTime = 0.0;      // s (a lower bound when !autocorrelation.resolved)
  double decorrelationCrossings = 0.0; // in d / U_int
  double windowCrossings = 0.0;        // window length in d / U_int
  double settleCrossings = 0.0;        // settle time in d / U_int
  std::size_t blockLength = 1;         // snapshots per bootstrap block
  stats::Trend slipTrend, rmsTrend;    // over the window, per second
  double massChange = std::numeric_limits<double>::quiet_NaN(); // model's fluid mass added / mass
  bool jammed = false, drifting = false, undetermined = false;
  std::string state() const; // "mobile", "jammed", "drifting", "trend undetermined", or "jammed, ..."
};

// d / U_int with U_int = U_s / eps the nominal interstitial slip (the particle-crossing time).
double crossingTime(const CellParameters& cell, const FlowPoint& flow);

RunState diagnose(const RunResult& r, const CellParameters& cell, const FlowPoint& flow,
                  const StatisticsOptions& options = {});

struct PairComparison {
  MetricEstimate hellinger, ks, wasserstein1, forceRel, permeabilityRel;
  metrics::Histogram a, b; // on the Freedman-Diaconis edges
};
// `test` against `ref` (the PNM against the LBM); the block lengths come from diagnose().
PairComparison compareRuns(const RunResult& test, const RunResult& ref, std::size_t testBlock,
                           std::size_t refBlock, const StatisticsOptions& options = {});

// The two-seed noise floor (issue 16 item 2): the same metrics between two runs of one method on two
// packings of the cell (another dem::randomPacking seed, the same Re and drive), point values; the
// Hellinger distance on `edges` (the PNM-LBM comparison's bins, so floor and distance share bins).
// The packing-to-packing spread of a method is what a PNM-LBM distance has to exceed to say the
// methods differ rather than the packings; it includes each window's sampling noise.
struct SeedFloor {
  double hellinger = 0, ks = 0, wasserstein1 = 0, forceRel = 0, permeabilityRel = 0;
};
SeedFloor seedFloor(const RunResult& a, const RunResult& b, const std::vector<double>& edges);
// The larger of the given methods' seed floors (elementwise).
SeedFloor largerFloor(const SeedFloor& x, const SeedFloor& y);
// Each metric's floor becomes the larger of `f` (kept in seedFloor) and its split-half floor (kept in
// splitHalfFloor), distinguishable = lo > floor. The larger, not the seed floor alone: measured at Re = 1
// (quick), the two packings' force errors are 0 (both runs hold the buoyant weight by construction) and their
// permeability error 0.012 against 0.030 between the halves of one drifting window, so the seed floor
// alone would have lowered the floor where the within-run drift is the larger noise.
void applySeedFloor(PairComparison& c, const SeedFloor& f);

// The snapshots of a run (vzRelative split by sample, every snapshot the same particles).
std::vector<std::vector<double>> snapshots(const RunResult& r);

} // namespace harness::comparison
