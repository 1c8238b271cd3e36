#include "ScoreReport.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/io/KittiTracks.h"

namespace cndt::cli {
namespace {

double percent(size_t part, size_t whole) {
  return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

std::string fixed1(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", v);
  return text;
}

std::string className(uint16_t cls) {
  const SemanticLabel* l = findSemanticLabel(cls);
  return l ? l->name : "class " + std::to_string(cls);
}

// tracks.csv of each input folder (instance -> name).
std::map<std::string, std::map<uint16_t, std::string>> trackNames(const std::vector<std::string>& inputs) {
  std::map<std::string, std::map<uint16_t, std::string>> out;
  for (const auto& in : inputs) out[in] = trackNamesIn(in);
  return out;
}

std::string csvText(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::map<uint16_t, std::string> trackNamesIn(const std::string& folder) {
  const std::filesystem::path tracks = std::filesystem::path(folder) / "tracks.csv";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(tracks, ec)) return {};
  return io::readTrackNames(tracks.string());
}

std::string dynamicObjectName(uint32_t label, const std::map<uint16_t, std::string>& names) {
  const uint16_t instance = labelInstance(label);
  std::string text = className(labelClass(label)) + " " + std::to_string(instance);
  const auto it = names.find(instance);
  if (it != names.end()) text += ", " + it->second;
  return text;
}

std::vector<ScoreColumn> scoreColumns(bool benchmark_rule) {
  std::vector<ScoreColumn> c;
  c.push_back({"residual dynamic cells", "residual_dynamic_cells", 0,
               [](const eval::DynamicRun& r) { return static_cast<double>(r.residual_dynamic_cells); }});
  c.push_back({"SA % (cell)", "sa", 2, [](const eval::DynamicRun& r) { return 100.0 * r.accuracy.staticAccuracy(); }});
  c.push_back({"DA % (cell)", "da", 2, [](const eval::DynamicRun& r) { return 100.0 * r.accuracy.dynamicAccuracy(); }});
  c.push_back(
      {"AA % (cell)", "aa", 2, [](const eval::DynamicRun& r) { return 100.0 * r.accuracy.associatedAccuracy(); }});
  if (!benchmark_rule) return c;
  c.push_back({"SA % (benchmark)", "bench_sa", 2,
               [](const eval::DynamicRun& r) { return 100.0 * r.benchmark.staticAccuracy(); }});
  c.push_back({"DA % (benchmark)", "bench_da", 2,
               [](const eval::DynamicRun& r) { return 100.0 * r.benchmark.dynamicAccuracy(); }});
  c.push_back({"AA % (benchmark)", "bench_aa", 2,
               [](const eval::DynamicRun& r) { return 100.0 * r.benchmark.associatedAccuracy(); }});
  return c;
}

std::string scoreCountsCsvHeader() {
  return "residual_dynamic_cells,bench_static_kept,bench_dynamic_removed,bench_sa,bench_da,bench_aa,output_points,"
         "mask";
}

std::string scoreCountsCsv(const eval::DynamicRun& r) {
  std::ostringstream s;
  s.precision(10);
  s << r.residual_dynamic_cells << ',';
  if (r.benchmark_measured)
    s << r.benchmark.static_kept << ',' << r.benchmark.dynamic_removed << ',' << r.benchmark.staticAccuracy() << ','
      << r.benchmark.dynamicAccuracy() << ',' << r.benchmark.associatedAccuracy() << ',';
  else
    s << ",,,,,";
  s << r.output_points << ',' << csvText(r.mask_folder);
  return s.str();
}

void printObjectTable(std::ostream& out, const std::vector<std::string>& inputs,
                      const std::vector<eval::MapVariant>& variants, const std::vector<eval::DynamicRun>& results) {
  const auto names = trackNames(inputs);
  out << "\n| input | variant | dynamic object | points | removed % (cell) | removed % (benchmark) |\n"
         "|---|---|---|---:|---:|---:|\n";
  for (size_t i = 0; i < results.size(); ++i) {
    const std::string& input = inputs[i / variants.size()];
    for (const auto& o : results[i].objects)
      out << "| " << input << " | " << variants[i % variants.size()].name << " | "
          << dynamicObjectName(o.label, names.at(input)) << " | " << o.points << " | "
          << fixed1(percent(o.removed_cell, o.points)) << " | "
          << (results[i].benchmark_measured ? fixed1(percent(o.removed_benchmark, o.points)) : "-") << " |\n";
  }
}

std::string objectCsv(const std::vector<std::string>& inputs, const std::vector<eval::MapVariant>& variants,
                      const std::vector<eval::DynamicRun>& results) {
  const auto names = trackNames(inputs);
  std::ostringstream s;
  s << "input,variant,class,instance,name,points,removed_cell,removed_benchmark\n";
  for (size_t i = 0; i < results.size(); ++i) {
    const std::string& input = inputs[i / variants.size()];
    for (const auto& o : results[i].objects)
      s << csvText(input) << ',' << csvText(variants[i % variants.size()].name) << ',' << labelClass(o.label) << ','
        << labelInstance(o.label) << ',' << csvText(dynamicObjectName(o.label, names.at(input)))
        << ',' << o.points << ',' << o.removed_cell << ','
        << (results[i].benchmark_measured ? std::to_string(o.removed_benchmark) : "") << '\n';
  }
  return s.str();
}

}  // namespace cndt::cli
