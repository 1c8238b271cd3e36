// cndt eval dynamic|lifelong: the paper's experiments on logged sequences.
// Each run builds one map variant of one input exactly as `cndt map` would
// and measures it (cndt_octomap_eval); runs go to --jobs workers, results
// come back as one Markdown table on stdout (mean +- sd over the inputs)
// and CSV files for plots.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "Command.h"
#include "Console.h"
#include "EvalSubcommands.h"
#include "Interrupt.h"
#include "OutputPath.h"
#include "Progress.h"
#include "ScoreReport.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/eval/Experiments.h"
#include "cndt_octomap/eval/Spread.h"
#include "cndt_octomap/io/Scan.h"
#include "options/ClusteringOptions.h"
#include "options/NumberChecks.h"
#include "options/ScoringOptions.h"
#include "options/SensorModelOptions.h"
#include "options/ThreadOptions.h"

namespace cndt::cli {
namespace {

// ---- arguments shared by the experiments -----------------------------------------

struct CommonArguments {
  std::vector<std::string> variants{"octomap", "ndt-om", "c-ndt-om"};
  double resolution_m = 0.6;
  std::string frames;
  std::string pose = "source";
  bool partial_sequence = false;
  unsigned jobs = 1;
  bool quiet = false;
  std::string csv;
  SensorModelOptions sensor;
  ClusteringOptions clustering;
  ThreadOptions threads;
};

struct DynamicArguments {
  CommonArguments common;
  std::vector<std::string> inputs;
  bool no_accuracy = false;
  ScoringOptions scoring;
};

struct LifelongArguments {
  CommonArguments common;
  std::vector<std::string> datasets;
  std::string before = "00", after = "01";
  double box_margin_m = -1.0;
  size_t min_rays_seen = 10;
  double damaged_fraction = 0.5;
  bool per_object = false;
};

// A stop request (Ctrl-C, or another run failed): thrown from the progress
// callback so a run ends after its current scan.
struct Stopped {};

std::string variantHelp() {
  std::string mods;
  for (const auto& m : eval::mapVariantModifiers()) mods += (mods.empty() ? "" : ", ") + m;
  return "Map variants to compare, comma-separated: MODE[+MODIFIER...], MODE octomap, ndt-om or c-ndt-om; "
         "modifiers " +
         mods +
         " (e.g. c-ndt-om+pearson, ndt-om+eta=0.5). Each starts from the sensor-model and clustering "
         "options below";
}

void addCommonOptions(CLI::App& app, CommonArguments& a) {
  app.add_option("--variants", a.variants, variantHelp())->delimiter(',')->type_name("SPEC,...")->capture_default_str();
  app.add_option("-r,--resolution", a.resolution_m, "Edge of the finest cell (m)")
      ->check(positiveNumber())
      ->capture_default_str();
  app.add_option("--frames", a.frames,
                 "Scans of each sequence: 0-based positions FIRST to LAST inclusive (clipped to the "
                 "sequence), every STEP-th (default: all)")
      ->type_name("FIRST:LAST[:STEP]");
  app.add_option("--pose", a.pose,
                 "Where scan poses come from: source (poses.txt with calib.txt, ...) or identity (every scan in "
                 "its own sensor frame, for a sequence without poses.txt)")
      ->check(CLI::IsMember({"source", "identity"}))
      ->capture_default_str();
  app.add_flag("--partial-sequence", a.partial_sequence,
               "Open KITTI sequences as partial sequences: velodyne/ holds only the first scans, and poses.txt may "
               "have more lines than there are scans");
  app.add_option("--jobs", a.jobs,
                 "Runs (input x variant) at a time; each holds its own map in memory (default 1)")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  a.threads.addTo(app);
  app.add_option("--csv", a.csv, "Write the per-run results here (CSV; more files beside it, see below)")
      ->type_name("FILE.csv");
  app.add_flag("-q,--quiet", a.quiet, "No progress output (the table still goes to stdout)");
  a.sensor.addTo(app, false);  // eval builds every map anew: no --update
  a.clustering.addTo(app, false);
}

eval::ScanSelection parseFrames(const std::string& text) {
  eval::ScanSelection s;
  if (text.empty()) return s;
  const std::vector<std::string> parts = CLI::detail::split(text, ':');
  long long v[3] = {0, 0, 1};
  bool ok = parts.size() == 2 || parts.size() == 3;
  for (size_t i = 0; ok && i < parts.size(); ++i) ok = CLI::detail::lexical_cast(parts[i], v[i]);
  if (!ok || v[0] < 0 || v[1] < v[0] || v[2] < 1)
    throw UsageError("--frames " + text + ": expected FIRST:LAST[:STEP] with 0 <= FIRST <= LAST and STEP >= 1");
  s.first = static_cast<size_t>(v[0]);
  s.last = static_cast<size_t>(v[1]);
  s.step = static_cast<size_t>(v[2]);
  return s;
}

std::vector<eval::MapVariant> parseVariants(const CommonArguments& a) {
  eval::MapVariant base;
  base.sensor_model = a.sensor.apply(NdtSensorModel::kitti());
  base.clustering = a.clustering.apply(ClusteringSettings{});
  std::vector<eval::MapVariant> out;
  for (const std::string& spec : a.variants) {
    try {
      out.push_back(eval::parseMapVariant(spec, base));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--variants: ") + e.what());
    }
  }
  if (out.empty()) throw UsageError("--variants: no variant given");
  return out;
}

eval::RunSettings runSettings(const CommonArguments& a) {
  eval::RunSettings s;
  s.resolution_m = a.resolution_m;
  s.threads = a.threads.threads();
  s.scans = parseFrames(a.frames);
  s.identity_pose = a.pose == "identity";
  s.partial_sequence = a.partial_sequence;
  return s;
}

// ---- running ----------------------------------------------------------------------

// Runs task(i, progress) for i < count on `jobs` workers, with one progress
// bar over `total_scans`. Rethrows the first failure once all workers stopped.
void runTasks(size_t count, unsigned jobs, size_t total_scans, bool quiet, const std::string& label,
              const std::function<void(size_t, const eval::ScanCallback&)>& task) {
  installInterruptHandler();
  ScanProgress progress(total_scans, ScanProgress::styleFor(quiet), label);
  std::mutex mutex;
  size_t done = 0;
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  auto worker = [&] {
    for (;;) {
      const size_t i = next++;
      if (i >= count || stop) return;
      size_t mine = 0;
      const eval::ScanCallback callback = [&](size_t d) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          done += d - mine;
          progress.update(done);
        }
        mine = d;
        if (stop || interruptRequested()) throw Stopped{};
      };
      try {
        task(i, callback);
      } catch (const Stopped&) {
        stop = true;
        return;
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
        return;
      }
    }
  };
  std::vector<std::thread> workers;
  const unsigned n = static_cast<unsigned>(std::min<size_t>(std::max(1u, jobs), count));
  for (unsigned w = 1; w < n; ++w) workers.emplace_back(worker);
  worker();
  for (auto& w : workers) w.join();
  progress.finish();
  if (failure) std::rethrow_exception(failure);
  if (stop) throw Stopped{};
}

