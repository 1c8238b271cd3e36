#pragma once
// ClusteredNdtOcTree: a drop-in replacement for octomap::OcTree that runs
// OctoMap's own update, NDT-OM, or C-NDT-OM (docs/design.md).
//
// Code written against OcTree keeps working: iterators, search, castRay,
// updateNode, insertPointCloud, isNodeOccupied, write/read, readBinary,
// writeBinary, and every call that passes an octomap::OcTreeNode* back
// (docs/octomap-compatibility.md).
// Labels, Gaussians and clusters are an addition. The OcTree-style calls
// that update single cells (updateNode, insertRay, setNodeValue) keep
// OctoMap's own model and parameters in every mode.
//
// Limits: keys are OctoMap's depth-16 keys, so a map spans
// +-32768 * resolution metres around the origin (+-19.6 km at 0.6 m); points
// outside are dropped. Log-odds are clamped as NdtSensorModel says. Results
// do not depend on the thread count: cross-cell sums are accumulated in
// fixed point, so the order in which threads add them cannot change a bit.

#include <octomap/OccupancyOcTreeBase.h>

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "cndt_octomap/ClusterIndex.h"
#include "cndt_octomap/ClusteredNdtOcTreeNode.h"
#include "cndt_octomap/ClusteringSettings.h"
#include "cndt_octomap/SensorModel.h"
#include "cndt_octomap/UpdateMode.h"

namespace cndt {

namespace detail {
struct OctoMapHeader;
}

/// What the last insertPointCloud did (for progress output and benchmarks).
struct ScanUpdateStats {
  size_t points_in = 0;          ///< points given
  size_t points_used = 0;        ///< inside the range limits and the key space
  size_t points_skipped = 0;     ///< non-finite, out of range or out of the key space
  size_t local_cells = 0;        ///< scan-local NDT cells (rays cast)
  size_t traversed_cells = 0;    ///< voxel visits along all rays
  size_t updated_cells = 0;      ///< map cells whose log-odds changed
  size_t clusters_touched = 0;   ///< clusters that shared evidence in this scan
  size_t cluster_cells_updated = 0;  ///< members updated through their cluster
  // Wall time of each step of the update (s), numbered as in docs/design.md.
  double seconds_local_grid = 0.0;  ///< 1. the scan's local NDT grid
  double seconds_rays = 0.0;        ///< 2. ray casting and free evidence
  double seconds_gather = 0.0;      ///< 3. one update per touched cell, Morton order
  double seconds_clusters = 0.0;    ///< 4 and 6. memberships, sharing, ghosts, growth
  double seconds_apply = 0.0;       ///< 5. the write to the tree
  double seconds_total = 0.0;
};

class ClusteredNdtOcTree : public octomap::OccupancyOcTreeBase<ClusteredNdtOcTreeNode> {
 public:
  using NodeType = ClusteredNdtOcTreeNode;

  /// An empty map; update mode ClusteredNdtOm, default settings.
  explicit ClusteredNdtOcTree(double resolution);
  /// Loads a map file: a native .ot written by write() (mode, settings,
  /// payloads and clusters as saved), or one of OctoMap's own: a .bt (as
  /// OcTree(filename) reads it) or an octomap::OcTree .ot. Those hold
  /// occupancy only; they load in OctoMap mode, without payloads, and can be
  /// continued in any mode. Throws cndt::FileError if the file cannot be
  /// opened and cndt::MapFormatError if it is none of these, or truncated or
  /// corrupt (where OcTree(filename) prints and leaves the tree empty).
  explicit ClusteredNdtOcTree(const std::string& filename);
  ClusteredNdtOcTree(const ClusteredNdtOcTree& rhs);
  ClusteredNdtOcTree& operator=(const ClusteredNdtOcTree& rhs);
  ~ClusteredNdtOcTree() override;

  ClusteredNdtOcTree* create() const override;
  std::string getTreeType() const override { return "ClusteredNdtOcTree"; }

