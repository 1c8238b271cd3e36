#pragma once
// Subcommands of `cndt eval` that live in their own files: each adds itself
// to the eval app and returns the runner to call when it was parsed.

#include "Command.h"

namespace CLI {
class App;
}

namespace cndt::cli {

/// `cndt eval benchmark --gt gt_cloud.pcd OUTPUT.pcd...`: the DynamicMap
/// Benchmark's scoring of output clouds. Returns a runner that returns -1
/// when the subcommand was not the one parsed.
CommandRunner addBenchmarkSubcommand(CLI::App& eval);

}  // namespace cndt::cli
