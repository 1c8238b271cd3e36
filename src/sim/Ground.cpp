#include "cndt_octomap/sim/Ground.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cndt::sim {

GroundProfile::GroundProfile() : bands_{GroundBand{}} {}

GroundProfile::GroundProfile(std::vector<GroundBand> bands, std::vector<LaneMarking> markings)
    : bands_(std::move(bands)), markings_(std::move(markings)) {
  if (bands_.empty()) throw std::invalid_argument("ground profile needs at least one band");
  for (size_t i = 1; i < bands_.size(); ++i)
    if (!(bands_[i].y_max > bands_[i - 1].y_max))
      throw std::invalid_argument("ground bands must be sorted by increasing y_max");
  bands_.back().y_max = std::numeric_limits<double>::infinity();
}

size_t GroundProfile::bandAt(double y) const {
  // Few bands (under 15): a linear scan beats a binary search.
  size_t i = 0;
  while (y >= bands_[i].y_max) ++i;
  return i;
}

double GroundProfile::bandMin(size_t i) const {
  return i == 0 ? -std::numeric_limits<double>::infinity() : bands_[i - 1].y_max;
}

GroundHit GroundProfile::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max) const {
  GroundHit hit;
  size_t band = bandAt(o.y());
  if (o.z() < bands_[band].height_m) return hit;
  // Walk across the bands the ray's footprint crosses: in each, it may come
  // down onto the band's top; at a band edge it may meet the face of a
  // higher band (a kerb).
  for (;;) {
    double t_exit = std::numeric_limits<double>::infinity();
    if (d.y() > 0.0 && band + 1 < bands_.size())
      t_exit = (bands_[band].y_max - o.y()) / d.y();
    else if (d.y() < 0.0 && band > 0)
      t_exit = (bandMin(band) - o.y()) / d.y();
    if (d.z() < 0.0) {
      const double t_top = (bands_[band].height_m - o.z()) / d.z();
      if (t_top <= t_exit) {
        if (t_top > 0.0 && t_top < t_max) {
          hit.hit = true;
          hit.t = t_top;
          hit.band = band;
          hit.normal = Eigen::Vector3d::UnitZ();
        }
        return hit;
      }
    }
    if (t_exit >= t_max) return hit;
    const size_t next = d.y() > 0.0 ? band + 1 : band - 1;
    if (o.z() + t_exit * d.z() < bands_[next].height_m) {
      hit.hit = true;
      hit.t = t_exit;
      hit.band = next;
      hit.normal = Eigen::Vector3d(0.0, d.y() > 0.0 ? -1.0 : 1.0, 0.0);
      return hit;
    }
    band = next;
  }
}

float GroundProfile::reflectivityAt(size_t band, double x, double y) const {
  for (const auto& m : markings_) {
    if (std::abs(y - m.y) > 0.5 * m.width_m) continue;
    // Dashes: 3 m painted out of every 9 m.
    if (m.dashed && std::fmod(std::fmod(x, 9.0) + 9.0, 9.0) >= 3.0) continue;
    return 0.65f;
  }
  return bands_[band].reflectivity;
}

GroundProfile makeCrossSection(double y_start, const std::vector<BandSpec>& specs,
                               std::vector<LaneMarking> markings) {
  std::vector<GroundBand> bands;
  double y = y_start;
  for (size_t i = 0; i < specs.size(); ++i) {
    if (i > 0 && i + 1 < specs.size() && !(specs[i].width_m > 0.0))
      throw std::invalid_argument("ground band widths must be positive");
    GroundBand b;
    b.height_m = specs[i].height_m;
    b.class_id = specs[i].class_id;
    b.reflectivity = specs[i].reflectivity;
    if (i + 1 == specs.size()) {
      b.y_max = std::numeric_limits<double>::infinity();
    } else {
      if (i > 0) y += specs[i].width_m;
      b.y_max = y;
    }
    bands.push_back(b);
  }
  return GroundProfile(std::move(bands), std::move(markings));
}

}  // namespace cndt::sim
