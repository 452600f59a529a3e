// KeyValueTable: command-line KEY=VALUE settings (`--set`, and the flags that stand for a key such
// as `--resolution`) as one TOML table, so the parameter tables read them with the same checks and
// messages as a scene table (harness/TomlTable.hpp). A value is read as a TOML literal (3, 0.5,
// true, [0, 0, -9.81], "text"); one that is not a literal is taken as a string (ladd).
#pragma once

#include <toml.hpp>

#include <string>
#include <vector>

namespace harness {

// Throws SceneError naming `origin` (e.g. "--set") for a setting without "=" or a key given twice.
toml::value keyValueTable(const std::vector<std::string>& settings, const std::string& origin);

} // namespace harness
