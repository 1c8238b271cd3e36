// The page itself: self-contained HTML whose cell data decodes (base64,
// inflate, filters) to the map's tables, written crash-safely.

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "TempDir.h"
#include "ViewTestScene.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/view/CellTable.h"
#include "cndt_octomap/view/ViewPage.h"

namespace cndt::view {
namespace {

using test::viewMaps;

std::string pageOf(const std::vector<ViewMap>& maps, const ViewPageOptions& options = {},
                   ViewPageSummary* summary = nullptr) {
  std::ostringstream out;
  const ViewPageSummary s = writeViewPage(out, maps, options);
  if (summary) *summary = s;
  return out.str();
}

std::string between(const std::string& text, const std::string& open, const std::string& close) {
  const size_t a = text.find(open);
  if (a == std::string::npos) return "";
  const size_t b = text.find(close, a + open.size());
  return text.substr(a + open.size(), b - a - open.size());
}

std::vector<uint8_t> fromBase64(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::vector<uint8_t> out;
  uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    const int v = value(c);
    if (v < 0) continue;  // padding
    acc = acc << 6 | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>(acc >> bits));
    }
  }
  return out;
}

std::vector<uint8_t> inflate(const std::vector<uint8_t>& in, size_t size) {
  std::vector<uint8_t> out(size);
  uLongf n = static_cast<uLongf>(size);
  EXPECT_EQ(uncompress(out.data(), &n, in.data(), static_cast<uLong>(in.size())), Z_OK);
  EXPECT_EQ(n, size);
  return out;
}

struct Column {
  std::string type, filter;
  size_t components = 0, count = 0, offset = 0;
};

// The column directory of map `i` (the JSON the page writes, read with a
// pattern: the writer puts the fields in this order).
std::map<std::string, Column> columnsOf(const std::string& header) {
  std::map<std::string, Column> out;
  static const std::regex entry(
      "\\{\"name\":\"([^\"]+)\",\"type\":\"([a-z0-9]+)\",\"components\":(\\d+),\"count\":(\\d+),\"offset\":(\\d+),"
      "\"filter\":\"([a-z-]+)\"\\}");
  for (std::sregex_iterator it(header.begin(), header.end(), entry), end; it != end; ++it) {
    Column c{(*it)[2], (*it)[6], std::stoul((*it)[3]), std::stoul((*it)[4]), std::stoul((*it)[5])};
    if (!out.emplace((*it)[1], c).second) break;  // the next map's directory starts
  }
  return out;
}

// Undoes a column's filter, as the page's loader does.
template <typename T>
std::vector<T> decode(const std::vector<uint8_t>& raw, const Column& c) {
  std::vector<T> out(c.count);
  if (c.count == 0) return out;
  std::vector<uint8_t> bytes(raw.begin() + c.offset, raw.begin() + c.offset + c.count * sizeof(T));
  auto* o = reinterpret_cast<uint8_t*>(out.data());
  if (c.filter == "none" || sizeof(T) == 1)
    std::memcpy(o, bytes.data(), bytes.size());
  else
    for (size_t b = 0; b < sizeof(T); ++b)
      for (size_t i = 0; i < c.count; ++i) o[i * sizeof(T) + b] = bytes[b * c.count + i];
  if (c.filter == "delta-shuffle")
    for (size_t i = c.components; i < c.count; ++i) out[i] = static_cast<T>(out[i] + out[i - c.components]);
  return out;
}

