#include "cndt_octomap/view/ViewPage.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <ostream>
#include <stdexcept>

#include "PackedColumns.h"
#include "ViewerAssets.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/io/MapColors.h"
#include "cndt_octomap/view/CellTable.h"

namespace cndt::view {
namespace {

using detail::ColumnFilter;
using detail::JsonWriter;
using detail::PackedColumns;

// Everything the page holds of one map, alive until the page is written
// (PackedColumns refers to these vectors).
struct MapData {
  CellTable cells;
  std::vector<int16_t> mean_offset;  // 3 per cell, see packColumns
  std::vector<float> covariance;     // rounded, see packColumns
  FreeCellTable free;
  std::vector<LodLevel> lod;
  std::vector<uint8_t> change;   // with a diff: CellChange per cell
  std::vector<uint32_t> match;   // with a diff: index of the same leaf in the other map
  std::vector<uint32_t> cluster_id, cluster_size;
  std::vector<uint16_t> cluster_label;
  std::vector<uint8_t> cluster_color;  // 3 per cluster
  PackedColumns columns;
};

void collectClusters(const ClusteredNdtOcTree& tree, MapData& m) {
  std::map<uint32_t, std::pair<uint32_t, uint16_t>> seen;  // id -> (cells here, label)
  for (size_t i = 0; i < m.cells.size(); ++i)
    if (const uint32_t id = m.cells.cluster[i]) {
      auto& entry = seen[id];
      ++entry.first;
      entry.second = m.cells.label[i];
    }
  const ClusterIndex& index = tree.clusters();
  for (const auto& [id, entry] : seen) {
    m.cluster_id.push_back(id);
    // The index's member count includes ghosts (vacated members that are no
    // longer occupied); without the index (a stale id) the occupied cells.
    const bool live = index.isLive(id);
    m.cluster_size.push_back(live ? static_cast<uint32_t>(index.cluster(id).members.size()) : entry.first);
    m.cluster_label.push_back(live ? index.cluster(id).label : entry.second);
    const io::Rgb c = io::clusterColor(id);
    m.cluster_color.insert(m.cluster_color.end(), {c.r, c.g, c.b});
  }
}

// float32 with the mantissa rounded to 13 of its 23 bits (relative error
// below 6.2e-5): the page shows covariances to 3 significant digits, and
// the zeroed low bytes deflate to nothing.
float roundMantissa13(float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if ((bits & 0x7F800000u) == 0x7F800000u) return v;  // inf, NaN
  bits = (bits + (1u << 9)) & ~((1u << 10) - 1u);
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// The mean of a cell's points lies in the cell: stored as its offset from
// the leaf centre in units of 1/65534 of the leaf edge (9 micrometres at
// 0.6 m), which deflates to little more than half of three float32s.
void packMeans(const CellTable& c, double resolution, std::vector<int16_t>& out) {
  out.resize(c.mean.size());
  for (size_t i = 0; i < c.size(); ++i) {
    const double edge = resolution * static_cast<double>(1u << (16u - c.depth[i]));
    for (int a = 0; a < 3; ++a) {
      const double centre = leafCentre(c.key[3 * i + a], c.depth[i], resolution);
      double offset = (c.flags[i] & kCellHasPayload) ? (c.mean[3 * i + a] - centre) / edge : 0.0;
      if (!std::isfinite(offset)) offset = 0.0;
      out[3 * i + a] = static_cast<int16_t>(std::clamp(std::lround(offset * 65534.0), -32767L, 32767L));
    }
  }
}

void packColumns(MapData& m, double resolution, bool with_diff) {
  PackedColumns& p = m.columns;
  const CellTable& c = m.cells;
  packMeans(c, resolution, m.mean_offset);
  m.covariance.resize(c.covariance.size());
  std::transform(c.covariance.begin(), c.covariance.end(), m.covariance.begin(), roundMantissa13);
  p.add("key", c.key, 3, ColumnFilter::DeltaShuffle);
  p.add("depth", c.depth);
  p.add("logOdds", c.log_odds);
  p.add("flags", c.flags);
  p.add("label", c.label);
  p.add("instance", c.instance);
  p.add("cluster", c.cluster);
  p.add("membership", c.membership);
  p.add("points", c.points);
  p.add("meanOffset", m.mean_offset, 3);
  p.add("covariance", m.covariance, 6);
  p.add("hits", c.hits);
  p.add("passes", c.passes);
  p.add("histCount", c.hist_count);
  p.add("histLabel", c.hist_label);
  p.add("histWeight", c.hist_weight);
  if (with_diff) {
    p.add("change", m.change);
    p.add("match", m.match);
  }
  p.add("clusterId", m.cluster_id);
  p.add("clusterSize", m.cluster_size);
  p.add("clusterLabel", m.cluster_label);
  p.add("clusterColor", m.cluster_color, 3);
  p.add("freeKey", m.free.key, 3, ColumnFilter::DeltaShuffle);
  p.add("freeDepth", m.free.depth);
  p.add("freeLogOdds", m.free.log_odds);
  for (const LodLevel& l : m.lod) {
    const std::string prefix = "lod" + std::to_string(l.depth) + ".";
    p.add(prefix + "key", l.key, 3, ColumnFilter::DeltaShuffle);
    p.add(prefix + "depth", l.box_depth);
    p.add(prefix + "logOdds", l.log_odds);
    p.add(prefix + "cells", l.cells);
    p.add(prefix + "label", l.label);
    p.add(prefix + "cluster", l.cluster);
    p.add(prefix + "membership", l.membership);
    if (with_diff) p.add(prefix + "changed", l.changed);
  }
}

const char* kindName(RemovedObject::Kind k) {
  switch (k) {
    case RemovedObject::Kind::Instance: return "instance";
    case RemovedObject::Kind::Cluster: return "cluster";
    case RemovedObject::Kind::Class: return "class";
  }
  return "class";
}

std::string className(uint16_t id) {
  const SemanticLabel* l = findSemanticLabel(id);
  return l ? l->name : "class " + std::to_string(id);
}

const char* groupName(LabelGroup g) {
  switch (g) {
    case LabelGroup::Unknown: return "unknown";
    case LabelGroup::Movable: return "movable";
    case LabelGroup::Static: return "static";
    case LabelGroup::Moving: return "moving";
  }
  return "unknown";
}

std::string header(const std::vector<ViewMap>& maps, const std::vector<MapData>& data, const ViewPageOptions& options,
                   const std::string& title, const std::optional<MapDiff>& diff) {
  JsonWriter j;
  j.beginObject();
  j.field("format", 1).field("generator", "cndt_octomap " CNDT_VIEW_VERSION);
  j.field("three", std::string(detail::viewerAssets().three_version));
  j.field("title", title);
  j.key("labels").beginArray();
  for (const SemanticLabel& l : semanticKittiLabels()) {
    const io::Rgb c = io::labelColor(l.id);
    j.beginObject().field("id", l.id).field("name", l.name).field("group", groupName(l.group));
    j.key("color").array(std::vector<int>{c.r, c.g, c.b}).endObject();
  }
  j.endArray();
  j.key("ramp").beginArray();  // the export's ramp, sampled: membership, occupancy, height
  for (int i = 0; i < 256; ++i) {
    const io::Rgb c = io::rampColor(i / 255.0);
    j.value(c.r).value(c.g).value(c.b);
  }
  j.endArray();
  const io::Rgb grey = io::kUnclusteredColor;
  j.key("unclusteredColor").array(std::vector<int>{grey.r, grey.g, grey.b});
  j.key("maps").beginArray();
  for (size_t i = 0; i < maps.size(); ++i) {
    const ClusteredNdtOcTree& t = *maps[i].tree;
    const MapData& m = data[i];
    j.beginObject();
    j.field("name", maps[i].name).field("mode", toString(t.getUpdateMode()));
    j.field("resolution", t.getResolution()).field("scans", static_cast<unsigned long>(t.scanCount()));
    j.field("occupancyThreshold", t.getOccupancyThresLog());
    j.field("occupied", m.cells.size()).field("free", m.free.size()).field("freeIncluded", options.include_free);
    j.field("clusters", m.cluster_id.size());
    j.key("lod").beginArray();
    for (const LodLevel& l : m.lod) j.value(l.depth);
    j.endArray();
    j.field("element", "cndt-map-" + std::to_string(i));
    j.field("bytes", m.columns.rawBytes());
    j.key("columns");
    m.columns.writeDirectory(j);
    j.endObject();
  }
  j.endArray();
  if (diff) {
    j.key("diff").beginObject();
    j.field("removed", diff->removed).field("added", diff->added).field("kept", diff->kept);
    j.key("objects").beginArray();
    for (const RemovedObject& o : diff->removed_objects) {
      j.beginObject().field("kind", kindName(o.kind)).field("label", o.label).field("name", className(o.label));
      j.field("instance", o.instance).field("cluster", o.cluster).field("cells", o.cells).field("removed", o.removed);
      j.key("centre").array(std::vector<double>{o.centre.x(), o.centre.y(), o.centre.z()}).endObject();
    }
    j.endArray().endObject();
  }
  j.endObject();
  return j.text();
}

std::string escapeHtml(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Writes the skeleton with each @NAME@ replaced by write(NAME).
template <typename Fill>
void fillTemplate(std::ostream& out, std::string_view page, Fill&& fill) {
  size_t at = 0;
  while (at < page.size()) {
    const size_t open = page.find('@', at);
    const size_t close = open == std::string_view::npos ? open : page.find('@', open + 1);
    if (close == std::string_view::npos) {
      out << page.substr(at);
      return;
    }
    out << page.substr(at, open - at);
    fill(page.substr(open + 1, close - open - 1));
    at = close + 1;
  }
}

}  // namespace

ViewPageSummary writeViewPage(std::ostream& out, const std::vector<ViewMap>& maps, const ViewPageOptions& options) {
  if (maps.empty() || maps.size() > 2) throw std::invalid_argument("a view page shows one map or two");
  for (const ViewMap& m : maps)
    if (!m.tree) throw std::invalid_argument("a view page needs its maps");
  if (options.compression_level < 0 || options.compression_level > 9)
    throw std::invalid_argument("compression level " + std::to_string(options.compression_level) +
                                " is not in 0-9");
  const bool two = maps.size() == 2;
  std::vector<MapData> data(maps.size());
  for (size_t i = 0; i < maps.size(); ++i) {
    data[i].cells = occupiedCells(*maps[i].tree);
    if (options.include_free) data[i].free = freeCells(*maps[i].tree);
    collectClusters(*maps[i].tree, data[i]);
  }
  ViewPageSummary summary;
  std::optional<CellTableDiff> diff;
  if (two) {
    diff = diffCellTables(*maps[0].tree, data[0].cells, *maps[1].tree, data[1].cells);
    for (int i = 0; i < 2; ++i) {
      const std::vector<CellChange>& changes = i == 0 ? diff->first : diff->second;
      data[i].change.reserve(changes.size());
      for (CellChange c : changes) data[i].change.push_back(static_cast<uint8_t>(c));
      data[i].match = i == 0 ? diff->first_match : diff->second_match;
    }
    summary.diff = diff->summary;
  }
  for (size_t i = 0; i < maps.size(); ++i) {
    const std::vector<CellChange>* changes = two ? (i == 0 ? &diff->first : &diff->second) : nullptr;
    data[i].lod = levelsOfDetail(*maps[i].tree, options.lod, changes);
    packColumns(data[i], maps[i].tree->getResolution(), two);
    ViewMapSummary s;
    s.occupied_cells = data[i].cells.size();
    s.free_cells = data[i].free.size();
    s.clusters = data[i].cluster_id.size();
    for (const LodLevel& l : data[i].lod) s.lod_levels.emplace_back(l.depth, l.size());
    summary.maps.push_back(std::move(s));
    summary.cell_bytes += data[i].columns.rawBytes();
  }

  std::string title = options.title;
  if (title.empty()) {
    title = "cndt view: " + maps[0].name;
    if (two) title += " -> " + maps[1].name;
  }
  const detail::ViewerAssets& assets = detail::viewerAssets();
  const std::streampos start = out.tellp();
  fillTemplate(out, assets.page, [&](std::string_view name) {
    if (name == "TITLE") {
      out << escapeHtml(title);
    } else if (name == "GENERATOR") {
      out << "cndt_octomap " CNDT_VIEW_VERSION ", three.js " << assets.three_version;
    } else if (name == "STYLE") {
      out << assets.style;
    } else if (name == "DATA") {
      out << "<script type=\"application/json\" id=\"cndt-view\">"
          << header(maps, data, options, title, summary.diff) << "</script>\n";
      out << "<script type=\"text/plain\" id=\"cndt-three-core\">" << assets.three_core << "</script>\n";
      out << "<script type=\"text/plain\" id=\"cndt-three-module\">" << assets.three_module << "</script>\n";
      for (size_t i = 0; i < data.size(); ++i) {
        out << "<script type=\"application/octet-stream\" id=\"cndt-map-" << i << "\">";
        summary.deflated_bytes += data[i].columns.writeData(out, options.compression_level);
        out << "</script>\n";
      }
    } else if (name == "SCRIPT") {
      out << "<script type=\"module\">\n" << assets.script << "</script>";
    } else {
      throw std::logic_error("page skeleton: unknown placeholder @" + std::string(name) + "@");
    }
  });
  if (!out) throw std::runtime_error("writing the view page failed");
  const std::streampos end = out.tellp();
  if (start != std::streampos(-1) && end != std::streampos(-1))
    summary.page_bytes = static_cast<size_t>(end - start);
  return summary;
}

ViewPageSummary writeViewPage(const std::string& path, const std::vector<ViewMap>& maps,
                              const ViewPageOptions& options) {
  ViewPageSummary summary;
  writeFileAtomically(path, [&](std::ostream& os) {
    summary = writeViewPage(os, maps, options);
    if (!os) throw FileError(path, "writing the page failed");
  });
  return summary;
}

}  // namespace cndt::view
