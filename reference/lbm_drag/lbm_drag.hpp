// Converged lattice Boltzmann drag on the drag suite's fixed random arrays (issue 16 item 6): our
// own runs of `porebench suite drag` (harness/suites/DragSuite.cpp), D3Q19 TRT, flux-controlled to
// the target Re, at 8, 12, 16 and 24 cells per diameter, one process per resolution. Stored so that
// a comparison against the converged LBM (harness/comparison/FixedBed.hpp) does not rerun the
// 24 cells/d cases (47-182 s CPU each). The commands, commits and CPU times are in SOURCE.md.
//
// Each series: the array (solid fraction phi, `spheres` equal spheres of d = 1 mm in a periodic
// cube, seed of harness::comparison::dragArray), the target Re = rho U_s d / mu and the normalised
// drag F_d / (3 pi mu d U_s) (BVK's convention, eps F_tot) per resolution. Dimensionless.
// Validity: these arrays and these Re only; a value at 24 cells/d is 1-3 % below its Richardson
// extrapolation (SOURCE.md).
#pragma once

#include <vector>

namespace reference::lbm_drag {

struct Series {
  double phi = 0.0;
  double reynolds = 0.0;
  int spheres = 0;
  int seed = 0;
  std::vector<double> cellsPerDiameter;
  std::vector<double> drag; // F_d / (3 pi mu d U_s), one per resolution
};

inline const std::vector<Series>& series() {
  const std::vector<double> n{8, 12, 16, 24};
  static const std::vector<Series> s{
      {0.5, 0.1, 20, 0, n, {15.529112248077, 17.355352580463, 18.044921092954, 18.588707867377}},
      {0.3, 0.1, 20, 0, n, {6.044280576359, 6.363203441417, 6.462836763733, 6.539451062264}},
      {0.5, 1.0, 20, 0, n, {16.169751379808, 17.335501428426, 18.066299130153, 18.635414352692}},
      {0.5, 10.0, 20, 0, n, {20.440573486522, 21.728607578227, 22.001916433615, 22.114296054670}},
      {0.3, 10.0, 20, 0, {8, 12, 16}, {7.827203662552, 8.051716130945, 8.080186882931}},
  };
  return s;
}

} // namespace reference::lbm_drag
