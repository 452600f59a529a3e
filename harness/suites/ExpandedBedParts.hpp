// ExpandedBedParts: the parts of the expanded-bed suite (harness/suites/ExpandedBedSuite.cpp),
// one file each:
//   ExpandedBedCorrelation.cpp  the paper's u_mb correlation (Eq. 11) against Table 2 (its calibration
//                               set) and Table 3 (printed and recomputed), alpha and beta refitted
//                               on a calibration set and judged on Table 3 only, the parity plot
//                               with the +-10 % band (Figs. 15-16), and the regular tetrahedron
//                               behind Eqs. 12-14 against the printed fits.
//   ExpandedBedAnalysis.*       the measurements on one state of the bed (pure functions).
#pragma once

#include "harness/Suite.hpp"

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

// Appends the correlation and tetrahedron cases, plots and markdown to `result`.
void addCorrelationPart(const SuiteContext& context, SuiteResult& result);

} // namespace harness::expanded_bed
