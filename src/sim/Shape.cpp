#include "cndt_octomap/sim/Shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cndt::sim {
namespace {

constexpr double kParallel = 1e-12;  // |direction component| below which a ray runs parallel to a face

/// World offset or direction turned into the shape's frame (yaw only).
Eigen::Vector3d toLocal(const WorldShape& s, const Eigen::Vector3d& v) {
  return {s.cos_yaw * v.x() + s.sin_yaw * v.y(), -s.sin_yaw * v.x() + s.cos_yaw * v.y(), v.z()};
}
Eigen::Vector3d toWorld(const WorldShape& s, const Eigen::Vector3d& v) {
  return {s.cos_yaw * v.x() - s.sin_yaw * v.y(), s.sin_yaw * v.x() + s.cos_yaw * v.y(), v.z()};
}

/// Narrows [t_near, t_far] to where p + t v lies within [-h, h].
bool clipSlab(double p, double v, double h, double& t_near, double& t_far) {
  if (std::abs(v) < kParallel) return std::abs(p) <= h;
  const double inv = 1.0 / v;
  double t1 = (-h - p) * inv;
  double t2 = (h - p) * inv;
  if (t1 > t2) std::swap(t1, t2);
  t_near = std::max(t_near, t1);
  t_far = std::min(t_far, t2);
  return t_near <= t_far;
}

/// Roots of a t^2 + b t + c = 0 (a > 0) into [t1, t2]; false without real roots.
bool quadraticRoots(double a, double b, double c, double& t1, double& t2) {
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return false;
  // The cancellation-free form: q = -(b + sign(b) sqrt(disc)) / 2.
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  if (q == 0.0) {
    t1 = t2 = 0.0;
    return true;
  }
  t1 = q / a;
  t2 = c / q;
  if (t1 > t2) std::swap(t1, t2);
  return true;
}

/// Signed distance of the 2D point (radial, vertical) outside-positive, for
/// shapes given by a radial excess and a vertical excess.
double combineExcess(double dr, double dz) {
  const double ox = std::max(dr, 0.0), oz = std::max(dz, 0.0);
  return std::sqrt(ox * ox + oz * oz) + std::min(std::max(dr, dz), 0.0);
}

/// First-order distance to the level set {f = 1} of f(q) = |q / a| in the
/// dimensions selected (2 = x, y only; 3 = x, y, z).
double ellipticExcess(const Eigen::Vector3d& q, const Eigen::Vector3d& a, int dims) {
  double f2 = 0.0, g2 = 0.0;
  for (int i = 0; i < dims; ++i) {
    f2 += (q[i] / a[i]) * (q[i] / a[i]);
    g2 += (q[i] / (a[i] * a[i])) * (q[i] / (a[i] * a[i]));
  }
  const double f = std::sqrt(f2);
  if (f < 1e-12) return -a.head(dims).minCoeff();  // at the centre
  const double grad = std::sqrt(g2) / f;
  return (f - 1.0) / grad;
}

double signedDistance(const WorldShape& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = toLocal(s, p - s.centre);
  const Eigen::Vector3d& h = s.half_size;
  switch (s.kind) {
    case ShapeKind::Box: {
      const Eigen::Vector3d e = q.cwiseAbs() - h;
      return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
    }
    case ShapeKind::Cylinder: {
      const double dr = (h.x() == h.y()) ? std::hypot(q.x(), q.y()) - h.x() : ellipticExcess(q, h, 2);
      return combineExcess(dr, std::abs(q.z()) - h.z());
    }
    case ShapeKind::Ellipsoid:
      return ellipticExcess(q, h, 3);
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

Eigen::Vector3d WorldShape::boundsMin() const { return 2.0 * centre - boundsMax(); }

Eigen::Vector3d WorldShape::boundsMax() const {
  const double c = std::abs(cos_yaw), s = std::abs(sin_yaw);
  double ex, ey;
  if (kind == ShapeKind::Box) {
    ex = c * half_size.x() + s * half_size.y();
    ey = s * half_size.x() + c * half_size.y();
  } else {  // elliptic section: exact extent of the turned ellipse
    ex = std::hypot(half_size.x() * c, half_size.y() * s);
    ey = std::hypot(half_size.x() * s, half_size.y() * c);
  }
  return centre + Eigen::Vector3d(ex, ey, half_size.z());
}

WorldShape placeShape(const Shape& shape, double x, double y, double z, double yaw, uint32_t label) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  WorldShape w;
  w.kind = shape.kind;
  w.centre = {x + c * shape.centre.x() - s * shape.centre.y(), y + s * shape.centre.x() + c * shape.centre.y(),
              z + shape.centre.z()};
  w.half_size = shape.half_size;
  w.cos_yaw = std::cos(yaw + shape.yaw);
  w.sin_yaw = std::sin(yaw + shape.yaw);
  w.label = label;
  w.reflectivity = shape.reflectivity;
  return w;
}

bool intersectRay(const WorldShape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                  double& t_hit) {
  const Eigen::Vector3d p = toLocal(s, o - s.centre);
  const Eigen::Vector3d v = toLocal(s, d);
  const Eigen::Vector3d& h = s.half_size;
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = t_max;
  switch (s.kind) {
    case ShapeKind::Box:
      if (!clipSlab(p.x(), v.x(), h.x(), t_near, t_far) || !clipSlab(p.y(), v.y(), h.y(), t_near, t_far) ||
          !clipSlab(p.z(), v.z(), h.z(), t_near, t_far))
        return false;
      break;
    case ShapeKind::Cylinder: {
      if (!clipSlab(p.z(), v.z(), h.z(), t_near, t_far)) return false;
      const double qx = p.x() / h.x(), qy = p.y() / h.y();
      const double wx = v.x() / h.x(), wy = v.y() / h.y();
      const double a = wx * wx + wy * wy;
      const double c = qx * qx + qy * qy - 1.0;
      if (a < kParallel) {  // vertical ray: inside the section or not
        if (c > 0.0) return false;
      } else {
        double t1, t2;
        if (!quadraticRoots(a, 2.0 * (qx * wx + qy * wy), c, t1, t2)) return false;
        t_near = std::max(t_near, t1);
        t_far = std::min(t_far, t2);
        if (t_near > t_far) return false;
      }
      break;
    }
    case ShapeKind::Ellipsoid: {
      const Eigen::Vector3d q = p.cwiseQuotient(h), w = v.cwiseQuotient(h);
      double t1, t2;
      if (!quadraticRoots(w.squaredNorm(), 2.0 * q.dot(w), q.squaredNorm() - 1.0, t1, t2)) return false;
      t_near = t1;
      t_far = std::min(t_far, t2);
      if (t_near > t_far) return false;
      break;
    }
  }
  // t_near <= 0: the origin is inside (or the shape is behind it).
  if (t_near <= 0.0 || t_near >= t_max) return false;
  t_hit = t_near;
  return true;
}

Eigen::Vector3d surfaceNormal(const WorldShape& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = toLocal(s, p - s.centre);
  const Eigen::Vector3d& h = s.half_size;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  switch (s.kind) {
    case ShapeKind::Box: {
      // The face whose plane the point is nearest to.
      const Eigen::Vector3d gap = h - q.cwiseAbs();
      int axis = 0;
      gap.minCoeff(&axis);
      n[axis] = q[axis] < 0.0 ? -1.0 : 1.0;
      break;
    }
    case ShapeKind::Cylinder: {
      const double cap_gap = h.z() - std::abs(q.z());
      const double side_gap = -ellipticExcess(q, h, 2);
      if (cap_gap < side_gap)
        n.z() = q.z() < 0.0 ? -1.0 : 1.0;
      else
        n = Eigen::Vector3d(q.x() / (h.x() * h.x()), q.y() / (h.y() * h.y()), 0.0).normalized();
      break;
    }
    case ShapeKind::Ellipsoid:
      n = q.cwiseQuotient(h.cwiseProduct(h)).normalized();
      break;
  }
  return toWorld(s, n);
}

double distanceToSurface(const WorldShape& shape, const Eigen::Vector3d& p) {
  return std::abs(signedDistance(shape, p));
}

bool contains(const WorldShape& shape, const Eigen::Vector3d& p) { return signedDistance(shape, p) <= 0.0; }

}  // namespace cndt::sim
