// cndt eval benchmark --gt gt_cloud.pcd OUTPUT.pcd...: output clouds of any
// method scored against a DynamicMap-layout ground truth by the benchmark's
// rule (an output point within 5 cm keeps a ground-truth point).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "Console.h"
#include "Interrupt.h"
#include "EvalSubcommands.h"
#include "OutputPath.h"
#include "ScoreReport.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/eval/BenchmarkScore.h"
#include "cndt_octomap/io/PointCloudPcd.h"
#include "options/ThreadOptions.h"

namespace cndt::cli {
namespace {

struct BenchmarkArguments {
  std::string gt;
  std::vector<std::string> outputs;
  double radius_m = 0.05;
  std::string csv;
  bool per_object = false;
  ThreadOptions threads;
};

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", 100.0 * share);
  return text;
}

int runBenchmark(const BenchmarkArguments& a) {
  installInterruptHandler();
  setInterruptOutputs("eval benchmark", {a.csv});
  if (!a.csv.empty()) {
    if (extensionOf(a.csv) != ".csv") throw UsageError("--csv " + a.csv + ": the file name must end in .csv");
    checkOutputWritable(a.csv);
  }
  const eval::GroundTruthCloud gt = eval::readGroundTruthPcd(a.gt);
  size_t dynamic = 0;
  for (uint8_t d : gt.dynamic) dynamic += d;
  std::vector<eval::BenchmarkScore> scores;
  for (const std::string& path : a.outputs) {
    const io::PointCloudData output = io::readPointCloudPcd(path);
    scores.push_back(eval::scoreOutputCloud(gt, output.points, a.radius_m, a.threads.threads()));
  }

  std::ostream& out = std::cout;
  out << "| output | output points | SA % | DA % | AA % | static kept | dynamic removed |\n"
         "|---|---:|---:|---:|---:|---:|---:|\n";
  std::ostringstream csv;
  csv << "output,output_points,static_points,static_kept,dynamic_points,dynamic_removed,sa,da,aa\n";
  for (size_t i = 0; i < scores.size(); ++i) {
    const auto& c = scores[i].counts;
    out << "| " << a.outputs[i] << " | " << scores[i].output_points << " | " << percent(c.staticAccuracy()) << " | "
        << percent(c.dynamicAccuracy()) << " | " << percent(c.associatedAccuracy()) << " | " << c.static_kept << " / "
        << c.static_points << " | " << c.dynamic_removed << " / " << c.dynamic_points << " |\n";
    csv << a.outputs[i] << ',' << scores[i].output_points << ',' << c.static_points << ',' << c.static_kept << ','
        << c.dynamic_points << ',' << c.dynamic_removed << ',' << c.staticAccuracy() << ',' << c.dynamicAccuracy()
        << ',' << c.associatedAccuracy() << '\n';
  }
  out << "\nRule (DynamicMap Benchmark): a point of " << a.gt << " (" << gt.size() << " points, " << dynamic
      << " dynamic) is kept when an output point lies within " << formatNumber(100.0 * a.radius_m)
      << " cm of it. SA = kept static / static, DA = removed dynamic / dynamic, AA = sqrt(SA * DA).\n";
  if (a.per_object) {
    if (gt.labels.empty())
      printWarning(a.gt + ": has no label field, so there are no per-object figures");
    else {
      const auto names = trackNamesIn(std::filesystem::path(a.gt).parent_path().string());
      out << "\n| output | dynamic object | points | removed % |\n|---|---|---:|---:|\n";
      for (size_t i = 0; i < scores.size(); ++i)
        for (const auto& o : scores[i].objects)
          out << "| " << a.outputs[i] << " | " << dynamicObjectName(o.label, names) << " | " << o.points << " | "
              << percent(o.removedShare()) << " |\n";
    }
  }
  out.flush();
  if (interruptRequested()) {
    reportInterrupted("after scoring, before writing", a.csv.empty() ? "nothing written (no --csv)" : "");
    return kExitInterrupted;
  }
  if (!a.csv.empty()) writeFileAtomically(a.csv, [&](std::ostream& os) { os << csv.str(); });
  reportInterruptDuringWrite();
  return kExitOk;
}

}  // namespace

CommandRunner addBenchmarkSubcommand(CLI::App& eval) {
  auto a = std::make_shared<BenchmarkArguments>();
  CLI::App* app = eval.add_subcommand(
      "benchmark", "Score output clouds against a DynamicMap-layout gt_cloud.pcd by the benchmark's 5 cm rule");
  app->add_option("--gt", a->gt, "The ground truth: x y z intensity [label], intensity 1 = dynamic, 0 = static")
      ->required()
      ->type_name("GT_CLOUD.pcd");
  app->add_option("OUTPUT", a->outputs,
                  "Cleaned clouds to score (world frame), e.g. cndt_output.pcd from `cndt clean` and "
                  "dufomap_output.pcd; one row each")
      ->required()
      ->type_name("OUTPUT.pcd");
  app->add_option("--radius", a->radius_m, "A ground-truth point is kept when an output point lies within this (m)")
      ->check(CLI::Range(1e-6, 100.0))
      ->capture_default_str();
  app->add_option("--csv", a->csv, "Also write one row per output here")->type_name("FILE.csv");
  app->add_flag("--per-object", a->per_object,
                "Also print the removal of each dynamic object (needs a label field; names from tracks.csv beside "
                "the ground truth, which `cndt convert` copies there)");
  a->threads.addTo(*app);
  app->footer(
      "Example (the DynamicMap layout of a sequence, cleaned by cndt and by DUFOMap):\n"
      "  cndt convert kitti-raw-0005/sequences/00 -o raw && cndt clean raw -o raw/cndt_output.pcd\n"
      "  dufomap_run raw config.toml\n"
      "  cndt eval benchmark --gt raw/gt_cloud.pcd raw/cndt_output.pcd raw/dufomap_output.pcd");
  return [a, app]() -> int { return app->parsed() ? runBenchmark(*a) : -1; };
}

}  // namespace cndt::cli
