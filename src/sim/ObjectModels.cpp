#include "ObjectModels.h"

#include <algorithm>

namespace cndt::sim::models {
namespace {

// Reflectivities: painted metal returns well, glass and rubber poorly,
// retro-reflective sign plates best of all.
constexpr float kPaint = 0.5f;
constexpr float kGlass = 0.12f;
constexpr float kRubber = 0.08f;
constexpr float kCloth = 0.3f;
constexpr float kWall = 0.35f;
constexpr float kLeaves = 0.33f;
constexpr float kBark = 0.22f;
constexpr float kMetal = 0.45f;
constexpr float kSign = 0.95f;

Shape cylinder(double x, double y, double z0, double z1, double rx, double ry, float reflectivity) {
  Shape s;
  s.kind = ShapeKind::Cylinder;
  s.centre = {x, y, 0.5 * (z0 + z1)};
  s.half_size = {rx, ry, 0.5 * (z1 - z0)};
  s.reflectivity = reflectivity;
  return s;
}

Shape ellipsoid(double x, double y, double z, double rx, double ry, double rz, float reflectivity) {
  Shape s;
  s.kind = ShapeKind::Ellipsoid;
  s.centre = {x, y, z};
  s.half_size = {rx, ry, rz};
  s.reflectivity = reflectivity;
  return s;
}

void addWheels(std::vector<Shape>& shapes, double length, double width, double radius, double inset_x) {
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      shapes.push_back(box(sx * (0.5 * length - inset_x), sy * (0.5 * width - 0.12), 0.0, 2.0 * radius,
                           2.0 * radius, 0.24, kRubber));
}

}  // namespace

Shape box(double x, double y, double z0, double z1, double length, double width, float reflectivity) {
  Shape s;
  s.kind = ShapeKind::Box;
  s.centre = {x, y, 0.5 * (z0 + z1)};
  s.half_size = {0.5 * length, 0.5 * width, 0.5 * (z1 - z0)};
  s.reflectivity = reflectivity;
  return s;
}

std::vector<Shape> car(double length, double width, double height) {
  const double body_top = 0.3 + 0.5 * (height - 0.3);
  std::vector<Shape> s{box(0.0, 0.0, 0.3, body_top, length, width, kPaint),
                       box(-0.06 * length, 0.0, body_top, height, 0.5 * length, width - 0.16, kGlass)};
  addWheels(s, length, width, 0.32, 0.85);
  return s;
}

std::vector<Shape> van(double length, double width, double height) {
  std::vector<Shape> s{box(0.0, 0.0, 0.35, 1.05, length, width, kPaint),
                       box(-0.11 * length, 0.0, 1.05, height, 0.78 * length, width - 0.08, kPaint)};
  addWheels(s, length, width, 0.34, 0.9);
  return s;
}

std::vector<Shape> truck(double length, double width, double height) {
  const double cab = 2.3;
  const double cargo = length - cab - 0.3;
  std::vector<Shape> s{
      box(0.5 * length - 0.5 * cab, 0.0, 0.6, height - 0.45, cab, width, kPaint),
      box(-0.5 * length + 0.5 * cargo, 0.0, 0.95, height, cargo, width, kPaint),
      box(-0.5 * length + 0.5 * cargo, 0.0, 0.5, 0.95, cargo, width - 0.7, kMetal),
  };
  addWheels(s, length, width, 0.5, 1.2);
  s.push_back(box(-0.5 * length + 2.4, 0.5 * width - 0.12, 0.0, 1.0, 1.0, 0.24, kRubber));
  s.push_back(box(-0.5 * length + 2.4, -0.5 * width + 0.12, 0.0, 1.0, 1.0, 0.24, kRubber));
  return s;
}

std::vector<Shape> person(double height) {
  const double hip = 0.48 * height, shoulder = 0.82 * height;
  return {cylinder(0.0, 0.0, 0.0, hip, 0.12, 0.19, kCloth),
          cylinder(0.0, 0.0, hip, shoulder, 0.13, 0.23, kCloth),
          ellipsoid(0.0, 0.0, height - 0.12, 0.1, 0.09, 0.12, kCloth)};
}

std::vector<Shape> cyclist() {
  return {box(0.0, 0.0, 0.05, 0.95, 1.75, 0.14, kMetal),
          box(-0.05, 0.0, 0.5, 1.0, 0.35, 0.32, kCloth),
          cylinder(-0.12, 0.0, 1.0, 1.52, 0.14, 0.21, kCloth),
          ellipsoid(0.02, 0.0, 1.65, 0.1, 0.09, 0.12, kCloth)};
}

std::vector<Shape> bicycle() { return {box(0.0, 0.0, 0.05, 1.0, 1.7, 0.12, kMetal)}; }

std::vector<Shape> building(double length, double depth, double height, bool roof_structure) {
  std::vector<Shape> s{box(0.0, 0.0, 0.0, height, length, depth, kWall)};
  if (roof_structure)
    s.push_back(box(0.1 * length, 0.1 * depth, height, height + 2.8, 0.4 * length, 0.4 * depth, kWall));
  return s;
}

std::vector<Shape> fence(double length, double height) { return {box(0.0, 0.0, 0.0, height, length, 0.06, kMetal)}; }

std::vector<Shape> hedge(double length, double depth, double height) {
  return {box(0.0, 0.0, 0.0, height, length, depth, kLeaves)};
}

std::vector<Shape> trunk(double radius, double height) {
  return {cylinder(0.0, 0.0, 0.0, height, radius, radius, kBark)};
}

std::vector<Shape> crown(double radius, double half_height, double centre_z) {
  return {ellipsoid(0.0, 0.0, centre_z, radius, radius, half_height, kLeaves)};
}

std::vector<Shape> lampPost(double height) {
  return {cylinder(0.0, 0.0, 0.0, height, 0.09, 0.09, kMetal),
          box(0.8, 0.0, height - 0.16, height - 0.06, 1.6, 0.08, kMetal),
          box(1.55, 0.0, height - 0.3, height - 0.1, 0.55, 0.28, kMetal)};
}

std::vector<Shape> signPost() { return {cylinder(0.0, 0.0, 0.0, 2.6, 0.04, 0.04, kMetal)}; }

std::vector<Shape> signPlate() { return {box(0.06, 0.0, 1.9, 2.6, 0.04, 0.7, kSign)}; }

}  // namespace cndt::sim::models
