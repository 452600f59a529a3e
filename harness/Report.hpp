// Report: writes what `porebench suite NAME` leaves in its output folder, from a SuiteResult
// (harness/Suite.hpp); suites never write these files themselves.
//   DIR/summary.json  design.md schema (Output.hpp)
//   DIR/results.h5    SuiteResult::datasets, each with its `units` attribute
//   DIR/report.md     header (version, git sha, threads, date, mode), summary table of cases
//                     (reference, tolerance, pass/fail), each suite's markdown, the plots
//   DIR/report.html   report.md converted by harness/plots/report_html.py (Python-Markdown, the
//                     report step's python3 as for the plots): self-contained, PNGs embedded as
//                     base64 data URIs, inline CSS, no external resources (opens offline in any
//                     browser). Where python3 or python3-markdown is missing, a page with the
//                     reason and report.md as preformatted text, and a warning on stderr.
// All files are written atomically. Suites' markdown: # headings, | tables |, - lists, ```
// fenced code, paragraphs, `code`, **bold** (a single * is literal), ![alt](file.png) images.
#pragma once

#include "harness/Suite.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace harness {

struct ReportOptions {
  std::filesystem::path outDir;
  int threads = 1;
  bool quick = false;
  std::string commandLine; // how the report was made, shown in the header
};

void writeReport(const SuiteResult& result, const ReportOptions& options);

// Several suites' results as one (for `suite all` and `suite quick`): cases and datasets
// concatenated, each part's markdown under a "## <suite>" heading, plots kept in order.
SuiteResult mergeSuiteResults(const std::string& name, const std::vector<SuiteResult>& parts);

// The pieces, exposed for tests and for suites that want them.
std::string reportMarkdown(const SuiteResult& result, const ReportOptions& options);
std::string formatNumber(double value); // 4 significant digits, for tables

} // namespace harness
