// Progress of `cndt map`: plain lines when stderr is not a terminal, a bar
// redrawn in place on a terminal, nothing under --quiet.

#include <gtest/gtest.h>

#include <filesystem>

#include "CliTestSupport.h"

namespace cndt::test {
namespace {

std::vector<std::string> mapThreeScans(const TempDir& dir) {
  return {"map", kitti00(), "--pose", "identity", "--frames", "0:2", "--mode", "octomap", "-o", dir.file("m.ot")};
}

TEST(CliProgress, PlainLinesWhenNotATerminal) {
  TempDir dir;
  const RunResult r = runCndt(mapThreeScans(dir));
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("cndt map: 1/3 scans (33%), "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cndt map: 2/3 scans (66%), "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cndt map: 3/3 scans (100%), "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" scans/s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" left"), std::string::npos) << "time left" << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no bar in a log";
  EXPECT_FALSE(fieldOf(r.out, "scans").empty()) << "summary on stdout";
}

TEST(CliProgress, QuietPrintsNothing) {
  TempDir dir;
  auto args = mapThreeScans(dir);
  args.push_back("--quiet");
  const RunResult r = runCndt(args);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

// util-linux's `script` runs the command on a pseudo-terminal.
TEST(CliProgress, BarOnATerminal) {
  const std::string script = "/usr/bin/script";
  if (!std::filesystem::exists(script)) GTEST_SKIP() << "no " << script << " to provide a terminal";
  TempDir dir;
  std::string command = CNDT_EXE;
  for (const std::string& a : mapThreeScans(dir)) command += " '" + a + "'";
  const RunResult r = runProgram(script, {"-q", "-e", "-c", command, "/dev/null"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("\rcndt map ["), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("] 3/3 scans"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("cndt map: 1/3 scans (33%)"), std::string::npos) << "no plain lines on a terminal";
}

}  // namespace
}  // namespace cndt::test
