// The native .ot format of ClusteredNdtOcTree. AbstractOcTree::write puts
// OctoMap's text header first ("# Octomap OcTree file", id, size, res,
// data); writeData then adds:
//   "CNDTOM\r\n" magic | uint32 format version | double resolution |
//   uint8 mode | OctoMap parameters | NDT sensor model | clustering settings |
//   uint64 scans | cluster ids | uint8 has_root | nodes (depth first, each
//   node's data then a child bitmask, like OcTree) | uint64 node count |
//   uint32 CRC-32 of everything after the magic | "END\n"
// so a reloaded map continues exactly where it stopped.

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CNDT_HAS_LSAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CNDT_HAS_LSAN 1
#endif
#ifdef CNDT_HAS_LSAN
#include <sanitizer/lsan_interface.h>
#endif

#include "BinaryStream.h"
#include "CellGaussian.h"
#include "CellSerialization.h"
#include "SettingsFields.h"
#include "NdtUpdate.h"
#include "OctoMapHeader.h"
#include "TreeInternals.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"

namespace cndt {
namespace {

constexpr char kMagic[8] = {'C', 'N', 'D', 'T', 'O', 'M', '\r', '\n'};
constexpr char kTrailer[4] = {'E', 'N', 'D', '\n'};
constexpr uint32_t kFormatVersion = 1;

bool readBool(detail::BinaryReader& r, const char* what) {
  const uint8_t v = r.get<uint8_t>(what);
  if (v > 1) throw MapFormatError(std::string("corrupt map header: invalid ") + what);
  return v == 1;
}

// How each type of settings field is stored: flags and enums as one byte,
// lists as a count and their entries, numbers as themselves.
template <typename T>
void putField(detail::BinaryWriter& w, const T& v) {
  if constexpr (std::is_same_v<T, bool> || std::is_enum_v<T>) {
    w.put(static_cast<uint8_t>(v));
  } else if constexpr (std::is_same_v<T, std::vector<uint16_t>>) {
    w.put(static_cast<uint32_t>(v.size()));
    for (uint16_t id : v) w.put(id);
  } else {
    w.put(v);
  }
}

template <typename T>
void getField(detail::BinaryReader& r, const char* what, T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    v = readBool(r, what);
  } else if constexpr (std::is_same_v<T, MembershipTest>) {
    const uint8_t test = r.get<uint8_t>(what);
    if (test > static_cast<uint8_t>(MembershipTest::ChiSquareDensity))
      throw MapFormatError("corrupt map header: unknown membership test");
    v = static_cast<MembershipTest>(test);
  } else if constexpr (std::is_same_v<T, std::vector<uint16_t>>) {
    const uint32_t n = r.get<uint32_t>(what);
    if (n > 65536) throw MapFormatError("corrupt map header: too many clusterable classes");
    v.resize(n);
    for (auto& id : v) id = r.get<uint16_t>(what);
  } else {
    v = r.get<T>(what);
  }
}

template <typename S, typename Fields>
void writeSettings(detail::BinaryWriter& w, const S& settings, const Fields& fields) {
  detail::forEachField(fields, [&](const auto& f) { putField(w, settings.*(f.member)); });
}

template <typename S, typename Fields>
S readSettings(detail::BinaryReader& r, const Fields& fields) {
  S settings;
  detail::forEachField(fields, [&](const auto& f) { getField(r, f.what, settings.*(f.member)); });
  return settings;
}

NdtSensorModel readSensorModel(detail::BinaryReader& r) {
  return readSettings<NdtSensorModel>(r, detail::kSensorModelFields);
}

ClusteringSettings readClustering(detail::BinaryReader& r) {
  return readSettings<ClusteringSettings>(r, detail::kClusteringFields);
}

// Everything the data block holds before the nodes, checked.
struct MapHeader {
  double resolution = 0.0;
  uint8_t mode = 0;
  float octomap_params[5] = {};  // clamping min, max, log-odds hit, miss, occupancy threshold
  NdtSensorModel model;
  ClusteringSettings clustering;
  uint64_t scans = 0;
  ClusterIndex::Snapshot clusters;
};

MapHeader readMapHeader(detail::BinaryReader& r) {
  MapHeader h;
  const uint32_t version = r.get<uint32_t>("format version");
  if (version != kFormatVersion)
    throw MapFormatError("map format version " + std::to_string(version) +
                         " is not supported (this build reads version " + std::to_string(kFormatVersion) + ")");
  h.resolution = r.get<double>("resolution");
  if (!(h.resolution > 0.0) || !std::isfinite(h.resolution)) throw MapFormatError("corrupt map header: resolution");
  h.mode = r.get<uint8_t>("update mode");
  if (h.mode > static_cast<uint8_t>(UpdateMode::ClusteredNdtOm))
    throw MapFormatError("corrupt map header: unknown update mode");
  for (float& p : h.octomap_params) {
    p = r.get<float>("OctoMap parameters");
    if (!std::isfinite(p)) throw MapFormatError("corrupt map header: OctoMap parameters");
  }
  h.model = readSensorModel(r);
  h.clustering = readClustering(r);
  try {
    h.model.validate();
    h.clustering.validate();
  } catch (const std::invalid_argument& e) {
    throw MapFormatError(std::string("corrupt map header: ") + e.what());
  }
  h.scans = r.get<uint64_t>("scan count");
  ClusterIndex::Snapshot& snap = h.clusters;
  snap.id_capacity = r.get<uint32_t>("cluster ids");
  const uint32_t live = r.get<uint32_t>("cluster ids");
  if (snap.id_capacity < 1 || live >= snap.id_capacity) throw MapFormatError("corrupt map header: cluster ids");
  snap.live.reserve(std::min<uint32_t>(live, 1u << 16));  // the data itself bounds the rest
  for (uint32_t i = 0; i < live; ++i) {
    ClusterIndex::Snapshot::Entry e{};
    e.id = r.get<uint32_t>("cluster ids");
    e.label = r.get<uint16_t>("cluster ids");
    e.instance = r.get<uint16_t>("cluster ids");
    snap.live.push_back(e);
  }
  return h;
}

// The nodes, depth first: each node's data, then its child mask.
void readNodes(detail::BinaryReader& r, ClusteredNdtOcTree& tree, ClusteredNdtOcTreeNode* node, unsigned depth,
               unsigned tree_depth, uint64_t& nodes) {
  detail::readNodeData(r, *node);
  ++nodes;
  if (node->hasPayload() && depth != tree_depth)
    throw MapFormatError("corrupt map data: cell payload on an inner node");
  const uint8_t children = r.get<uint8_t>("child mask");
  if (children != 0 && depth == tree_depth) throw MapFormatError("corrupt map data: children below the leaf level");
  for (unsigned i = 0; i < 8; ++i)
    if (children & (1u << i)) readNodes(r, tree, tree.createNodeChild(node, i), depth + 1, tree_depth, nodes);
}

// Derives every cell's Gaussian; every cluster id a cell names must be a
// live cluster of the header, and every cluster must have a member.
void refreshCellsAndCheckClusters(detail::CellIndex& cells, const ClusterIndex& clusters,
                                  const ClusterIndex::Snapshot& snap, const NdtSensorModel& model) {
  bool clusters_ok = true;
  cells.forEach([&](uint64_t, ClusteredNdtOcTreeNode* node) {
    NdtCell& cell = *node->payload();
    if (cell.cluster != 0 && !clusters.isLive(cell.cluster)) clusters_ok = false;
    detail::refreshCellGaussian(model, cell);
  });
  if (!clusters_ok) throw MapFormatError("corrupt map data: a cell names an unknown cluster");
  for (const auto& e : snap.live)
    if (clusters.cluster(e.id).members.empty()) throw MapFormatError("corrupt map data: a cluster without members");
}

// The end of the data block: node count, checksum, end marker.
void checkMapTrailer(std::istream& s, detail::BinaryReader& r, uint64_t nodes) {
  const uint64_t stored_nodes = r.get<uint64_t>("node count");
  const uint32_t computed_crc = r.crc();
  uint32_t stored_crc = 0;
  s.read(reinterpret_cast<char*>(&stored_crc), sizeof(stored_crc));
  char trailer[sizeof(kTrailer)];
  s.read(trailer, sizeof(trailer));
  if (s.gcount() != static_cast<std::streamsize>(sizeof(trailer)))
    throw MapFormatError("truncated map data (no end marker)");
  if (stored_nodes != nodes) throw MapFormatError("corrupt map data: node count mismatch");
  if (stored_crc != computed_crc) throw MapFormatError("corrupt map data: checksum mismatch");
  if (std::memcmp(trailer, kTrailer, sizeof(kTrailer)) != 0) throw MapFormatError("corrupt map data: bad end marker");
}


}  // namespace

