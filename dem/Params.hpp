// Params: one declaration per parameter. A parameter table is data: one row per key, naming the
// member it sets (a member path into the model's own struct), its range, unit, one-line doc and
// citation. The member's initialiser in that struct is the only default of the key.
//
// Everything else follows from the rows (docs/recipes.md, "A parameter"): the scene reader reads
// a table with readParams() from a ParamSource (the harness implements it over TOML, so dem knows
// nothing of files), the range check is done there once, `porebench schema` and the schema
// tables of cases/README.md are printed from describeParams(), and the engine asserts instead of
// checking again (dem/Error.hpp).
//
//   struct Drag { double coefficient = 0.44; bool enabled = true; };
//   const dem::ParamTable<Drag>& dragParams() {
//     static const dem::ParamTable<Drag> table{{
//         {.key = "coefficient", .field = dem::field<&Drag::coefficient>(),
//          .range = dem::ParamRange::positive(), .unit = "-", .doc = "Newton drag coefficient"},
//     }};
//     return table;
//   }
//
// Field kinds: double, std::optional<double> (absent = nullopt), int, long long, bool,
// std::string (free text, or one of Param::choices), an enum (one of Param::choices, in enum
// order), dem::Vec3 ([x, y, z]) and std::array<bool, 3> (a list of axis names "x", "y", "z").
#pragma once

