// Interrupt: SIGINT / SIGTERM as a request to stop cleanly. installInterruptHandler() (called by
// `porebench run`, whose step loop polls interruptRequested()) makes the first signal set a flag,
// so the run stops at a step boundary, writes what it has (marked partial) and exits with
// kExitInterrupted; a second signal ends the process at once (the default action). The other
// commands do not poll and keep the default action (their outputs are atomic: a killed command
// leaves no truncated file). ignoreFileSizeSignal() (every command) ignores SIGXFSZ, so a file-size
// limit (`ulimit -f`) makes a write fail with EFBIG, reported like a full disk, instead of killing
// the process mid-file.
#pragma once

namespace harness {

constexpr int kExitInterrupted = 130; // 128 + SIGINT, the shell's convention

void installInterruptHandler();
void ignoreFileSizeSignal();
bool interruptRequested();
int interruptSignal(); // the signal that asked, 0 if none

} // namespace harness
