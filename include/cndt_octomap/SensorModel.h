#pragma once
// Parameters of the NDT-OM sensor model, shared by the
// `ndt-om` and `c-ndt-om` modes, and the range limits of the points, which
// insertPointCloud applies in every mode. The `octomap` mode keeps OctoMap's
// own parameters (setProbHit, setClampingThresMin, ...) on the tree itself.
//
// The defaults drop no point, as OcTree drops none; kitti() holds the range
// limits of the paper's KITTI experiments, which `cndt map` and the
// evaluation start from.

#include <cstdint>
#include <limits>

namespace cndt {

struct NdtSensorModel {
  /// Strength of the free evidence of a ray through a Gaussian, in [0, 0.5]:
  /// p = 0.5 - eta * h * (1 - e).
  double eta = 0.2;
  /// Per-point probability that the endpoint cell is occupied.
  double prob_hit = 0.6;
  /// Per-point probability for a traversed cell that has no valid Gaussian.
  double prob_miss = 0.4;
  /// Range noise of the sensor (m); s = sensor_noise_m + 0.5 |x_ML - origin| / 30.
  double sensor_noise_m = 0.06;
  /// Upper log-odds clamp (the reference's 255).
  double clamp_max_log_odds = 255.0;
  /// Lower log-odds clamp, a setting of its own: the reference's symmetric
  /// -255 keeps cells that were long seen free from ever turning occupied
  /// again (nothing can arrive) and keeps distant free cells from pruning.
  /// The default is chosen by measurement (docs/design.md, "Choosing the free clamp").
  double clamp_min_log_odds = -10.0;
  /// Cap on a cell's point count N: past it old moments are down-weighted,
  /// so a cell keeps adapting (the reference's 10000).
  double max_point_count = 10000.0;
  /// Points a cell needs before its Gaussian is used by the ray model.
  uint32_t min_points_for_gaussian = 3;
  /// Covariance eigenvalues are raised to at least lambda_max / this.
  double eigenvalue_ratio = 1000.0;
  /// Points closer than this to the sensor are dropped (m), in every mode.
  double min_range_m = 0.0;
  /// Points farther than this are no hits (m), in every mode; a positive
  /// `maxrange` argument of insertPointCloud overrides it. In OctoMap mode it
  /// is OcTree's maxrange: the rays of farther points still clear free space
  /// up to it. Infinite: no limit (OcTree's maxrange -1).
  double max_range_m = std::numeric_limits<double>::infinity();
  /// p_th: a pass with Gaussian likelihood h above this is decisive: its free
  /// evidence speaks for the whole object (C-NDT-OM) and counts as a miss in
  /// the membership evidence.
  double decisive_likelihood = 0.5;
  /// Decisive means h (1 - e) > p_th rather than the paper's h > p_th. A ray
  /// that grazes a cell's Gaussian just before its own endpoint (e ~ 1) has
  /// p ~ 0.5: it says nothing about the cell being empty, yet with h > p_th
  /// alone it counts as a miss in the membership evidence. On car roofs
  /// such grazing passes lowered the memberships of cells that, hidden
  /// later, then kept a departed car in the map for 7 extra scans
  /// (docs/design.md, the table of departures from the paper).
  bool decisive_needs_free_evidence = true;
  /// A traversed cell that has no Gaussian in the map yet but is hit in this
  /// scan is judged by the scan's own Gaussian of it. The reference updates
  /// one local cell at a time, so a cell hit earlier in the same scan already
  /// has a Gaussian when later rays pass it (and it loads the first scan with
  /// no rays at all); this gives that protection independently of the order.
  /// Off: such cells take p_miss per point, which erodes surfaces (ground,
  /// car sides) wherever rays graze them on their first scan.
  bool judge_new_cells_by_scan_gaussian = true;
  /// Lower bound on p of a pass, so that eta = 0.5 with h = 1, e = 0 gives a
  /// finite logit.
  double min_pass_probability = 0.01;

  /// The defaults with the range limits of the paper's KITTI experiments,
  /// the reference's scan range for the Velodyne HDL-64E on the KITTI car:
  /// points closer than 2.5 m are dropped, and 120 m is the sensor's range.
  /// `cndt map` and the evaluation runners start from it.
  static NdtSensorModel kitti() {
    NdtSensorModel m;
    m.min_range_m = 2.5;
    m.max_range_m = 120.0;
    return m;
  }
  /// The reference's experiment settings, for reproducing the paper: kitti()
  /// with its symmetric +-255 clamp and the paper's decisive test h > p_th.
  /// (New cells stay judged by the scan's Gaussian: the order-independent
  /// form of the reference's one-local-cell-at-a-time update.)
  static NdtSensorModel paper() {
    NdtSensorModel m = kitti();
    m.clamp_min_log_odds = -255.0;
    m.decisive_needs_free_evidence = false;
    return m;
  }
  /// The settings recommended for cleaning maps of dynamic objects (with
  /// pose refinement and a fine resolution, docs/cleaning.md): kitti() with
  /// a near-neutral p_miss = 0.49 and a deeper free clamp of -30. With a few
  /// centimetres of residual pose error, rays pass just in front of walls,
  /// parked cars and vegetation through cells that hold too few points for
  /// a Gaussian yet; at the mapping default p_miss = 0.4 each such pass
  /// erodes the static world. A moving object's cells are hit often enough
  /// to have Gaussians, so the rays through it still clear it through the
  /// NDT pass model (eta), and with it its cluster. The deeper clamp lets
  /// space seen free for long resist a few stray hits.
  static NdtSensorModel cleaning() {
    NdtSensorModel m = kitti();
    m.prob_miss = 0.49;
    m.clamp_min_log_odds = -30.0;
    return m;
  }
  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const;
};

}  // namespace cndt
