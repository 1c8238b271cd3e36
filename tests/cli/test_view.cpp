// `cndt view`: the page of one map or two, the counts it prints, and its
// errors (exit 2 for a bad command line, 1 for a bad map or output).

#include <gtest/gtest.h>

#include <filesystem>

#include "CliTestSupport.h"
#include "ViewTestScene.h"
#include "cndt_octomap/view/MapDiff.h"

namespace cndt::test {
namespace {

class CliView : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    viewMaps().before.write(path("before.ot"));
    viewMaps().after.write(path("after.ot"));
    ClusteredNdtOcTree(0.6).write(path("coarse.ot"));
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string path(const std::string& name) { return dir_->file(name); }
  static TempDir* dir_;
};
TempDir* CliView::dir_ = nullptr;

size_t countAfter(const std::string& text, const std::string& field) {
  const std::string value = fieldOf(text, field);
  return value.empty() ? size_t(-1) : std::stoul(value);
}

TEST_F(CliView, OneMapGivesOnePage) {
  const RunResult r = runCndt({"view", path("before.ot"), "-o", path("one.html")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(std::filesystem::file_size(path("one.html")) > 100000) << "three.js alone is larger";
  EXPECT_NE(r.out.find("occupied cells"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("open it in a browser: file://"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("removed:"), std::string::npos) << "no diff with one map";
}

TEST_F(CliView, TwoMapsPrintWhatTheUpdateRemovedAndAdded) {
  const RunResult r = runCndt({"view", path("before.ot"), path("after.ot"), "-o", path("diff.html")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const view::MapDiff d = view::diffMaps(viewMaps().before, viewMaps().after);
  ASSERT_GT(d.removed, 0u);
  EXPECT_EQ(countAfter(r.out, "removed"), d.removed) << r.out;
  EXPECT_EQ(countAfter(r.out, "added"), d.added) << r.out;
  EXPECT_EQ(countAfter(r.out, "kept"), d.kept) << r.out;
  EXPECT_NE(r.out.find("  car 2: " + std::to_string(d.removed_objects.front().removed) + " of "), std::string::npos)
      << r.out;
  const RunResult quiet = runCndt({"view", path("before.ot"), path("after.ot"), "-o", path("diff.html"), "-q"});
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.out, "");
}

TEST_F(CliView, BadCommandLinesExitWithTwo) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"view", path("before.ot")},                                    // no -o
           {"view", path("before.ot"), "-o", path("view.txt")},            // not .html
           {"view", path("before.ot"), "--compression", "12", "-o", path("v.html")},
           {"view", path("before.ot"), path("after.ot"), path("x.ot"), "-o", path("v.html")}}) {
    const RunResult r = runCndt(args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
  }
  std::filesystem::copy_file(path("before.ot"), path("same.html"), std::filesystem::copy_options::overwrite_existing);
  const RunResult same = runCndt({"view", path("same.html"), "-o", path("same.html")});
  EXPECT_EQ(same.exit_code, 2) << describe(same);
}

TEST_F(CliView, BadMapsAndOutputsExitWithOneAndNameTheFile) {
  const RunResult missing = runCndt({"view", path("nope.ot"), "-o", path("v.html")});
  EXPECT_EQ(missing.exit_code, 1) << describe(missing);
  EXPECT_NE(missing.err.find("nope.ot"), std::string::npos) << missing.err;
  const RunResult resolution = runCndt({"view", path("before.ot"), path("coarse.ot"), "-o", path("v.html")});
  EXPECT_EQ(resolution.exit_code, 1) << describe(resolution);
  EXPECT_NE(resolution.err.find("coarse.ot: resolution 0.6 m differs"), std::string::npos) << resolution.err;
  const RunResult folder = runCndt({"view", path("before.ot"), "-o", path("missing/v.html")});
  EXPECT_EQ(folder.exit_code, 1) << describe(folder);
  EXPECT_FALSE(std::filesystem::exists(path("v.html"))) << "no page from a failed run";
}

TEST_F(CliView, HelpExplainsEveryOption) {
  const RunResult r = runCndt({"view", "--help"});
  ASSERT_EQ(r.exit_code, 0);
  for (const char* option : {"MAP", "OTHER", "--output", "--free", "--title", "--compression", "--lod-boxes", "--quiet"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace cndt::test
