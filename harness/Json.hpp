// Json: a small ordered JSON value with a writer and a strict parser, enough for summary.json,
// `permeability --json` and the plot specs handed to harness/plots/*.py. Objects keep insertion
// order so files read in the order the schema lists them. Numbers are doubles; non-finite
// numbers are written as null (JSON has no NaN).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace harness {

class Json {
public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() = default; // null
  Json(std::nullptr_t) {}
  Json(bool b) : value_(b) {}
  Json(double d) : value_(d) {}
  Json(int i) : value_(static_cast<double>(i)) {}
  Json(long i) : value_(static_cast<double>(i)) {}
  Json(long long i) : value_(static_cast<double>(i)) {}
  Json(unsigned long i) : value_(static_cast<double>(i)) {}
  Json(unsigned long long i) : value_(static_cast<double>(i)) {}
  Json(const char* s) : value_(std::string(s)) {}
  Json(std::string s) : value_(std::move(s)) {}
  Json(Array a) : value_(std::move(a)) {}
  Json(Object o) : value_(std::move(o)) {}
  static Json object() { return Json(Object{}); }
  static Json array() { return Json(Array{}); }
  static Json numberMap(const std::map<std::string, double>& values);
  static Json stringArray(const std::vector<std::string>& values);
  static Json numberArray(const std::vector<double>& values);

  bool isNull() const { return std::holds_alternative<std::nullptr_t>(value_); }
  bool isBool() const { return std::holds_alternative<bool>(value_); }
  bool isNumber() const { return std::holds_alternative<double>(value_); }
  bool isString() const { return std::holds_alternative<std::string>(value_); }
  bool isArray() const { return std::holds_alternative<Array>(value_); }
  bool isObject() const { return std::holds_alternative<Object>(value_); }

  // Accessors throw std::runtime_error naming the expected type.
  bool asBool() const;
  double asNumber() const; // null reads as NaN (how non-finite numbers were written)
  const std::string& asString() const;
  const Array& asArray() const;
  const Object& asObject() const;

  // Object access: operator[] inserts (turning null into an object); at() throws if absent.
  Json& operator[](const std::string& key);
  const Json& at(const std::string& key) const;
  bool contains(const std::string& key) const;
  void push_back(Json value); // turns null into an array

  // indent < 0: one line; otherwise pretty-printed with `indent` spaces.
  std::string dump(int indent = 2) const;
  // Throws std::runtime_error with the offset of the problem.
  static Json parse(const std::string& text);

private:
  void write(std::string& out, int indent, int depth) const;
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> value_{nullptr};
};

} // namespace harness
