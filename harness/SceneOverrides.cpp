// SceneOverrides: see SceneOverrides.hpp. Table names follow harness/TomlTable ("" for the top
// level, "a.b" for a sub-table, "a[i]" for entry i of an array of tables), so that the keys an
// override touched can be matched against the table and key of a reader error.
#include "harness/SceneOverrides.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

namespace harness {

namespace {

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos)
      return parts;
    start = dot + 1;
  }
}

bool isIndex(const std::string& part) {
  return !part.empty() &&
         std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string childName(const std::string& table, const std::string& key) {
  return table.empty() ? key : table + "." + key;
}

int lineOf(const toml::value& v) {
  return static_cast<int>(v.location().line());
}

// The value of an override, parsed as the right-hand side of a TOML key/value pair.
toml::value parseLiteral(const std::string& literal, const std::string& assignment,
                         const std::string& sourceName, int line, const std::string& table,
                         const std::string& key) {
  const std::string hint = "--set " + assignment +
                           ": the value is not a TOML literal (a number, true or false, \"a string\" in "
                           "quotes, [an, array] or {an = inline_table})";
  if (literal.find('\n') != std::string::npos)
    throw SceneError(sourceName, line, table, key, hint);
  toml::value parsed;
  try {
    std::istringstream in("value = " + literal + "\n");
    parsed = toml::parse(in, "--set " + assignment);
  } catch (const toml::syntax_error&) {
    throw SceneError(sourceName, line, table, key, hint);
  }
  if (parsed.as_table().size() != 1 || !parsed.as_table().count("value"))
    throw SceneError(sourceName, line, table, key, hint);
  return parsed.as_table().at("value");
}

AppliedOverride applyOne(toml::value& root, const std::string& path, const std::string& literal,
                         const std::string& sourceName) {
  AppliedOverride applied;
  applied.assignment = path + "=" + literal;
  const std::string set = "--set " + applied.assignment;
  const std::vector<std::string> parts = splitPath(path);
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw SceneError(sourceName, 0, "", path,
                     set + ": an empty key in the path; write keys joined by dots, e.g. run.duration or "
                           "materials.0.restitution");

  toml::value* current = &root;
  std::string table;      // the name of *current when it is a table
  std::string arrayOwner; // the (table, key) that holds *current when it is not a table
  std::string arrayKey;
  applied.line = lineOf(root);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (current->is_array()) {
      auto& array = current->as_array();
      if (!isIndex(part))
        throw SceneError(sourceName, applied.line, arrayOwner, arrayKey,
                         set + ": " + arrayKey + " is an array; select an entry by its index (" +
                             childName(arrayOwner, arrayKey) + ".0...)");
      const std::size_t index = part.size() > 9 ? array.size() : std::stoul(part);
      if (index >= array.size())
        throw SceneError(sourceName, applied.line, arrayOwner, arrayKey,
                         fmt::format("{}: there is no entry {}; {} has {} entr{}", set, index, arrayKey,
                                     array.size(), array.size() == 1 ? "y" : "ies"));
      if (last) {
        const int line = lineOf(array[index]);
        array[index] = parseLiteral(literal, applied.assignment, sourceName, line, arrayOwner, arrayKey);
        applied.line = line;
        applied.keys.emplace_back(arrayOwner, arrayKey);
        return applied;
      }
      current = &array[index];
      table = fmt::format("{}[{}]", childName(arrayOwner, arrayKey), index);
      applied.line = lineOf(*current);
      continue;
    }
    if (!current->is_table())
      throw SceneError(sourceName, applied.line, arrayOwner, arrayKey,
                       set + ": " + arrayKey + " is a value, not a table; it has no key " + part);
    auto& map = current->as_table();
    const bool existed = map.count(part) != 0;
    if (existed)
      applied.line = lineOf(map.at(part));
    if (!existed || last)
      applied.keys.emplace_back(table, part);
    if (last) {
      map[part] = parseLiteral(literal, applied.assignment, sourceName, applied.line, table, part);
      return applied;
    }
    if (!existed) {
      map[part] = toml::value(toml::table{});
      applied.keys.emplace_back(childName(table, part), ""); // errors about the added table itself
    }
    current = &map[part];
    arrayOwner = table;
    arrayKey = part;
    if (current->is_table())
      table = childName(table, part);
  }
  return applied;
}

} // namespace

std::vector<AppliedOverride> applyOverrides(toml::value& root, const SceneOverrideList& overrides,
                                            const std::string& sourceName) {
  std::vector<AppliedOverride> applied;
  if (overrides.empty())
    return applied;
  if (!root.is_table())
    throw SceneError(sourceName, 1, "", "", "the scene is not a TOML table");
  for (const auto& [path, literal] : overrides)
    applied.push_back(applyOne(root, path, literal, sourceName));
  return applied;
}

SceneError nameOverride(const SceneError& error, const std::vector<AppliedOverride>& applied) {
  // The last override that set the key wins, as it does for the value.
  for (auto it = applied.rbegin(); it != applied.rend(); ++it)
    for (const auto& [table, key] : it->keys)
      if (error.table() == table && error.key() == key)
        return SceneError(error.file(), it->line, error.table(), error.key(),
                          "--set " + it->assignment + ": " + error.problem());
  return error;
}

std::string overridesAsComments(const SceneOverrideList& overrides) {
  std::string text;
  for (const auto& [path, literal] : overrides)
    text += "\n# --set " + path + "=" + literal;
  return text.empty() ? text : text + "\n";
}

std::pair<std::string, std::string> parseAssignment(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--set " + text +
                                ": expected KEY=VALUE, e.g. --set run.duration=0.01 or --set "
                                "materials.0.restitution=0.9");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::string tomlLiteral(double value) {
  std::string s = fmt::format("{}", value); // shortest digits that read back as the same double
  if (s.find_first_of(".en") == std::string::npos)
    s += ".0";
  return s;
}

std::string tomlLiteral(const dem::Vec3& value) {
  return fmt::format("[{}, {}, {}]", tomlLiteral(value.x), tomlLiteral(value.y), tomlLiteral(value.z));
}

std::string tomlLiteral(const std::vector<dem::Vec3>& values) {
  std::vector<std::string> items;
  for (const auto& v : values)
    items.push_back(tomlLiteral(v));
  return fmt::format("[{}]", fmt::join(items, ", "));
}

} // namespace harness
