// Commands: the `porebench` commands (design.md "Command line"), as functions returning
// the process exit code, so tests and main.cpp share them.
//   0  success (a suite ran; its cases may still fail, see summary.json and --strict)
//   1  a run failed while running (instability, I/O, a fluid model error)
//   2  bad input: scene errors, bad options; nothing is written
//   4  `suite --strict` and at least one case failed
#pragma once

#include "harness/Json.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace harness {

constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitCasesFailed = 4;

struct RunCommandOptions {
  std::filesystem::path scene;
  std::optional<std::string> fluid;
  std::vector<std::string> assignments; // `--set KEY=VALUE`, in order (harness/SceneOverrides.hpp)
  std::filesystem::path outDir;         // empty: out/<scene stem>
  int threads = 0;                      // 0: OpenMP default
};
int runCommand(const RunCommandOptions& options);

struct PermeabilityCommandOptions {
  std::filesystem::path packing;
  std::string box; // "x0,y0,z0,x1,y1,z1" in m
  std::string axis = "z";
  std::string periodic; // "x,y" or ""
  std::string fluid = "pnm";
  // KEY=VALUE for the model's permeability keys (`porebench schema`), in the order given.
  std::vector<std::string> settings;
  double viscosity = 1.8e-5;  // Pa s
  double density = 1.2;       // kg/m^3
  std::filesystem::path json; // empty: print only
  std::filesystem::path out;  // views for ParaView (network.xdmf or lattice.xdmf); empty: none
  int threads = 0;
  double overlapTolerance = 0.01; // largest overlap of two spheres / smaller radius (as [domain])
};
int permeabilityCommand(const PermeabilityCommandOptions& options);

// `porebench drag`: the permeability inputs (periodic on x, y, z unless --periodic says otherwise)
// and the target particle Reynolds number Re = rho U_s d / mu (harness/DragCommand.cpp).
struct DragCommandOptions {
  PermeabilityCommandOptions input;
  double reynolds = 1.0;
};
int dragCommand(const DragCommandOptions& options);

struct SuiteCommandOptions {
  std::string name;
  bool quick = false;
  std::filesystem::path outDir; // empty: report-<name>
  int threads = 0;
  bool strict = false; // exit 4 if a case fails
  std::string commandLine;
};
int suiteCommand(const SuiteCommandOptions& options);

// `porebench umb`: the paper's u_mb correlation (Eq. 11) or, with tetrahedron, the regular-tetrahedron
// pore unit behind Eqs. 12-14 against the printed fits (harness/UmbCommand.cpp).
struct UmbCommandOptions {
  double hamaker = 0.0;          // J
  double diameter = 0.0;         // m
  double density = 0.0;          // kg/m^3
  double porosity = 0.0;         // eps_mb
  double alpha = 0.28;           // paper section 3.3
  double beta = 8.5;             // paper section 3.3
  double viscosity = 1.8e-5;     // Pa s (paper Table 1)
  double minSeparation = 1.0e-9; // m, h_min (paper Table 1)
  bool tetrahedron = false;
  std::filesystem::path json; // empty: print only
};
int umbCommand(const UmbCommandOptions& options);

// Threads the run will use (OpenMP max threads after applying `requested`; 0 keeps the default).
int applyThreads(int requested);

// A command's result: printed to stdout as indented JSON and, when `file` is not empty, written
// there atomically (Output.hpp). kExitOk, or kExitRunFailed with the error on stderr if the write fails.
int printResultJson(const Json& result, const std::filesystem::path& file);

} // namespace harness
