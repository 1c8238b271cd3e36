// ClusteredNdtOcTree: construction, settings, registration with OctoMap's
// factory, copies, indices and OcTree overrides. The per-scan update is in
// NdtUpdate.cpp, the file format in TreeSerialization.cpp.

#include "cndt_octomap/ClusteredNdtOcTree.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "NdtUpdate.h"
#include "RangeLimits.h"
#include "SettingsFields.h"
#include "TreeInternals.h"
#include "cndt_octomap/RegisterTreeTypes.h"

namespace cndt {

ClusteredNdtOcTree::ClusteredNdtOcTree(double resolution)
    : octomap::OccupancyOcTreeBase<ClusteredNdtOcTreeNode>(resolution),
      internals_(std::make_unique<Internals>()) {}

ClusteredNdtOcTree::ClusteredNdtOcTree(const ClusteredNdtOcTree& rhs)
    : octomap::OccupancyOcTreeBase<ClusteredNdtOcTreeNode>(rhs),  // deep copy via the node's copy constructor
      mode_(rhs.mode_),
      sensor_model_(rhs.sensor_model_),
      clustering_(rhs.clustering_),
      threads_(rhs.threads_),
      scan_count_(rhs.scan_count_),
      last_stats_(rhs.last_stats_),
      internals_(std::make_unique<Internals>()) {
  clusters_.restore(rhs.clusters_.snapshot());
  rebuildIndices();
}

ClusteredNdtOcTree& ClusteredNdtOcTree::operator=(const ClusteredNdtOcTree& rhs) {
  if (this == &rhs) return *this;
  ClusteredNdtOcTree copy(rhs);
  this->clear();
  this->setResolution(rhs.getResolution());
  this->swapContent(copy);  // root and size
  this->clamping_thres_min = rhs.clamping_thres_min;
  this->clamping_thres_max = rhs.clamping_thres_max;
  this->prob_hit_log = rhs.prob_hit_log;
  this->prob_miss_log = rhs.prob_miss_log;
  this->occ_prob_thres_log = rhs.occ_prob_thres_log;
  mode_ = copy.mode_;
  sensor_model_ = copy.sensor_model_;
  clustering_ = copy.clustering_;
  threads_ = copy.threads_;
  scan_count_ = copy.scan_count_;
  last_stats_ = copy.last_stats_;
  std::swap(clusters_, copy.clusters_);
  std::swap(internals_, copy.internals_);
  return *this;
}

ClusteredNdtOcTree::~ClusteredNdtOcTree() = default;

ClusteredNdtOcTree* ClusteredNdtOcTree::create() const {
  auto* tree = new ClusteredNdtOcTree(this->resolution);
  tree->factory_shell_ = true;
  return tree;
}

void ClusteredNdtOcTree::setSensorModel(const NdtSensorModel& model) {
  model.validate();
  sensor_model_ = model;
  // The ray model's Gaussians depend on the regularisation settings.
  NdtUpdate::refreshAllGaussians(*this);
}

void ClusteredNdtOcTree::setClusteringSettings(const ClusteringSettings& settings) {
  settings.validate();
  clustering_ = settings;
}

void ClusteredNdtOcTree::setThreadCount(unsigned threads) {
  if (threads == 0) throw std::invalid_argument("thread count must be >= 1");
  threads_ = threads;
}

// ---- updates -------------------------------------------------------------------

void ClusteredNdtOcTree::insertPointCloud(const octomap::Pointcloud& scan,
                                          const octomap::point3d& sensor_origin, double maxrange,
                                          bool lazy_eval, bool discretize) {
  if (mode_ != UpdateMode::OctoMap) {
    NdtUpdate(*this).run(scan, nullptr, sensor_origin, maxrange);
    return;
  }
  // OctoMap's own update, unchanged (node for node the OcTree map), on the
  // points the range limits keep. (Its ray buffer is gone only from a
  // factory shell whose read failed.)
  const double max_range = detail::octoMapMaxRange(maxrange, sensor_model_);
  ScanUpdateStats stats;
  stats.points_in = scan.size();
  const octomap::Pointcloud* points = &scan;
  octomap::Pointcloud kept;
  if (sensor_model_.min_range_m > 0.0) {
    stats.points_skipped =
        detail::keepPointsFromRange(scan, nullptr, sensor_origin, sensor_model_.min_range_m, kept, nullptr);
    points = &kept;
  }
  stats.points_skipped += detail::countPointsBeyond(*points, sensor_origin, max_range);
  stats.points_used = stats.points_in - stats.points_skipped;
  if (this->keyrays.empty()) this->keyrays.resize(1);
  Base::insertPointCloud(*points, sensor_origin, max_range, lazy_eval, discretize);
  last_stats_ = stats;
  ++scan_count_;
}

void ClusteredNdtOcTree::insertPointCloud(const octomap::Pointcloud& points,
                                          const std::vector<uint32_t>& labels,
                                          const octomap::point3d& origin, double maxrange) {
  if (labels.size() != points.size())
    throw std::invalid_argument("insertPointCloud: " + std::to_string(points.size()) +
                                " points but " + std::to_string(labels.size()) + " labels");
  if (mode_ != UpdateMode::OctoMap) {
    NdtUpdate(*this).run(points, labels.data(), origin, maxrange);
    return;
  }
  const double max_range = detail::octoMapMaxRange(maxrange, sensor_model_);
  if (sensor_model_.min_range_m <= 0.0) {
    NdtUpdate(*this).runOctoMapLabelled(points, labels.data(), origin, max_range);
    return;
  }
  octomap::Pointcloud kept;
  std::vector<uint32_t> kept_labels;
  const size_t closer =
      detail::keepPointsFromRange(points, labels.data(), origin, sensor_model_.min_range_m, kept, &kept_labels);
  NdtUpdate(*this).runOctoMapLabelled(kept, kept_labels.data(), origin, max_range);
  last_stats_.points_in = points.size();
  last_stats_.points_skipped += closer;
}

// ---- indices -------------------------------------------------------------------

const ClusteredNdtOcTreeNode* ClusteredNdtOcTree::findCell(const octomap::OcTreeKey& key) const {
  auto* const* node = internals_->cells.find(detail::packKey(key));
  return node ? *node : nullptr;
}

size_t ClusteredNdtOcTree::payloadCellCount() const { return internals_->cells.size(); }

void ClusteredNdtOcTree::rebuildIndices() {
  internals_->cells.clear();
  clusters_.forEachRoot([](uint32_t, ClusterIndex::Cluster& c) { c.members.clear(); });
  if (!this->root) return;
  for (auto it = this->begin_leafs(), end = this->end_leafs(); it != end; ++it) {
    ClusteredNdtOcTreeNode& node = *it;
    NdtCell* cell = node.payload();
    if (!cell) continue;
    const octomap::OcTreeKey key = it.getKey();
    internals_->cells.insert(detail::packKey(key), &node);
    if (cell->cluster != 0) clusters_.addMember(cell->cluster, key);
  }
}

size_t ClusteredNdtOcTree::memoryUsage() const {
  return octomap::OccupancyOcTreeBase<ClusteredNdtOcTreeNode>::memoryUsage() +
         internals_->cells.size() * sizeof(NdtCell) + internals_->cells.memoryUsage() +
         clusters_.memoryUsage();
}

void ClusteredNdtOcTree::clear() {
  octomap::OccupancyOcTreeBase<ClusteredNdtOcTreeNode>::clear();
  internals_->cells.clear(1024);
  clusters_.clear();
}

bool ClusteredNdtOcTree::deleteNode(const octomap::OcTreeKey& key, unsigned int depth) {
  if (!this->root) return true;
  if (depth == 0) depth = this->tree_depth;
  // Forget the payload cells below the node first, so no index names a
  // deleted node.
  octomap::OcTreeKey min_key, max_key;
  const unsigned shift = this->tree_depth - depth;
  for (int a = 0; a < 3; ++a) {
    min_key[a] = static_cast<octomap::key_type>((key[a] >> shift) << shift);
    max_key[a] = static_cast<octomap::key_type>(min_key[a] + ((1u << shift) - 1));
  }
  std::vector<octomap::OcTreeKey> doomed;
  for (auto it = this->begin_leafs_bbx(min_key, max_key), end = this->end_leafs_bbx(); it != end; ++it)
    if (it->hasPayload()) doomed.push_back(it.getKey());
  for (const auto& k : doomed) detail::forgetCell(internals_->cells, clusters_, k);
  deleteNodeRecursive(this->root, 0, depth, key);
  return true;
}

void ClusteredNdtOcTree::deleteChildren(ClusteredNdtOcTreeNode* node) {
  if (!node->children) return;
  for (unsigned i = 0; i < 8; ++i) {
    if (!this->nodeChildExists(node, i)) continue;
    deleteChildren(this->getNodeChild(node, i));
    Base::deleteNodeChild(node, i);
  }
  delete[] node->children;
  node->children = nullptr;
}

bool ClusteredNdtOcTree::deleteNodeRecursive(ClusteredNdtOcTreeNode* node, unsigned depth,
                                             unsigned max_depth, const octomap::OcTreeKey& key) {
  if (depth >= max_depth) return true;
  const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(this->tree_depth - 1 - depth));
  if (!this->nodeChildExists(node, pos)) {
    if (!this->nodeHasChildren(node) && node != this->root)
      this->expandNode(node);  // a pruned node: delete one part of it
    else
      return false;
  }
  ClusteredNdtOcTreeNode* child = this->getNodeChild(node, pos);
  if (!deleteNodeRecursive(child, depth + 1, max_depth, key)) return false;
  deleteChildren(child);
  Base::deleteNodeChild(node, pos);
  if (!this->nodeHasChildren(node)) {
    delete[] node->children;
    node->children = nullptr;
    return true;  // an emptied inner node goes too, as in OctoMap
  }
  node->updateOccupancyChildren();
  return false;
}

