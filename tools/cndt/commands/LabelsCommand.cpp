// cndt labels: the SemanticKITTI label table built into the library (ids,
// names, groups, official colours), e.g. to make the octovis colour legend.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "Command.h"
#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::cli {
namespace {

struct LabelsArguments {
  std::string format = "table";
};

const char* groupName(LabelGroup g) {
  switch (g) {
    case LabelGroup::Unknown: return "unknown";
    case LabelGroup::Movable: return "movable";
    case LabelGroup::Static: return "static";
    case LabelGroup::Moving: return "moving";
  }
  return "?";
}

int runLabels(const LabelsArguments& a) {
  std::ostream& out = std::cout;
  char line[160];
  if (a.format == "markdown") {
    out << "| id | name | group | colour (r, g, b) | hex |\n|---:|---|---|---|---|\n";
  } else if (a.format == "tsv") {
    out << "# id\tname\tgroup\tr\tg\tb\n";
  } else {
    std::snprintf(line, sizeof(line), "%5s  %-20s %-8s %s\n", "id", "name", "group", "r   g   b   hex");
    out << line;
  }
  for (const SemanticLabel& l : semanticKittiLabels()) {
    if (a.format == "markdown")
      std::snprintf(line, sizeof(line), "| %u | %s | %s | %u, %u, %u | `#%02x%02x%02x` |\n", l.id, l.name,
                    groupName(l.group), l.r, l.g, l.b, l.r, l.g, l.b);
    else if (a.format == "tsv")
      std::snprintf(line, sizeof(line), "%u\t%s\t%s\t%u\t%u\t%u\n", l.id, l.name, groupName(l.group), l.r, l.g,
                    l.b);
    else
      std::snprintf(line, sizeof(line), "%5u  %-20s %-8s %3u %3u %3u #%02x%02x%02x\n", l.id, l.name,
                    groupName(l.group), l.r, l.g, l.b, l.r, l.g, l.b);
    out << line;
  }
  out.flush();
  return 0;
}

CommandRunner setupLabels(CLI::App& app) {
  auto a = std::make_shared<LabelsArguments>();
  app.add_option("--format", a->format,
                 "table (aligned text), markdown (a Markdown table) or tsv (tab-separated, for gnuplot and "
                 "scripts)")
      ->check(CLI::IsMember({"table", "markdown", "tsv"}))
      ->capture_default_str();
  app.footer("Colours are SemanticKITTI's official ones as r, g, b (its label file stores them as b, g, r).");
  return [a] { return runLabels(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"labels", "Print the built-in SemanticKITTI label table (ids, names, groups, colours)", 90, &setupLabels});

}  // namespace
}  // namespace cndt::cli
