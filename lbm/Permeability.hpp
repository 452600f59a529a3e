// lbm/Permeability: the fixed-bed permeability of a sphere packing computed with the in-house
// D3Q19 lattice Boltzmann solver. This is the function `porebench permeability --fluid lbm`
// calls. Input and output are SI (dem/Packing.hpp); lattice units stay inside lbm/.
//
// What it does: maps the spheres onto a lattice of `resolution` cells per mean diameter, drives
// the flow (periodic flow axis: a uniform Guo body force on the fluid nodes, which is the same
// flow as a mean pressure gradient -dp/dx = g; otherwise a pressure inlet and outlet on the two
// faces normal to the axis and no-slip walls on the other non-periodic faces), runs to a steady
// state and returns Darcy's k = mu U_s / |grad p|, with U_s the superficial velocity.
#pragma once

#include "dem/Packing.hpp"

#include <iosfwd>
#include <string>
#include <string_view>

namespace lbm {

struct FieldSample; // lbm/FieldSample.hpp
class Communicator; // lbm/Decomposition.hpp

// Collision operator. TRT (Ginzburg) is the default: with a fixed magic parameter the steady
// solution, hence the permeability, does not depend on tau. BGK is kept for comparison. Regularised:
// the recursive regularised operator of Malaspinas 2015 (lbm/RegularisedCollision.hpp), for
// tau -> 1/2 (high Re).
enum class Collision { Trt, Bgk, Regularised };
// Particle boundary law. Ladd 1994 half-way moving bounce-back, or Bouzidi, Firdaouss and
// Lallemand 2001 interpolated bounce-back (Ladd fallback where the second fluid node is missing).
enum class BoundaryLaw { Ladd, Bouzidi };
// Double; Float: float storage and arithmetic; Single: float storage shifted by the rest
// equilibrium (f_i - w_i), arithmetic in double (lbm/Storage.hpp, ShiftedInPlaceStorage).
enum class Precision { Double, Float, Single };

struct LbmOptions {
  double resolution = 16.0; // cells per mean sphere diameter, > 2
  Collision collision = Collision::Trt;
  BoundaryLaw boundaryLaw = BoundaryLaw::Bouzidi;
  Precision precision = Precision::Double;
  double tau = 1.0;          // relaxation time (lu): nu = (tau - 1/2)/3; BGK and TRT need tau in (0.5, 5]
  double magic = 3.0 / 16.0; // TRT magic parameter Lambda (3/16: mid-link-exact bounce-back)
  double tolerance = 1e-6;   // steady state: relative change of U_s over one check interval
  int checkInterval = 100;   // steps between convergence checks
  int maxSteps = 200000;     // error if not converged by then
  double reynolds = 0.01;    // target Re = U_s d / nu used to size the driving (Stokes regime)
  int threads = 0;           // OpenMP threads, 0 = the OpenMP default
  // Flux control (`porebench drag`; not a scene key): the body force is iterated until the
  // superficial velocity is Re nu / d (`reynolds` then may exceed 1, up to 1000). Each time the flow
  // is quasi-steady (relative change of U_s over one check interval below 1e-4) and U_s misses the
  // target by more than fluxTolerance, g <- g U_target / U_s (exact in Stokes flow, a fixed-point
  // iteration with inertia); converged when both the steady test and the flux test hold.
  // Periodic flow axis only.
  bool fluxControl = false;
  double fluxTolerance = 1e-3; // |U_s - U_target| <= fluxTolerance U_target
  // Views: if not null, filled with the steady fields on every fieldStride-th node
  // (lbm/FieldSample.hpp; `porebench permeability --fluid lbm --out DIR`). Not a scene key.
  FieldSample* fields = nullptr;
  int fieldStride = 1;
  // Slab decomposition over ranks (lbm/Decomposition.hpp; `mpirun -np N porebench permeability
  // --fluid lbm`): the z planes split across the communicator's ranks, the same result on every
  // rank (equal to one rank's to 1e-12, test LbmMpi.*). nullptr or one rank: the whole lattice
  // here. Not with `fields`. Not a scene key.
  const Communicator* comm = nullptr;
  // Progress trace (`DRAG_PROGRESS=<checks>` of the drag suite; not a scene key): if not null, one
  // line every progressEvery check intervals: steps, U_s / U_target, the last relative change of
  // U_s, the drive updates so far and the body force, so a long run that is stopped still tells
  // how far it got and whether the flux controller had settled.
  std::ostream* progress = nullptr;
  int progressEvery = 10;
};

// Throws std::invalid_argument naming the option and the allowed range on bad input (including a
// tau outside the collision's stable range or a requested Re whose speed exceeds Mach 0.1), and
// std::runtime_error with step, cell and a suggested fix if the run diverges or does not converge.
dem::PermeabilityResult computePermeability(const dem::PermeabilityProblem& problem,
                                            const LbmOptions& options);

// Name <-> enum, for command lines and scene files ("trt"|"bgk", "ladd"|"bouzidi",
// "double"|"float"). Unknown names throw std::invalid_argument listing the allowed names.
Collision collisionFromName(std::string_view name);
BoundaryLaw boundaryLawFromName(std::string_view name);
Precision precisionFromName(std::string_view name);
std::string toString(Collision c);
std::string toString(BoundaryLaw b);
std::string toString(Precision p);

} // namespace lbm
