// dempnm/Params: see Params.hpp.
#include "dempnm/Params.hpp"

#include "dempnm/Conductance.hpp"
#include "dempnm/PoreMerge.hpp"

namespace dempnm {

using dem::field;
using dem::ParamRange;

const dem::ParamTable<PnmOptions>& networkParams() {
  static const dem::ParamTable<PnmOptions> table{{
      {.key = "conductance",
       .field = field<&PnmOptions::conductance>(),
       .choices = conductanceLawNames(),
       .doc = "throat conductance law (dempnm/Conductance.hpp)",
       .citation = "paper Eq. 5; Chareyre et al. 2012; series: Valvatne & Blunt 2004"},
      {.key = "pore_merge",
       .field = field<&PnmOptions::poreMerge>(),
       .choices = poreMergeModes(),
       .doc = "merge cells into pores: none (YADE), coincident power centres, or inscribed-sphere overlap "
              "(dempnm/PoreMerge.hpp)",
       .citation = "issue 11; Al-Raoush, Thompson & Willson 2003 (inscribed_overlap)"},
      {.key = "merge_tolerance",
       .field = field<&PnmOptions::mergeTolerance>(),
       .range = ParamRange::positive(),
       .unit = "radius",
       .doc = "power centres closer than this x the mean radius coincide (pore_merge)"},
      {.key = "merge_overlap",
       .field = field<&PnmOptions::mergeOverlap>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "inscribed_overlap: merge when |c_a - c_b| < merge_overlap (r_a + r_b)",
       .citation = "Al-Raoush, Thompson & Willson 2003, Soil Sci. Soc. Am. J. 67:1687"},
      {.key = "inertial",
       .field = field<&PnmOptions::inertial>(),
       .doc = "add the inertial throat term rho L U^2 / (2 D*)",
       .citation = "paper Eq. 5"},
      {.key = "inertial_law",
       .field = field<&PnmOptions::inertialLaw>(),
       .choices = inertialLawNames(),
       .doc = "inertial throat loss: paper_eq5 (rho L U^2 / (2 D*) at every window) or constriction "
              "(contraction + expansion only where the window is narrower than its pores)",
       .citation = "paper Eq. 5; White, Fluid Mechanics, section 6.9"},
      {.key = "inertial_factor",
       .field = field<&PnmOptions::inertialFactor>(),
       .range = ParamRange::atLeast(0.0),
       .unit = "-",
       .doc =
           "C_I: multiplies the inertial law's coefficient (dP = q / g + C_I b q^2); 1 = the law as written",
       .citation = "issue 11: a Forchheimer scale, calibrated off the judged case (docs/pnm.md)"},
      {.key = "walls",
       .field = field<&PnmOptions::walls>(),
       .choices = {"no-slip", "slip"},
       .doc = "wall condition of the hydraulic radius: no-slip (wall face is solid surface) or slip (YADE "
              "FlowEngine's default slipBoundary)",
       .citation = "Chareyre et al. 2012; YADE FlowBoundingSphere computeHydraulicRadius"},
      {.key = "shape_factor",
       .field = field<&PnmOptions::shapeFactor>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "shape factor C_s of thompson_fogler(_series): g = A_f D*^2 / (32 C_s mu L); 1 = the paper "
              "as printed; absent: the law's fit against the converged LBM (thompson_fogler 0.7007, "
              "thompson_fogler_series 1.1769; chareyre_hydraulic_radius has none)",
       .citation = "paper Eq. 5 (D* 'carries a shape factor', value not given); fit: "
                   "reference/lbm_shape_factor, tools/calibrate-shape-factor.sh"},
      {.key = "pressure_solve",
       .field = field<&PnmOptions::pressureSolve>(),
       .choices = {"double", "float_refined"},
       .doc = "pressure solve: double (CHOLMOD) or float_refined (float copy of the factor, iterative "
              "refinement in double to pressure_solve_tolerance, at most 3 steps, else double)",
       .citation = "Moler 1967, J. ACM 14:316 (iterative refinement); dempnm/FloatFactor.hpp"},
      {.key = "pressure_solve_tolerance",
       .field = field<&PnmOptions::pressureSolveTolerance>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "float_refined: relative residual ||b - A x||_inf / ||b||_inf to reach"},
      {.key = "nonlinear_tolerance",
       .field = field<&PnmOptions::nonlinearTolerance>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "inertial law: stop when max pore mass residual <= tolerance x total flow"},
      {.key = "max_nonlinear_iterations",
       .field = field<&PnmOptions::maxNonlinearIterations>(),
       .range = ParamRange::atLeast(1),
       .unit = "-",
       .doc = "inertial law: iteration limit"},
      {.key = "min_throat_length_factor",
       .field = field<&PnmOptions::minThroatLengthFactor>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "throat length floor as a fraction of the mean radius",
       .citation = "Chareyre's minPermLength"},
      {.key = "wall_radius_factor",
       .field = field<&PnmOptions::wallRadiusFactor>(),
       .range = ParamRange::above(1.0),
       .unit = "-",
       .doc = "radius of the wall spheres as a multiple of the box diagonal",
       .citation = "Chareyre et al. 2012"},
      {.key = "ghost_margin_diameters",
       .field = field<&PnmOptions::ghostMarginDiameters>(),
       .range = ParamRange::positive(),
       .unit = "d",
       .doc = "initial ghost-layer width along periodic axes (widened automatically)"},
  }};
  return table;
}

const dem::ParamTable<PnmOptions>& permeabilityParams() {
  static const dem::ParamTable<PnmOptions> table{{
      {.key = "pressure_drop",
       .field = field<&PnmOptions::pressureDrop>(),
       .range = ParamRange::positive(),
       .unit = "Pa",
       .doc = "pressure drop over the box along the flow axis (sets Re with the inertial term)"},
  }};
  return table;
}

const dem::ParamTable<PnmFluidConfig>& coupledParams() {
  static const dem::ParamTable<PnmFluidConfig> table{{
      {.key = "fluid_time_step",
       .field = field<&PnmFluidConfig::fluidTimeStep>(),
       .range = ParamRange::positive(),
       .unit = "s",
       .doc = "time between fluid exchanges; the DEM sub-cycles in between",
       .required = true},
      {.key = "retessellation_fraction",
       .field = field<&PnmFluidConfig::retessellationFraction>(),
       .range = ParamRange::nonNegative(),
       .unit = "radius",
       .doc = "re-tessellate when a particle moved this fraction of its radius; 0: every exchange"},
      {.key = "pressure_drop",
       .field = field<&PnmFluidConfig::initialPressureDrop>(),
       .range = ParamRange::nonNegative(),
       .unit = "Pa",
       .doc = "pressure drop bottom minus top (the initial one with target_force)"},
      {.key = "target_force",
       .field = field<&PnmFluidConfig::targetForce>(),
       .range = ParamRange::nonNegative(),
       .unit = "N",
       .doc = "relax the pressure drop until the total fluid force along z is this; 0: fixed drop",
       .citation = "paper Fig. 4"},
      {.key = "force_relaxation",
       .field = field<&PnmFluidConfig::forceRelaxation>(),
       .range = ParamRange::openClosed(0.0, 1.0),
       .unit = "-",
       .doc = "relaxation factor of target_force"},
      {.key = "superficial_velocity",
       .field = field<&PnmFluidConfig::superficialVelocity>(),
       .range = ParamRange::nonNegative(),
       .unit = "m/s",
       .doc = "prescribe the inlet flux / cross-section (pressure_drop is then the first guess); 0: off",
       .citation = "paper Fig. 4 and section 3.2"},
      {.key = "flux_tolerance",
       .field = field<&PnmFluidConfig::fluxTolerance>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "superficial_velocity: relative flux tolerance of the secant iterations"},
      {.key = "max_flux_iterations",
       .field = field<&PnmFluidConfig::maxFluxIterations>(),
       .range = ParamRange::atLeast(2),
       .unit = "-",
       .doc = "superficial_velocity: secant iteration limit per exchange"},
      {.key = "boundary_drag",
       .field = field<&PnmFluidConfig::boundaryDrag>(),
       .doc = "empirical drag on particles in the large inlet and outlet pores",
       .citation = "paper 2.2; Rong et al. 2013"},
      {.key = "large_pore_factor",
       .field = field<&PnmFluidConfig::largePoreFactor>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "a boundary pore is large above this many times the median interior void volume"},
      {.key = "volume_change_sources",
       .field = field<&PnmFluidConfig::volumeChangeSources>(),
       .doc =
           "pore balance sum q = -dV/dt (true) or the paper's literal sum q = 0 (false, a sensitivity case)",
       .citation = "paper Eq. 4"},
      {.key = "force_jump_diagnostics",
       .field = field<&PnmFluidConfig::forceJumpDiagnostics>(),
       .doc = "log the force jump of each re-tessellation (an extra solve each; no force changes)"},
      {.key = "flux_diagnostics",
       .field = field<&PnmFluidConfig::fluxDiagnostics>(),
       .doc = "log the fixed-bed flux of each exchange without the volume sources (an extra solve each)"},
  }};
  return table;
}

} // namespace dempnm