// ---- writing -------------------------------------------------------------------

std::ostream& ClusteredNdtOcTree::writeData(std::ostream& s) const {
  s.write(kMagic, sizeof(kMagic));
  detail::BinaryWriter w(s);
  w.put(kFormatVersion);
  w.put(this->resolution);
  w.put(static_cast<uint8_t>(mode_));
  w.put(this->clamping_thres_min);
  w.put(this->clamping_thres_max);
  w.put(this->prob_hit_log);
  w.put(this->prob_miss_log);
  w.put(this->occ_prob_thres_log);
  writeSettings(w, sensor_model_, detail::kSensorModelFields);
  writeSettings(w, clustering_, detail::kClusteringFields);
  w.put(scan_count_);
  const ClusterIndex::Snapshot snap = clusters_.snapshot();
  w.put(snap.id_capacity);
  w.put(static_cast<uint32_t>(snap.live.size()));
  for (const auto& e : snap.live) {
    w.put(e.id);
    w.put(e.label);
    w.put(e.instance);
  }
  w.put(static_cast<uint8_t>(this->root ? 1 : 0));
  uint64_t nodes = 0;
  std::function<void(const ClusteredNdtOcTreeNode*)> writeRecurs =
      [&](const ClusteredNdtOcTreeNode* node) {
        detail::writeNodeData(w, *node);
        ++nodes;
        uint8_t children = 0;
        for (unsigned i = 0; i < 8; ++i)
          if (this->nodeChildExists(node, i)) children |= static_cast<uint8_t>(1u << i);
        w.put(children);
        for (unsigned i = 0; i < 8; ++i)
          if (children & (1u << i)) writeRecurs(this->getNodeChild(node, i));
      };
  if (this->root) writeRecurs(this->root);
  w.put(nodes);
  const uint32_t crc = w.crc();
  s.write(reinterpret_cast<const char*>(&crc), sizeof(crc));
  s.write(kTrailer, sizeof(kTrailer));
  return s;
}

