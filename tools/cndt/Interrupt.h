#pragma once
// Ctrl-C during a long run: the first SIGINT asks the command to stop after
// the scan in progress, without writing any output (a half-built map must
// not replace a good one); a second SIGINT ends the process at once.

namespace cndt::cli {

void installInterruptHandler();
bool interruptRequested();

}  // namespace cndt::cli
