#pragma once
// SIGINT and SIGTERM ask a running program to stop after the frame in hand, so that it writes
// only complete rows, finishes its output files and exits with 128 + the signal's number (the
// console closes its window as Quit would). A second signal ends the process at once (the
// default action comes back after the first).
namespace docksight::core {

void installStopSignals();
bool stopRequested();
// 128 + the signal that asked to stop (130 for SIGINT, 143 for SIGTERM); 0 when none did.
int stopExitCode();

}  // namespace docksight::core
