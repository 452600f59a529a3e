// Lattice Boltzmann permeabilities of small random periodic packings at 16 and 24 cells per mean
// diameter, the reference of the pore network's throat shape factor C_s (issue 11; SOURCE.md: how
// they were made, the command, units, validity). Seeds 1-2 are the calibration set, seeds 3-4 the
// held-out set; the fitted C_s are below (tools/calibrate-shape-factor.sh; test
// PnmValidation.ShapeFactorFittedOnTheLbmCalibrationSet recomputes them).
#pragma once

#include <array>

namespace reference::lbm_shape_factor {

struct LbmFigure {
  const char* packing; // file under reference/lbm_shape_factor/packings/, header x,y,z,r (m)
  double side;         // periodic cube side (m); box [0, side]^3, flow along z
  double porosity;     // of the packing
  int seed;            // dem::randomPacking seed
  bool calibration;    // true: calibration set; false: held out
  double k16;          // m^2, LBM at 16 cells/d
  double k24;          // m^2, LBM at 24 cells/d
};

// k extrapolated to the continuum (Richardson, order 2, from 16 and 24 cells/d).
constexpr double extrapolated(const LbmFigure& f) {
  return f.k24 + (f.k24 - f.k16) / (1.5 * 1.5 - 1.0);
}

inline constexpr std::array<LbmFigure, 12> figures{{
    {"random30_eps0.38_seed1.csv", 0.0029756865062884794, 0.38, 1, true, 9.464714972409535e-10,
     8.900809669086747e-10},
    {"random30_eps0.43_seed1.csv", 0.003060267947062031, 0.43, 1, true, 1.5668083454785034e-09,
     1.5018062683191104e-09},
    {"random30_eps0.48_seed1.csv", 0.0031553675693018215, 0.48, 1, true, 2.4790279796939874e-09,
     2.3932144177365113e-09},
    {"random30_eps0.38_seed2.csv", 0.0029756865062884794, 0.38, 2, true, 1.0219774682728489e-09,
     9.723664593468745e-10},
    {"random30_eps0.43_seed2.csv", 0.003060267947062031, 0.43, 2, true, 1.7806418254410135e-09,
     1.707206400741748e-09},
    {"random30_eps0.48_seed2.csv", 0.0031553675693018215, 0.48, 2, true, 2.857512548274148e-09,
     2.7722232017245412e-09},
    {"random30_eps0.38_seed3.csv", 0.0029756865062884794, 0.38, 3, false, 8.858146881739288e-10,
     8.350506678445397e-10},
    {"random30_eps0.43_seed3.csv", 0.003060267947062031, 0.43, 3, false, 1.9541741472475257e-09,
     1.8905211033317873e-09},
    {"random30_eps0.48_seed3.csv", 0.0031553675693018215, 0.48, 3, false, 2.7179097414106038e-09,
     2.628643602149805e-09},
    {"random30_eps0.38_seed4.csv", 0.0029756865062884794, 0.38, 4, false, 1.0293239758838325e-09,
     9.736813478408387e-10},
    {"random30_eps0.43_seed4.csv", 0.003060267947062031, 0.43, 4, false, 1.5146336616424402e-09,
     1.4478467562535308e-09},
    {"random30_eps0.48_seed4.csv", 0.0031553675693018215, 0.48, 4, false, 2.407377476785042e-09,
     2.314568172997389e-09},
}};

// C_s fitted on the calibration rows (geometric mean of k_pnm(C_s = 1) / extrapolated k), one per
// conductance law, default options otherwise (pore_merge coincident).
inline constexpr double kShapeFactorThompsonFogler = 0.7007;
inline constexpr double kShapeFactorThompsonFoglerSeries = 1.1769;

} // namespace reference::lbm_shape_factor