#include "dem/Vec3.hpp"

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dem {

// Allowed interval of a number; open or closed at each end, unbounded where not set.
struct ParamRange {
  std::optional<double> lo, hi;
  bool loOpen = false, hiOpen = false;

  static ParamRange any() { return {}; }
  static ParamRange positive() { return {0.0, std::nullopt, true, false}; }
  static ParamRange nonNegative() { return {0.0, std::nullopt, false, false}; }
  static ParamRange above(double lo) { return {lo, std::nullopt, true, false}; }
  static ParamRange atLeast(double lo) { return {lo, std::nullopt, false, false}; }
  static ParamRange open(double lo, double hi) { return {lo, hi, true, true}; }
  static ParamRange closed(double lo, double hi) { return {lo, hi, false, false}; }
  static ParamRange openClosed(double lo, double hi) { return {lo, hi, true, false}; }
  static ParamRange closedOpen(double lo, double hi) { return {lo, hi, false, true}; }
  bool contains(double v) const;
  std::string describe(const std::string& key) const; // e.g. "0 < poisson_ratio < 0.5"
};

// One table of a scene as a parameter table reads it. Every accessor throws (naming the file,
// line, table and key, and what is allowed) on a wrong type or a value out of range.
class ParamSource {
public:
  virtual ~ParamSource() = default;
  // Whether the key is present; also marks it as a key of this table (unknown keys are errors).
  virtual bool has(const std::string& key) const = 0;
  virtual double number(const std::string& key, const ParamRange& range) const = 0;
  virtual long long integer(const std::string& key, long long lo, long long hi) const = 0;
  virtual bool boolean(const std::string& key) const = 0;
  virtual std::string text(const std::string& key, const std::vector<std::string>& allowed) const = 0;
  virtual std::vector<std::string> textList(const std::string& key,
                                            const std::vector<std::string>& allowed) const = 0;
  virtual Vec3 vector3(const std::string& key) const = 0;
  [[noreturn]] virtual void fail(const std::string& key, const std::string& problem) const = 0;
  // A required key is absent; `what` says what it takes ("(a number, 0 < density)").
  [[noreturn]] virtual void missing(const std::string& key, const std::string& what) const = 0;
};

template <class Owner> struct Param;

// How a row reads its member and shows its default; made by field<>() from a member path.
template <class Owner> struct Field {
  void (*read)(const ParamSource& source, const Param<Owner>& row, Owner& out) = nullptr;
  std::string (*show)(const Param<Owner>& row, const Owner& value) = nullptr; // "" when unset
  const char* type = "";                                                      // for the docs
};

template <class Owner> struct Param {
  std::string key;
  Field<Owner> field;
  ParamRange range{};               // numbers (an integer's range too)
  std::vector<std::string> choices; // text and enums: the allowed names (enums: in enum order)
  std::string unit;                 // SI unit, "-" for dimensionless, "lu" for lattice units
  std::string doc;                  // one line
  std::string citation;             // paper and equation, where the parameter has one
  bool required = false;
};

// A problem a cross-key check found: the key to point at and what is wrong.
struct ParamProblem {
  std::string key;
  std::string problem;
};

template <class Owner> struct ParamTable {
  std::vector<Param<Owner>> rows;
  // Checks that need several keys (e.g. cutoff > min_separation); nullopt when all is well.
  std::optional<ParamProblem> (*check)(const Owner&) = nullptr;
};

// A row as text, for `porebench schema`, --help and cases/README.md.
struct ParamDoc {
  std::string key, type, defaultValue, allowed, unit, doc, citation;
  bool required = false;
};

std::string formatParamNumber(double v); // shortest text that reads back as v
std::string axesText(const std::array<bool, 3>& axes);
// The rows of `docs` as a Markdown table (key, type, default, allowed, unit, meaning).
std::string paramMarkdownTable(const std::vector<ParamDoc>& docs);

namespace detail {

template <class M> struct MemberTraits;
template <class C, class T> struct MemberTraits<T C::*> { using Owner = C; };

template <auto First, auto... Rest> struct MemberPath {
  using Owner = typename MemberTraits<decltype(First)>::Owner;
  static auto& ref(Owner& o) { return ((o.*First).*....*Rest); }
  static const auto& cref(const Owner& o) { return ((o.*First).*....*Rest); }
  using Type = std::remove_cvref_t<decltype(ref(std::declval<Owner&>()))>;
};

template <class T> struct IsOptional : std::false_type {};
template <class T> struct IsOptional<std::optional<T>> : std::true_type {};

std::string showValue(double v);
std::string showValue(long long v);
std::string showValue(bool v);
std::string showValue(const std::string& v);
std::string showValue(const Vec3& v);
std::string showValue(const std::array<bool, 3>& v);
std::array<bool, 3> axesFrom(const std::vector<std::string>& names);
std::vector<std::string> axisNames();

template <class Path, class Owner = typename Path::Owner> Field<Owner> makeField() {
  using T = typename Path::Type;
  Field<Owner> f;
  if constexpr (std::is_same_v<T, double>) {
    f.type = "number";
    f.read = [](const ParamSource& s, const Param<Owner>& row, Owner& o) {
      Path::ref(o) = s.number(row.key, row.range);
    };
    f.show = [](const Param<Owner>&, const Owner& o) { return showValue(Path::cref(o)); };
  } else if constexpr (std::is_same_v<T, std::optional<double>>) {
    f.type = "number";
    f.read = [](const ParamSource& s, const Param<Owner>& row, Owner& o) {
      Path::ref(o) = s.number(row.key, row.range);
    };
    f.show = [](const Param<Owner>&, const Owner& o) {
      return Path::cref(o) ? showValue(*Path::cref(o)) : std::string();
    };
  } else if constexpr (std::is_same_v<T, bool>) {
    f.type = "boolean";
    f.read = [](const ParamSource& s, const Param<Owner>& row, Owner& o) {
      Path::ref(o) = s.boolean(row.key);
    };
    f.show = [](const Param<Owner>&, const Owner& o) { return showValue(Path::cref(o)); };
  } else if constexpr (std::is_integral_v<T>) {
    f.type = "integer";
    f.read = [](const ParamSource& s, const Param<Owner>& row, Owner& o) {
      const auto lo =
          row.range.lo ? static_cast<long long>(*row.range.lo) : (long long)std::numeric_limits<T>::min();
      const auto hi =
          row.range.hi ? static_cast<long long>(*row.range.hi) : (long long)std::numeric_limits<T>::max();
      Path::ref(o) = static_cast<T>(s.integer(row.key, lo, hi));
    };
    f.show = [](const Param<Owner>&, const Owner& o) {
      return showValue(static_cast<long long>(Path::cref(o)));
    };
  } else if constexpr (std::is_same_v<T, std::string>) {
    f.type = "string";
    f.read = [](const ParamSource& s, const Param<Owner>& row, Owner& o) {
      Path::ref(o) = s.text(row.key, row.choices);
    };
    f.show = [](const Param<Owner>&, const Owner& o) { return showValue(Path::cref(o)); };
  } else if constexpr (std::is_enum_v<T>) {
    f.type = "string";
    f.read = [](const ParamSource& s, const Param<Owner>& row, Owner& o) {
      const std::string name = s.text(row.key, row.choices);
      for (std::size_t i = 0; i < row.choices.size(); ++i)
        if (row.choices[i] == name)
          Path::ref(o) = static_cast<T>(i);
    };
    f.show = [](const Param<Owner>& row, const Owner& o) {
      const auto i = static_cast<std::size_t>(Path::cref(o));
      return i < row.choices.size() ? showValue(row.choices[i]) : std::string();
    };
  } else if constexpr (std::is_same_v<T, Vec3>) {
    f.type = "[x, y, z]";
    f.read = [](const ParamSource& s, const Param<Owner>& row, Owner& o) {
      Path::ref(o) = s.vector3(row.key);
    };
    f.show = [](const Param<Owner>&, const Owner& o) { return showValue(Path::cref(o)); };
  } else if constexpr (std::is_same_v<T, std::array<bool, 3>>) {
    f.type = "list of axes";
    f.read = [](const ParamSource& s, const Param<Owner>& row, Owner& o) {
      Path::ref(o) = axesFrom(s.textList(row.key, axisNames()));
    };
    f.show = [](const Param<Owner>&, const Owner& o) { return showValue(Path::cref(o)); };
  } else {
    static_assert(sizeof(T) == 0, "dem::field: unsupported parameter type");
  }
  return f;
}

} // namespace detail

// The field of a row: a member, or a path of members (field<&Config::options, &Options::tau>()).
template <auto... Path> auto field() {
  return detail::makeField<detail::MemberPath<Path...>>();
}

// What a required row takes, for the message when it is absent: "(a number, 0 < density)".
template <class Owner> std::string missingText(const Param<Owner>& row) {
  const std::string type = row.field.type;
  if (type == "number")
    return "(a number, " + row.range.describe(row.key) + ")";
  if (type == "integer")
    return "(an integer, " + row.range.describe(row.key) + ")";
  if (type == "string" && !row.choices.empty()) {
    std::string s = "(a string: ";
    for (std::size_t i = 0; i < row.choices.size(); ++i)
      s += (i ? ", \"" : "\"") + row.choices[i] + "\"";
    return s + ")";
  }
  return "(" + type + ")";
}

// Reads every row present in `source` into `out`; absent rows keep the member's default, absent
// required rows fail naming the key. Then runs the table's cross-key check.
template <class Owner>
void readParams(const ParamTable<Owner>& table, const ParamSource& source, Owner& out) {
  for (const auto& row : table.rows) {
    if (source.has(row.key))
      row.field.read(source, row, out);
    else if (row.required)
      source.missing(row.key, missingText(row));
  }
  if (table.check)
    if (const auto problem = table.check(out))
      source.fail(problem->key, problem->problem);
}

// Whether any row of the table is present in `source` (used to name an effect that is not listed).
template <class Owner>
std::optional<std::string> firstPresentKey(const ParamTable<Owner>& table, const ParamSource& source) {
  for (const auto& row : table.rows)
    if (source.has(row.key))
      return row.key;
  return std::nullopt;
}

template <class Owner> std::vector<ParamDoc> describeParams(const ParamTable<Owner>& table) {
  const Owner defaults{};
  std::vector<ParamDoc> out;
  for (const auto& row : table.rows) {
    ParamDoc d;
    d.key = row.key;
    d.type = row.field.type;
    d.required = row.required;
    d.defaultValue = row.required ? "required" : row.field.show(row, defaults);
    if (!row.choices.empty()) {
      for (std::size_t i = 0; i < row.choices.size(); ++i)
        d.allowed += (i ? ", " : "") + ("\"" + row.choices[i] + "\"");
    } else if (std::string(row.field.type) == "number" || std::string(row.field.type) == "integer") {
      d.allowed = row.range.describe(row.key);
    } else if (std::string(row.field.type) == "list of axes") {
      d.allowed = "any of \"x\", \"y\", \"z\"";
    }
    d.unit = row.unit;
    d.doc = row.doc;
    d.citation = row.citation;
    out.push_back(std::move(d));
  }
  return out;
}

} // namespace dem
