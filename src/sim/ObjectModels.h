#pragma once
// Shapes of the things and stuff a street holds, in the object's frame
// (x forward, y left, z up, origin on the ground under its centre). Coarse
// on purpose: a map of 0.2-0.6 m cells sees a car as a body and a cabin, a
// person as a column, a tree as a trunk under a crown.

#include <vector>

#include "cndt_octomap/sim/Shape.h"

namespace cndt::sim::models {

/// An axis-aligned box given by its centre x, y, the z range it spans and its size.
Shape box(double x, double y, double z0, double z1, double length, double width, float reflectivity);

std::vector<Shape> car(double length, double width, double height);
std::vector<Shape> van(double length, double width, double height);
std::vector<Shape> truck(double length, double width, double height);
std::vector<Shape> person(double height);
/// Rider and bicycle as one object (SemanticKITTI labels both "bicyclist").
std::vector<Shape> cyclist();
std::vector<Shape> bicycle();

std::vector<Shape> building(double length, double depth, double height, bool roof_structure);
std::vector<Shape> fence(double length, double height);
std::vector<Shape> hedge(double length, double depth, double height);
std::vector<Shape> trunk(double radius, double height);
std::vector<Shape> crown(double radius, double half_height, double centre_z);
/// A street light: pole with an arm reaching along +x.
std::vector<Shape> lampPost(double height);
std::vector<Shape> signPost();
/// The sign plate on a sign post, facing +x.
std::vector<Shape> signPlate();

}  // namespace cndt::sim::models