bool ClusteredNdtOcTree::deleteNode(const octomap::point3d& value, unsigned int depth) {
  octomap::OcTreeKey key;
  if (!this->coordToKeyChecked(value, key)) return false;
  return deleteNode(key, depth);
}

bool ClusteredNdtOcTree::deleteNode(double x, double y, double z, unsigned int depth) {
  return deleteNode(octomap::point3d(static_cast<float>(x), static_cast<float>(y),
                                     static_cast<float>(z)),
                    depth);
}

void ClusteredNdtOcTree::deleteNodeChild(ClusteredNdtOcTreeNode* node, unsigned int child_idx) {
  ClusteredNdtOcTreeNode* child = this->getNodeChild(node, child_idx);
  // The payload cells below the child leave the cell index and their
  // clusters first. The index maps keys to nodes, so their keys are found
  // by one pass over it, and only when the subtree holds a payload at all.
  std::vector<const ClusteredNdtOcTreeNode*> doomed;
  std::vector<const ClusteredNdtOcTreeNode*> stack{child};
  while (!stack.empty()) {
    const ClusteredNdtOcTreeNode* n = stack.back();
    stack.pop_back();
    if (n->hasPayload()) doomed.push_back(n);
    for (unsigned i = 0; i < 8; ++i)
      if (this->nodeChildExists(n, i)) stack.push_back(this->getNodeChild(n, i));
  }
  if (!doomed.empty()) {
    std::sort(doomed.begin(), doomed.end());
    std::vector<octomap::OcTreeKey> keys;
    internals_->cells.forEach([&](uint64_t packed, ClusteredNdtOcTreeNode* n) {
      if (std::binary_search(doomed.begin(), doomed.end(), n)) keys.push_back(detail::unpackKey(packed));
    });
    for (const auto& k : keys) detail::forgetCell(internals_->cells, clusters_, k);
  }
  // OcTreeBaseImpl's deleteNodeChild frees the child alone: its own children
  // would be leaked (and trip ~OcTreeDataNode's assertion). Free them first.
  deleteChildren(child);
  Base::deleteNodeChild(node, child_idx);
}

