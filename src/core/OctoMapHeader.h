#pragma once
// OctoMap's text headers: "# Octomap OcTree file" (.ot, written by
// AbstractOcTree::write) and "# Octomap OcTree binary file" (.bt, written by
// writeBinary), each followed by "id", "size", "res" lines and "data".
// Read here without printing (OctoMap's own readers report through their
// logging macros) and with typed errors.

#include <iosfwd>
#include <string>

namespace cndt::detail {

struct OctoMapHeader {
  bool binary = false;  ///< .bt (occupancy bits) rather than .ot (a tree's own node data)
  std::string id;       ///< the tree type, e.g. "OcTree", "ClusteredNdtOcTree"
  unsigned long long size = 0;  ///< nodes
  double res = 0.0;
};

/// Reads the header up to and including the "data" line. Throws
/// cndt::MapFormatError if the stream is neither an .ot nor a .bt, or the
/// header is truncated or malformed.
OctoMapHeader readOctoMapHeader(std::istream& s);

/// Writes the header OctoMap writes, byte for byte.
void writeOctoMapHeader(std::ostream& s, bool binary, const std::string& id, unsigned long long size,
                        double res);

}  // namespace cndt::detail
