#pragma once
// The solid primitives a simulated scene is built from: boxes, elliptic
// cylinders and ellipsoids, each turned about the vertical axis only. Street
// scenes need nothing else (cars are boxes, poles cylinders, tree crowns
// ellipsoids), and yaw-only rotation keeps the ray tests a 2D rotation plus
// an axis-aligned test.

#include <Eigen/Core>
#include <cstdint>

namespace cndt::sim {

enum class ShapeKind : uint8_t {
  Box,        ///< half_size = half extents along the shape's x, y, z
  Cylinder,   ///< vertical elliptic cylinder: semi-axes half_size.x/.y, half height half_size.z
  Ellipsoid,  ///< semi-axes half_size.x, .y, .z
};

/// A primitive in the frame of the object that owns it (x forward, y left,
/// z up, origin on the ground under the object's centre).
struct Shape {
  ShapeKind kind = ShapeKind::Box;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();        ///< m, object frame
  Eigen::Vector3d half_size = Eigen::Vector3d::Constant(0.5);  ///< m
  double yaw = 0.0;                                        ///< rad, about z, relative to the object
  float reflectivity = 0.3f;  ///< in [0,1]: what the intensity model scales
};

/// A primitive placed in the world, with the label that a ray hitting it returns.
struct WorldShape {
  ShapeKind kind = ShapeKind::Box;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();            ///< m, world frame
  Eigen::Vector3d half_size = Eigen::Vector3d::Constant(0.5);  ///< m
  double cos_yaw = 1.0, sin_yaw = 0.0;  ///< world yaw of the shape's x axis
  uint32_t label = 0;                   ///< SemanticKITTI encoding (class | instance << 16)
  float reflectivity = 0.3f;

  /// Axis-aligned world bounds (m).
  Eigen::Vector3d boundsMin() const;
  Eigen::Vector3d boundsMax() const;
};

/// Places `shape` of an object whose origin is at (x, y, z) with heading `yaw`.
WorldShape placeShape(const Shape& shape, double x, double y, double z, double yaw, uint32_t label);

/// Distance t in (0, t_max) along the ray o + t d at which it enters `shape`
/// from outside; false when it does not. A shape that contains the origin is
/// not hit (the sensor sees surfaces from outside). `d` need not be unit
/// length; t is in units of |d|.
bool intersectRay(const WorldShape& shape, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                  double t_max, double& t_hit);

/// Outward unit normal of the surface point of `shape` nearest to `p`.
Eigen::Vector3d surfaceNormal(const WorldShape& shape, const Eigen::Vector3d& p);

/// Distance from `p` to the surface of `shape` (m). Exact for boxes and for
/// cylinders with a circular section; for ellipsoids and elliptic sections a
/// first-order estimate, exact on the surface and accurate near it.
double distanceToSurface(const WorldShape& shape, const Eigen::Vector3d& p);

/// True when `p` lies inside `shape` (or on its surface).
bool contains(const WorldShape& shape, const Eigen::Vector3d& p);

}  // namespace cndt::sim
