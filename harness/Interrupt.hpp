// Interrupt: SIGINT / SIGTERM as a request to stop cleanly. installInterruptHandler() makes the first
// signal set a flag that long loops poll (interruptRequested()) so the command can stop at a step
// boundary, write what it has (marked partial) and exit with kExitInterrupted; a second signal
// ends the process at once (the default action), for a loop that does not poll. It also ignores
// SIGXFSZ, so a file-size limit (`ulimit -f`) makes a write fail with EFBIG, reported like a full
// disk, instead of killing the process mid-file.
#pragma once

namespace harness {

constexpr int kExitInterrupted = 130; // 128 + SIGINT, the shell's convention

void installInterruptHandler();
bool interruptRequested();
int interruptSignal(); // the signal that asked, 0 if none

} // namespace harness