bool ClusteredNdtOcTree::write(std::ostream& s) const {
  // AbstractOcTree::write's header, except that an empty map says "size 1":
  // AbstractOcTree::read calls readData only for a size above 0, and the
  // data block holds the mode and settings an empty map must keep too. Its
  // node count is the one the data block stores; readers take it from there.
  detail::writeOctoMapHeader(s, false, getTreeType(), std::max<size_t>(this->size(), 1), this->getResolution());
  writeData(s);
  return static_cast<bool>(s);
}

bool ClusteredNdtOcTree::write(const std::string& filename) const {
  writeFileAtomically(filename, [&](std::ostream& os) {
    if (!write(os) || !os) throw FileError(filename, "writing the map failed");
  });
  return true;
}

// ---- reading -------------------------------------------------------------------

std::istream& ClusteredNdtOcTree::readData(std::istream& s) {
  clear();
  if (this->keyrays.empty()) this->keyrays.resize(1);  // a failed factory shell read again
  try {
    char magic[sizeof(kMagic)];
    s.read(magic, sizeof(magic));
    if (s.gcount() != static_cast<std::streamsize>(sizeof(magic)))
      throw MapFormatError("truncated map data (no ClusteredNdtOcTree header block)");
    if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0)
      throw MapFormatError("not a ClusteredNdtOcTree data block (bad magic)");
    detail::BinaryReader r(s);
    const MapHeader h = readMapHeader(r);
    try {
      clusters_.restore(h.clusters);
    } catch (const std::invalid_argument& e) {
      throw MapFormatError(std::string("corrupt map header: ") + e.what());
    }

    const bool has_root = readBool(r, "root flag");
    uint64_t nodes = 0;
    if (has_root) {
      this->root = new ClusteredNdtOcTreeNode();
      readNodes(r, *this, this->root, 0, this->tree_depth, nodes);
    }
    checkMapTrailer(s, r, nodes);

    this->setResolution(h.resolution);
    mode_ = static_cast<UpdateMode>(h.mode);
    this->clamping_thres_min = h.octomap_params[0];
    this->clamping_thres_max = h.octomap_params[1];
    this->prob_hit_log = h.octomap_params[2];
    this->prob_miss_log = h.octomap_params[3];
    this->occ_prob_thres_log = h.octomap_params[4];
    sensor_model_ = h.model;
    clustering_ = h.clustering;
    scan_count_ = h.scans;
    this->tree_size = static_cast<size_t>(nodes);
    this->size_changed = true;
    rebuildIndices();
    refreshCellsAndCheckClusters(internals_->cells, clusters_, h.clusters, sensor_model_);
    factory_shell_ = false;
  } catch (const MapFormatError&) {
    clear();
    s.setstate(std::ios::failbit);
    // OctoMap's factory cannot free a tree whose read threw; keep what it
    // leaks small (OcTreeBaseImpl allocates a 100 000-key ray buffer).
    if (factory_shell_) std::vector<octomap::KeyRay>().swap(this->keyrays);
#ifdef CNDT_HAS_LSAN
    // Through octomap::AbstractOcTree::read, OctoMap's factory allocated this
    // tree and has no way to release it when readData throws: an (empty)
    // object leaked by OctoMap's API, not by ours. Let LeakSanitizer report
    // only real leaks. (No effect on trees that are freed.)
    __lsan_ignore_object(this);
#endif
    throw;
  }
  return s;
}

