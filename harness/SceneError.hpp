// SceneError: bad scene input (unknown key, missing key, wrong type, value out of range,
// inconsistent declarations). The message always names the file, the line, the table and the
// key, then says what is wrong and what is allowed, e.g.
//   cases/drop.toml:14: [materials[0]] poisson_ratio: 0.6 is out of range; allowed: 0 < poisson_ratio < 0.5
// `porebench` turns it into exit code 2 before anything is written.
#pragma once

#include <stdexcept>
#include <string>

namespace harness {

class SceneError : public std::runtime_error {
public:
  SceneError(std::string file, int line, std::string table, std::string key, const std::string& problem)
      : std::runtime_error(compose(file, line, table, key, problem)), file_(std::move(file)), line_(line),
        table_(std::move(table)), key_(std::move(key)), problem_(problem) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; } // 1-based; 0 when the problem has no line (a missing table)
  const std::string& table() const { return table_; }     // e.g. "materials[0]", "" for the top level
  const std::string& key() const { return key_; }         // "" when the problem is the table itself
  const std::string& problem() const { return problem_; } // what is wrong, without the location

private:
  static std::string compose(const std::string& file, int line, const std::string& table,
                             const std::string& key, const std::string& problem) {
    std::string where =
        file + ":" + std::to_string(line) + ": [" + (table.empty() ? "top level" : table) + "]";
    if (!key.empty())
      where += " " + key;
    return where + ": " + problem;
  }

  std::string file_;
  int line_;
  std::string table_;
  std::string key_;
  std::string problem_;
};

} // namespace harness
