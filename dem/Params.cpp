// Params: the non-template parts of dem/Params.hpp (ranges, how defaults are shown, the
// Markdown table of the schema).
#include "dem/Params.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace dem {

namespace {

std::string shortNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

const std::array<const char*, 3> kAxisNames = {"x", "y", "z"};

} // namespace

bool ParamRange::contains(double v) const {
  if (!std::isfinite(v))
    return false;
  if (lo && (loOpen ? v <= *lo : v < *lo))
    return false;
  if (hi && (hiOpen ? v >= *hi : v > *hi))
    return false;
  return true;
}

std::string ParamRange::describe(const std::string& key) const {
  if (!lo && !hi)
    return "any finite number";
  std::string s;
  if (lo)
    s += shortNumber(*lo) + (loOpen ? " < " : " <= ");
  s += key;
  if (hi)
    s += std::string(hiOpen ? " < " : " <= ") + shortNumber(*hi);
  return s;
}

std::string formatParamNumber(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string axesText(const std::array<bool, 3>& axes) {
  std::string s = "[";
  for (int k = 0; k < 3; ++k)
    if (axes[k])
      s += std::string(s.size() > 1 ? ", " : "") + "\"" + kAxisNames[k] + "\"";
  return s + "]";
}

namespace detail {

std::string showValue(double v) {
  return formatParamNumber(v);
}
std::string showValue(long long v) {
  return std::to_string(v);
}
std::string showValue(bool v) {
  return v ? "true" : "false";
}
std::string showValue(const std::string& v) {
  return "\"" + v + "\"";
}
std::string showValue(const Vec3& v) {
  return "[" + formatParamNumber(v.x) + ", " + formatParamNumber(v.y) + ", " + formatParamNumber(v.z) + "]";
}
std::string showValue(const std::array<bool, 3>& v) {
  return axesText(v);
}

std::vector<std::string> axisNames() {
  return {kAxisNames.begin(), kAxisNames.end()};
}

std::array<bool, 3> axesFrom(const std::vector<std::string>& names) {
  std::array<bool, 3> axes{false, false, false};
  for (const auto& name : names)
    for (int k = 0; k < 3; ++k)
      if (name == kAxisNames[k])
        axes[k] = true;
  return axes;
}

} // namespace detail

std::string paramMarkdownTable(const std::vector<ParamDoc>& docs) {
  std::string s = "| key | type | default | allowed | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& d : docs) {
    std::string meaning = d.doc;
    if (!d.citation.empty())
      meaning += " (" + d.citation + ")";
    s += "| `" + d.key + "` | " + d.type + " | " + (d.defaultValue.empty() ? "unset" : d.defaultValue) +
         " | " + d.allowed + " | " + d.unit + " | " + meaning + " |\n";
  }
  return s;
}

} // namespace dem
