#include "ThreadOptions.h"

#include <CLI/CLI.hpp>

#include "NumberChecks.h"

#include <algorithm>
#include <thread>

namespace cndt::cli {

unsigned availableCores() { return std::max(1u, std::thread::hardware_concurrency()); }

void ThreadOptions::addTo(CLI::App& app) {
  threads_ = availableCores();
  app.add_option("--threads", threads_,
                 "Threads for the map update (default: all cores, " + std::to_string(threads_) +
                     " here); the map does not depend on it")
      ->check(wholeNumberIn(1, 4096))
      ->default_str("all cores");
}

}  // namespace cndt::cli
