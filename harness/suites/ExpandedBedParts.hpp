// ExpandedBedParts: the parts of the expanded-bed suite (harness/suites/ExpandedBedSuite.cpp),
// one file each:
//   ExpandedBedCorrelation.cpp  the paper's u_mb correlation (Eq. 11) against Table 2 (its calibration
//                               set) and Table 3 (printed and recomputed), alpha and beta refitted
//                               on a calibration set and judged on Table 3 only, the parity plot
//                               with the +-10 % band (Figs. 15-16), and the regular tetrahedron
//                               behind Eqs. 12-14 against the printed fits.
//   ExpandedBedUmb.cpp          u_mb measured in simulation: a velocity ramp per powder, bubbling
//                               onset by the porosity's temporal fluctuation.
//   ExpandedBedAnalysis.*       the measurements on one state of the bed (pure functions).
//   ExpandedBedFigures.cpp      the snapshot figures (paper Figs. 8 and 11) drawn from the CSVs.
#pragma once

#include "dem/Packing.hpp"
#include "harness/OutputMesh.hpp"
#include "harness/Suite.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace harness::expanded_bed {

// alpha, beta of Eq. 11 by linear least squares on the relative error: u = a1 X + a2 Y with
// a1 = alpha / beta, a2 = 1 / beta, X = P_t D^2 / (32 mu L), Y = P_g D^2 / (32 mu L).
struct CalibrationPoint {
  double hamaker, diameter, density, porosity, umb; // SI
};
struct AlphaBeta {
  double alpha = 0.0, beta = 0.0;
};
AlphaBeta fitAlphaBeta(const std::vector<CalibrationPoint>& points);

// One powder of Table 2 or 3 and the paper's values for it.
struct UmbCase {
  int table = 2, caseNo = 0;
  double hamaker = 0.0, diameter = 0.0, density = 0.0; // SI
  double umbReference = 0.0; // m/s, the paper's u_mb (Table 2) or u_mb,sim (Table 3)
  double epsReference = 0.0; // the paper's eps_mb
};
struct SimulatedUmb {
  UmbCase input;
  std::vector<double> velocity, meanPorosity, sigma; // per ramp step
  double threshold = 0.0;                            // on sigma
  double umb = NAN, epsMb = NAN;                     // at the threshold; NaN: no onset in the ramp
  double umbLowThreshold = NAN, umbHighThreshold = NAN;
  double wall_s = 0.0;
};
// The ramp of ExpandedBedUmb.cpp (quick: shorter holds).
SimulatedUmb simulateUmb(const UmbCase& c, bool quick, int threads);

// Appends the correlation and tetrahedron cases, plots and markdown to `result`; `simulated` are our
// own u_mb runs (Table 2 ones are the calibration set of the refit, Table 3 ones its judges).
void addCorrelationPart(const SuiteContext& context, const std::vector<SimulatedUmb>& simulated,
                        SuiteResult& result);

// The throats of a network view (harness/OutputNetwork.hpp) as CSV: one row per throat, its
// segment (the far pore as its periodic image) and |q| / A_f, header x0_m,...,z1_m,velocity_m_s.
void writeThroatCsv(const std::filesystem::path& file, const LineMesh& mesh);

// A figure of snapshot panels (label, CSV) drawn by harness/plots/expanded_bed_snapshots.py:
// kind "particles" (CSV of writeParticlesCsv) or "throats" (CSV of writeThroatCsv). The spec is
// kept as outDir/plot-data/<name>.json; when it cannot be drawn the Plot says why.
Plot snapshotFigure(const std::filesystem::path& outDir, const std::string& name, const std::string& kind,
                    const std::string& title,
                    const std::vector<std::pair<std::string, std::filesystem::path>>& panels,
                    const dem::Box& box, const std::string& caption);

} // namespace harness::expanded_bed
