// Plot: see Plot.hpp.
#include "harness/Plot.hpp"

#include "harness/Output.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace harness {

namespace fs = std::filesystem;

namespace {

Json seriesToJson(const PlotSeries& s) {
  if (s.x.size() != s.y.size())
    throw std::invalid_argument("plot series \"" + s.label + "\": x and y differ in length");
  if (!s.yError.empty() && s.yError.size() != s.y.size())
    throw std::invalid_argument("plot series \"" + s.label + "\": yError and y differ in length");
  if (!s.yBand.empty() && s.yBand.size() != s.y.size())
    throw std::invalid_argument("plot series \"" + s.label + "\": yBand and y differ in length");
  Json j = Json::object();
  j["label"] = s.label;
  j["style"] = s.style;
  j["x"] = s.x;
  j["y"] = s.y;
  if (!s.yError.empty())
    j["y_error"] = s.yError;
  if (!s.yBand.empty())
    j["y_band"] = s.yBand;
  return j;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

} // namespace

Json plotSpecToJson(const PlotSpec& spec) {
  Json j = Json::object();
  j["name"] = spec.name;
  j["title"] = spec.title;
  j["x_label"] = spec.xLabel;
  j["y_label"] = spec.yLabel;
  j["log_x"] = spec.logX;
  j["log_y"] = spec.logY;
  Json series = Json::array();
  for (const auto& s : spec.series)
    series.push_back(seriesToJson(s));
  j["series"] = series;
  Json lines = Json::array();
  for (const auto& l : spec.lines) {
    Json line = Json::object();
    line["value"] = l.value;
    line["vertical"] = l.vertical;
    line["label"] = l.label;
    if (l.band > 0.0)
      line["band"] = l.band;
    lines.push_back(line);
  }
  j["lines"] = lines;
  j["highlight"] = spec.highlight ? seriesToJson(*spec.highlight) : Json();
  return j;
}

std::string pythonInterpreter() {
  if (const char* p = std::getenv("POREBENCH_PYTHON"); p && *p)
    return p;
  return "/usr/bin/python3";
}

fs::path plotScriptDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(exe.parent_path() / "plots" / "xy.py"))
    return exe.parent_path() / "plots";
  return sourceDir() / "harness" / "plots";
}

std::string runPythonScript(const std::string& script, const std::vector<std::string>& args,
                            const std::string& module) {
  const std::string python = pythonInterpreter();
  if (access(python.c_str(), X_OK) != 0)
    return "the interpreter " + python + " is missing (install python3 and " + module +
           ", or set POREBENCH_PYTHON)";
  const fs::path scriptPath = plotScriptDir() / script;
  if (!fs::exists(scriptPath))
    return "script " + scriptPath.string() + " not found";
  std::string command = shellQuote(python) + " " + shellQuote(scriptPath.string());
  for (const std::string& a : args)
    command += " " + shellQuote(a);
  command += " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe)
    return "cannot start " + python;
  std::string output;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe))
    output += buffer.data();
  const int status = pclose(pipe);
  if (status == 0)
    return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3)
    return python + " cannot import what " + module + " provides (install " + module + "): " + output;
  return fmt::format("{} {} failed (status {}): {}", python, scriptPath.string(), status, output);
}

std::string runPlotScript(const std::string& script, const fs::path& dataFile, const fs::path& png) {
  const std::string error = runPythonScript(script, {dataFile.string(), png.string()}, "python3-matplotlib");
  if (error.empty() && !fs::exists(png))
    return script + " exited without writing " + png.string();
  return error;
}

Plot makePlot(const PlotSpec& spec, const fs::path& outDir) {
  if (spec.name.empty() ||
      spec.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") !=
          std::string::npos)
    throw std::invalid_argument("plot name \"" + spec.name + "\" must be letters, digits, '-' or '_'");
  const Json data = plotSpecToJson(spec);
  fs::create_directories(outDir / "plot-data");
  const fs::path dataFile = outDir / "plot-data" / (spec.name + ".json");
  writeTextAtomically(dataFile, data.dump(1) + "\n");
  const fs::path png = outDir / (spec.name + ".png");
  const std::string error = runPlotScript("xy.py", dataFile, png);
  if (!error.empty()) {
    std::cerr << "warning: plot " << spec.name << " not drawn: " << error << "\n";
    return Plot{{},
                "Plot \"" + spec.title + "\" was not drawn: " + error + " (data: plot-data/" + spec.name +
                    ".json)",
                "plot-data/" + spec.name + ".json",
                spec.headline};
  }
  return Plot{spec.name + ".png", spec.caption, "plot-data/" + spec.name + ".json", spec.headline};
}

} // namespace harness
