// The parameter tables (dem/Params.hpp) as the one declaration of every key: cases/README.md's
// generated section is exactly what they print, every default is allowed by its own row, and a
// table of all defaults read back through the reader gives the struct's defaults.
#include "dem/Effects.hpp"
#include "dempnm/Params.hpp"
#include "harness/KeyValueTable.hpp"
#include "harness/Output.hpp"
#include "harness/SceneReader.hpp"
#include "harness/TomlTable.hpp"
#include "lbm/Params.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SceneSchema, CasesReadmeMatchesTheParameterTables) {
  const std::string readme = readFile(harness::sourceDir() / "cases" / "README.md");
  const std::string begin = "<!-- schema:begin -->\n", end = "<!-- schema:end -->";
  const auto i = readme.find(begin), j = readme.find(end);
  ASSERT_NE(i, std::string::npos) << "cases/README.md lacks the schema:begin marker";
  ASSERT_NE(j, std::string::npos) << "cases/README.md lacks the schema:end marker";
  EXPECT_EQ(readme.substr(i + begin.size(), j - i - begin.size()), harness::sceneSchemaMarkdown())
      << "cases/README.md is out of date: run tools/update-schema.sh";
}

// Every row's shown default, written back as KEY=VALUE and read through the same rows, passes the
// row's own range and choice checks and gives back the default: a default outside its range, or a
// row whose reader and printer disagree, fails here. (Required rows have no default and the
// cross-key checks need a whole table: both are left out.)
template <class Owner>
void expectDefaultsReadBack(const dem::ParamTable<Owner>& table, const std::string& name) {
  dem::ParamTable<Owner> optional;
  for (const auto& row : table.rows)
    if (!row.required)
      optional.rows.push_back(row);
  std::vector<std::string> settings;
  const auto docs = dem::describeParams(optional);
  for (const auto& doc : docs)
    if (!doc.defaultValue.empty())
      settings.push_back(doc.key + "=" + doc.defaultValue);
  const toml::value value = harness::keyValueTable(settings, name);
  const harness::TomlTable toml(value, name, name);
  Owner read{};
  ASSERT_NO_THROW(dem::readParams(optional, harness::TomlParamSource(toml), read)) << name;
  for (std::size_t k = 0; k < docs.size(); ++k)
    if (!docs[k].defaultValue.empty()) {
      EXPECT_EQ(optional.rows[k].field.show(optional.rows[k], read), docs[k].defaultValue)
          << name << " " << docs[k].key;
    }
}

TEST(SceneSchema, EveryDefaultIsAllowedByItsRowAndReadsBack) {
  expectDefaultsReadBack(dem::domainParams(), "domain");
  expectDefaultsReadBack(dem::runParams(), "run");
  expectDefaultsReadBack(dem::outputIntervalParams(), "output");
  expectDefaultsReadBack(dem::gravityParams(), "gravity");
  expectDefaultsReadBack(dem::vanDerWaalsParams(), "van_der_waals");
  expectDefaultsReadBack(lbm::latticeParams(), "lbm lattice");
  expectDefaultsReadBack(lbm::permeabilityParams(), "lbm permeability");
  expectDefaultsReadBack(lbm::coupledParams(), "lbm coupled");
  expectDefaultsReadBack(dempnm::networkParams(), "pnm network");
  expectDefaultsReadBack(dempnm::permeabilityParams(), "pnm permeability");
  expectDefaultsReadBack(dempnm::coupledParams(), "pnm coupled");
}

TEST(SceneSchema, EveryKeyIsDocumentedWithAUnitOrAType) {
  for (const auto& section : harness::sceneSchema())
    for (const auto& row : section.rows) {
      EXPECT_FALSE(row.doc.empty()) << section.title << " " << row.key;
      EXPECT_FALSE(row.type.empty()) << section.title << " " << row.key;
      if (row.type == "number" || row.type == "integer" || row.type == "[x, y, z]") {
        EXPECT_FALSE(row.unit.empty())
            << section.title << " " << row.key << ": a number needs its unit ('-' if none)";
      }
    }
}

} // namespace
