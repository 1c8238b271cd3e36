#pragma once
// Byte layout of one node in the native .ot format, shared by the node's
// own readData/writeData and the tree's CRC-checked serializer:
//   float log_odds | uint8 flags (bit 0: payload) | payload:
//   float N | 3 float mean | 6 float scatter | uint8 n_labels |
//   n x (uint32 label, float weight) | uint32 cluster | float membership |
//   float hits | float passes
// Derived state (inverse covariance, Gaussian validity) is not stored.

#include <cmath>

#include "BinaryStream.h"
#include "cndt_octomap/ClusteredNdtOcTreeNode.h"

namespace cndt::detail {

constexpr uint8_t kNodeHasPayload = 1u;

template <class Writer>
void writeNodeData(Writer& w, const ClusteredNdtOcTreeNode& node) {
  w.put(node.getLogOdds());
  const NdtCell* c = node.payload();
  w.put(static_cast<uint8_t>(c ? kNodeHasPayload : 0u));
  if (!c) return;
  w.put(c->moments.count);
  for (float v : c->moments.mean) w.put(v);
  for (float v : c->moments.scatter) w.put(v);
  const int n = c->labels.size();
  w.put(static_cast<uint8_t>(n));
  for (int i = 0; i < n; ++i) {
    w.put(c->labels.entry(i).label);
    w.put(c->labels.entry(i).weight);
  }
  w.put(c->cluster);
  w.put(c->membership);
  w.put(c->hits);
  w.put(c->passes);
}

/// Throws MapFormatError on truncated data or values no map can hold.
template <class Reader>
void readNodeData(Reader& r, ClusteredNdtOcTreeNode& node) {
  const float log_odds = r.template get<float>("node log-odds");
  if (!std::isfinite(log_odds)) throw MapFormatError("corrupt map data: non-finite log-odds");
  node.setLogOdds(log_odds);
  const uint8_t flags = r.template get<uint8_t>("node flags");
  if (flags & ~kNodeHasPayload) throw MapFormatError("corrupt map data: unknown node flags");
  if (!(flags & kNodeHasPayload)) {
    node.clearPayload();
    return;
  }
  NdtCell& c = node.ensurePayload();
  c = NdtCell{};
  c.moments.count = r.template get<float>("cell point count");
  for (float& v : c.moments.mean) v = r.template get<float>("cell mean");
  for (float& v : c.moments.scatter) v = r.template get<float>("cell scatter");
  bool ok = std::isfinite(c.moments.count) && c.moments.count >= 0.0f;
  for (float v : c.moments.mean) ok = ok && std::isfinite(v);
  for (float v : c.moments.scatter) ok = ok && std::isfinite(v);
  if (!ok) throw MapFormatError("corrupt map data: invalid cell moments");
  const uint8_t n = r.template get<uint8_t>("label count");
  if (n > LabelHistogram::kCapacity) throw MapFormatError("corrupt map data: too many labels in a cell");
  for (int i = 0; i < n; ++i) {
    const uint32_t label = r.template get<uint32_t>("label");
    const float weight = r.template get<float>("label weight");
    if (!(weight > 0.0f) || !std::isfinite(weight))
      throw MapFormatError("corrupt map data: invalid label weight");
    c.labels.add(label, weight);
  }
  c.cluster = r.template get<uint32_t>("cluster id");
  c.membership = r.template get<float>("membership");
  c.hits = r.template get<float>("hit count");
  c.passes = r.template get<float>("pass count");
  if (!(c.membership >= 0.0f && c.membership <= 1.0f) || !(c.hits >= 0.0f) ||
      !(c.passes >= 0.0f) || !std::isfinite(c.hits) || !std::isfinite(c.passes))
    throw MapFormatError("corrupt map data: invalid membership or evidence counts");
}

}  // namespace cndt::detail
