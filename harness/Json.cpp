// Json: see Json.hpp.
#include "harness/Json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace harness {

Json Json::numberMap(const std::map<std::string, double>& values) {
  Json j = object();
  for (const auto& [k, v] : values)
    j[k] = v;
  return j;
}

Json Json::stringArray(const std::vector<std::string>& values) {
  Json j = array();
  for (const auto& v : values)
    j.push_back(v);
  return j;
}

Json Json::numberArray(const std::vector<double>& values) {
  Json j = array();
  for (double v : values)
    j.push_back(v);
  return j;
}

bool Json::asBool() const {
  if (!isBool())
    throw std::runtime_error("JSON: expected a boolean");
  return std::get<bool>(value_);
}

double Json::asNumber() const {
  if (isNull())
    return std::numeric_limits<double>::quiet_NaN();
  if (!isNumber())
    throw std::runtime_error("JSON: expected a number");
  return std::get<double>(value_);
}

const std::string& Json::asString() const {
  if (!isString())
    throw std::runtime_error("JSON: expected a string");
  return std::get<std::string>(value_);
}

const Json::Array& Json::asArray() const {
  if (!isArray())
    throw std::runtime_error("JSON: expected an array");
  return std::get<Array>(value_);
}

const Json::Object& Json::asObject() const {
  if (!isObject())
    throw std::runtime_error("JSON: expected an object");
  return std::get<Object>(value_);
}

Json& Json::operator[](const std::string& key) {
  if (isNull())
    value_ = Object{};
  if (!isObject())
    throw std::runtime_error("JSON: expected an object for key " + key);
  auto& o = std::get<Object>(value_);
  for (auto& [k, v] : o)
    if (k == key)
      return v;
  o.emplace_back(key, Json());
  return o.back().second;
}

const Json& Json::at(const std::string& key) const {
  for (const auto& [k, v] : asObject())
    if (k == key)
      return v;
  throw std::runtime_error("JSON: missing key " + key);
}

bool Json::contains(const std::string& key) const {
  if (!isObject())
    return false;
  for (const auto& [k, v] : asObject())
    if (k == key)
      return true;
  return false;
}

void Json::push_back(Json value) {
  if (isNull())
    value_ = Array{};
  if (!isArray())
    throw std::runtime_error("JSON: push_back on a non-array");
  std::get<Array>(value_).push_back(std::move(value));
}

namespace {

void writeString(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    switch (c) {
    case '"':
      out += "\\\"";
      break;
    case '\\':
      out += "\\\\";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\r':
      out += "\\r";
      break;
    case '\t':
      out += "\\t";
      break;
    default:
      if (static_cast<unsigned char>(c) < 0x20)
        out += fmt::format("\\u{:04x}", static_cast<int>(c));
      else
        out += c;
    }
  }
  out += '"';
}

void newline(std::string& out, int indent, int depth) {
  if (indent < 0)
    return;
  out += '\n';
  out.append(static_cast<std::size_t>(indent * depth), ' ');
}

class Parser {
public:
  explicit Parser(const std::string& text) : text_(text) {}