void ClusteredNdtOcTree::readOtStream(std::istream& in, const std::string& source) {
  try {
    const detail::OctoMapHeader h = detail::readOctoMapHeader(in);
    if (h.binary) {
      // A .bt, read as OcTree(filename) reads it: an occupancy map.
      readBinaryBody(in, h);
      mode_ = UpdateMode::OctoMap;
    } else if (h.id == getTreeType()) {
      this->setResolution(h.res);
      readData(in);
    } else if (h.id == "OcTree") {
      readOcTreeBody(in, h);
      mode_ = UpdateMode::OctoMap;
    } else {
      throw MapFormatError("the map is an octomap::" + h.id +
                           ", not a ClusteredNdtOcTree or an octomap::OcTree (read it with "
                           "octomap::AbstractOcTree::read)");
    }
  } catch (const MapFormatError& e) {
    throw MapFormatError(source + ": " + e.what());
  }
}

ClusteredNdtOcTree::ClusteredNdtOcTree(const std::string& filename) : ClusteredNdtOcTree(0.1) {
  std::ifstream in(filename, std::ios::binary);
  if (!in.is_open()) throw FileError(filename, "cannot open the map file");
  readOtStream(in, filename);
}

std::unique_ptr<ClusteredNdtOcTree> readClusteredNdtOcTree(const std::string& ot_file) {
  return std::make_unique<ClusteredNdtOcTree>(ot_file);
}

std::unique_ptr<ClusteredNdtOcTree> readClusteredNdtOcTree(std::istream& in, const std::string& source) {
  auto tree = std::make_unique<ClusteredNdtOcTree>(0.1);
  tree->readOtStream(in, source);
  return tree;
}

// ---- .bt: OcTree's binary occupancy file ----------------------------------------

bool ClusteredNdtOcTree::writeBinary(const std::string& filename) {
  writeFileAtomically(filename, [&](std::ostream& os) {
    if (!writePrunedBinary(os) || !os) throw FileError(filename, "writing the .bt map failed");
  });
  thresholdAndPruneForBinary();
  return true;
}

bool ClusteredNdtOcTree::writeBinary(std::ostream& s) {
  const bool ok = writePrunedBinary(s);
  thresholdAndPruneForBinary();
  return ok;
}

void ClusteredNdtOcTree::thresholdAndPruneForBinary() {
  // What OcTree's writeBinary does to the map it writes. Only in OctoMap
  // mode: in the NDT modes the log-odds are evidence the next scans build
  // on (a cell at +200 would become +3.5 and clear after a few misses), and
  // OctoMap's clamping thresholds are not this model's clamps.
  if (mode_ != UpdateMode::OctoMap) return;
  this->toMaxLikelihood();
  this->prune();  // isNodeCollapsible keeps every payload cell
}

namespace {

// OcTree::writeBinary runs toMaxLikelihood() and prune() on the live tree,
// then writes it. This writes the same bytes from a read-only walk: prune()
// collapses, for depth = 15 down to 1, every node whose eight children are
// leaves of equal value, and stops at the first depth where it collapsed
// nothing. After toMaxLikelihood leaves differ only in their occupancy, so
// a node collapses iff its children are (now) leaves with the same
// occupancy.
class VirtuallyPrunedTree {
 public:
  explicit VirtuallyPrunedTree(const ClusteredNdtOcTree& tree)
      : tree_(tree), collapsed_at_(tree.getTreeDepth() + 1, 0) {
    const ClusteredNdtOcTreeNode* root = tree.getRoot();
    if (!root) return;
    evaluate(root, 0);
    for (unsigned d = tree.getTreeDepth() - 1; d > 0; --d)
      if (collapsed_at_[d] == 0) {
        stop_depth_ = d;
        break;
      }
  }

