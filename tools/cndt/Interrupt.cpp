#include "Interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "cndt_octomap/AtomicFile.h"

namespace cndt::cli {
namespace {

// Set by the handler, which may run on any thread (eval's workers, the
// map update's): a lock-free atomic is both async-signal-safe and race-free.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");

// Prepared before any signal can come: the handler may not allocate.
char g_second_line[1024] = "cndt: second signal: stopped at once; temporary files removed\n";
size_t g_second_length = std::strlen(g_second_line);

std::string g_command = "cndt";
std::string g_outputs_note;  // "out.ot unchanged, traj.txt not created"

extern "C" void onSignal(int signal) {
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, signal)) {
    removeLiveTemporaryFiles();
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, g_second_line, g_second_length);
    ::_exit(128 + signal);
  }
}

void prepareSecondLine(const std::string& note) {
  const std::string line = g_command + ": second signal: stopped at once; temporary files removed" +
                           (note.empty() ? "" : "; " + note) + "\n";
  const size_t n = std::min(line.size(), sizeof(g_second_line) - 1);
  // Set before the work starts; two signals during this copy could print
  // a garbled line, nothing worse (the handler only writes it out).
  std::memcpy(g_second_line, line.data(), n);
  g_second_line[n] = '\0';
  g_second_length = n;
}

}  // namespace

void installInterruptHandler() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current {};
    ::sigaction(signal, nullptr, &current);
    if (signal == SIGHUP && current.sa_handler == SIG_IGN) continue;  // nohup
    struct sigaction action {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: a write interrupted by the first signal must go on, not
    // fail with EINTR and abandon an output that was about to be complete.
    action.sa_flags = SA_RESTART;
    ::sigaction(signal, &action, nullptr);
  }
}

bool interruptRequested() { return g_signal.load() != 0; }

int interruptSignal() { return g_signal.load(); }

std::string signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(signal);
  }
}

int interruptExitCode() {
  const int signal = g_signal.load();
  return 128 + (signal != 0 ? signal : SIGINT);
}

void setInterruptOutputs(const std::string& command, const std::vector<std::string>& outputs,
                         const std::string& second_signal_note) {
  g_command = "cndt " + command;
  g_outputs_note.clear();
  for (const std::string& path : outputs) {
    if (path.empty()) continue;
    std::error_code ec;
    const bool exists = std::filesystem::exists(path, ec);
    g_outputs_note += (g_outputs_note.empty() ? "" : ", ") + path + (exists ? " unchanged" : " not created");
  }
  prepareSecondLine(second_signal_note);
}

void reportInterrupted(const std::string& when, const std::string& written) {
  std::string line = g_command + ": interrupted by " + signalName(interruptSignal()) + (when.empty() ? "" : " ") +
                     when + "; ";
  if (!written.empty())
    line += written;
  else
    line += "nothing written" + (g_outputs_note.empty() ? std::string() : " (" + g_outputs_note + ")");
  std::cerr << line << std::endl;
}

void reportInterruptDuringWrite() {
  if (!interruptRequested()) return;
  std::cerr << g_command << ": " << signalName(interruptSignal())
            << " came while the outputs were being written; they were completed" << std::endl;
}

}  // namespace cndt::cli
