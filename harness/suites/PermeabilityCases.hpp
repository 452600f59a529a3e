// PermeabilityCases: the fixed-bed cases shared by the `permeability` and `cost` suites, and the
// isolated runner both use.
//
// Cases (all periodic on the three axes, flow along z, Stokes regime, d = 1 mm, SI):
// - simple-cubic (SC) unit cell, one sphere, at a solid fraction phi: reference Zick & Homsy 1982
//   Table 2 (reference/zick_homsy), k/d^2 = 1/(18 phi K);
// - face-centred cubic (FCC) unit cell, four spheres: no exact reference in reference/ (the Z&H
//   FCC column is [NOT FOUND], physics.md 3.2); Kozeny-Carman is shown beside it;
// - random packing (dem::randomPacking, FIRE overlap relaxation, monodisperse) of about N spheres
//   at a target porosity and seed: Kozeny-Carman (reference/kozeny_carman) and the finest LBM.
//
// Each (case, method) runs in a child process, `porebench permeability ... --json FILE`
// (design.md), started with posix_spawn from /proc/self/exe and reaped with wait4, so wall time,
// CPU time and the peak resident set (rusage ru_maxrss) belong to that case alone: cases never
// share a high-water mark. The packing goes to the child as a CSV (dem/PackingIo).
#pragma once

#include "dem/Packing.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace harness::permeability_cases {

constexpr double kDiameter = 1.0e-3; // m, every case

enum class Family { SimpleCubic, FaceCentredCubic, Random };
std::string familyName(Family f); // "sc", "fcc", "random"

struct PackingCase {
  std::string name; // "sc phi=0.125", "random eps=0.40 seed=1"
  std::string slug; // file-name safe
  Family family = Family::SimpleCubic;
  double solidFraction = 0.0; // target (lattices: exact)
  double porosity = 0.0;      // geometric, of the packing as built
  std::uint64_t seed = 0;     // random packings
  double maxOverlapFraction = 0.0;
  dem::Packing packing;
};

PackingCase latticeCase(Family family, double solidFraction);
// Random packing of `spheres` equal spheres in a periodic cube at `porosity`. Near random close
// packing (seed-dependent, porosity <= 0.40 here) FIRE jams above the default overlap tolerance;
// the packing is then accepted with overlaps up to 0.15 R (maxOverlapFraction says what was reached)
// and `porosity` is corrected for the overlap lenses.
PackingCase randomCase(double porosity, std::uint64_t seed, int spheres);
// The initial packing of the periodic-cell comparison (issue 5, harness/comparison/CoupledRun.cpp
// cellPacking): a periodic cube of `sideInDiameters` d, equal spheres at `porosity`, the same
// dem::randomPacking call and seed, scaled to d = kDiameter (k/d^2 does not depend on the scale).
PackingCase periodicCellCase(double sideInDiameters, double porosity, std::uint64_t seed);

// 1 - (sphere volumes - pairwise lens overlaps) / box volume (periodic minimum image).
double overlapCorrectedPorosity(const dem::Packing& packing);

struct MethodSpec {
  std::string fluid = "pnm";                   // "pnm" | "lbm"
  std::string conductance = "thompson_fogler"; // pnm
  std::string poreMerge = "coincident";        // pnm: dempnm/PoreMerge.hpp ("none": unmerged cells)
  double resolution = 16.0;                    // lbm: cells per diameter (requested)
  std::string boundary = "bouzidi";            // lbm
  std::string collision = "trt";               // lbm
  std::string pnmLaw() const;                  // "thompson_fogler", "thompson_fogler unmerged"
  std::string label() const;                   // "pnm thompson_fogler", "lbm bouzidi N=24"
  std::string key() const;                     // file-name safe label
};

// What one isolated run measured.
struct CaseRun {
  bool ok = false;
  std::string error; // the child's stderr tail or the exit status, when !ok
  double k_over_d2 = 0.0;
  double solverPorosity = 0.0; // porosity the method saw (LBM: voxelised)
  double forceBalanceRelError = 0.0;
  double solverWallSeconds = 0.0;                         // PermeabilityResult::wall_s (the computation only)
  double wallSeconds = 0.0;                               // the child process, start to exit
  double cpuSeconds = 0.0;                                // child user + system
  double peakRssMb = 0.0;                                 // child ru_maxrss
  std::vector<std::pair<std::string, double>> components; // component_wall_s
  std::vector<std::pair<std::string, double>> diagnostics; // model diagnostics
  double diagnostic(const std::string& name, double fallback = 0.0) const;
};

// A child process's cost as wait4 reports it.
struct ChildUsage {
  int exitStatus = -1; // exit code, or -1 if killed by a signal
  int signal = 0;
  bool timedOut = false; // killed (SIGKILL) after timeoutSeconds of wall time
  double wallSeconds = 0.0, cpuSeconds = 0.0, peakRssMb = 0.0;
};
// Starts this executable (/proc/self/exe) with `args` (argv[1...]), stdout to /dev/null, stderr to
// `stderrPath`, and waits for it, killing it after timeoutSeconds of wall time (<= 0: no limit).
// Throws std::runtime_error if it cannot be started.
ChildUsage runSelf(const std::vector<std::string>& args, const std::filesystem::path& stderrPath,
                   double timeoutSeconds = 0.0);

// Runs `porebench permeability` on `c` with `m` in a child process. `workDir` receives the packing
// CSV, the result JSON and the child's stderr. threads > 0 is passed as --threads. A run longer than
// timeoutSeconds (wall) is killed and reported as failed. Never throws for a failed case (ok = false
// with the reason); throws std::runtime_error if the child cannot start.
CaseRun runIsolated(const PackingCase& c, const MethodSpec& m, const std::filesystem::path& workDir,
                    int threads, double timeoutSeconds);

// The LBM boundary law used for the resolution sweep and the reference of a family: Bouzidi for
// the SC and FCC unit cells; Ladd for random packings, because with Bouzidi the random packings do
// not reach the steady state (measured 15:30: random eps=0.40 seed 1, 27 spheres, 8 cells/d: U_s
// still changes by more than 1e-4 per 1000 steps after 40 000 steps, while Ladd meets 1e-6 per 100
// steps in 900 steps; docs/suites.md, 'Boundary law of random packings').
inline std::string primaryBoundary(Family f) {
  return f == Family::Random ? "ladd" : "bouzidi";
}

// Wall-time limit of one run: 120 s in quick mode (the slowest quick run takes about 3 CPU-s; the
// rest is waiting on a loaded machine), 1800 s in full mode. An LBM run that never meets its
// steady-state criterion otherwise runs to its 200 000-step limit.
inline double runTimeout(bool quick) {
  return quick ? 120.0 : 1800.0;
}

// References (dimensionless k/d^2).
double zickHomsyKOverD2(double solidFraction); // SC, reference/zick_homsy
double kozenyCarmanKOverD2(double porosity);   // reference/kozeny_carman
bool isZickHomsyNode(double solidFraction);    // phi is a row of Z&H Table 2 (no interpolation)
std::string zickHomsySource(double solidFraction);
std::string kozenyCarmanSource();

} // namespace harness::permeability_cases
