// SceneReader: TOML scene file -> validated SceneFile: the dem::Scene (plain SI) and what the
// harness runs around it (the fluid model, a settling stage, the outputs). The keys of the tables
// are the rows of the modules' parameter tables (dem/Effects.hpp, dempnm/Params.hpp,
// lbm/Params.hpp, and the harness's own below); sceneSchema() prints them, and the schema tables of
// cases/README.md are that output (a test checks they match). Every problem throws harness::SceneError naming
// file, line, table and key and what is allowed; nothing is built or written before the whole scene has been
// read.
//
// Particle sources ([[particles]] source = "list" | "csv" | "lattice" | "random" | "deposition")
// are resolved here into dem::ParticleInit (lattice, random and loose packings come from
// dem/PackingGenerator, CSV from dem/PackingIo). "deposition" also sets SceneFile::settling.
// After all sources, the placement check of harness/SceneChecks (finite values, inside the domain
// and on the inner side of every wall, no duplicates, no pair overlapping by more than [domain]
// overlap_tolerance of the smaller radius).
#pragma once

#include "dem/Scene.hpp"
#include "harness/SceneError.hpp"
#include "harness/models/FluidModels.hpp"

#include <any>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace harness {

// [fluid] and the model's own table: which model, the fluid, and the model's configuration (the
// row's type, read from [pnm] / [lbm]; harness/models/FluidModels.hpp).
struct FluidChoice {
  std::string model = "none"; // "none" or a row of fluidModels()
  double viscosity = 0.0;     // Pa s
  double density = 0.0;       // kg/m^3
  std::any config;
};

// Gravity deposition: the reader inserts particles loosely, and the harness runs the DEM for
// `duration` before the [run] stage starts (samples are not recorded).
struct SettlingStage {
  double duration = 0.0; // s of simulated time
};

// What `porebench run` writes besides summary.json.
struct OutputSettings {
  bool hdf5 = true;   // result.h5 + result.xdmf, particles at every output sample
  bool csv = true;    // particles.csv, final state
  bool views = false; // opt-in (a view costs a write per sample); contacts/network/lattice .xdmf + .h5 at
                      // every output sample (OutputViews.hpp)
};

// The checks of the reader itself.
struct ReaderChecks {
  double overlapTolerance = 0.01; // largest initial overlap / smaller radius
};

struct SceneFile {
  dem::Scene scene;
  std::optional<FluidChoice> fluid; // nullopt: model "none", no fluid model is built
  std::optional<SettlingStage> settling;
  OutputSettings output;
};

struct SceneReadOptions {
  // `--fluid`: replaces [fluid] model (its table must then be present if the model needs one).
  std::optional<std::string> fluidOverride;
  // `--set KEY=VALUE` and suite sweeps: (key path, TOML literal) applied to the parsed file
  // before it is read, so they are checked like the file's keys (harness/SceneOverrides.hpp).
  std::vector<std::pair<std::string, std::string>> overrides;
  // Most particles all sources together may make; a source that would exceed it is refused before
  // it is generated. 1e7 is far above every case in cases/ (a few thousand particles) and below
  // what the DEM engine's per-particle arrays fit in a few GB; the fuzz test lowers it to keep
  // every input fast.
  std::size_t maxParticles = 10'000'000;
};

// Reads and validates `file`. CSV particle files are resolved relative to the scene's folder.
SceneFile readSceneFile(const std::filesystem::path& file, const SceneReadOptions& options = {});
// Same from text; `sourceName` is used in messages, `baseDir` resolves relative file names.
SceneFile parseSceneFile(const std::string& text, const std::string& sourceName,
                         const std::filesystem::path& baseDir, const SceneReadOptions& options = {});

// The DEM part only (for suites that set up the rest themselves).
dem::Scene readScene(const std::filesystem::path& file, const SceneReadOptions& options = {});
dem::Scene parseScene(const std::string& text, const std::string& sourceName,
                      const std::filesystem::path& baseDir, const SceneReadOptions& options = {});

// Every table of a scene with its rows, in the order cases/README.md documents them.
std::vector<ParamSection> sceneSchema();
// sceneSchema() and the permeability keys of each fluid model as Markdown (`porebench schema`).
std::string sceneSchemaMarkdown();

} // namespace harness