  // ---- settings -----------------------------------------------------------
  void setUpdateMode(UpdateMode mode) { mode_ = mode; }
  UpdateMode getUpdateMode() const { return mode_; }
  /// Throws std::invalid_argument if a parameter is out of range.
  void setSensorModel(const NdtSensorModel& model);
  const NdtSensorModel& getSensorModel() const { return sensor_model_; }
  /// Throws std::invalid_argument if a parameter is out of range. Changing
  /// settings on a map that has clusters keeps the clusters.
  void setClusteringSettings(const ClusteringSettings& settings);
  const ClusteringSettings& getClusteringSettings() const { return clustering_; }
  /// Threads used by insertPointCloud (>= 1). Not saved; results do not depend on it.
  void setThreadCount(unsigned threads);
  unsigned getThreadCount() const { return threads_; }

  // ---- updates --------------------------------------------------------------
  using octomap::OccupancyOcTreeBase<ClusteredNdtOcTreeNode>::insertPointCloud;
  /// OcTree's signature and meaning. The sensor model's range limits apply
  /// in every mode (the defaults drop nothing): points closer than
  /// min_range_m are dropped, and max_range_m, or a positive maxrange, is
  /// the maximum range. In OctoMap mode this is then OcTree's own update
  /// with that maxrange (node for node the same map: with the default
  /// limits, OcTree's map of the same call). In the NDT modes the scan is one
  /// unlabelled NDT-OM update, points beyond the maximum range dropped;
  /// lazy_eval and discretize do not change the result there.
  void insertPointCloud(const octomap::Pointcloud& scan, const octomap::point3d& sensor_origin,
                        double maxrange = -1., bool lazy_eval = false,
                        bool discretize = false) override;
  /// A labelled scan (SemanticKITTI encoding: class | instance << 16), points
  /// and origin in the world frame. Throws std::invalid_argument if the sizes
  /// differ. Range limits as above. In OctoMap mode occupancy is exactly
  /// OcTree's; the endpoint cells additionally collect labels and moments.
  void insertPointCloud(const octomap::Pointcloud& points, const std::vector<uint32_t>& labels,
                        const octomap::point3d& origin, double maxrange = -1.);

  const ScanUpdateStats& lastScanStats() const { return last_stats_; }
  /// Scans inserted through insertPointCloud since the map was created.
  uint64_t scanCount() const { return scan_count_; }

  // ---- clusters -------------------------------------------------------------
  const ClusterIndex& clusters() const { return clusters_; }
  /// The cell of `key` if it holds a payload (Gaussian, labels or cluster).
  const ClusteredNdtOcTreeNode* findCell(const octomap::OcTreeKey& key) const;
  /// Number of cells that hold a payload.
  size_t payloadCellCount() const;

  // ---- files ------------------------------------------------------------------
  // Errors are typed exceptions where OcTree prints and returns false: the
  // bool results are OcTree's signatures and are always true.

  /// Writes the native .ot (AbstractOcTree::write's header, then writeData).
  /// An empty map's header says size 1, so that AbstractOcTree::read, which
  /// reads the data of a non-empty tree only, restores its mode and settings.
  bool write(std::ostream& s) const;
  /// The same, crash-safely (temporary file + rename); throws cndt::FileError.
  bool write(const std::string& filename) const;
  /// The .bt OcTree::writeBinary writes (maximum likelihood, pruned, tree id
  /// "OcTree"), byte for byte. In OctoMap mode it then thresholds and prunes
  /// this map as OcTree's does (toMaxLikelihood, prune; cells with a payload
  /// are never collapsed), so the live tree is OcTree's too. In the NDT modes
  /// the map is left as it is: its log-odds are the evidence later scans
  /// build on. Crash-safe for files; throws cndt::FileError.
  bool writeBinary(const std::string& filename);
  bool writeBinary(std::ostream& s);
  /// The .bt of the tree as it is (OcTree::writeBinaryConst), with the tree
  /// id "OcTree" so that every OctoMap tool reads it as the occupancy map it
  /// is. Never modifies the map. Crash-safe for files.
  bool writeBinaryConst(const std::string& filename) const;
  bool writeBinaryConst(std::ostream& s) const;
  /// Reads a .bt as OcTree::readBinary does (tree id "OcTree", or this
  /// tree's): occupied and free cells at OctoMap's clamping thresholds, no
  /// payloads, no clusters, scan count 0; the update mode and settings stay
  /// as they are. Throws cndt::FileError (cannot open) or
  /// cndt::MapFormatError (not a .bt, another tree's, truncated, corrupt),
  /// and then leaves the map as it was.
  bool readBinary(const std::string& filename);
  bool readBinary(std::istream& s);
  /// OccupancyOcTreeBase's .bt node reader, with checks (depth, truncation:
  /// cndt::MapFormatError, the tree left empty).
  std::istream& readBinaryData(std::istream& s) override;
  /// Native .ot payload stream: a header block (format version, mode, all
  /// settings, cluster ids) then the nodes. readData throws
  /// cndt::MapFormatError on truncated or corrupt data and leaves the tree
  /// empty. (Through octomap::AbstractOcTree::read, a failed read cannot
  /// hand back the tree OctoMap's factory allocated: prefer the file
  /// constructor or cndt::readClusteredNdtOcTree.)
  std::istream& readData(std::istream& s) override;
  std::ostream& writeData(std::ostream& s) const override;

