// Drag: the mean fluid force on a fixed sphere packing at a prescribed particle Reynolds number
// (`porebench drag`, suite `drag`; issue 12 item 5). The model's row (harness/models/FluidModels.hpp)
// runs the bed flux-controlled: the drive is iterated until the superficial velocity is
// U_s = Re mu / (rho d) (d the mean diameter). From the steady pressure drop dP over the length L the
// total fluid force per particle is F_tot = (dP / L) V / N (V the box volume, N the spheres: in a
// periodic bed the mean pressure gradient is carried by the particles alone), and the drag of
// Beetstra, van der Hoef & Kuipers 2007 excludes the mean-pressure-gradient part,
// F_d = eps F_tot (physics.md section 3.1; reference/beetstra). Reported as
// F_d / (3 pi mu d U_s) (normalized_drag) and F_tot / (3 pi mu d U_s), with eps = 1 - solid volume / V
// from the sphere volumes (the exact porosity of the packing, not the model's discretised one).
#pragma once

#include "dem/Packing.hpp"
#include "harness/models/FluidModels.hpp"

#include <any>
#include <string>
#include <vector>

namespace harness {

struct DragResult {
  double normalizedDrag = 0.0;       // F_d / (3 pi mu d U_s), F_d = eps F_tot
  double normalizedTotalForce = 0.0; // F_tot / (3 pi mu d U_s)
  double reynolds = 0.0;             // rho U_s d / mu reached
  double reynoldsTarget = 0.0;
  double porosity = 0.0;            // 1 - solid volume / box volume
  double superficialVelocity = 0.0; // m/s reached
  dem::PermeabilityResult fluid;    // the flux-controlled run (cost keys, diagnostics)
};

// Runs `model`'s flux-controlled fixed bed at `reynolds` with `options` (already read; prepareDrag
// is applied here with `keysSet`). Throws std::invalid_argument for a model without a drag run or a
// flow axis that is not periodic, and whatever the model throws.
DragResult fixedBedDrag(const FluidModelRow& model, const dem::PermeabilityProblem& problem, std::any options,
                        double reynolds, const std::vector<std::string>& keysSet, int threads = 0);

// The keys of KEY=VALUE assignments, in order.
std::vector<std::string> assignmentKeys(const std::vector<std::string>& assignments);

} // namespace harness
