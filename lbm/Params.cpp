// lbm/Params: see Params.hpp.
#include "lbm/Params.hpp"

namespace lbm {

using dem::field;
using dem::ParamRange;

const dem::ParamTable<LbmOptions>& latticeParams() {
  static const dem::ParamTable<LbmOptions> table{{
      {.key = "resolution",
       .field = field<&LbmOptions::resolution>(),
       .range = ParamRange::above(2.0),
       .unit = "cells/d",
       .doc = "lattice cells per mean sphere diameter"},
      {.key = "tau",
       .field = field<&LbmOptions::tau>(),
       .range = ParamRange::openClosed(0.5, 5.0),
       .unit = "lu",
       .doc = "relaxation time; nu = (tau - 1/2)/3 in lattice units"},
      {.key = "collision",
       .field = field<&LbmOptions::collision>(),
       .choices = {"trt", "bgk", "regularised"},
       .doc = "collision operator (regularised: recursive regularised, for tau near 1/2)",
       .citation = "TRT: Ginzburg et al. 2008; regularised: Malaspinas 2015"},
      {.key = "boundary",
       .field = field<&LbmOptions::boundaryLaw>(),
       .choices = {"ladd", "bouzidi"},
       .doc = "particle boundary law: mid-link or interpolated bounce-back",
       .citation = "Ladd 1994; Bouzidi et al. 2001"},
      {.key = "precision",
       .field = field<&LbmOptions::precision>(),
       .choices = {"double", "float", "single"},
       .doc = "storage of the populations: double; float (float arithmetic too); single (float storage "
              "of f_i - w_i, the deviation from rest, arithmetic in double: half the memory of double)",
       .citation = "single: shifted storage as in Lehmann et al. 2022, Phys. Rev. E 106, 015308"},
      {.key = "magic",
       .field = field<&LbmOptions::magic>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "TRT magic parameter Lambda (3/16: mid-link-exact bounce-back, 1/4: most stable)"},
  }};
  return table;
}

const dem::ParamTable<LbmOptions>& permeabilityParams() {
  static const dem::ParamTable<LbmOptions> table{{
      {.key = "tolerance",
       .field = field<&LbmOptions::tolerance>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "steady state: relative change of U_s over one check interval"},
      {.key = "check_interval",
       .field = field<&LbmOptions::checkInterval>(),
       .range = ParamRange::atLeast(1),
       .unit = "steps",
       .doc = "steps between convergence checks"},
      {.key = "max_steps",
       .field = field<&LbmOptions::maxSteps>(),
       .range = ParamRange::atLeast(1),
       .unit = "steps",
       .doc = "error if not converged by then"},
      {.key = "reynolds",
       .field = field<&LbmOptions::reynolds>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "Reynolds number U_s d / nu that sizes the drive (Stokes regime)"},
  }};
  return table;
}

const dem::ParamTable<LbmFluidConfig>& coupledParams() {
  static const dem::ParamTable<LbmFluidConfig> table{{
      {.key = "expected_speed",
       .field = field<&LbmFluidConfig::expectedSpeed>(),
       .range = ParamRange::positive(),
       .unit = "m/s",
       .doc = "largest fluid speed expected; sets the lattice time step (Mach and Re check)",
       .required = true},
      {.key = "body_force",
       .field = field<&LbmFluidConfig::bodyForce>(),
       .unit = "N/m^3",
       .doc = "uniform body force on the fluid (a mean pressure gradient)",
       .citation = "Guo et al. 2002"},
      {.key = "add_gradient_force",
       .field = field<&LbmFluidConfig::addGradientForce>(),
       .doc = "add body_force x particle volume to every particle (the gradient's share on the solid)"},
      {.key = "health_every",
       .field = field<&LbmFluidConfig::healthEvery>(),
       .range = ParamRange::atLeast(1),
       .unit = "steps",
       .doc = "steps between NaN and Mach checks"},
      {.key = "max_lattice_speed",
       .field = field<&LbmFluidConfig::maxLatticeSpeed>(),
       .range = ParamRange::open(0.0, 1.0),
       .unit = "lu",
       .doc = "fluid speed that stops the run (Mach 0.3)"},
      {.key = "average_force_over_two_steps",
       .field = field<&LbmFluidConfig::averageForceOverTwoSteps>(),
       .doc = "hand the DEM the mean force of the last two LBM steps",
       .citation = "Ladd 1994"},
      {.key = "max_mass_change",
       .field = field<&LbmFluidConfig::maxMassChange>(),
       .range = ParamRange::open(0.0, 1.0),
       .unit = "-",
       .doc = "relative change of the fluid mass that stops the run (reported as mass_change_fraction)"},
      {.key = "lubrication",
       .field = field<&LbmFluidConfig::lubrication>(),
       .doc = "add the sub-grid lubrication force of gaps below the cut-offs (lbm/Lubrication.hpp)",
       .citation = "Nguyen and Ladd 2002"},
      {.key = "lubrication_normal_cutoff",
       .field = field<&LbmFluidConfig::lubricationNormalCutoff>(),
       .range = ParamRange::positive(),
       .unit = "lu",
       .doc = "gap below which the normal squeeze correction acts (lattice spacings)",
       .citation = "Nguyen and Ladd 2002"},
      {.key = "lubrication_tangential_cutoff",
       .field = field<&LbmFluidConfig::lubricationTangentialCutoff>(),
       .range = ParamRange::positive(),
       .unit = "lu",
       .doc = "gap below which the tangential ln(1/h) correction acts (lattice spacings)",
       .citation = "Jeffrey and Onishi 1984"},
      {.key = "lubrication_min_gap",
       .field = field<&LbmFluidConfig::lubricationMinGap>(),
       .range = ParamRange::open(0.0, 1.0),
       .unit = "-",
       .doc = "floor of the gap (surface roughness) as a fraction of the reduced radius a1 a2/(a1+a2)"},
      {.key = "develop_flow_max_steps",
       .field = field<&LbmFluidConfig::developFlowMaxSteps>(),
       .range = ParamRange::atLeast(0),
       .unit = "steps",
       .doc =
           "develop the flow through the packing at rest first, at most this many steps; 0: start at rest"},
      {.key = "develop_flow_tolerance",
       .field = field<&LbmFluidConfig::developFlowTolerance>(),
       .range = ParamRange::positive(),
       .unit = "-",
       .doc = "developed: relative change of the mean fluid speed over 50 steps"},
      {.key = "develop_flow_ramp_steps",
       .field = field<&LbmFluidConfig::developFlowRampSteps>(),
       .range = ParamRange::atLeast(0),
       .unit = "steps",
       .doc = "the body force rises linearly over these steps"},
      {.key = "develop_flow_ramp_relaxations",
       .field = field<&LbmFluidConfig::developFlowRampRelaxations>(),
       .range = ParamRange::atLeast(0.0),
       .unit = "-",
       .doc = "> 0: the ramp lasts so many drive times rho_f u / |G| (u the expected speed) instead of "
              "develop_flow_ramp_steps"},
  }};
  return table;
}

} // namespace lbm
