#pragma once
// SIGINT (Ctrl-C), SIGTERM and SIGHUP during a long run. The first signal
// asks the command to stop: it abandons the step in progress, removes its
// temporary files, writes nothing (a half-built map must not replace a good
// one), prints one line saying so and exits with 128 + the signal's number
// (130, 143, 129). A signal that arrives once the outputs are being written
// lets them complete (they are renamed into place one after the other) and
// the command ends normally. A second signal ends the process at once, from
// the handler: it removes the temporary files being written (async-signal-
// safe, cndt::removeLiveTemporaryFiles) and exits with 128 + its number.
// A SIGHUP that was ignored when the command started (nohup) stays ignored.

#include <string>
#include <vector>

namespace cndt::cli {

/// Installs the handler; harmless to call again.
void installInterruptHandler();
/// Whether a signal asked the command to stop.
bool interruptRequested();
/// SIGINT, SIGTERM or SIGHUP, as received first; 0 if none.
int interruptSignal();
/// "SIGINT", "SIGTERM", "SIGHUP".
std::string signalName(int signal);
/// 128 + the signal's number; 130 (SIGINT's) if none came.
int interruptExitCode();

/// The command's name and the files (or folders) it may write, recorded
/// before any work so that the line can say which existed and so were left
/// unchanged. `second_signal_note` is added to the line a second signal
/// prints (what it leaves behind, if anything).
void setInterruptOutputs(const std::string& command, const std::vector<std::string>& outputs,
                         const std::string& second_signal_note = "");

/// The one line of an interrupted run, on stderr:
///   cndt map: interrupted by SIGTERM after 37 of 120 scans; nothing written (out.ot unchanged)
/// `when` is "after 37 of 120 scans" or the like; `written` overrides
/// "nothing written (...)" for a command that keeps what it wrote so far.
void reportInterrupted(const std::string& when, const std::string& written = "");

/// When a signal came while the outputs were being written: one line saying
/// they were completed. A no-op if no signal came.
void reportInterruptDuringWrite();

}  // namespace cndt::cli
