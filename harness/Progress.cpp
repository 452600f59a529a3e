// Progress: see Progress.hpp.
#include "harness/Progress.hpp"

#include <fmt/format.h>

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

} // namespace harness