TEST(ViewPage, IsOneFileThatLoadsNothingFromElsewhere) {
  const std::string page = pageOf({{&viewMaps().before, "before.ot"}});
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  EXPECT_NE(page.find("<title>cndt view: before.ot</title>"), std::string::npos);
  for (const char* external : {"<link", "<iframe", "<img", "<object", "<embed", "<base", "@import"})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  // Every script is inline, every element opened is closed, and nothing
  // inlined closes one early.
  size_t opened = 0, closed = 0;
  for (size_t at = 0; (at = page.find("<script", at)) != std::string::npos; ++at) {
    ++opened;
    const std::string tag = page.substr(at, page.find('>', at) - at);
    EXPECT_EQ(tag.find("src="), std::string::npos) << tag;
  }
  for (size_t at = 0; (at = page.find("</script>", at)) != std::string::npos; ++at) ++closed;
  EXPECT_EQ(opened, 5u) << "header, three core, three module, one map, the viewer; and no other";
  EXPECT_EQ(closed, opened);
  EXPECT_NE(page.find("id=\"cndt-three-core\""), std::string::npos);
  EXPECT_NE(page.find("\"./three.core.min.js\""), std::string::npos) << "the import the loader rewrites";
  for (const char* placeholder : {"@TITLE@", "@GENERATOR@", "@STYLE@", "@DATA@", "@SCRIPT@"})
    EXPECT_EQ(page.find(placeholder), std::string::npos) << placeholder << " left unfilled";
}

TEST(ViewPage, CellDataDecodesToTheMapsTables) {
  const ClusteredNdtOcTree& tree = viewMaps().before;
  ViewPageSummary summary;
  const std::string page = pageOf({{&tree, "before.ot"}}, {}, &summary);
  const CellTable t = occupiedCells(tree);
  ASSERT_EQ(summary.maps.size(), 1u);
  EXPECT_EQ(summary.maps[0].occupied_cells, t.size());
  EXPECT_EQ(summary.page_bytes, page.size());
  EXPECT_LT(summary.deflated_bytes, summary.cell_bytes / 2) << "the filters and deflate halve the data at least";

  const std::string header = between(page, "<script type=\"application/json\" id=\"cndt-view\">", "</script>");
  EXPECT_NE(header.find("\"occupied\":" + std::to_string(t.size())), std::string::npos);
  EXPECT_NE(header.find("\"bytes\":" + std::to_string(summary.cell_bytes)), std::string::npos);
  const auto columns = columnsOf(header);
  ASSERT_TRUE(columns.count("key") && columns.count("meanOffset") && columns.count("covariance"));
  const std::string data = between(page, "id=\"cndt-map-0\">", "</script>");
  const std::vector<uint8_t> deflated = fromBase64(data);
  EXPECT_EQ(deflated.size(), summary.deflated_bytes);
  const std::vector<uint8_t> raw = inflate(deflated, summary.cell_bytes);

  EXPECT_EQ(decode<uint16_t>(raw, columns.at("key")), t.key);
  EXPECT_EQ(decode<uint32_t>(raw, columns.at("cluster")), t.cluster);
  EXPECT_EQ(decode<float>(raw, columns.at("logOdds")), t.log_odds);
  EXPECT_EQ(decode<float>(raw, columns.at("hits")), t.hits);
  EXPECT_EQ(decode<uint32_t>(raw, columns.at("histLabel")), t.hist_label);
  // Means as offsets in the cell, covariances to 13 mantissa bits.
  const auto offsets = decode<int16_t>(raw, columns.at("meanOffset"));
  const auto cov = decode<float>(raw, columns.at("covariance"));
  const double res = tree.getResolution();
  for (size_t i = 0; i < t.size(); ++i) {
    if (!(t.flags[i] & kCellHasPayload)) continue;
    for (int a = 0; a < 3; ++a) {
      const double mean = leafCentre(t.key[3 * i + a], t.depth[i], res) + offsets[3 * i + a] / 65534.0 * res;
      ASSERT_NEAR(mean, t.mean[3 * i + a], res / 65534.0 + 1e-6);
    }
    for (int k = 0; k < 6; ++k)
      ASSERT_NEAR(cov[6 * i + k], t.covariance[6 * i + k], 6.2e-5 * std::abs(t.covariance[6 * i + k]) + 1e-30);
  }
}