  Json document() {
    Json v = value();
    skipSpace();
    if (pos_ != text_.size())
      fail("trailing characters");
    return v;
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("JSON parse error at offset {}: {}", pos_, what));
  }
  void skipSpace() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\n' || text_[pos_] == '\r' || text_[pos_] == '\t'))
      ++pos_;
  }
  bool consume(const char* word) {
    const std::string w(word);
    if (text_.compare(pos_, w.size(), w) == 0) {
      pos_ += w.size();
      return true;
    }
    return false;
  }
  void expect(char c) {
    skipSpace();
    if (pos_ >= text_.size() || text_[pos_] != c)
      fail(std::string("expected '") + c + "'");
    ++pos_;
  }

  std::string string() {
    expect('"');
    std::string s;
    while (true) {
      if (pos_ >= text_.size())
        fail("unterminated string");
      const char c = text_[pos_++];
      if (c == '"')
        return s;
      if (c != '\\') {
        s += c;
        continue;
      }
      if (pos_ >= text_.size())
        fail("unterminated escape");
      const char e = text_[pos_++];
      switch (e) {
      case '"':
        s += '"';
        break;
      case '\\':
        s += '\\';
        break;
      case '/':
        s += '/';
        break;
      case 'n':
        s += '\n';
        break;
      case 'r':
        s += '\r';
        break;
      case 't':
        s += '\t';
        break;
      case 'b':
        s += '\b';
        break;
      case 'f':
        s += '\f';
        break;
      case 'u': {
        if (pos_ + 4 > text_.size())
          fail("bad \\u escape");
        const unsigned code = static_cast<unsigned>(std::stoul(text_.substr(pos_, 4), nullptr, 16));
        pos_ += 4;
        if (code < 0x80) {
          s += static_cast<char>(code);
        } else if (code < 0x800) {
          s += static_cast<char>(0xC0 | (code >> 6));
          s += static_cast<char>(0x80 | (code & 0x3F));
        } else {
          s += static_cast<char>(0xE0 | (code >> 12));
          s += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
          s += static_cast<char>(0x80 | (code & 0x3F));
        }
        break;
      }
      default:
        fail("bad escape");
      }
    }
  }

  Json value() {
    skipSpace();
    if (pos_ >= text_.size())
      fail("unexpected end");
    const char c = text_[pos_];
    if (c == '{') {
      ++pos_;
      Json o = Json::object();
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == '}') {
        ++pos_;
        return o;
      }
      while (true) {
        skipSpace();
        std::string key = string();
        expect(':');
        o[key] = value();
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == ',') {
          ++pos_;
          continue;
        }
        expect('}');
        return o;
      }
    }
    if (c == '[') {
      ++pos_;
      Json a = Json::array();
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == ']') {
        ++pos_;
        return a;
      }
      while (true) {
        a.push_back(value());
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == ',') {
          ++pos_;
          continue;
        }
        expect(']');
        return a;
      }
    }
    if (c == '"')
      return Json(string());
    if (consume("true"))
      return Json(true);
    if (consume("false"))
      return Json(false);
    if (consume("null"))
      return Json();
    std::size_t used = 0;
    double d = 0.0;
    try {
      d = std::stod(text_.substr(pos_, 64), &used);
    } catch (const std::exception&) {
      fail("expected a value");
    }
    pos_ += used;
    return Json(d);
  }

  const std::string& text_;
  std::size_t pos_ = 0;
};

} // namespace

void Json::write(std::string& out, int indent, int depth) const {
  if (isNull()) {
    out += "null";
  } else if (isBool()) {
    out += std::get<bool>(value_) ? "true" : "false";
  } else if (isNumber()) {
    const double d = std::get<double>(value_);
    out += std::isfinite(d) ? fmt::format("{}", d) : "null";
  } else if (isString()) {
    writeString(out, std::get<std::string>(value_));
  } else if (isArray()) {
    const auto& a = std::get<Array>(value_);
    out += '[';
    bool scalars = true;
    for (const auto& v : a)
      scalars = scalars && !v.isArray() && !v.isObject();
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (i)
        out += scalars && indent >= 0 ? ", " : ",";
      if (!scalars)
        newline(out, indent, depth + 1);
      a[i].write(out, indent, depth + 1);
    }
    if (!scalars && !a.empty())
      newline(out, indent, depth);
    out += ']';
  } else {
    const auto& o = std::get<Object>(value_);
    out += '{';
    for (std::size_t i = 0; i < o.size(); ++i) {
      if (i)
        out += ',';
      newline(out, indent, depth + 1);
      writeString(out, o[i].first);
      out += indent >= 0 ? ": " : ":";
      o[i].second.write(out, indent, depth + 1);
    }
    if (!o.empty())
      newline(out, indent, depth);
    out += '}';
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  write(out, indent, 0);
  return out;
}

Json Json::parse(const std::string& text) {
  return Parser(text).document();
}

} // namespace harness