  // ---- OcTree's node API, with octomap::OcTreeNode* --------------------------------
  // Code written for OcTree holds nodes as octomap::OcTreeNode* (what
  // search() and the iterators give an OcTree user) and passes them back.
  // Every node of this tree is a ClusteredNdtOcTreeNode, so these overloads
  // take the base pointer; it must be a node of this tree, as in OcTree.
  using Base = octomap::OccupancyOcTreeBase<ClusteredNdtOcTreeNode>;
  using Base::createNodeChild;
  using Base::getNodeChild;
  using Base::integrateHit;
  using Base::integrateMiss;
  using Base::nodeChildExists;
  using Base::nodeHasChildren;
  using Base::nodeToMaxLikelihood;
  using Base::pruneNode;
  using Base::readBinaryNode;
  using Base::updateNodeLogOdds;
  using Base::writeBinaryNode;
  ClusteredNdtOcTreeNode* createNodeChild(octomap::OcTreeNode* node, unsigned int child_idx) {
    return createNodeChild(own(node), child_idx);
  }
  ClusteredNdtOcTreeNode* getNodeChild(octomap::OcTreeNode* node, unsigned int child_idx) const {
    return getNodeChild(own(node), child_idx);
  }
  const ClusteredNdtOcTreeNode* getNodeChild(const octomap::OcTreeNode* node,
                                             unsigned int child_idx) const {
    return getNodeChild(own(node), child_idx);
  }
  bool nodeChildExists(const octomap::OcTreeNode* node, unsigned int child_idx) const {
    return nodeChildExists(own(node), child_idx);
  }
  bool nodeHasChildren(const octomap::OcTreeNode* node) const { return nodeHasChildren(own(node)); }
  bool isNodeCollapsible(const octomap::OcTreeNode* node) const { return isNodeCollapsible(own(node)); }
  void expandNode(octomap::OcTreeNode* node) { expandNode(own(node)); }
  bool pruneNode(octomap::OcTreeNode* node) { return pruneNode(own(node)); }
  void integrateHit(octomap::OcTreeNode* node) const { integrateHit(own(node)); }
  void integrateMiss(octomap::OcTreeNode* node) const { integrateMiss(own(node)); }
  void updateNodeLogOdds(octomap::OcTreeNode* node, const float& update) const {
    updateNodeLogOdds(own(node), update);
  }
  void nodeToMaxLikelihood(octomap::OcTreeNode* node) const { nodeToMaxLikelihood(own(node)); }
  void nodeToMaxLikelihood(octomap::OcTreeNode& node) const { nodeToMaxLikelihood(own(&node)); }
  std::istream& readBinaryNode(std::istream& s, octomap::OcTreeNode* node) {
    return readBinaryNode(s, own(node));
  }
  std::ostream& writeBinaryNode(std::ostream& s, const octomap::OcTreeNode* node) const {
    return writeBinaryNode(s, own(node));
  }
  /// Deletes a child and everything below it. Unlike OcTreeBaseImpl's own,
  /// which leaves the cell and cluster indices naming freed nodes, cells with
  /// a payload below it leave the indices and their clusters first.
  void deleteNodeChild(ClusteredNdtOcTreeNode* node, unsigned int child_idx);
  void deleteNodeChild(octomap::OcTreeNode* node, unsigned int child_idx) {
    deleteNodeChild(own(node), child_idx);
  }
  /// OcTree's: expands a pruned inner node into eight children of its value.
  /// Throws std::invalid_argument for a cell with a payload: such a cell is a
  /// leaf at the finest level, which OcTree's documentation says not to
  /// expand (its children would lie below the key resolution), and copying
  /// the payload eightfold would multiply its point counts.
  void expandNode(ClusteredNdtOcTreeNode* node) override;
  /// Pruning collapses only payload-free leaves: a Gaussian, labels or a
  /// cluster membership must never be merged away or copied eightfold.
  bool isNodeCollapsible(const ClusteredNdtOcTreeNode* node) const override;

