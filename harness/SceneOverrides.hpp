// SceneOverrides: `path = value` edits of a parsed scene, applied to the toml::value before the
// scene reader reads it, so an override is checked exactly like a key written in the file.
//
// Used by `porebench run SCENE --set KEY=VALUE` (harness/RunCommand.cpp) and by the suites that
// sweep one case file (harness/suites/CaseFiles.hpp: the DEM suite's two-sphere collision at
// several restitutions, speeds and time steps), through SceneReadOptions::overrides.
//
// A path is the keys from the top level joined by dots; a number selects an entry of an array:
//   "materials.0.restitution" = "0.7"     [[materials]] entry 0, key restitution
//   "run.duration"            = "0.01"
//   "particles.0.velocities"  = "[[0.25, 0, 0], [-0.25, 0, 0]]"
//   "fluid.model"             = "\"pnm\""   (a string value needs its quotes: values are TOML literals)
// A missing key (and missing tables on the way) is created, so the reader's own checks decide:
// a key the schema does not have gives the reader's "unknown key" error, a wrong type its type
// error. nameOverride() then rewrites such an error so that it names the override and the line of
// the file it replaced. Problems of the override itself (an empty key, an index past the end of an
// array, a path through a value that is not a table, a value that is not a TOML literal) throw
// SceneError at once.
#pragma once

#include "dem/Vec3.hpp"
#include "harness/SceneError.hpp"

#include <toml.hpp>

#include <string>
#include <utility>
#include <vector>

namespace harness {

// (path, value as a TOML literal), applied in order; a later one wins.
using SceneOverrideList = std::vector<std::pair<std::string, std::string>>;

// What one applied override touched, for nameOverride().
struct AppliedOverride {
  std::string assignment; // "path=value", as messages show it
  // (table, key) pairs, named as harness/TomlTable names them ("materials[0]", "restitution"),
  // of the keys this override set or created.
  std::vector<std::pair<std::string, std::string>> keys;
  int line = 0; // the line of the file it replaced (or of the table it added to)
};

// Applies `overrides` to `root` (a parsed scene). `sourceName` names the scene in messages.
std::vector<AppliedOverride> applyOverrides(toml::value& root, const SceneOverrideList& overrides,
                                            const std::string& sourceName);

// `error` rewritten to name the override it is about ("--set path=value: ...", the file's line),
// or `error` itself when no override set the key it names.
SceneError nameOverride(const SceneError& error, const std::vector<AppliedOverride>& applied);

// The overrides as TOML comment lines ("# --set path=value"), appended to the scene text the
// outputs record; "" when there are none.
std::string overridesAsComments(const SceneOverrideList& overrides);

// "KEY=VALUE" (the command line's form) -> (KEY, VALUE), split at the first '='. Throws
// std::invalid_argument when there is no '=' or KEY is empty.
std::pair<std::string, std::string> parseAssignment(const std::string& text);

// TOML literals that read back as exactly the same doubles (shortest round-trip digits, always
// a float literal), for suites that compute a value and set it.
std::string tomlLiteral(double value);
std::string tomlLiteral(const dem::Vec3& value);
std::string tomlLiteral(const std::vector<dem::Vec3>& values);

} // namespace harness
