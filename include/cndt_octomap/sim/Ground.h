#pragma once
// The ground of a straight street: a cross-section that varies with y only
// (bands of road, parking, sidewalk, terrain side by side along the x axis,
// each at its own height), extending without end in x. Raised bands step up
// with a vertical face, the kerb. Rays meet this ground analytically, so the
// largest surface of every scan costs a few comparisons per ray.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace cndt::sim {

/// One band of the cross-section, from the previous band's y_max (or -inf)
/// to its own y_max (+inf for the last band).
struct GroundBand {
  double y_max = std::numeric_limits<double>::infinity();  ///< m, world y
  double height_m = 0.0;                                   ///< surface z, m
  uint16_t class_id = 72;                                  ///< SemanticKITTI class (road 40, sidewalk 48, ...)
  float reflectivity = 0.2f;
};

/// A painted line on the road (brighter returns, label unchanged: SemanticKITTI
/// rarely labels markings separately from the road in the odometry data).
struct LaneMarking {
  double y = 0.0;        ///< centre of the line, m
  double width_m = 0.15;
  bool dashed = false;   ///< 3 m painted, 6 m gap
};

struct GroundHit {
  bool hit = false;
  double t = 0.0;                                          ///< ray parameter
  size_t band = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();       ///< up, or +-y on a kerb face
};

class GroundProfile {
 public:
  /// Flat terrain at z = 0 everywhere.
  GroundProfile();
  /// Bands sorted by y_max, the last with y_max = +inf. Throws
  /// std::invalid_argument when unsorted or empty.
  explicit GroundProfile(std::vector<GroundBand> bands, std::vector<LaneMarking> markings = {});

  const std::vector<GroundBand>& bands() const { return bands_; }
  const std::vector<LaneMarking>& markings() const { return markings_; }

  size_t bandAt(double y) const;
  double heightAt(double y) const { return bands_[bandAt(y)].height_m; }
  uint16_t classAt(double y) const { return bands_[bandAt(y)].class_id; }
  /// Lower y bound of band i (-inf for the first).
  double bandMin(size_t i) const;

  /// First ground surface (top of a band or a kerb face) hit by o + t d with
  /// 0 < t < t_max. A ray that starts below the surface does not hit.
  GroundHit intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max) const;

  /// Reflectivity at a point on the ground (markings included).
  float reflectivityAt(size_t band, double x, double y) const;

 private:
  std::vector<GroundBand> bands_;
  std::vector<LaneMarking> markings_;
};

/// One band of a cross-section given by width, for makeCrossSection.
struct BandSpec {
  double width_m = 0.0;
  double height_m = 0.0;
  uint16_t class_id = 72;
  float reflectivity = 0.2f;
};
/// Builds a cross-section from -y to +y: the first band covers (-inf, y_start),
/// each following band the next width_m, and the last band extends to +inf
/// (the first and last widths are ignored).
GroundProfile makeCrossSection(double y_start, const std::vector<BandSpec>& bands,
                               std::vector<LaneMarking> markings = {});

}  // namespace cndt::sim
