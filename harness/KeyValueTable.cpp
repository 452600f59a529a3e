// KeyValueTable: see KeyValueTable.hpp.
#include "harness/KeyValueTable.hpp"

#include "harness/SceneError.hpp"

#include <sstream>

namespace harness {

namespace {

toml::value parseLiteral(const std::string& text) {
  try {
    std::istringstream in("v = " + text);
    return toml::find(toml::parse(in, "value"), "v");
  } catch (const std::exception&) {
    return toml::value(text);
  }
}

} // namespace

toml::value keyValueTable(const std::vector<std::string>& settings, const std::string& origin) {
  toml::value table = toml::table{};
  for (const auto& setting : settings) {
    const auto eq = setting.find('=');
    if (eq == std::string::npos || eq == 0)
      throw SceneError(origin, 0, "", setting, "expected KEY=VALUE, got \"" + setting + "\"");
    const std::string key = setting.substr(0, eq);
    if (table.as_table().count(key))
      throw SceneError(origin, 0, "", key, "given twice");
    table.as_table()[key] = parseLiteral(setting.substr(eq + 1));
  }
  return table;
}

} // namespace harness