  // ---- OcTree overrides ---------------------------------------------------------
  /// Nodes and payloads, plus the cluster and cell indices.
  size_t memoryUsage() const override;
  void clear() override;
  /// Hides OcTreeBaseImpl::deleteNode so the cell and cluster indices stay
  /// consistent with the nodes, and deletes whole subtrees correctly
  /// (OctoMap 1.9's own deleteNode leaves an emptied parent's child array
  /// behind, which aborts on the assertion in ~OcTreeDataNode).
  bool deleteNode(const octomap::OcTreeKey& key, unsigned int depth = 0);
  bool deleteNode(const octomap::point3d& value, unsigned int depth = 0);
  bool deleteNode(double x, double y, double z, unsigned int depth = 0);

  /// Same nodes (keys, depths, log-odds, payloads), same mode and settings,
  /// same clusters.
  bool operator==(const ClusteredNdtOcTree& rhs) const;
  bool operator!=(const ClusteredNdtOcTree& rhs) const { return !(*this == rhs); }

  /// Registers the type with OctoMap's AbstractOcTree factory (idempotent).
  /// The library does this when it is loaded; a static link or
  /// `--as-needed` can drop that, which the exported CMake target prevents
  /// by compiling a call to this into every consumer.
  static void registerTreeType();

  struct Internals;  // cell index and scan scratch space (src/core)

 private:
  static ClusteredNdtOcTreeNode* own(octomap::OcTreeNode* node) {
    return static_cast<ClusteredNdtOcTreeNode*>(node);
  }
  static const ClusteredNdtOcTreeNode* own(const octomap::OcTreeNode* node) {
    return static_cast<const ClusteredNdtOcTreeNode*>(node);
  }

  friend class NdtUpdate;
  friend std::unique_ptr<ClusteredNdtOcTree> readClusteredNdtOcTree(std::istream&, const std::string&);
  void readOtStream(std::istream& in, const std::string& source);
  // OctoMap's formats (OctoMapFormats.cpp).
  void readBinaryBody(std::istream& s, const detail::OctoMapHeader& h);
  void readBinaryNodeChecked(std::istream& s, ClusteredNdtOcTreeNode* node, unsigned depth, size_t& nodes);
  void readOcTreeBody(std::istream& s, const detail::OctoMapHeader& h);
  void readOcTreeNode(std::istream& s, ClusteredNdtOcTreeNode* node, unsigned depth, size_t& nodes);
  void adoptNodes(ClusteredNdtOcTree& fresh, double resolution);
  bool writePrunedBinary(std::ostream& s) const;
  void thresholdAndPruneForBinary();
  void rebuildIndices();
  bool deleteNodeRecursive(ClusteredNdtOcTreeNode* node, unsigned depth, unsigned max_depth,
                           const octomap::OcTreeKey& key);
  void deleteChildren(ClusteredNdtOcTreeNode* node);

  UpdateMode mode_ = UpdateMode::ClusteredNdtOm;
  NdtSensorModel sensor_model_;
  ClusteringSettings clustering_;
  unsigned threads_ = 1;
  uint64_t scan_count_ = 0;
  // Made by create() for OctoMap's factory and not yet read successfully: if
  // its read fails, AbstractOcTree::read loses the pointer, so the shell
  // drops OctoMap's 600 KB ray buffer before the error leaves readData.
  bool factory_shell_ = false;
  ScanUpdateStats last_stats_;
  ClusterIndex clusters_;
  std::unique_ptr<Internals> internals_;
};

/// Reads a native .ot file; the same errors as the file constructor.
std::unique_ptr<ClusteredNdtOcTree> readClusteredNdtOcTree(const std::string& ot_file);
/// Reads a native .ot from a stream (OctoMap's text header included);
/// `source` names it in errors. Throws cndt::MapFormatError.
std::unique_ptr<ClusteredNdtOcTree> readClusteredNdtOcTree(std::istream& in,
                                                           const std::string& source = "stream");

}  // namespace cndt
