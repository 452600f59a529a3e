// CaseFiles: see CaseFiles.hpp.
#include "harness/suites/CaseFiles.hpp"

#include "harness/Output.hpp"
#include "harness/SceneReader.hpp"

#include <fstream>

namespace harness {

std::filesystem::path caseFile(const std::string& relative) {
  return sourceDir() / "cases" / relative;
}

SceneFile loadCaseFile(const std::string& relative, const SceneOverrideList& overrides) {
  SceneReadOptions options;
  options.overrides = overrides;
  return readSceneFile(caseFile(relative), options);
}

dem::Scene loadCase(const std::string& relative, const SceneOverrideList& overrides) {
  return loadCaseFile(relative, overrides).scene;
}

SuiteData::SuiteData(const std::string& relative) : file_(caseFile(relative).string()) {
  std::ifstream in(file_, std::ios::binary);
  if (!in)
    throw SceneError(file_, 0, "", "", "cannot open the suite's data file");
  try {
    root_ = std::make_shared<const toml::value>(toml::parse(in, file_));
  } catch (const toml::syntax_error& e) {
    throw SceneError(file_, static_cast<int>(e.location().line()), "", "",
                     std::string("TOML syntax error: ") + e.what());
  }
}

} // namespace harness