  /// Nodes of the pruned tree below and including `node`.
  size_t count(const ClusteredNdtOcTreeNode* node, unsigned depth) const {
    size_t n = 1;
    bool occupied = false;
    if (isLeaf(node, depth, occupied)) return n;
    for (unsigned i = 0; i < 8; ++i)
      if (tree_.nodeChildExists(node, i)) n += count(tree_.getNodeChild(node, i), depth + 1);
    return n;
  }

  /// OctoMap's binary stream of the pruned tree below `node`.
  void write(std::ostream& s, const ClusteredNdtOcTreeNode* node, unsigned depth) const {
    uint8_t bits[2] = {0, 0};
    for (unsigned i = 0; i < 8; ++i) {
      if (!tree_.nodeChildExists(node, i)) continue;
      bool occupied = false;
      const bool leaf = isLeaf(tree_.getNodeChild(node, i), depth + 1, occupied);
      // OctoMap's 2-bit child codes: 11 inner, 01 occupied leaf, 10 free leaf
      // (bit i*2 first), in two bytes for children 0-3 and 4-7.
      const unsigned b = (i % 4) * 2;
      uint8_t& byte = bits[i / 4];
      if (!leaf)
        byte |= static_cast<uint8_t>(3u << b);
      else if (occupied)
        byte |= static_cast<uint8_t>(2u << b);
      else
        byte |= static_cast<uint8_t>(1u << b);
    }
    s.write(reinterpret_cast<const char*>(bits), 2);
    for (unsigned i = 0; i < 8; ++i) {
      if (!tree_.nodeChildExists(node, i)) continue;
      bool occupied = false;
      const ClusteredNdtOcTreeNode* child = tree_.getNodeChild(node, i);
      if (!isLeaf(child, depth + 1, occupied)) write(s, child, depth + 1);
    }
  }

 private:
  // Returns 0 free leaf, 1 occupied leaf, 2 inner (after virtual pruning).
  int evaluate(const ClusteredNdtOcTreeNode* node, unsigned depth) {
    if (!tree_.nodeHasChildren(node)) return tree_.isNodeOccupied(node) ? 1 : 0;
    int state = -1;
    bool uniform = true;
    for (unsigned i = 0; i < 8; ++i) {
      if (!tree_.nodeChildExists(node, i)) {
        uniform = false;
        continue;
      }
      const int c = evaluate(tree_.getNodeChild(node, i), depth + 1);
      if (c == 2 || (state >= 0 && c != state)) uniform = false;
      state = c;
    }
    if (uniform && depth > 0) {
      collapses_[node] = state == 1;
      ++collapsed_at_[depth];
      return state;
    }
    return 2;
  }

  bool isLeaf(const ClusteredNdtOcTreeNode* node, unsigned depth, bool& occupied) const {
    if (!tree_.nodeHasChildren(node)) {
      occupied = tree_.isNodeOccupied(node);
      return true;
    }
    auto it = collapses_.find(node);
    if (it == collapses_.end() || depth <= stop_depth_) return false;
    occupied = it->second;
    return true;
  }

  const ClusteredNdtOcTree& tree_;
  std::unordered_map<const ClusteredNdtOcTreeNode*, bool> collapses_;  // node -> its occupancy
  std::vector<size_t> collapsed_at_;
  unsigned stop_depth_ = 0;  // prune() stops at the first depth it collapses nothing
};

}  // namespace

bool ClusteredNdtOcTree::writePrunedBinary(std::ostream& s) const {
  const VirtuallyPrunedTree pruned(*this);
  // The header OctoMap's writeBinary writes, with the node count of the
  // pruned tree it would have written.
  const size_t pruned_size = this->root ? pruned.count(this->root, 0) : 0;
  detail::writeOctoMapHeader(s, true, "OcTree", pruned_size, this->getResolution());
  if (this->root) pruned.write(s, this->root, 0);
  return s.good();
}

bool ClusteredNdtOcTree::writeBinaryConst(const std::string& filename) const {
  writeFileAtomically(filename, [&](std::ostream& os) {
    if (!writeBinaryConst(os)) throw FileError(filename, "writing the .bt map failed");
  });
  return true;
}

bool ClusteredNdtOcTree::writeBinaryConst(std::ostream& s) const {
  detail::writeOctoMapHeader(s, true, "OcTree", this->size(), this->getResolution());
  this->writeBinaryData(s);
  return s.good();
}

}  // namespace cndt
