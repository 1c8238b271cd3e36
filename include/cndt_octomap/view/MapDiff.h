#pragma once
// What an update changed between two maps of the same place (a map and the
// same map after `cndt map --update`), cell by cell and object by object.
//
// A leaf occupied in the first map is *removed* when the second map does not
// hold it as occupied (the node at its key and depth there is free, unknown,
// or an inner node with no occupied leaf below), *kept* otherwise; a leaf
// occupied in the second map is *added* when the first does not hold it as
// occupied. Removed cells are grouped into the objects they belonged to in
// the first map: the (class, instance) of the cell's majority label where the
// labels carry instance ids, else its cluster, else only its class.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/view/CellTable.h"

namespace cndt::view {

enum class CellChange : uint8_t { Kept = 0, Removed = 1, Added = 2 };

/// An object of the first map that lost cells.
struct RemovedObject {
  enum class Kind : uint8_t { Instance, Cluster, Class };
  Kind kind = Kind::Class;
  uint16_t label = 0;     ///< semantic class
  uint16_t instance = 0;  ///< Kind::Instance: the instance id
  uint32_t cluster = 0;   ///< Kind::Cluster: the cluster id in the first map
  size_t cells = 0;       ///< occupied leaves of the object in the first map
  size_t removed = 0;     ///< of those, the removed ones
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< mean centre of the removed leaves (m)
};

struct MapDiff {
  size_t removed = 0;  ///< leaves occupied in the first map only
  size_t added = 0;    ///< leaves occupied in the second map only
  size_t kept = 0;     ///< leaves of the first map still occupied in the second
  /// Objects with removed cells: instances and clusters first, by removed
  /// cells (most first), then the class-only groups.
  std::vector<RemovedObject> removed_objects;
};

/// The change of each cell of both tables, aligned with them, and the index
/// of the same leaf (same first key and depth) in the other table, or
/// kNoMatch. Throws std::invalid_argument if the resolutions differ.
struct CellTableDiff {
  static constexpr uint32_t kNoMatch = 0xFFFFFFFFu;
  std::vector<CellChange> first;   ///< Kept or Removed, per cell of the first table
  std::vector<CellChange> second;  ///< Kept or Added, per cell of the second table
  std::vector<uint32_t> first_match, second_match;
  MapDiff summary;
};
CellTableDiff diffCellTables(const ClusteredNdtOcTree& first_tree, const CellTable& first,
                             const ClusteredNdtOcTree& second_tree, const CellTable& second);

/// The summary alone. Throws std::invalid_argument if the resolutions differ.
MapDiff diffMaps(const ClusteredNdtOcTree& first, const ClusteredNdtOcTree& second);

}  // namespace cndt::view
