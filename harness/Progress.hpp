// Progress: the progress reports on stderr (design.md).
// - Progress: one line for long runs: simulated time, steps per second and the estimated time
//   left. Silent for the first `delay` seconds of wall time, so short runs print nothing; then
//   refreshes the line at most once per second (carriage return on a terminal, a new line every
//   10 s otherwise, so logs stay readable).
// - SuiteProgress: for `porebench suite`: the suite part and case in progress, cases done of the
//   total, the elapsed time and an estimate of what is left, one line rewritten in place at most
//   once per second. Only on a terminal: when stderr is not one (CI logs, tests) it prints nothing.
//   The total and the estimate come from the summary.json a previous run of the same suite left
//   in the output folder (each case's wall time, scaled by how fast the cases done so far ran
//   against their previous times); without one the total is unknown and the estimate is the mean
//   time per finished part times the parts left. SuiteCommand installs one (SuiteProgress::Scope);
//   runComposite reports the parts; recordCost (Output.hpp) reports each finished case, and a
//   suite may call SuiteProgress::current()->caseStarted(name) before a long case.
#pragma once

#include "harness/Output.hpp"

#include <cstddef>
#include <map>
#include <string>

namespace harness {

class Progress {
public:
  Progress(std::string label, std::size_t totalSteps, double delaySeconds = 2.0);
  // Call every step or every few steps; cheap when no line is due.
  void update(std::size_t step, double simulatedTime);
  void finish(); // ends the line if one was printed

private:
  std::string label_;
  std::size_t total_;
  double delay_;
  double lastPrint_ = -1e9;
  bool printed_ = false;
  bool terminal_;
  Stopwatch clock_;
};

class SuiteProgress {
public:
  // previousWall: case name -> wall seconds of the last run (empty: none). terminal: print at all.
  SuiteProgress(std::string suite, std::map<std::string, double> previousWall, bool terminal);
  // The one installed by a Scope, or nullptr.
  static SuiteProgress* current();
  struct Scope {
    explicit Scope(SuiteProgress& p);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
  };

  void partStarted(const std::string& part, std::size_t index, std::size_t parts);
  void partDone(std::size_t casesOfPart);
  void caseStarted(const std::string& name);
  void caseDone(const std::string& name, double wallSeconds);
  void finish(); // ends the line
  bool terminal() const { return terminal_; }

  // The line as it would be printed at `elapsed` seconds (for tests).
  std::string line(double elapsed) const;
  // Estimated seconds left at `elapsed`; negative when unknown.
  double estimateLeft(double elapsed) const;

private:
  void print(bool force = false);

  std::string suite_, part_, case_;
  std::map<std::string, double> previous_;
  double previousTotal_ = 0.0, previousDone_ = 0.0, actualDone_ = 0.0;
  std::size_t partIndex_ = 0, parts_ = 0, partsDone_ = 0, casesDone_ = 0, casesInPart_ = 0;
  double partsDoneSeconds_ = 0.0;
  bool terminal_;
  bool printed_ = false;
  double lastPrint_ = -1e9;
  Stopwatch clock_;
};

// Wall seconds per case name from a summary.json (empty if the file is missing or unreadable).
std::map<std::string, double> previousCaseWall(const std::filesystem::path& summary);

} // namespace harness
