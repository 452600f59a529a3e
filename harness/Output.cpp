// Output: see Output.hpp.
#include "harness/Output.hpp"

#include "harness/Commands.hpp"
#include "harness/Progress.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <sys/resource.h>
#include <unistd.h>

namespace harness {

int printResultJson(const Json& result, const std::filesystem::path& file) {
  const std::string text = result.dump(2) + "\n";
  std::cout << text;
  if (file.empty())
    return kExitOk;
  try {
    writeTextAtomically(file, text);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}

namespace fs = std::filesystem;

fs::path temporaryPathFor(const fs::path& path) {
  return path.parent_path() /
         fmt::format(".{}.tmp-{}", path.filename().string(), static_cast<long>(getpid()));
}

std::size_t removeStaleTemporaries(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.rfind(".tmp-");
    if (name.empty() || name[0] != '.' || at == std::string::npos || at + 5 >= name.size())
      continue;
    const std::string digits = name.substr(at + 5);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
      continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (pid == getpid() || ::kill(pid, 0) == 0 || errno != ESRCH)
      continue; // its writer may still be running
    std::error_code ignored;
    removed += fs::remove(entry.path(), ignored) ? 1 : 0;
  }
  return removed;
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
  // POSIX writes, so a failure reports its errno (ENOSPC: disk full, EFBIG: a file-size limit).
  writeAtomically(path, [&](const fs::path& tmp) {
    const auto failed = [&](const char* what) {
      const int error = errno;
      return std::runtime_error(fmt::format("cannot write {}: {} {} ({}); {} was not written", path.string(),
                                            what, tmp.string(), std::strerror(error),
                                            path.filename().string()));
    };
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
      throw failed("open");
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR)
        continue;
      if (n <= 0) {
        const auto e = failed("write");
        ::close(fd);
        throw e;
      }
      done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0)
      throw failed("close");
  });
}

std::string porebenchVersion() {
  return POREBENCH_VERSION;
}
std::string buildGitSha(); // generated at build time: cmake/GitSha.cmake
std::string gitSha() {
  return buildGitSha();
}
fs::path sourceDir() {
  return POREBENCH_SOURCE_DIR;
}

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

void recordCost(CaseResult& c, const Stopwatch& clock) {
  c.wall_s = clock.wallSeconds();
  c.cpu_s = clock.cpuSeconds();
  c.peak_rss_mb = peakRssMb();
  if (SuiteProgress* progress = SuiteProgress::current())
    progress->caseDone(c.name, c.wall_s);
}

Json caseToJson(const CaseResult& c) {
  Json j = Json::object();
  j["name"] = c.name;
  j["method"] = c.method;
  j["params"] = c.params; // std::map: keys sorted, as before
  j["metrics"] = c.metrics;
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
  j["effects"] = c.effects;
  j["effect_wall_s"] = c.effect_wall_s;
  return j;
}

namespace {

std::map<std::string, double> numberMapFrom(const Json& j, const std::string& field) {
  if (!j.at(field).is_object())
    throw std::runtime_error("expected an object of numbers");
  std::map<std::string, double> out;
  for (const auto& [k, v] : j.at(field).items())
    out[k] = numberOrNaN(v);
  return out;
}

} // namespace

CaseResult caseFromJson(const Json& j) {
  CaseResult c;
  std::string field;
  try {
    field = "name";
    c.name = j.at(field).get<std::string>();
    field = "method";
    c.method = j.at(field).get<std::string>();
    field = "params";
    c.params = numberMapFrom(j, field);
    field = "metrics";
    c.metrics = numberMapFrom(j, field);
    field = "reference";
    if (!j.at(field).is_null())
      c.reference =
          ReferenceValue{numberOrNaN(j.at(field).at("value")), j.at(field).at("source").get<std::string>()};
    field = "tolerance";
    if (!j.at(field).is_null())
      c.tolerance = j.at(field).get<double>();
    field = "pass";
    if (!j.at(field).is_null())
      c.pass = j.at(field).get<bool>();
    field = "wall_s";
    c.wall_s = numberOrNaN(j.at(field));
    field = "cpu_s";
    c.cpu_s = numberOrNaN(j.at(field));
    field = "peak_rss_mb";
    c.peak_rss_mb = numberOrNaN(j.at(field));
    field = "effects";
    c.effects = j.at(field).get<std::vector<std::string>>();
    field = "effect_wall_s";
    c.effect_wall_s = numberMapFrom(j, field);
  } catch (const std::exception& e) {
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
  if (!header.partial.empty())
    j["partial"] = header.partial;
  Json rows = Json::array();
  for (const auto& c : cases)
    rows.push_back(caseToJson(c));
  j["cases"] = rows;
  return j;
}

std::vector<CaseResult> casesFromSummary(const Json& summary, SummaryHeader* header) {
  if (!summary.is_object())
    throw std::runtime_error("summary.json: not a JSON object");
  for (const char* field : {"porebench_version", "git_sha", "suite", "threads", "cases"})
    if (!summary.contains(field))
      throw std::runtime_error(std::string("summary.json: missing field ") + field);
  if (header) {
    try {
      header->version = summary.at("porebench_version").get<std::string>();
      header->gitSha = summary.at("git_sha").get<std::string>();
      header->suite = summary.at("suite").get<std::string>();
      header->threads = summary.at("threads").get<int>();
      header->partial = summary.value("partial", std::string());
    } catch (const Json::exception& e) {
      throw std::runtime_error(std::string("summary.json header: ") + e.what());
    }
  }
  if (!summary.at("cases").is_array())
    throw std::runtime_error("summary.json: cases is not an array");
  std::vector<CaseResult> cases;
  for (const auto& c : summary.at("cases"))
    cases.push_back(caseFromJson(c));
  return cases;
}

Json readJsonFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot read " + file.string());
  try {
    return Json::parse(in);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

void writeSummary(const fs::path& file, const SummaryHeader& header, const std::vector<CaseResult>& cases) {
  writeTextAtomically(file, summaryToJson(header, cases).dump(2) + "\n");
}

} // namespace harness
