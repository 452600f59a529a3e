// Report: see Report.hpp.
#include "harness/Report.hpp"

#include "harness/Output.hpp"
#include "harness/OutputH5.hpp"
#include "harness/Plot.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace harness {

namespace fs = std::filesystem;

std::string formatNumber(double v) {
  if (std::isnan(v))
    return "NaN";
  if (std::isinf(v))
    return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}", v);
}

SuiteResult mergeSuiteResults(const std::string& name, const std::vector<SuiteResult>& parts) {
  SuiteResult merged;
  merged.suite = name;
  for (const auto& p : parts) {
    merged.cases.insert(merged.cases.end(), p.cases.begin(), p.cases.end());
    merged.plots.insert(merged.plots.end(), p.plots.begin(), p.plots.end());
    merged.datasets.insert(merged.datasets.end(), p.datasets.begin(), p.datasets.end());
    merged.markdown += "## " + p.suite + "\n\n" + p.markdown + "\n\n";
  }
  return merged;
}

namespace {

std::string utcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buffer;
}

std::string cell(std::string s) {
  for (std::size_t at = s.find('|'); at != std::string::npos; at = s.find('|', at + 2))
    s.replace(at, 1, "\\|");
  return s;
}

std::string metricsText(const CaseResult& c) {
  std::string s;
  std::size_t shown = 0;
  for (const auto& [k, v] : c.metrics) {
    if (shown++ == 6) {
      s += fmt::format(", … ({} more)", c.metrics.size() - 6);
      break;
    }
    s += (s.empty() ? "" : ", ") + k + " = " + formatNumber(v);
  }
  return s;
}

std::string escapeHtml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

// The page written when report_html.py cannot run: the reason and report.md as preformatted text.
std::string fallbackHtml(const std::string& markdown, const std::string& title, const std::string& reason) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + escapeHtml(title) +
         "</title></head><body>\n<p><strong>report.html was not rendered</strong>: " + escapeHtml(reason) +
         ". report.md holds the same report; its text follows.</p>\n<pre>" + escapeHtml(markdown) +
         "</pre>\n</body></html>\n";
}

} // namespace

std::string reportMarkdown(const SuiteResult& r, const ReportOptions& o) {
  std::size_t passed = 0, failed = 0, informational = 0;
  for (const auto& c : r.cases)
    (c.pass ? (*c.pass ? passed : failed) : informational)++;
  std::string md = fmt::format("# porebench report: suite `{}`{}\n\n", r.suite, o.quick ? " (quick)" : "");
  md += fmt::format("- porebench {} (git {}), {} thread{}, {}\n", porebenchVersion(), gitSha(), o.threads,
                    o.threads == 1 ? "" : "s", utcNow());
  if (!o.commandLine.empty())
    md += "- command: `" + o.commandLine + "`\n";
  md += fmt::format("- {} case{}: **{} pass**, **{} fail**, {} informational\n\n", r.cases.size(),
                    r.cases.size() == 1 ? "" : "s", passed, failed, informational);
  md += "## Summary\n\n"
        "| case | method | metrics | reference | source | tolerance | result | wall (s) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : r.cases) {
    md += "| " + cell(c.name) + " | " + cell(c.method) + " | " + cell(metricsText(c)) + " | " +
          (c.reference ? formatNumber(c.reference->value) : "—") + " | " +
          cell(c.reference ? c.reference->source : "—") + " | " +
          (c.tolerance ? formatNumber(*c.tolerance) : "—") + " | " +
          (c.pass ? (*c.pass ? "PASS" : "FAIL") : "info") + " | " + formatNumber(c.wall_s) + " |\n";
  }
  md += "\n" + r.markdown + "\n";
  if (!r.plots.empty()) {
    md += "## Plots\n\n";
    for (const auto& p : r.plots) {
      if (p.png.empty())
        md += "*" + p.caption + "*\n\n";
      else
        md += "![" + p.caption + "](" + p.png.generic_string() + ")\n\n" + p.caption + "\n\n";
    }
  }
  return md;
}

void writeReport(const SuiteResult& r, const ReportOptions& o) {
  fs::create_directories(o.outDir);
  writeSummary(o.outDir / "summary.json", SummaryHeader{r.suite, o.threads}, r.cases);
  writeDatasetsFile((o.outDir / "results.h5").string(), r.datasets,
                    {{"porebench_version", porebenchVersion()}, {"git_sha", gitSha()}, {"suite", r.suite}});
  const std::string md = reportMarkdown(r, o);
  writeTextAtomically(o.outDir / "report.md", md);
  const std::string title = "porebench report: " + r.suite;
  writeAtomically(o.outDir / "report.html", [&](const fs::path& tmp) {
    const std::string error = runPythonScript(
        "report_html.py", {(o.outDir / "report.md").string(), tmp.string(), title}, "python3-markdown");
    if (error.empty() && fs::exists(tmp))
      return;
    std::cerr << "warning: report.html not rendered from report.md: " << error << "\n";
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << fallbackHtml(md, title, error.empty() ? "report_html.py wrote nothing" : error);
    if (!out)
      throw std::runtime_error("cannot write " + tmp.string());
  });
}

} // namespace harness