void ClusteredNdtOcTree::expandNode(ClusteredNdtOcTreeNode* node) {
  if (node->hasPayload())
    throw std::invalid_argument(
        "expandNode: the node is a map cell with a payload (a leaf at the finest level); only pruned "
        "inner nodes can be expanded");
  Base::expandNode(node);
}

bool ClusteredNdtOcTree::isNodeCollapsible(const ClusteredNdtOcTreeNode* node) const {
  if (!Base::isNodeCollapsible(node)) return false;
  for (unsigned i = 0; i < 8; ++i)
    if (this->getNodeChild(node, i)->hasPayload()) return false;
  return true;
}

namespace {

bool sameSensorModel(const NdtSensorModel& a, const NdtSensorModel& b) {
  return detail::sameFields(a, b, detail::kSensorModelFields);
}

bool sameClustering(const ClusteringSettings& a, const ClusteringSettings& b) {
  return detail::sameFields(a, b, detail::kClusteringFields);
}

bool sameClusters(const ClusterIndex& a, const ClusterIndex& b) {
  const auto sa = a.snapshot(), sb = b.snapshot();
  if (sa.id_capacity != sb.id_capacity || sa.live.size() != sb.live.size()) return false;
  for (size_t i = 0; i < sa.live.size(); ++i) {
    const auto &x = sa.live[i], &y = sb.live[i];
    if (x.id != y.id || x.label != y.label || x.instance != y.instance) return false;
    if (a.cluster(x.id).members.size() != b.cluster(y.id).members.size()) return false;
  }
  return true;
}

}  // namespace

bool ClusteredNdtOcTree::operator==(const ClusteredNdtOcTree& rhs) const {
  return mode_ == rhs.mode_ && scan_count_ == rhs.scan_count_ &&
         sameSensorModel(sensor_model_, rhs.sensor_model_) &&
         sameClustering(clustering_, rhs.clustering_) && sameClusters(clusters_, rhs.clusters_) &&
         this->clamping_thres_min == rhs.clamping_thres_min &&
         this->clamping_thres_max == rhs.clamping_thres_max &&
         this->prob_hit_log == rhs.prob_hit_log && this->prob_miss_log == rhs.prob_miss_log &&
         this->occ_prob_thres_log == rhs.occ_prob_thres_log &&
         octomap::OccupancyOcTreeBase<ClusteredNdtOcTreeNode>::operator==(rhs);
}

// ---- registration with OctoMap's factory ------------------------------------------

void ClusteredNdtOcTree::registerTreeType() {
  static std::once_flag once;
  std::call_once(once, [] {
    // The prototype belongs to OctoMap's class-id map for the life of the
    // process, as OcTree's own does.
    auto* prototype = new ClusteredNdtOcTree(0.1);
    prototype->clearKeyRays();
    octomap::AbstractOcTree::registerTreeType(prototype);
  });
}

void registerTreeTypes() { ClusteredNdtOcTree::registerTreeType(); }

namespace {
// Registers the type when the library is loaded (shared library, or the
// object file pulled into a static link).
const bool registered_at_load = (ClusteredNdtOcTree::registerTreeType(), true);
}  // namespace

}  // namespace cndt
