// Suites: factory functions of every suite, for the table in harness/SuiteRegistry.cpp.
// Add one declaration per suite (its .cpp in harness/suites/ is globbed by CMake).
#pragma once

#include "harness/Suite.hpp"

#include <memory>

namespace harness {

std::unique_ptr<Suite> makeQuickSuite(); // "quick": every part's --quick cases (quickSuiteParts())
std::unique_ptr<Suite> makeAllSuite();   // "all": every registered suite
std::unique_ptr<Suite> makeDemSuite();   // "dem": restitution, Hertz contact duration, settling bed
std::unique_ptr<Suite> makeBedSuite();   // "bed": fixed-bed dP against U, u_mf vs Ergun and Wen-Yu (issue 6)
std::unique_ptr<Suite>
makeStabilitySuite(); // "stability": hard cases that must stay finite or stop clearly (issue 6)

std::unique_ptr<Suite> makePeriodicCellSuite(); // "periodic-cell": DEM-PNM vs DEM-LBM, paper 3.1 (issue 5)

std::unique_ptr<Suite>
makePermeabilitySuite(); // "permeability": SC/FCC/random packings, PNM and LBM (issue 6)
std::unique_ptr<Suite> makeExpandedBedSuite(); // "expanded-bed": the paper's Table 1 bed and u_mb (issue 17)
std::unique_ptr<Suite> makeDragSuite(); // "drag": fixed-array drag vs BVK and Tenneti (issue 12 item 5)
std::unique_ptr<Suite> makeCostSuite(); // "cost": error vs wall time and memory, Pareto front (issue 6)

} // namespace harness
