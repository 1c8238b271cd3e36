// The exit status table every subcommand follows (docs/cli.md, "Exit
// status"): 0 success, 1 an error in the input, a map or an output file,
// 2 a bad command line. (130, 143 and 129 — interrupted — are tested with
// the signals.) Each subcommand's failure cases are run here; a subcommand
// that `cndt --help` lists but this table does not is a failure, so a new
// one cannot skip the table.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "CliTestSupport.h"

namespace cndt::test {
namespace {

struct Case {
  std::vector<std::string> args;
  int exit_code;
};

// {subcommand: cases}; "MISSING" is replaced by a path that does not exist,
// "OUT" by a writable output folder.
std::map<std::string, std::vector<Case>> table() {
  return {
      {"map",
       {{{"map", "MISSING/seq", "-o", "OUT/x.ot"}, 1},
        {{"map", "MISSING/seq"}, 2},  // -o is required
        {{"map", "MISSING/seq", "-o", "OUT/x.ot", "-r", "abc"}, 2},
        {{"map", "MISSING/seq", "-o", "OUT/x.bt"}, 2},
        {{"map", "MISSING/seq", "-o", "MISSING/x.ot"}, 1}}},
      {"export", {{{"export", "MISSING/a.ot", "-o", "OUT/b.ot"}, 1}, {{"export", "MISSING/a.ot"}, 2}}},
      {"view", {{{"view", "MISSING/a.ot", "-o", "OUT/v.html"}, 1}, {{"view", "--no-such-option"}, 2}}},
      {"info", {{{"info", "MISSING/a.ot"}, 1}, {{"info"}, 2}}},
      {"labels", {{{"labels", "--format", "nope"}, 2}}},
      {"sim",
       {{{"sim", "--preset", "tiny", "-o", "MISSING/scene"}, 1},
        {{"sim", "--preset", "no-such-preset", "-o", "OUT/scene"}, 2}}},
      {"eval",
       {{{"eval", "dynamic", "MISSING/seq"}, 1},
        {{"eval", "lifelong", "MISSING/dataset"}, 1},
        {{"eval", "benchmark", "--gt", "MISSING/gt.pcd", "MISSING/out.pcd"}, 1},
        {{"eval"}, 2},
        {{"eval", "dynamic", "MISSING/seq", "--no-such-option"}, 2}}},
      {"clean", {{{"clean", "MISSING/seq", "-o", "OUT/s.pcd"}, 1}, {{"clean", "MISSING/seq"}, 2}}},
      {"convert", {{{"convert", "MISSING/seq", "-o", "OUT/bench"}, 1}, {{"convert", "MISSING/seq"}, 2}}},
      {"localize",
       {{{"localize", "--map", "MISSING/a.ot", "MISSING/seq", "-o", "OUT/t.txt"}, 1},
        {{"localize", "MISSING/seq", "-o", "OUT/t.txt"}, 2}}},
  };
}

// The subcommands `cndt --help` lists.
std::set<std::string> listedSubcommands() {
  const RunResult r = runCndt({"--help"});
  std::set<std::string> names;
  std::istringstream lines(r.out);
  std::string line;
  bool in_list = false;
  while (std::getline(lines, line)) {
    if (line.rfind("Subcommands:", 0) == 0 || line.rfind("SUBCOMMANDS:", 0) == 0) {
      in_list = true;
      continue;
    }
    if (!in_list) continue;
    if (line.empty() || line[0] != ' ') break;
    std::istringstream words(line);
    std::string name;
    words >> name;
    if (!name.empty()) names.insert(name);
  }
  return names;
}

TEST(CliExitCodes, EverySubcommandIsInTheTable) {
  const std::set<std::string> listed = listedSubcommands();
  ASSERT_FALSE(listed.empty()) << runCndt({"--help"}).out;
  const auto cases = table();
  for (const std::string& name : listed) EXPECT_TRUE(cases.count(name)) << "cndt " << name << " has no exit-code cases";
}

// One test per subcommand, so that each stays short (a few runs of cndt).
class CliExitCodesOf : public testing::TestWithParam<std::string> {};

TEST_P(CliExitCodesOf, FailuresExitAsTheTableSays) {
  const std::string name = GetParam();
  if (!listedSubcommands().count(name)) GTEST_SKIP() << "cndt " << name << " is not built";  // view: its module
  TempDir dir;
  const std::string missing = dir.file("missing"), out = dir.file("out");
  std::filesystem::create_directories(out);
  // Help is success for every subcommand.
  EXPECT_EQ(runCndt({name, "--help"}).exit_code, 0) << name;
  const auto cases = table();  // held: a range-for over table().at(name) would outlive the map
  for (Case c : cases.at(name)) {
    for (std::string& a : c.args) {
      if (a.rfind("MISSING", 0) == 0) a = missing + a.substr(7);
      if (a.rfind("OUT", 0) == 0) a = out + a.substr(3);
    }
    const RunResult r = runCndt(c.args);
    std::string command = "cndt";
    for (const std::string& a : c.args) command += " " + a;
    EXPECT_EQ(r.exit_code, c.exit_code) << command << "\n" << describe(r);
    // One error line in cndt's format, never an uncaught exception.
    EXPECT_NE(r.err.find("cndt: error: "), std::string::npos) << command << "\n" << describe(r);
    if (c.exit_code == 1) {
      EXPECT_NE(r.err.find(missing), std::string::npos) << command << ": the message does not name the file\n"
                                                        << describe(r);
    }
  }
  EXPECT_EQ(filesIn(out), std::vector<std::string>{}) << "cndt " << name << " left a file behind";
}

std::vector<std::string> subcommandsInTheTable() {
  std::vector<std::string> names;
  for (const auto& entry : table()) names.push_back(entry.first);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Subcommands, CliExitCodesOf, testing::ValuesIn(subcommandsInTheTable()),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(CliExitCodes, TheCommandItself) {
  EXPECT_EQ(runCndt({}).exit_code, 2);
  EXPECT_EQ(runCndt({"no-such-command"}).exit_code, 2);
  EXPECT_EQ(runCndt({"--version"}).exit_code, 0);
  EXPECT_EQ(runCndt({"--help"}).exit_code, 0);
}

}  // namespace
}  // namespace cndt::test
