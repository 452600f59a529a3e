// Interrupt: see Interrupt.hpp. The handler only stores to a sig_atomic_t and resets the
// disposition to the default (both async-signal-safe, POSIX sigaction(2)).
#include "harness/Interrupt.hpp"

#include <csignal>

namespace harness {

namespace {

volatile std::sig_atomic_t requested = 0;

extern "C" void onSignal(int signal) {
  requested = signal;
  std::signal(signal, SIG_DFL); // a second one ends the process
}

} // namespace

void installInterruptHandler() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void ignoreFileSizeSignal() {
  std::signal(SIGXFSZ, SIG_IGN);
}

bool interruptRequested() {
  return requested != 0;
}

int interruptSignal() {
  return requested;
}

} // namespace harness
