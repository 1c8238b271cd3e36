#pragma once
// Lifelong update: a map of one traversal, updated scan by scan with a later
// traversal of the same place, and what it still holds of the objects that
// left in between (the paper shows this only as pictures).
//
// Which cells are an object's: occupied cells whose centre lies inside the
// object's ground-truth box grown by a margin AND whose majority label is
// the object's class and instance (or class and no instance, for labels
// without instance ids). Both, because either alone is wrong:
//   - the box alone counts the ground, kerb and neighbours' cells that the
//     box grazes (its bottom face is the road surface), which are rightly
//     occupied after the object left, and their number depends on where the
//     cell boundaries fall;
//   - the label alone is exact for the departed object's own cells (nothing
//     else carries its instance), but gives no bound on where to look; the
//     box keeps the count local and cheap.
// The default margin is half a cell diagonal, so every cell that holds a
// point of the object's surface is inside. Labels live on occupied cells
// only (every mode clears them when a cell turns free, octomap mode
// included), so "carries the label" also means "was occupied by the
// object's points"; ghosts (vacated C-NDT-OM members) are free and never
// count.
//
// Counted per scan of the update:
//   residual cells   of each departed object (status `left` in the later
//                    traversal's ground truth): its cells in the map before
//                    the update that are still occupied and still carry its label;
//   false removal    cells of objects that stayed (status `static`) that were
//                    occupied before the update and are not any more;
//   arrivals         occupied cells carrying the label of objects that
//                    arrived (status `arrived`).
// A departed object's former place is "seen" in a scan with at least
// min_rays_seen rays (sensor origin to point) through one of its former
// cells (the cells it had before the update): rays that would have hit the
// object, or given evidence about it, had it stayed. The scans needed to
// remove it count from the first such scan; how many scans saw it until
// then tells a glimpse from a look (an object mostly hidden behind another
// is first seen early, through a gap, and seen again only rarely).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/OcTreeKey.h>
#include <octomap/Pointcloud.h>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/sim/GroundTruth.h"

namespace cndt::eval {

struct LifelongSettings {
  /// Cells whose centre lies within an object's box grown by this count as
  /// the object's (m); negative: half a cell diagonal (0.52 m at 0.6 m).
  double box_margin_m = -1.0;
  /// Rays through a departed object's former cells that make its place
  /// seen in a scan (>= 1).
  size_t min_rays_seen = 10;
  /// A staying object that lost at least this share of its cells counts as
  /// damaged (wrongly removed with the departed one), in (0, 1].
  double damaged_fraction = 0.5;
};

struct DepartedObject {
  uint16_t instance = 0;
  uint16_t class_id = 0;
  std::string class_name;
  size_t initial_cells = 0;          ///< its cells in the map before the update
  long first_seen_scan = -1;         ///< -1: its former place was never seen
  /// First scan from which none of its cells remain to the end; -1: some remain.
  long removed_scan = -1;
  std::vector<uint32_t> residual;    ///< residual cells after each scan of the update
  std::vector<uint32_t> rays;        ///< rays through its former cells in each scan
  /// Scans that saw its place until it was removed (that scan included) or the end.
  size_t seen_scans = 0;
  /// Scans from first seen to removed, both counted (removed in the scan that
  /// first saw it: 1). 0: removed before its place was seen (or never
  /// mapped); -1: not removed by the end.
  long scansToRemove() const;
  size_t finalResidual() const { return residual.empty() ? initial_cells : residual.back(); }
};

struct StayingObject {
  uint16_t instance = 0;
  uint16_t class_id = 0;
  std::string class_name;
  size_t initial_cells = 0;      ///< its occupied cells before the update
  size_t removed_cells = 0;      ///< of those, not occupied after the last scan
  size_t max_removed_cells = 0;  ///< the most not occupied after any scan
};

struct ArrivedObject {
  uint16_t instance = 0;
  uint16_t class_id = 0;
  std::string class_name;
  size_t cells = 0;              ///< its occupied cells after the last scan
  long first_mapped_scan = -1;   ///< first scan after which it had a cell; -1: never
};

/// Totals after one scan of the update.
struct LifelongScan {
  size_t scan = 0;                 ///< index within the update (0-based)
  size_t residual_cells = 0;       ///< summed over departed objects
  size_t departed_seen = 0;        ///< departed objects whose place was seen so far
  size_t false_removed_cells = 0;  ///< summed over staying objects
  size_t arrived_cells = 0;        ///< summed over arrived objects
};

class LifelongEvaluation {
 public:
  /// `before`: the map before the update; `after`: ground truth of the
  /// traversal that updates it (objects.csv, boxes.csv of the later
  /// sequence: departed objects carry their former box at scan -1). Throws
  /// std::invalid_argument for settings out of range.
  LifelongEvaluation(const ClusteredNdtOcTree& before, const sim::GroundTruth& after,
                     const LifelongSettings& settings = {});

  /// After each scan of the update has been inserted into `map`: the scan's
  /// points (world frame) and origin, to tell when a former place is seen.
  void addScan(const ClusteredNdtOcTree& map, const octomap::Pointcloud& points, const octomap::point3d& origin);

  /// Departed objects, by instance (those with no cell before the update too).
  const std::vector<DepartedObject>& departed() const { return departed_; }
  const std::vector<StayingObject>& staying() const { return staying_; }
  const std::vector<ArrivedObject>& arrived() const { return arrived_; }
  const std::vector<LifelongScan>& scans() const { return scans_; }
  /// Staying objects that lost at least damaged_fraction of their cells by the end.
  size_t damagedStayingObjects() const;
  double boxMarginM() const { return margin_m_; }

 private:
  struct Tracked {
    sim::BoxRecord box;
    std::vector<octomap::OcTreeKey> cells;  // departed/staying: the cells before; arrived: box candidates
    Eigen::AlignedBox3d bounds;             // departed: the union of its cells' cubes
    std::vector<Eigen::AlignedBox3d> cubes; // departed: each cell's cube
  };
  LifelongSettings settings_;
  double margin_m_ = 0.0;
  std::vector<DepartedObject> departed_;
  std::vector<StayingObject> staying_;
  std::vector<ArrivedObject> arrived_;
  std::vector<Tracked> departed_cells_, staying_cells_, arrived_cells_;
  std::vector<LifelongScan> scans_;
};

}  // namespace cndt::eval
