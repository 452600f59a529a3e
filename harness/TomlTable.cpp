// TomlTable: see TomlTable.hpp.
#include "harness/TomlTable.hpp"

#include "harness/SceneError.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace harness {

namespace {

std::string typeName(const toml::value& v) {
  switch (v.type()) {
  case toml::value_t::boolean:
    return "a boolean";
  case toml::value_t::integer:
    return "an integer";
  case toml::value_t::floating:
    return "a float";
  case toml::value_t::string:
    return "a string";
  case toml::value_t::array:
    return "an array";
  case toml::value_t::table:
    return "a table";
  case toml::value_t::empty:
    return "nothing";
  default:
    return "a date/time";
  }
}

std::string shortNumber(double v) {
  return fmt::format("{:g}", v);
}

} // namespace

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(3, word.size() / 2) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

std::string joinQuoted(const std::vector<std::string>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i)
    s += (i ? ", \"" : "\"") + words[i] + "\"";
  return s;
}

TomlTable::TomlTable(const toml::value& table, std::string file, std::string name)
    : value_(&table), file_(std::move(file)), name_(std::move(name)) {}

int TomlTable::line() const {
  return static_cast<int>(value_->location().line());
}

int TomlTable::line(const std::string& key) const {
  return has(key) ? static_cast<int>(value_->as_table().at(key).location().line()) : line();
}

bool TomlTable::has(const std::string& key) const {
  return value_->as_table().count(key) != 0;
}

const toml::value& TomlTable::at(const std::string& key) const {
  known_.insert(key);
  return value_->as_table().at(key);
}

void TomlTable::missing(const std::string& key, const std::string& what) const {
  // A misspelt key is more likely than a forgotten one: point at the misspelling if there is one.
  for (const auto& [present, v] : value_->as_table())
    if (!known_.count(present) && closestMatch(present, {key}) == key)
      fail(present, "unknown key (did you mean " + key + "?)");
  fail("", "missing key " + key + " " + what);
}

void TomlTable::fail(const std::string& key, const std::string& problem) const {
  throw SceneError(file_, key.empty() ? line() : line(key), name_, key, problem);
}

double TomlTable::toNumber(const std::string& key, const toml::value& v) const {
  if (v.is_floating())
    return v.as_floating();
  if (v.is_integer())
    return static_cast<double>(v.as_integer());
  fail(key, "expected a number, got " + typeName(v));
}

std::optional<double> TomlTable::optNumber(const std::string& key, const NumberRange& range) const {
  known_.insert(key);
  if (!has(key))
    return std::nullopt;
  const double v = toNumber(key, at(key));
  if (!range.contains(v))
    fail(key, shortNumber(v) + " is out of range; allowed: " + range.describe(key));
  return v;
}

double TomlTable::number(const std::string& key, const NumberRange& range) const {
  if (auto v = optNumber(key, range))
    return *v;
  missing(key, "(a number, " + range.describe(key) + ")");
}

double TomlTable::numberOr(const std::string& key, double fallback, const NumberRange& range) const {
  return optNumber(key, range).value_or(fallback);
}

std::optional<long long> TomlTable::optInteger(const std::string& key, long long lo, long long hi) const {
  known_.insert(key);
  if (!has(key))
    return std::nullopt;
  const toml::value& v = at(key);
  if (!v.is_integer())
    fail(key, "expected an integer, got " + typeName(v));
  const long long n = v.as_integer();
  if (n < lo || n > hi)
    fail(key, fmt::format("{} is out of range; allowed: {} <= {} <= {}", n, lo, key, hi));
  return n;
}

long long TomlTable::integer(const std::string& key, long long lo, long long hi) const {
  if (auto v = optInteger(key, lo, hi))
    return *v;
  missing(key, fmt::format("(an integer, {} <= {} <= {})", lo, key, hi));
}

bool TomlTable::booleanOr(const std::string& key, bool fallback) const {
  known_.insert(key);
  if (!has(key))
    return fallback;
  const toml::value& v = at(key);
  if (!v.is_boolean())
    fail(key, "expected true or false, got " + typeName(v));
  return v.as_boolean();
}

std::optional<std::string> TomlTable::optString(const std::string& key,
                                                const std::vector<std::string>& allowed) const {
  known_.insert(key);
  if (!has(key))
    return std::nullopt;
  const toml::value& v = at(key);
  if (!v.is_string())
    fail(key, "expected a string, got " + typeName(v) +
                  (allowed.empty() ? "" : "; allowed: " + joinQuoted(allowed)));
  std::string s = v.as_string().str;
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
    const std::string near = closestMatch(s, allowed);
    fail(key, "\"" + s + "\" is not allowed" + (near.empty() ? "" : " (did you mean \"" + near + "\"?)") +
                  "; allowed: " + joinQuoted(allowed));
  }
  return s;
}

std::string TomlTable::string(const std::string& key, const std::vector<std::string>& allowed) const {
  if (auto v = optString(key, allowed))
    return *v;
  missing(key, "(a string" + (allowed.empty() ? "" : ": " + joinQuoted(allowed)) + ")");
}

