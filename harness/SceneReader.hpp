// SceneReader: TOML scene file -> validated dem::Scene (plain SI). The schema is documented
// in cases/README.md. Every problem throws harness::SceneError naming file, line, table and key
// and what is allowed; nothing is built or written before the whole scene has been read.
//
// Particle sources ([[particles]] source = "list" | "csv" | "lattice" | "random" | "deposition")
// are resolved here into dem::ParticleInit (lattice, random and loose packings come from
// dem/PackingGenerator, CSV from dem/PackingIo). "deposition" also sets Scene::settling.
// After all sources: every particle inside the domain and on the inner side of every wall, and
// no pair overlapping by more than [domain] overlap_tolerance of the smaller radius.
#pragma once

#include "dem/Scene.hpp"
#include "harness/SceneError.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace harness {

struct SceneReadOptions {
  // `--fluid`: replaces [fluid] model (its table must then be present if the model needs one).
  std::optional<std::string> fluidOverride;
};

// Reads and validates `file`. CSV particle files are resolved relative to the scene's folder.
dem::Scene readScene(const std::filesystem::path& file, const SceneReadOptions& options = {});

// Same from text; `sourceName` is used in messages, `baseDir` resolves relative file names.
dem::Scene parseScene(const std::string& text, const std::string& sourceName,
                      const std::filesystem::path& baseDir, const SceneReadOptions& options = {});

// Effect names the reader accepts, in the order messages list them.
const std::vector<std::string>& knownEffects();

} // namespace harness
