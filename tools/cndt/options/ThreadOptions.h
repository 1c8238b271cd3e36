#pragma once
// --threads: how many threads a subcommand's map update may use. Results do
// not depend on it (the library accumulates cross-cell sums in fixed point).

namespace CLI {
class App;
}

namespace cndt::cli {

class ThreadOptions {
 public:
  void addTo(CLI::App& app);
  /// The count given, or every core of this machine.
  unsigned threads() const { return threads_; }

 private:
  unsigned threads_ = 1;
};

/// std::thread::hardware_concurrency(), at least 1.
unsigned availableCores();

}  // namespace cndt::cli
