// Output: see Output.hpp.
#include "harness/Output.hpp"

#include <fmt/format.h>

#include <ctime>
#include <fstream>
#include <stdexcept>
#include <sys/resource.h>
#include <unistd.h>

namespace harness {

namespace fs = std::filesystem;

fs::path temporaryPathFor(const fs::path& path) {
  return path.parent_path() /
         fmt::format(".{}.tmp-{}", path.filename().string(), static_cast<long>(getpid()));
}

void writeAtomically(const fs::path& path, const std::function<void(const fs::path& tmp)>& write) {
  const fs::path tmp = temporaryPathFor(path);
  try {
    write(tmp);
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

void writeTextAtomically(const fs::path& path, const std::string& text) {
  writeAtomically(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.close();
    if (!out)
      throw std::runtime_error("write failed: " + tmp.string());
  });
}

std::string porebenchVersion() {
  return POREBENCH_VERSION;
}
std::string gitSha() {
  return POREBENCH_GIT_SHA;
}
fs::path sourceDir() {
  return POREBENCH_SOURCE_DIR;
}

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}


Json caseToJson(const CaseResult& c) {
  Json j = Json::object();
  j["name"] = c.name;
  j["method"] = c.method;
  j["params"] = Json::numberMap(c.params);
  j["metrics"] = Json::numberMap(c.metrics);
  if (c.reference) {
    Json r = Json::object();
    r["value"] = c.reference->value;
    r["source"] = c.reference->source;
    j["reference"] = r;
  } else {
    j["reference"] = Json();
  }
  j["tolerance"] = c.tolerance ? Json(*c.tolerance) : Json();
  j["pass"] = c.pass ? Json(*c.pass) : Json();
  j["wall_s"] = c.wall_s;
  j["cpu_s"] = c.cpu_s;
  j["peak_rss_mb"] = c.peak_rss_mb;
  j["effects"] = Json::stringArray(c.effects);
  j["effect_wall_s"] = Json::numberMap(c.effect_wall_s);
  return j;
}

namespace {

std::map<std::string, double> numberMapFrom(const Json& j, const std::string& field) {
  std::map<std::string, double> out;
  for (const auto& [k, v] : j.at(field).asObject())
    out[k] = v.asNumber();
  return out;
}

} // namespace

CaseResult caseFromJson(const Json& j) {
  CaseResult c;
  std::string field;
  try {
    field = "name";
    c.name = j.at(field).asString();
    field = "method";
    c.method = j.at(field).asString();
    field = "params";
    c.params = numberMapFrom(j, field);
    field = "metrics";
    c.metrics = numberMapFrom(j, field);
    field = "reference";
    if (!j.at(field).isNull())
      c.reference = ReferenceValue{j.at(field).at("value").asNumber(), j.at(field).at("source").asString()};
    field = "tolerance";
    if (!j.at(field).isNull())
      c.tolerance = j.at(field).asNumber();
    field = "pass";
    if (!j.at(field).isNull())
      c.pass = j.at(field).asBool();
    field = "wall_s";
    c.wall_s = j.at(field).asNumber();
    field = "cpu_s";
    c.cpu_s = j.at(field).asNumber();
    field = "peak_rss_mb";
    c.peak_rss_mb = j.at(field).asNumber();
    field = "effects";
    for (const auto& e : j.at(field).asArray())
      c.effects.push_back(e.asString());
    field = "effect_wall_s";
    c.effect_wall_s = numberMapFrom(j, field);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("summary.json case \"" + c.name + "\", field " + field + ": " + e.what());
  }
  return c;
}

Json summaryToJson(const SummaryHeader& header, const std::vector<CaseResult>& cases) {
  Json j = Json::object();
  j["porebench_version"] = header.version;
  j["git_sha"] = header.gitSha;
  j["suite"] = header.suite;
  j["threads"] = header.threads;
  Json rows = Json::array();
  for (const auto& c : cases)
    rows.push_back(caseToJson(c));
  j["cases"] = rows;
  return j;
}

std::vector<CaseResult> casesFromSummary(const Json& summary, SummaryHeader* header) {
  for (const char* field : {"porebench_version", "git_sha", "suite", "threads", "cases"})
    if (!summary.contains(field))
      throw std::runtime_error(std::string("summary.json: missing field ") + field);
  if (header) {
    header->version = summary.at("porebench_version").asString();
    header->gitSha = summary.at("git_sha").asString();
    header->suite = summary.at("suite").asString();
    header->threads = static_cast<int>(summary.at("threads").asNumber());
  }
  std::vector<CaseResult> cases;
  for (const auto& c : summary.at("cases").asArray())
    cases.push_back(caseFromJson(c));
  return cases;
}

void writeSummary(const fs::path& file, const SummaryHeader& header, const std::vector<CaseResult>& cases) {
  writeTextAtomically(file, summaryToJson(header, cases).dump(2) + "\n");
}

} // namespace harness