TEST(ViewPage, TwoMapsCarryTheirChangesAndTheObjectsThatLostCells) {
  ViewPageSummary summary;
  const std::string page = pageOf({{&viewMaps().before, "before.ot"}, {&viewMaps().after, "after.ot"}}, {}, &summary);
  ASSERT_TRUE(summary.diff.has_value());
  EXPECT_GT(summary.diff->removed, 0u);
  const std::string header = between(page, "id=\"cndt-view\">", "</script>");
  EXPECT_NE(header.find("\"diff\":{\"removed\":" + std::to_string(summary.diff->removed) + ","), std::string::npos);
  EXPECT_NE(header.find("\"kind\":\"instance\",\"label\":10,\"name\":\"car\",\"instance\":2"), std::string::npos);
  EXPECT_NE(page.find("id=\"cndt-map-1\""), std::string::npos);
  const auto columns = columnsOf(header);
  std::smatch bytes;
  ASSERT_TRUE(std::regex_search(header, bytes, std::regex("\"bytes\":(\\d+)")));
  const std::vector<uint8_t> raw =
      inflate(fromBase64(between(page, "id=\"cndt-map-0\">", "</script>")), std::stoul(bytes[1]));
  const auto change = decode<uint8_t>(raw, columns.at("change"));
  EXPECT_EQ(static_cast<size_t>(std::count(change.begin(), change.end(), 1)), summary.diff->removed);
  EXPECT_EQ(static_cast<size_t>(std::count(change.begin(), change.end(), 0)), summary.diff->kept);
}

TEST(ViewPage, FreeCellsOnlyWhenAskedFor) {
  ViewPageSummary without, with;
  ViewPageOptions options;
  const std::string small = pageOf({{&viewMaps().before, "m.ot"}}, options, &without);
  options.include_free = true;
  const std::string large = pageOf({{&viewMaps().before, "m.ot"}}, options, &with);
  EXPECT_EQ(without.maps[0].free_cells, 0u);
  EXPECT_EQ(with.maps[0].free_cells, freeCells(viewMaps().before).size());
  EXPECT_GT(large.size(), small.size());
}

TEST(ViewPage, NamesCannotBreakOutOfThePage) {
  ViewPageOptions options;
  options.title = "</title><script>alert(1)</script>";
  const std::string page = pageOf({{&viewMaps().before, "</script><b>x.ot"}}, options);
  EXPECT_EQ(page.find("<script>alert"), std::string::npos);
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
  EXPECT_NE(page.find("&lt;/title&gt;"), std::string::npos);
  EXPECT_NE(page.find("\\u003c/script\\u003e\\u003cb\\u003ex.ot"), std::string::npos);
}

TEST(ViewPage, AnEmptyMapGivesAnEmptyPageNotAnError) {
  const ClusteredNdtOcTree empty(0.5);
  ViewPageSummary summary;
  const std::string page = pageOf({{&empty, "empty.ot"}}, {}, &summary);
  EXPECT_EQ(summary.maps[0].occupied_cells, 0u);
  EXPECT_NE(page.find("\"occupied\":0"), std::string::npos);
}

TEST(ViewPage, BadRequestsAreRefused) {
  const ClusteredNdtOcTree other(0.6);
  EXPECT_THROW(pageOf({}), std::invalid_argument);
  EXPECT_THROW(pageOf({{&viewMaps().before, "a"}, {&other, "b"}}), std::invalid_argument);
  ViewPageOptions options;
  options.compression_level = 10;
  EXPECT_THROW(pageOf({{&viewMaps().before, "a"}}, options), std::invalid_argument);
}

TEST(ViewPage, IsWrittenCrashSafely) {
  test::TempDir dir;
  const std::string path = dir.file("view.html");
  const ViewPageSummary s = writeViewPage(path, {{&viewMaps().before, "m.ot"}});
  EXPECT_EQ(std::filesystem::file_size(path), s.page_bytes);
  // A failed write leaves the old page as it was and no temporary file.
  const auto before = std::filesystem::file_size(path);
  const ClusteredNdtOcTree other(0.6);
  EXPECT_THROW(writeViewPage(path, {{&viewMaps().before, "a"}, {&other, "b"}}), std::invalid_argument);
  EXPECT_EQ(std::filesystem::file_size(path), before);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1);
  EXPECT_THROW(writeViewPage(dir.file("missing/view.html"), {{&viewMaps().before, "m.ot"}}), FileError);
}

}  // namespace
}  // namespace cndt::view