size_t countScans(const std::string& path, const eval::RunSettings& settings) {
  io::SourceOptions options;
  if (settings.identity_pose) options.pose = io::SourceOptions::Pose::Identity;
  options.partial_sequence = settings.partial_sequence;
  const auto source = io::openScanSource(path, options);
  const eval::ScanSelection& selection = settings.scans;
  if (!source->hasLabels())
    throw InputError(path, "has no labels: the evaluation needs SemanticKITTI labels (labels/*.label)");
  try {
    return selection.positions(source->size()).size();
  } catch (const std::invalid_argument& e) {
    throw InputError(path, e.what());
  }
}

// ---- formatting -----------------------------------------------------------------

std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

// "12.34 ± 0.56" over several runs, "12.34" for one.
std::string meanSd(const eval::Spread& s, int digits) {
  if (s.n == 0) return "-";
  if (s.n == 1) return fixed(s.mean, digits);
  return fixed(s.mean, digits) + " ± " + fixed(s.sd, digits);
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// Columns that say what a variant is, for the CSV files.
const char* kVariantColumns = "variant,mode,eta,membership_test,share_decisive_only,keep_ghosts,eject_new_occupant,instance_aware";
std::string variantColumns(const eval::MapVariant& v) {
  const bool ndt = v.mode != UpdateMode::OctoMap;
  const bool clustered = v.mode == UpdateMode::ClusteredNdtOm && v.clustering.enabled;
  const auto flag = [](bool b) { return b ? "1" : "0"; };
  std::ostringstream s;
  s << csvField(v.name) << ',' << toString(v.mode) << ',' << (ndt ? num(v.sensor_model.eta) : "") << ',';
  if (clustered)
    s << toString(v.clustering.membership_test) << ',' << flag(v.clustering.share_decisive_only) << ','
      << flag(v.clustering.keep_ghosts) << ',' << flag(v.clustering.eject_new_occupant) << ','
      << flag(v.clustering.instance_aware);
  else
    s << ",,,,";
  return s.str();
}

// <stem><suffix> beside `csv`: results.csv -> results-curve.csv.
std::string sibling(const std::string& csv, const std::string& suffix) {
  const std::filesystem::path p(csv);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

void writeText(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

void checkCsvOutputs(const std::string& csv, const std::vector<std::string>& suffixes) {
  if (csv.empty()) return;
  if (extensionOf(csv) != ".csv") throw UsageError("--csv " + csv + ": the file name must end in .csv");
  checkOutputWritable(csv);
  for (const auto& s : suffixes) checkOutputWritable(sibling(csv, s));
}

// ---- cndt eval dynamic ------------------------------------------------------------

// Under the table: what was scored and how, and the per-object rows.
void printScoringNotes(std::ostream& out, const DynamicArguments& a, const eval::RunSettings& settings,
                       const std::vector<eval::DynamicRun>& results) {
  out << "\n" << a.scoring.describe(settings.scoring) << "\n";
  const size_t per_input = results.size() / std::max<size_t>(1, a.inputs.size());
  for (size_t in = 0; in < a.inputs.size(); ++in)
    if (!results[in * per_input].mask_folder.empty())
      out << "Masks of " << a.inputs[in] << ": " << results[in * per_input].mask_folder << "\n";
  if (a.scoring.perObject()) printObjectTable(out, a.inputs, parseVariants(a.common), results);
}

// The CSV files of a run, for the interruption line.
std::vector<std::string> csvOutputs(const std::string& csv, const std::vector<std::string>& suffixes) {
  if (csv.empty()) return {};
  std::vector<std::string> paths = {csv};
  for (const auto& s : suffixes) paths.push_back(sibling(csv, s));
  return paths;
}

// Once the tables are made, before the first CSV is written: the last
// moment at which a signal still leaves every output as it was.
bool stoppedBeforeWriting(const std::string& csv) {
  if (!interruptRequested()) return false;
  reportInterrupted("after every run, before writing", csv.empty() ? "nothing written (no --csv)" : "");
  return true;
}

int runDynamic(const DynamicArguments& a) {
  const std::vector<std::string> suffixes = {"-summary.csv", "-objects.csv"};
  installInterruptHandler();
  setInterruptOutputs("eval dynamic", csvOutputs(a.common.csv, suffixes));
  checkCsvOutputs(a.common.csv, suffixes);
  const std::vector<eval::MapVariant> variants = parseVariants(a.common);
  eval::RunSettings settings = runSettings(a.common);
  settings.accuracy = !a.no_accuracy;
  settings.scoring = a.scoring.settings();
  const std::vector<ScoreColumn> score_columns = scoreColumns(settings.scoring.benchmark_rule);
  std::vector<size_t> scans;
  for (const auto& in : a.inputs) scans.push_back(countScans(in, settings));

  const size_t runs = a.inputs.size() * variants.size();
  std::vector<eval::DynamicRun> results(runs);
  size_t total = 0;
  for (size_t i = 0; i < runs; ++i) total += scans[i / variants.size()] * (settings.accuracy ? 2 : 1);
  if (!a.common.quiet)
    std::cerr << "cndt eval dynamic: " << a.inputs.size() << (a.inputs.size() == 1 ? " input" : " inputs") << " x "
              << variants.size() << " variants, " << a.common.jobs << " at a time\n";
  try {
    runTasks(runs, a.common.jobs, total, a.common.quiet, "eval", [&](size_t i, const eval::ScanCallback& cb) {
      results[i] = eval::runDynamicEvaluation(a.inputs[i / variants.size()], variants[i % variants.size()],
                                              settings, cb);
    });
  } catch (const Stopped&) {
    reportInterrupted("during the runs", a.common.csv.empty() ? "nothing written (no --csv)" : "");
    return kExitInterrupted;
  }

  // Per run (CSV) and per variant over the inputs (table, summary CSV).
  std::ostringstream rows, summary;
  rows << "input," << kVariantColumns
       << ",scans,occupied_cells,dynamic_cells,density,static_points,static_kept,dynamic_points,dynamic_removed,"
          "sa,da,aa,map_seconds,eval_seconds,"
       << scoreCountsCsvHeader() << "\n";
  for (size_t i = 0; i < runs; ++i) {
    const auto& r = results[i];
    const auto& v = variants[i % variants.size()];
    rows << csvField(a.inputs[i / variants.size()]) << ',' << variantColumns(v) << ',' << r.scans << ','
         << r.density.occupied_cells << ',' << r.density.dynamic_cells << ',' << num(r.density.density()) << ',';
    if (r.accuracy_measured)
      rows << r.accuracy.static_points << ',' << r.accuracy.static_kept << ',' << r.accuracy.dynamic_points << ','
           << r.accuracy.dynamic_removed << ',' << num(r.accuracy.staticAccuracy()) << ','
           << num(r.accuracy.dynamicAccuracy()) << ',' << num(r.accuracy.associatedAccuracy()) << ',';
    else
      rows << ",,,,,,,";
    rows << num(r.map_seconds) << ',' << num(r.eval_seconds) << ',' << scoreCountsCsv(r) << '\n';
  }
  summary << "variant,runs,density_mean,density_sd,density_min,density_max,dynamic_cells_mean,sa_mean,sa_sd,"
             "da_mean,da_sd,aa_mean,aa_sd";
  for (const auto& c : score_columns)
    if (c.csv != "sa" && c.csv != "da" && c.csv != "aa") summary << ',' << c.csv << "_mean," << c.csv << "_sd";
  summary << '\n';
  std::ostream& out = std::cout;
  out << "| variant | runs | scans | occupied cells | dynamic cells | density (cells/scan) |";
  if (settings.accuracy)
    for (const auto& c : score_columns) out << ' ' << c.header << " |";
  out << "\n|---|---:|---:|---:|---:|---:|";
  if (settings.accuracy)
    for (size_t c = 0; c < score_columns.size(); ++c) out << "---:|";
  out << "\n";
  for (size_t v = 0; v < variants.size(); ++v) {
    std::vector<double> density, dyn, occ, sa, da, aa, nscans;
    for (size_t in = 0; in < a.inputs.size(); ++in) {
      const auto& r = results[in * variants.size() + v];
      density.push_back(r.density.density());
      dyn.push_back(static_cast<double>(r.density.dynamic_cells));
      occ.push_back(static_cast<double>(r.density.occupied_cells));
      nscans.push_back(static_cast<double>(r.scans));
      sa.push_back(100.0 * r.accuracy.staticAccuracy());
      da.push_back(100.0 * r.accuracy.dynamicAccuracy());
      aa.push_back(100.0 * r.accuracy.associatedAccuracy());
    }
    const auto sd = eval::spreadOf(density), sdyn = eval::spreadOf(dyn), ssa = eval::spreadOf(sa),
               sda = eval::spreadOf(da), saa = eval::spreadOf(aa);
    out << "| " << variants[v].name << " | " << a.inputs.size() << " | " << meanSd(eval::spreadOf(nscans), 0)
        << " | " << meanSd(eval::spreadOf(occ), 0) << " | " << meanSd(sdyn, 0) << " | " << meanSd(sd, 3) << " |";
    std::vector<eval::Spread> score_spreads;
    for (const auto& c : score_columns) {
      std::vector<double> values;
      for (size_t in = 0; in < a.inputs.size(); ++in) values.push_back(c.value(results[in * variants.size() + v]));
      score_spreads.push_back(eval::spreadOf(values));
      if (settings.accuracy) out << ' ' << meanSd(score_spreads.back(), c.digits) << " |";
    }
    out << "\n";
    summary << csvField(variants[v].name) << ',' << a.inputs.size() << ',' << num(sd.mean) << ',' << num(sd.sd)
            << ',' << num(sd.min) << ',' << num(sd.max) << ',' << num(sdyn.mean) << ',';
    if (settings.accuracy)
      summary << num(ssa.mean) << ',' << num(ssa.sd) << ',' << num(sda.mean) << ',' << num(sda.sd) << ','
              << num(saa.mean) << ',' << num(saa.sd);
    else
      summary << ",,,,,";
    for (size_t c = 0; c < score_columns.size(); ++c) {
      const std::string& name = score_columns[c].csv;
      if (name == "sa" || name == "da" || name == "aa") continue;
      if (settings.accuracy)
        summary << ',' << num(score_spreads[c].mean) << ',' << num(score_spreads[c].sd);
      else
        summary << ",,";
    }
    summary << '\n';
  }
  if (a.inputs.size() > 1) out << "\nmean ± sd over " << a.inputs.size() << " inputs\n";
  if (settings.accuracy) printScoringNotes(out, a, settings, results);
  out.flush();
  if (stoppedBeforeWriting(a.common.csv)) return kExitInterrupted;
  if (!a.common.csv.empty()) {
    writeText(a.common.csv, rows.str());
    writeText(sibling(a.common.csv, "-summary.csv"), summary.str());
    if (settings.accuracy) writeText(sibling(a.common.csv, "-objects.csv"), objectCsv(a.inputs, variants, results));
  }
  reportInterruptDuringWrite();
  return kExitOk;
}

// ---- cndt eval lifelong -----------------------------------------------------------

// DATASET/sequences/NN, or DATASET/NN when DATASET is the sequences folder.
std::string sequenceIn(const std::string& dataset, const std::string& sequence) {
  const std::filesystem::path root(dataset);
  if (std::filesystem::is_directory(root / "sequences" / sequence)) return (root / "sequences" / sequence).string();
  if (std::filesystem::is_directory(root / sequence)) return (root / sequence).string();
  throw InputError(dataset, "holds neither sequences/" + sequence + " nor " + sequence +
                                " (a lifelong run needs both traversals, in one world frame)");
}

int runLifelong(const LifelongArguments& a) {
  const std::vector<std::string> suffixes = {"-summary.csv", "-curve.csv", "-curve-mean.csv", "-objects.csv",
                                             "-object-curve.csv"};
  installInterruptHandler();
  setInterruptOutputs("eval lifelong", csvOutputs(a.common.csv, suffixes));
  checkCsvOutputs(a.common.csv, suffixes);
  const std::vector<eval::MapVariant> variants = parseVariants(a.common);
  eval::RunSettings settings = runSettings(a.common);
  settings.lifelong.box_margin_m = a.box_margin_m;
  settings.lifelong.min_rays_seen = a.min_rays_seen;
  settings.lifelong.damaged_fraction = a.damaged_fraction;
  struct Pair {
    std::string before, after;
    size_t scans = 0;
  };
  std::vector<Pair> pairs;
  for (const auto& d : a.datasets) {
    Pair p{sequenceIn(d, a.before), sequenceIn(d, a.after)};
    p.scans = countScans(p.before, settings) + countScans(p.after, settings);
    pairs.push_back(p);
  }
  const size_t runs = pairs.size() * variants.size();
  std::vector<eval::LifelongRun> results(runs);
  size_t total = 0;
  for (size_t i = 0; i < runs; ++i) total += pairs[i / variants.size()].scans;
  if (!a.common.quiet)
    std::cerr << "cndt eval lifelong: " << pairs.size() << (pairs.size() == 1 ? " dataset" : " datasets") << " x "
              << variants.size() << " variants, " << a.common.jobs << " at a time\n";
  try {
    runTasks(runs, a.common.jobs, total, a.common.quiet, "eval", [&](size_t i, const eval::ScanCallback& cb) {
      const Pair& p = pairs[i / variants.size()];
      results[i] = eval::runLifelongEvaluation(p.before, p.after, variants[i % variants.size()], settings, cb);
    });
  } catch (const Stopped&) {
    reportInterrupted("during the runs", a.common.csv.empty() ? "nothing written (no --csv)" : "");
    return kExitInterrupted;
  }

  std::ostringstream rows, summary, curve, curve_mean, objects, object_curve;
  rows << "input," << kVariantColumns
       << ",scans_before,scans_after,departed_mapped,departed_seen,departed_removed,scans_to_remove_median,"
          "scans_to_remove_max,residual_initial,residual_final,staying_objects,staying_cells,false_removed_final,"
          "false_removed_max,damaged_staying,arrived_objects,arrived_cells,seconds\n";
  curve << "input,variant,scan,residual_cells,residual_fraction,departed_seen,false_removed_cells,arrived_cells\n";
  objects << "input,variant,kind,instance,class,initial_cells,first_seen_scan,removed_scan,scans_to_remove,"
             "seen_scans,final_cells,max_removed_cells\n";
  object_curve << "input,variant,instance,class,scan,since_seen,residual_cells,residual_fraction,rays\n";
  for (size_t i = 0; i < runs; ++i) {
    const auto& r = results[i];
    const auto& v = variants[i % variants.size()];
    const std::string input = csvField(a.datasets[i / variants.size()]);
    const eval::LifelongTotals t = eval::lifelongTotals(r);
    const auto tr = eval::spreadOf(t.scans_to_remove);
    rows << input << ',' << variantColumns(v) << ',' << r.scans_before << ',' << r.scans_after << ','
         << t.departed_mapped << ',' << t.departed_seen << ',' << t.departed_removed << ','
         << (tr.n ? num(tr.median) : "") << ',' << (tr.n ? num(tr.max) : "") << ',' << t.residual_initial << ','
         << t.residual_final << ',' << t.staying_objects << ',' << t.staying_cells << ',' << t.false_removed_final
         << ',' << t.false_removed_max << ',' << r.damaged_staying << ',' << r.arrived.size() << ','
         << t.arrived_cells << ',' << num(r.seconds) << '\n';
    const size_t residual0 = t.residual_initial;
    for (const auto& c : r.curve)
      curve << input << ',' << csvField(v.name) << ',' << c.scan << ',' << c.residual_cells << ','
            << num(residual0 ? static_cast<double>(c.residual_cells) / static_cast<double>(residual0) : 0.0) << ','
            << c.departed_seen << ',' << c.false_removed_cells << ',' << c.arrived_cells << '\n';
    for (const auto& d : r.departed)
      objects << input << ',' << csvField(v.name) << ",departed," << d.instance << ',' << d.class_name << ','
              << d.initial_cells << ',' << d.first_seen_scan << ',' << d.removed_scan << ',' << d.scansToRemove()
              << ',' << d.seen_scans << ',' << d.finalResidual() << ",\n";
    for (const auto& d : r.departed)
      for (size_t k = 0; k < d.residual.size(); ++k)
        object_curve << input << ',' << csvField(v.name) << ',' << d.instance << ',' << d.class_name << ',' << k << ','
                     << (d.first_seen_scan >= 0 ? std::to_string(static_cast<long>(k) - d.first_seen_scan) : "")
                     << ',' << d.residual[k] << ','
                     << num(d.initial_cells ? static_cast<double>(d.residual[k]) / static_cast<double>(d.initial_cells)
                                            : 0.0)
                     << ',' << d.rays[k] << '\n';
    for (const auto& st : r.staying)
      objects << input << ',' << csvField(v.name) << ",staying," << st.instance << ',' << st.class_name << ','
              << st.initial_cells << ",,,,," << (st.initial_cells - st.removed_cells) << ',' << st.max_removed_cells
              << '\n';
    for (const auto& ar : r.arrived)
      objects << input << ',' << csvField(v.name) << ",arrived," << ar.instance << ',' << ar.class_name << ",0,"
              << ar.first_mapped_scan << ",,,," << ar.cells << ",\n";
  }

  // Per variant: objects pooled over the inputs; cell counts mean +- sd over inputs.
  summary << "variant,runs,departed,seen,removed,scans_to_remove_median,scans_to_remove_min,scans_to_remove_max,"
             "residual_final_mean,residual_final_sd,residual_final_fraction,false_removed_mean,false_removed_sd,"
             "false_removed_max_mean,staying_cells_mean,damaged_mean,arrived_cells_mean\n";
  curve_mean << "variant,since_seen,objects,remaining_mean,remaining_min,remaining_max\n";
  std::ostream& out = std::cout;
  out << "| variant | runs | departed objects (seen) | removed | scans to remove, median [range] | residual cells "
         "at end | staying cells | falsely removed at end (max) | damaged staying objects | arrived cells |\n";
  out << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (size_t v = 0; v < variants.size(); ++v) {
    size_t departed = 0, seen = 0, removed = 0, residual0 = 0, residual1 = 0;
    std::vector<double> to_remove, residual_end, false_end, false_max, staying, damaged, arrived;
    std::map<long, std::vector<double>> remaining;  // scans since seen -> fractions left
    for (size_t in = 0; in < pairs.size(); ++in) {
      const auto& r = results[in * variants.size() + v];
      const eval::LifelongTotals t = eval::lifelongTotals(r);
      departed += t.departed_mapped;
      seen += t.departed_seen;
      removed += t.departed_removed;
      residual0 += t.residual_initial;
      residual1 += t.residual_final;
      to_remove.insert(to_remove.end(), t.scans_to_remove.begin(), t.scans_to_remove.end());
      for (const auto& d : r.departed) {
        if (d.initial_cells == 0 || d.first_seen_scan < 0) continue;
        for (long k = -1; d.first_seen_scan + k < static_cast<long>(d.residual.size()); ++k) {
          const long at = d.first_seen_scan + k;
          const double left = at < 0 ? 1.0 : static_cast<double>(d.residual[static_cast<size_t>(at)]);
          remaining[k].push_back(at < 0 ? 100.0 : 100.0 * left / static_cast<double>(d.initial_cells));
        }
      }
      residual_end.push_back(static_cast<double>(t.residual_final));
      false_end.push_back(static_cast<double>(t.false_removed_final));
      false_max.push_back(static_cast<double>(t.false_removed_max));
      staying.push_back(static_cast<double>(t.staying_cells));
      damaged.push_back(static_cast<double>(r.damaged_staying));
      arrived.push_back(static_cast<double>(t.arrived_cells));
    }
    const auto tr = eval::spreadOf(to_remove), re = eval::spreadOf(residual_end), fe = eval::spreadOf(false_end),
               fm = eval::spreadOf(false_max);
    std::string scans_text = "-";
    if (tr.n) scans_text = fixed(tr.median, tr.median == std::floor(tr.median) ? 0 : 1) + " [" + fixed(tr.min, 0) +
                           "–" + fixed(tr.max, 0) + "]";
    out << "| " << variants[v].name << " | " << pairs.size() << " | " << departed << " (" << seen << ") | "
        << removed << " | " << scans_text << " | " << meanSd(re, 1) << " | " << meanSd(eval::spreadOf(staying), 0)
        << " | " << meanSd(fe, 1) << " (" << fixed(fm.mean, 1) << ") | " << meanSd(eval::spreadOf(damaged), 1)
        << " | " << meanSd(eval::spreadOf(arrived), 1) << " |\n";
    summary << csvField(variants[v].name) << ',' << pairs.size() << ',' << departed << ',' << seen << ',' << removed
            << ',' << (tr.n ? num(tr.median) : "") << ',' << (tr.n ? num(tr.min) : "") << ','
            << (tr.n ? num(tr.max) : "") << ',' << num(re.mean) << ',' << num(re.sd) << ','
            << num(residual0 ? static_cast<double>(residual1) / static_cast<double>(residual0) : 0.0) << ','
            << num(fe.mean) << ',' << num(fe.sd) << ',' << num(fm.mean) << ',' << num(eval::spreadOf(staying).mean)
            << ',' << num(eval::spreadOf(damaged).mean) << ',' << num(eval::spreadOf(arrived).mean) << '\n';
    for (const auto& [k, fractions] : remaining) {
      const auto s = eval::spreadOf(fractions);
      curve_mean << csvField(variants[v].name) << ',' << k << ',' << s.n << ',' << num(s.mean) << ',' << num(s.min)
                 << ',' << num(s.max) << '\n';
    }
  }
  out << "\nDeparted objects pooled over " << pairs.size() << (pairs.size() == 1 ? " dataset" : " datasets")
      << " (only those mapped before the update); scans to remove count from the first scan with at least "
      << a.min_rays_seen << " rays through the object's former cells, that scan included; cell counts mean ± sd over the datasets.\n";
  if (a.per_object) {
    out << "\n| dataset | variant | departed object | cells before | first seen (scan) | removed (scan) | scans to "
           "remove | seen in scans | cells at end |\n|---|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (size_t i = 0; i < runs; ++i)
      for (const auto& d : results[i].departed)
        out << "| " << a.datasets[i / variants.size()] << " | " << variants[i % variants.size()].name << " | "
            << d.class_name << ' ' << d.instance << " | " << d.initial_cells << " | " << d.first_seen_scan << " | "
            << d.removed_scan << " | " << d.scansToRemove() << " | " << d.seen_scans << " | " << d.finalResidual()
            << " |\n";
  }
  out.flush();
  if (stoppedBeforeWriting(a.common.csv)) return kExitInterrupted;
  if (!a.common.csv.empty()) {
    writeText(a.common.csv, rows.str());
    writeText(sibling(a.common.csv, "-summary.csv"), summary.str());
    writeText(sibling(a.common.csv, "-curve.csv"), curve.str());
    writeText(sibling(a.common.csv, "-curve-mean.csv"), curve_mean.str());
    writeText(sibling(a.common.csv, "-objects.csv"), objects.str());
    writeText(sibling(a.common.csv, "-object-curve.csv"), object_curve.str());
  }
  reportInterruptDuringWrite();
  return kExitOk;
}

// ---- the command ------------------------------------------------------------------

CommandRunner setupEval(CLI::App& app) {
  app.require_subcommand(1);
  app.footer(
      "Run `cndt eval dynamic --help`, `cndt eval lifelong --help` or `cndt eval benchmark --help`. The scripts in experiments/ run every "
      "experiment of the paper on simulated data (experiments/run_all.sh) or on a SemanticKITTI sequence.");

  auto d = std::make_shared<DynamicArguments>();
  CLI::App* dyn = app.add_subcommand(
      "dynamic", "Dynamic-cell density (paper Tables I-II) and point-wise SA/DA/AA (DynamicMap Benchmark)");
  dyn->add_option("SEQUENCE", d->inputs,
                  "Labelled sequences (a SemanticKITTI sequence folder, or anything `cndt map` reads with labels); "
                  "several give mean ± sd")
      ->required()
      ->type_name("PATH");
  dyn->add_flag("--no-accuracy", d->no_accuracy, "Density only: skip the SA/DA pass (a second read of every scan)");
  addCommonOptions(*dyn, d->common);
  d->scoring.addTo(*dyn);
  dyn->footer(
      "Density: occupied cells whose majority label is a moving class (252-259) / scans. Every point of the "
      "scans is then kept or removed by the final map (as `cndt clean` does). Ground truth (the DynamicMap "
      "Benchmark's by default): the points within --score-max-range of their scan's sensor, inside the mask "
      "(SEQUENCE/fov_mask when present), every class; dynamic = 252-259, static = the rest. SA = kept static / "
      "static, DA = removed dynamic / dynamic, AA = sqrt(SA*DA), by two rules: cell (a point is kept when its own "
      "cell keeps it) and benchmark (kept when a kept point lies within --radius, 5 cm). Residual dynamic cells: "
      "occupied cells that hold dynamic ground-truth points and no static one. --csv FILE writes one row per run "
      "(input x variant), FILE-summary.csv with one row per variant and FILE-objects.csv with one row per dynamic "
      "object (instance) and run. The former definition of this command (2.5-120 m, classes 0 and 1 left out, "
      "cell rule): --score-min-range 2.5 --score-max-range 120 --ignore-classes 0,1 --rules cell.\n"
      "Example: cndt eval dynamic sim/sequences/00 --variants ndt-om,c-ndt-om --csv density.csv");

  auto l = std::make_shared<LifelongArguments>();
  CLI::App* life = app.add_subcommand(
      "lifelong", "A map of one traversal updated scan by scan with a later one: residual cells of departed "
                  "objects, scans to remove them, false removal of objects that stayed");
  life->add_option("DATASET", l->datasets,
                   "Folders holding sequences/NN (as `cndt sim` writes them) with the ground truth of the later "
                   "traversal (objects.csv, boxes.csv); several give pooled results")
      ->required()
      ->type_name("DIR");
  life->add_option("--before", l->before, "Sequence that builds the map")->capture_default_str();
  life->add_option("--after", l->after, "Sequence that updates it, scan by scan")->capture_default_str();
  life->add_option("--box-margin", l->box_margin_m,
                   "An object's cells are those within its box grown by this (m); negative: half a cell diagonal")
      ->capture_default_str();
  life->add_option("--min-rays", l->min_rays_seen,
                   "Rays through a departed object's former cells that make its place seen in a scan")
      ->check(CLI::Range(size_t{1}, size_t{1000000}))
      ->capture_default_str();
  life->add_option("--damaged-fraction", l->damaged_fraction,
                   "A staying object that lost this share of its cells counts as damaged")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  life->add_flag("--per-object", l->per_object, "Also print one row per departed object and run");
  addCommonOptions(*life, l->common);
  life->footer(
      "An object's cells: occupied cells inside its ground-truth box (grown by --box-margin) whose majority "
      "label is its class and instance. A departed object's place is seen in a scan with --min-rays rays through "
      "its former cells. Residual: cells of a departed object (status left) still there; false "
      "removal: cells of objects that stayed (status static) no longer occupied. --csv FILE writes one row per "
      "run, FILE-summary.csv (per variant), FILE-curve.csv (per scan), FILE-curve-mean.csv (share of a departed "
      "object's cells left, by scans since its place was first seen), FILE-objects.csv (per object) and "
      "FILE-object-curve.csv (per departed object and scan).\n"
      "Example: cndt sim --preset lifelong -o sim && cndt eval lifelong sim --variants ndt-om,c-ndt-om "
      "--eta 0.5 --csv lifelong.csv");

  const CommandRunner benchmark = addBenchmarkSubcommand(app);

  return [d, l, dyn, life, benchmark]() -> int {
    if (dyn->parsed()) return runDynamic(*d);
    if (life->parsed()) return runLifelong(*l);
    if (const int code = benchmark(); code >= 0) return code;
    return kExitUsage;
  };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"eval", "Evaluate maps as the paper does: dynamic-cell density, SA/DA/AA, lifelong removal", 50, &setupEval});

}  // namespace
}  // namespace cndt::cli
