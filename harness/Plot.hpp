// Plot: PNG plots for reports, drawn by matplotlib (Agg) in a separate /usr/bin/python3 process
// so the C++ side needs no plotting library. makePlot() writes the data and styling of a plot as
// JSON next to the PNG (outDir/plot-data/<name>.json, kept so a plot can be redrawn or replotted
// by hand) and runs harness/plots/xy.py on it. Suites with special plots write their own data
// file and call runPlotScript("<name>.py", ...).
//
// Scripts (these and the report's report_html.py) are found in <porebench binary dir>/plots (CMake
// copies them there) or else in the source tree (POREBENCH_SOURCE_DIR/harness/plots). The interpreter is
// /usr/bin/python3 unless POREBENCH_PYTHON names another. When python or matplotlib is missing, or the script
// fails, the plot is not drawn: the returned Plot has an empty png and its caption says why (the report shows
// that text instead of the image) and a warning goes to stderr; nothing crashes.
#pragma once

#include "harness/Json.hpp"
#include "harness/Suite.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace harness {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> yError; // optional error bars (same size as y)
  std::string style = "line"; // "line", "scatter", "linepoints", "step", "dashed"
  // Optional tolerance band of a reference curve: half-width at each point (same size as y, same
  // units), drawn shaded in the series' colour.
  std::vector<double> yBand;
};

// A horizontal or vertical reference line (a target, a tolerance band edge, a limit).
struct PlotLine {
  double value = 0.0;
  bool vertical = false;
  std::string label;
  double band = 0.0; // half-width of a shaded tolerance band around value (same units); 0: none
};

struct PlotSpec {
  std::string name; // file stem: <outDir>/<name>.png; letters, digits, '-', '_'
  std::string title;
  std::string xLabel, yLabel; // with units, e.g. "time (s)"
  bool logX = false, logY = false;
  std::vector<PlotSeries> series;
  std::vector<PlotLine> lines;
  std::string caption; // shown under the plot in the report
  // Extra points drawn with a distinct marker and annotated (e.g. a Pareto front); optional.
  std::optional<PlotSeries> highlight;
  bool headline = false; // Plot::headline: shown on the report's first screen
};

Json plotSpecToJson(const PlotSpec& spec);

// Style (harness/plots/xy.py): every series, highlight and line gets its own colour and dash
// pattern from one cycle, so no two share a colour; a line with a band is drawn with its shaded
// tolerance band. Draws `spec` into outDir/<name>.png. Never throws for a missing python/matplotlib (see
// above); throws std::invalid_argument for a malformed spec (bad name, x/y sizes differ).
Plot makePlot(const PlotSpec& spec, const std::filesystem::path& outDir);

// Runs `<python> <scripts>/<script> ARGS...`; returns "" on success, otherwise the reason
// (interpreter missing, the script's exit status 3: `module`, the Debian package it imports, is
// missing; any other failure: the script's output).
std::string runPythonScript(const std::string& script, const std::vector<std::string>& args,
                            const std::string& module);
// runPythonScript(script, {dataFile, png}, "python3-matplotlib"), and the PNG must exist after it.
std::string runPlotScript(const std::string& script, const std::filesystem::path& dataFile,
                          const std::filesystem::path& png);

std::filesystem::path plotScriptDir();
std::string pythonInterpreter();

} // namespace harness
