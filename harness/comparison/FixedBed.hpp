// FixedBed: the pore network's drag error on fixed random arrays against the converged lattice
// Boltzmann drag (issue 16 item 6), a comparison of the methods on a problem where neither has
// dynamics, so what differs is the method, not an artefact of a coupled run.
// - dragArray: the drag suite's arrays (harness/suites/DragSuite.cpp, `porebench suite drag`):
//   `spheres` spheres of d = 1 mm in a periodic cube sized for solid fraction phi, placed by
//   dem::randomPacking with seed 1000 + seed. The same call in both places, so the PNM runs on the
//   packing the stored LBM series (reference/lbm_drag) ran on.
// - convergedValue: the converged value of a resolution series F(N) = F_inf + C N^-p from its three
//   finest members (harness::metrics::richardson, Roache 1998, the order solved from the three). The
//   LBM's own convergence error, the noise floor of the comparison, is |F_finest / F_inf - 1|: how
//   far the finest run is from the converged value.
// - fixedBedError: PNM against the converged LBM with an interval (the PNM against both ends of
//   [F_finest, F_inf]: the converged LBM is known to lie between its finest run and its
//   extrapolation if the series is monotone, else within the floor of the finest run) and the floor max(LBM
//   convergence error, PNM seed spread), where the seed spread is the change of the PNM's error against BVK
//   from one packing to another of the same phi (the method's own packing-to-packing variation, issue 16 item
//   3). Distinguishable: the interval excludes zero by more than the floor.
#pragma once

#include "dem/Packing.hpp"

#include <vector>

namespace harness::comparison {

constexpr double kDragArrayRadius = 0.5e-3; // m
dem::Packing dragArray(double phi, int spheres, int seed);

struct ConvergedValue {
  double value = 0.0;  // F_inf (the finest value where the series is not monotone)
  double order = 0.0;  // p (0 where not solved)
  double finest = 0.0; // F at the largest N
  double floor = 0.0;  // |F_finest / F_inf - 1|
  bool monotone = false;
};

// `n` ascending cells per diameter, `f` one value each; at least three (else throws
// std::invalid_argument). Uses the last three; where metrics::richardson finds no order (not
// monotone, or p outside [0.3, 4]), value = finest and the floor is the relative spread of the three.
ConvergedValue convergedValue(const std::vector<double>& n, const std::vector<double>& f);

struct FixedBedError {
  double relLbm = 0.0, relLbmLo = 0.0, relLbmHi = 0.0; // PNM / F_LBM - 1 and its interval
  double relBvk = 0.0;                                 // PNM / F_BVK - 1
  double lbmFloor = 0.0, seedSpread = 0.0, floor = 0.0;
  bool distinguishable = false;
};

// pnm: the PNM's drag on the LBM's packing; pnmOther, bvkOther: on another packing of the same phi
// (NaN: no seed spread); bvk at the first packing.
FixedBedError fixedBedError(double pnm, double bvk, const ConvergedValue& lbm, double pnmOther,
                            double bvkOther);

} // namespace harness::comparison
