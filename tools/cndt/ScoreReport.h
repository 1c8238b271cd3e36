#pragma once
// What `cndt eval dynamic` reports of the scoring pass beyond density: the
// columns of both rules (table and CSV), and the per-object removal.

#include <cstdint>
#include <functional>
#include <map>
#include <iosfwd>
#include <string>
#include <vector>

#include "cndt_octomap/eval/Experiments.h"

namespace cndt::cli {

struct ScoreColumn {
  std::string header;  ///< in the Markdown table
  std::string csv;     ///< CSV column name (per run; the summary adds _mean, _sd)
  int digits = 2;
  std::function<double(const eval::DynamicRun&)> value;
};

/// The columns after the density ones: residual dynamic cells, SA/DA/AA of
/// the cell rule and (when measured) of the benchmark rule, in %.
std::vector<ScoreColumn> scoreColumns(bool benchmark_rule);

/// Extra per-run CSV columns that are counts, not spread over runs.
std::string scoreCountsCsvHeader();
std::string scoreCountsCsv(const eval::DynamicRun& run);

/// The instance names of tracks.csv in `folder` (empty when there is none).
std::map<uint16_t, std::string> trackNamesIn(const std::string& folder);
/// "moving-car 1" and, when `names` has the instance, ", Van (track 0)".
std::string dynamicObjectName(uint32_t label, const std::map<uint16_t, std::string>& names);

/// One row per dynamic object and run: | input | variant | object | points
/// | removed (cell) | removed (benchmark) |. Names come from tracks.csv in
/// the input folder when there is one.
void printObjectTable(std::ostream& out, const std::vector<std::string>& inputs,
                      const std::vector<eval::MapVariant>& variants, const std::vector<eval::DynamicRun>& results);
/// The same as CSV (for FILE-objects.csv).
std::string objectCsv(const std::vector<std::string>& inputs, const std::vector<eval::MapVariant>& variants,
                      const std::vector<eval::DynamicRun>& results);

}  // namespace cndt::cli
