// Permeability: the public entry points of the pore-network (DEM-PNM) module for fixed beds.
//
// computePermeability() tessellates the packing (CGAL regular triangulation, weights r^2, walls as
// very large spheres, periodic axes by ghost images), computes pore and throat geometry, assembles
// the pore mass balances (paper Eq. 4, quasi-static) with the throat law of the paper's Eq. 5,
// solves them with CHOLMOD, distributes the fluid forces to particles and walls (paper Eqs. 6-7,
// Chareyre et al. 2012) and returns Darcy's k = mu U_s / |grad p| (design.md contract).
//
// solveForSuperficialVelocity() is the flux control of the paper's Fig. 4: the pressure drop is
// iterated with relaxation until the superficial velocity matches a prescribed value.
//
// Which conductance law is used is chosen by name (PnmOptions::conductance); conductanceLawNames()
// lists the registered ones. Everything crossing this header is SI.
#pragma once

#include "dem/Packing.hpp"

#include <optional>
#include <string>
#include <vector>

namespace dempnm {

struct PnmOptions {
  // Throat conductance law, by registered name: "thompson_fogler" (default; D* area-equivalent
  // diameter, L distance between power centres, see dempnm/Conductance.hpp) or
  // "chareyre_hydraulic_radius" (Chareyre et al. 2012, alpha = 1/2).
  std::string conductance = "thompson_fogler";
  // Pore merge (dempnm/PoreMerge.hpp): "none" (every cell a pore, as YADE's FlowEngine),
  // "coincident" (cells with one power centre, within mergeTolerance x mean radius, are one pore)
  // or "inscribed_overlap" (also cells whose inscribed spheres overlap by mergeOverlap).
  std::string poreMerge = "coincident";
  double mergeTolerance = 1e-6;
  double mergeOverlap = 1.0;
  // Wall condition of the hydraulic radius on non-periodic, non-inlet/outlet box faces: "no-slip"
  // (the wall face is solid surface) or "slip" (as YADE FlowEngine's default slipBoundary: not
  // solid surface, plus YADE's symmetry factor; PoreGeometry.hpp). Only R_h (the Chareyre law) uses it.
  std::string walls = "no-slip";
  // Shape factor C_s of thompson_fogler(_series): g = A_f D*^2 / (32 C_s mu L); 1 = the paper as
  // printed. Absent: the law's calibrated C_s (ConductanceLaw::calibratedShapeFactor, fitted against
  // the converged LBM, reference/lbm_shape_factor).
  std::optional<double> shapeFactor;
  // Inertial throat term (needs PermeabilityProblem::density), and its law by registered name:
  // "paper_eq5" (rho L U^2 / (2 D*) at every window, the paper as printed) or "constriction"
  // (contraction + expansion loss only at windows narrower than their pores). Conductance.hpp.
  bool inertial = false;
  std::string inertialLaw = "paper_eq5";
  // C_I: multiplies the inertial law's coefficient b (dP = q / g + C_I b q^2); 1 = the law as
  // written. A Forchheimer scale to be calibrated off the judged case (docs/pnm.md, issue 11).
  double inertialFactor = 1.0;
  // Pressure drop imposed over the box length along the flow axis, Pa. In the viscous limit the
  // permeability does not depend on it; with the inertial term it sets the Reynolds number.
  double pressureDrop = 1.0;
  // Newton iteration of the inertial law: stop when max_i |sum_j q_ij| <= tol * |Q| (Q the total flow).
  double nonlinearTolerance = 1e-10;
  int maxNonlinearIterations = 50;
  // Pressure solve: "double" (CHOLMOD's triangular solves on the double factor) or "float_refined"
  // (a float copy of the factor, refined in double until ||b - A x||_inf <= pressureSolveTolerance
  // ||b||_inf, at most 3 steps, else the double factor; dempnm/FloatFactor.hpp).
  std::string pressureSolve = "double";
  double pressureSolveTolerance = 1e-10;
  // Throat length floor, as a fraction of the mean radius (Chareyre's minPermLength = 0.01).
  double minThroatLengthFactor = 0.01;
  // Radius of the wall spheres as a multiple of the box diagonal (Chareyre 2012 "infinite" spheres).
  double wallRadiusFactor = 1.0e4;
  // Initial ghost layer width for periodic axes, in mean diameters; widened automatically (x1.6)
  // until no omitted image can conflict with an owned pore: a power sphere inside the layer, or a
  // bound from where the particles lie on the non-periodic axes (dempnm/Tessellation.cpp), and no
  // owned facet without its owned image.
  double ghostMarginDiameters = 2.0;
};

struct FluxControlOptions {
  double relaxation = 0.5; // delta of the paper's Fig. 4
  double tolerance = 1e-6; // |U - U_target| <= tolerance * U_target
  int maxIterations = 500;
  double initialPressureDrop = 0.0; // Pa; <= 0: start from PnmOptions::pressureDrop
};

struct FluxControlResult {
  dem::PermeabilityResult result;   // at the converged pressure drop
  double pressureDrop = 0.0;        // Pa
  double superficialVelocity = 0.0; // m/s reached
  int iterations = 0;
  bool converged = false;
};

// Permeability of a fixed packing. Throws std::invalid_argument naming the bad input (empty packing,
// non-positive radius or viscosity, unknown conductance law, inertial term without density).
dem::PermeabilityResult computePermeability(const dem::PermeabilityProblem& problem,
                                            const PnmOptions& options = {});

// Flux control (paper Fig. 4): dP_{n+1} = dP_n + relaxation (dP_n U_target / U_n - dP_n).
// The tessellation and the symbolic factorisation are built once and reused across iterations.
FluxControlResult solveForSuperficialVelocity(const dem::PermeabilityProblem& problem,
                                              double superficialVelocity, const PnmOptions& options = {},
                                              const FluxControlOptions& control = {});

// Names accepted by PnmOptions::conductance.
std::vector<std::string> conductanceLawNames();

} // namespace dempnm
