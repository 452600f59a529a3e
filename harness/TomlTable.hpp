// TomlTable: typed, checked access to one TOML table for the scene reader. Every accessor
// declares its key as valid, checks type and range, and on failure throws a SceneError naming
// the file, the line, this table and the key with what is allowed. finish() rejects every key
// that no accessor declared and suggests the closest declared one ("did you mean ...").
// Used by harness/SceneReader.cpp; TomlParamSource lets the parameter tables of the modules
// (dem/Params.hpp) read a TomlTable.
#pragma once

#include "dem/Params.hpp"
#include "dem/Vec3.hpp"

#include <toml.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace harness {

// Allowed interval of a number (dem/Params.hpp).
using NumberRange = dem::ParamRange;

// Levenshtein distance, and the closest of `candidates` to `word` (empty if none is close).
std::size_t editDistance(const std::string& a, const std::string& b);
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);
std::string joinQuoted(const std::vector<std::string>& words); // "a", "b", "c"

class TomlTable {
public:
  // `name` is how messages name the table: "domain", "materials[1]", "" for the top level.
  TomlTable(const toml::value& table, std::string file, std::string name);

  const std::string& name() const { return name_; }
  const std::string& file() const { return file_; }
  int line() const;                       // the table header's line
  int line(const std::string& key) const; // the key's line, or the table's if absent
  bool has(const std::string& key) const;
  // Marks keys valid without reading them (they are read elsewhere, or are tables of their own).
  void declare(const std::string& key) const { known_.insert(key); }

  double number(const std::string& key, const NumberRange& range) const;
  std::optional<double> optNumber(const std::string& key, const NumberRange& range) const;
  double numberOr(const std::string& key, double fallback, const NumberRange& range) const;
  long long integer(const std::string& key, long long lo, long long hi) const;
  std::optional<long long> optInteger(const std::string& key, long long lo, long long hi) const;
  bool booleanOr(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::vector<std::string>& allowed = {}) const;
  std::optional<std::string> optString(const std::string& key,
                                       const std::vector<std::string>& allowed = {}) const;
  std::vector<std::string> stringList(const std::string& key,
                                      const std::vector<std::string>& allowed = {}) const;
  dem::Vec3 vec3(const std::string& key) const;
  std::optional<dem::Vec3> optVec3(const std::string& key) const;
  std::vector<dem::Vec3> vec3List(const std::string& key) const;
  std::vector<double> numberList(const std::string& key, const NumberRange& range) const;
  std::optional<TomlTable> optTable(const std::string& key) const;
  std::vector<TomlTable> tableArray(const std::string& key) const; // [[key]]; empty if absent

  // Throws SceneError at `key`'s line (the table's line if the key is absent or empty).
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  // Throws for a required key that is absent, or at a present undeclared key spelt like it.
  [[noreturn]] void missing(const std::string& key, const std::string& what) const;
  // Rejects undeclared keys, naming the closest declared one.
  void finish() const;

private:
  const toml::value& at(const std::string& key) const;
  double toNumber(const std::string& key, const toml::value& v) const;

  const toml::value* value_;
  std::string file_;
  std::string name_;
  mutable std::set<std::string> known_;
};

// A TomlTable as the dem::ParamSource the parameter tables read (dem/Params.hpp).
class TomlParamSource : public dem::ParamSource {
public:
  explicit TomlParamSource(const TomlTable& table) : table_(table) {}
  bool has(const std::string& key) const override;
  double number(const std::string& key, const dem::ParamRange& range) const override;
  long long integer(const std::string& key, long long lo, long long hi) const override;
  bool boolean(const std::string& key) const override;
  std::string text(const std::string& key, const std::vector<std::string>& allowed) const override;
  std::vector<std::string> textList(const std::string& key,
                                    const std::vector<std::string>& allowed) const override;
  dem::Vec3 vector3(const std::string& key) const override;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const override;
  [[noreturn]] void missing(const std::string& key, const std::string& what) const override;

private:
  const TomlTable& table_;
};

} // namespace harness
