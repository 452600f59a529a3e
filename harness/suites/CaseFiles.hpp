// CaseFiles: how the suites read their scenes and sweep data from cases/ (grouped by suite:
// cases/dem/, cases/stability/, cases/periodic_cell/), the files a user runs alone with
// `porebench run`. Every suite goes through loadCase, so a change of what readScene returns is one
// edit here. Paths are relative to cases/ in the source tree (harness/Output.hpp sourceDir()).
//
// A suite that sweeps one scene passes overrides (harness/SceneOverrides.hpp), checked like keys
// of the file. A suite's sweeps, references and tolerances live in cases/<suite>/suite.toml, read
// with loadSuiteData: not a scene (the reader would reject it), a plain TOML table read through
// harness/TomlTable, so a misspelt key there is an error too.
#pragma once

#include "dem/Scene.hpp"
#include "harness/SceneOverrides.hpp"
#include "harness/SceneReader.hpp"
#include "harness/TomlTable.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace harness {

// sourceDir()/cases/relative.
std::filesystem::path caseFile(const std::string& relative);

// Reads and validates cases/relative with `overrides` applied; throws SceneError. loadCase gives
// the DEM scene, loadCaseFile also what the harness runs around it (fluid model, settling, output).
dem::Scene loadCase(const std::string& relative, const SceneOverrideList& overrides = {});
SceneFile loadCaseFile(const std::string& relative, const SceneOverrideList& overrides = {});

// A parsed cases/<suite>/suite.toml. table() views the top level; call finish() on each table
// read, as the scene reader does, to reject keys nobody reads.
class SuiteData {
public:
  explicit SuiteData(const std::string& relative); // throws SceneError (unreadable file, syntax)
  TomlTable table() const { return TomlTable(*root_, file_, ""); }
  const std::string& file() const { return file_; }

private:
  std::string file_;
  std::shared_ptr<const toml::value> root_; // TomlTable views point into it
};

} // namespace harness
