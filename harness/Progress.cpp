// Progress: see Progress.hpp.
#include "harness/Progress.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace harness {

Progress::Progress(std::string label, std::size_t totalSteps, double delaySeconds)
    : label_(std::move(label)), total_(totalSteps), delay_(delaySeconds),
      terminal_(isatty(STDERR_FILENO) != 0) {}

void Progress::update(std::size_t step, double simulatedTime) {
  const double wall = clock_.wallSeconds();
  if (wall < delay_ || wall - lastPrint_ < (terminal_ ? 1.0 : 10.0))
    return;
  lastPrint_ = wall;
  const double rate = static_cast<double>(step) / wall;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - std::min(step, total_)) / rate : 0.0;
  const std::string line = fmt::format("{}: t = {:.4g} s, step {}/{}, {:.3g} steps/s, ETA {:.0f} s", label_,
                                       simulatedTime, step, total_, rate, eta);
  std::fprintf(stderr, terminal_ ? "\r%s\033[K" : "%s\n", line.c_str());
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (printed_ && terminal_)
    std::fprintf(stderr, "\n");
  printed_ = false;
}

namespace {

SuiteProgress* installed = nullptr;

std::string duration(double s) {
  if (!(s >= 0.0) || !std::isfinite(s))
    return "?";
  const long t = std::lround(s);
  return t >= 60 ? fmt::format("{}m{:02d}s", t / 60, t % 60) : fmt::format("{}s", t);
}

} // namespace

SuiteProgress::SuiteProgress(std::string suite, std::map<std::string, double> previousWall, bool terminal)
    : suite_(std::move(suite)), previous_(std::move(previousWall)), terminal_(terminal) {
  for (const auto& [name, wall] : previous_)
    previousTotal_ += wall;
}

SuiteProgress* SuiteProgress::current() {
  return installed;
}

SuiteProgress::Scope::Scope(SuiteProgress& p) {
  installed = &p;
}

SuiteProgress::Scope::~Scope() {
  installed = nullptr;
}

void SuiteProgress::partStarted(const std::string& part, std::size_t index, std::size_t parts) {
  part_ = part;
  partIndex_ = index;
  parts_ = parts;
  casesInPart_ = 0;
  case_.clear();
  print(true);
}

void SuiteProgress::partDone(std::size_t casesOfPart) {
  casesDone_ += casesOfPart > casesInPart_ ? casesOfPart - casesInPart_ : 0; // those not reported one by one
  ++partsDone_;
  partsDoneSeconds_ = clock_.wallSeconds();
  casesInPart_ = 0;
  print();
}

void SuiteProgress::caseStarted(const std::string& name) {
  case_ = name;
  print();
}

void SuiteProgress::caseDone(const std::string& name, double wallSeconds) {
  ++casesDone_;
  ++casesInPart_;
  if (const auto it = previous_.find(name); it != previous_.end()) {
    previousDone_ += it->second;
    actualDone_ += wallSeconds;
  }
  case_.clear();
  print();
}

double SuiteProgress::estimateLeft(double elapsed) const {
  if (previousTotal_ > 0.0) {
    // The previous run's remaining time, scaled by this run's pace on the cases both ran.
    const double pace = previousDone_ > 0.0 && actualDone_ > 0.0 ? actualDone_ / previousDone_ : 1.0;
    const double left = std::max(0.0, previousTotal_ - previousDone_) * pace;
    return previousDone_ > 0.0 ? left : std::max(0.0, previousTotal_ - elapsed);
  }
  if (parts_ > 0 && partsDone_ > 0)
    return partsDoneSeconds_ / static_cast<double>(partsDone_) * static_cast<double>(parts_ - partsDone_);
  return -1.0;
}

std::string SuiteProgress::line(double elapsed) const {
  std::string s = "suite " + suite_;
  if (parts_ > 1)
    s += fmt::format(": {} ({}/{})", part_, partIndex_ + 1, parts_);
  if (!case_.empty())
    s += ", case " + case_;
  if (!previous_.empty())
    s += fmt::format(", {}/{} cases done", std::min(casesDone_, previous_.size()), previous_.size());
  else
    s += fmt::format(", {} cases done", casesDone_);
  s += ", " + duration(elapsed) + " elapsed";
  const double left = estimateLeft(elapsed);
  s +=
      left >= 0.0 ? ", ~" + duration(left) + " left" : ", time left unknown (no previous run in this folder)";
  return s;
}

void SuiteProgress::print(bool force) {
  if (!terminal_)
    return;
  const double now = clock_.wallSeconds();
  if (!force && now - lastPrint_ < 1.0)
    return;
  lastPrint_ = now;
  std::fprintf(stderr, "\r%s\033[K", line(now).c_str());
  std::fflush(stderr);
  printed_ = true;
}

void SuiteProgress::finish() {
  if (printed_ && terminal_)
    std::fprintf(stderr, "\n");
  printed_ = false;
}

std::map<std::string, double> previousCaseWall(const std::filesystem::path& summary) {
  std::map<std::string, double> wall;
  try {
    if (!std::filesystem::exists(summary))
      return wall;
    for (const CaseResult& c : casesFromSummary(readJsonFile(summary)))
      wall[c.name] += c.wall_s;
  } catch (const std::exception&) {
    wall.clear(); // a damaged summary gives no estimate, never an error
  }
  return wall;
}

} // namespace harness
