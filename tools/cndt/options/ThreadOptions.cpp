#include "ThreadOptions.h"

#include <CLI/CLI.hpp>

#include "Console.h"
#include "NumberChecks.h"

#include <algorithm>
#include <string>
#include <thread>

namespace cndt::cli {

unsigned availableCores() { return std::max(1u, std::thread::hardware_concurrency()); }

void ThreadOptions::addTo(CLI::App& app) {
  threads_ = availableCores();
  // More threads than cores add nothing (the library's task arenas run at
  // most one thread a core); the count asked for is taken down to the cores
  // here, once, in our words, instead of TBB's own warning.
  app.add_option_function<unsigned>(
         "--threads",
         [this](const unsigned& n) {
           const unsigned cores = availableCores();
           threads_ = std::min(n, cores);
           if (n > cores)
             printWarning("--threads " + std::to_string(n) + ": this machine has " + std::to_string(cores) +
                          (cores == 1 ? " core" : " cores") + ", so " + std::to_string(cores) +
                          (cores == 1 ? " thread is" : " threads are") +
                          " used (the results do not depend on the count)");
         },
         "Threads for the map update (default: all cores, " + std::to_string(threads_) +
             " here; more than that are taken down to it); the map does not depend on it")
      ->check(wholeNumberIn(1, 4096))
      ->default_str("all cores");
}

}  // namespace cndt::cli