std::vector<std::string> TomlTable::stringList(const std::string& key,
                                               const std::vector<std::string>& allowed) const {
  known_.insert(key);
  if (!has(key))
    missing(key, "(an array of strings" + (allowed.empty() ? "" : " from " + joinQuoted(allowed)) + ")");
  const toml::value& v = at(key);
  if (!v.is_array())
    fail(key, "expected an array of strings, got " + typeName(v));
  std::vector<std::string> out;
  for (const auto& item : v.as_array()) {
    if (!item.is_string())
      fail(key, "expected an array of strings, found " + typeName(item));
    std::string s = item.as_string().str;
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
      const std::string near = closestMatch(s, allowed);
      fail(key, "\"" + s + "\" is not allowed" + (near.empty() ? "" : " (did you mean \"" + near + "\"?)") +
                    "; allowed: " + joinQuoted(allowed));
    }
    if (std::find(out.begin(), out.end(), s) != out.end())
      fail(key, "\"" + s + "\" is listed twice");
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<dem::Vec3> TomlTable::optVec3(const std::string& key) const {
  known_.insert(key);
  if (!has(key))
    return std::nullopt;
  const toml::value& v = at(key);
  if (!v.is_array() || v.as_array().size() != 3)
    fail(key, "expected an array of 3 numbers [x, y, z], got " + typeName(v));
  const auto& a = v.as_array();
  dem::Vec3 out{toNumber(key, a[0]), toNumber(key, a[1]), toNumber(key, a[2])};
  if (!std::isfinite(out.x) || !std::isfinite(out.y) || !std::isfinite(out.z))
    fail(key, "components must be finite numbers");
  return out;
}

dem::Vec3 TomlTable::vec3(const std::string& key) const {
  if (auto v = optVec3(key))
    return *v;
  missing(key, "(an array of 3 numbers [x, y, z])");
}

std::vector<dem::Vec3> TomlTable::vec3List(const std::string& key) const {
  known_.insert(key);
  if (!has(key))
    missing(key, "(an array of [x, y, z] arrays)");
  const toml::value& v = at(key);
  if (!v.is_array())
    fail(key, "expected an array of [x, y, z] arrays, got " + typeName(v));
  std::vector<dem::Vec3> out;
  for (const auto& item : v.as_array()) {
    if (!item.is_array() || item.as_array().size() != 3)
      fail(key, fmt::format("entry {} is not an array of 3 numbers [x, y, z]", out.size()));
    const auto& a = item.as_array();
    out.push_back({toNumber(key, a[0]), toNumber(key, a[1]), toNumber(key, a[2])});
  }
  return out;
}

std::vector<double> TomlTable::numberList(const std::string& key, const NumberRange& range) const {
  known_.insert(key);
  if (!has(key))
    missing(key, "(an array of numbers)");
  const toml::value& v = at(key);
  if (!v.is_array())
    fail(key, "expected an array of numbers, got " + typeName(v));
  std::vector<double> out;
  for (const auto& item : v.as_array()) {
    const double x = toNumber(key, item);
    if (!range.contains(x))
      fail(key, fmt::format("entry {} = {} is out of range; allowed: {}", out.size(), shortNumber(x),
                            range.describe(key)));
    out.push_back(x);
  }
  return out;
}

std::optional<TomlTable> TomlTable::optTable(const std::string& key) const {
  known_.insert(key);
  if (!has(key))
    return std::nullopt;
  const toml::value& v = at(key);
  if (!v.is_table())
    fail(key, "expected a table [" + key + "], got " + typeName(v));
  return TomlTable(v, file_, name_.empty() ? key : name_ + "." + key);
}

std::vector<TomlTable> TomlTable::tableArray(const std::string& key) const {
  known_.insert(key);
  std::vector<TomlTable> out;
  if (!has(key))
    return out;
  const toml::value& v = at(key);
  if (!v.is_array())
    fail(key, "expected an array of tables [[" + key + "]], got " + typeName(v));
  for (const auto& item : v.as_array()) {
    if (!item.is_table())
      fail(key, "expected an array of tables [[" + key + "]], found " + typeName(item));
    out.emplace_back(item, file_, fmt::format("{}[{}]", name_.empty() ? key : name_ + "." + key, out.size()));
  }
  return out;
}

void TomlTable::finish() const {
  std::vector<std::string> unknown;
  for (const auto& [key, v] : value_->as_table())
    if (!known_.count(key))
      unknown.push_back(key);
  if (unknown.empty())
    return;
  std::sort(unknown.begin(), unknown.end(),
            [this](const std::string& a, const std::string& b) { return line(a) < line(b); });
  const std::vector<std::string> valid(known_.begin(), known_.end());
  const std::string near = closestMatch(unknown.front(), valid);
  fail(unknown.front(), "unknown key" + (near.empty() ? "" : " (did you mean " + near + "?)") +
                            "; valid keys here: " + joinQuoted(valid));
}

bool TomlParamSource::has(const std::string& key) const {
  table_.declare(key);
  return table_.has(key);
}
double TomlParamSource::number(const std::string& key, const dem::ParamRange& range) const {
  return table_.number(key, range);
}
long long TomlParamSource::integer(const std::string& key, long long lo, long long hi) const {
  return table_.integer(key, lo, hi);
}
bool TomlParamSource::boolean(const std::string& key) const {
  return table_.booleanOr(key, false);
}
std::string TomlParamSource::text(const std::string& key, const std::vector<std::string>& allowed) const {
  return table_.string(key, allowed);
}
std::vector<std::string> TomlParamSource::textList(const std::string& key,
                                                   const std::vector<std::string>& allowed) const {
  return table_.stringList(key, allowed);
}
dem::Vec3 TomlParamSource::vector3(const std::string& key) const {
  return table_.vec3(key);
}
void TomlParamSource::fail(const std::string& key, const std::string& problem) const {
  table_.fail(key, problem);
}
void TomlParamSource::missing(const std::string& key, const std::string& what) const {
  table_.missing(key, what);
}

} // namespace harness
