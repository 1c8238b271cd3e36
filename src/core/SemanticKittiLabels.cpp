#include "cndt_octomap/SemanticKittiLabels.h"

#include <algorithm>
#include <stdexcept>

namespace cndt {

const std::vector<SemanticLabel>& semanticKittiLabels() {
  // Facts from SemanticKITTI's label definition (semantic-kitti.yaml); the
  // colours are given here as r, g, b.
  static const std::vector<SemanticLabel> table = {
      {0, "unlabeled", LabelGroup::Unknown, 0, 0, 0},
      {1, "outlier", LabelGroup::Unknown, 255, 0, 0},
      {10, "car", LabelGroup::Movable, 100, 150, 245},
      {11, "bicycle", LabelGroup::Movable, 100, 230, 245},
      {13, "bus", LabelGroup::Movable, 100, 80, 250},
      {15, "motorcycle", LabelGroup::Movable, 30, 60, 150},
      {16, "on-rails", LabelGroup::Movable, 0, 0, 255},
      {18, "truck", LabelGroup::Movable, 80, 30, 180},
      {20, "other-vehicle", LabelGroup::Movable, 0, 0, 255},
      {30, "person", LabelGroup::Movable, 255, 30, 30},
      {31, "bicyclist", LabelGroup::Movable, 255, 40, 200},
      {32, "motorcyclist", LabelGroup::Movable, 150, 30, 90},
      {40, "road", LabelGroup::Static, 255, 0, 255},
      {44, "parking", LabelGroup::Static, 255, 150, 255},
      {48, "sidewalk", LabelGroup::Static, 75, 0, 75},
      {49, "other-ground", LabelGroup::Static, 175, 0, 75},
      {50, "building", LabelGroup::Static, 255, 200, 0},
      {51, "fence", LabelGroup::Static, 255, 120, 50},
      {52, "other-structure", LabelGroup::Static, 255, 150, 0},
      {60, "lane-marking", LabelGroup::Static, 150, 255, 170},
      {70, "vegetation", LabelGroup::Static, 0, 175, 0},
      {71, "trunk", LabelGroup::Static, 135, 60, 0},
      {72, "terrain", LabelGroup::Static, 150, 240, 80},
      {80, "pole", LabelGroup::Static, 255, 240, 150},
      {81, "traffic-sign", LabelGroup::Static, 255, 0, 0},
      {99, "other-object", LabelGroup::Static, 50, 255, 255},
      {252, "moving-car", LabelGroup::Moving, 100, 150, 245},
      {253, "moving-bicyclist", LabelGroup::Moving, 255, 40, 200},
      {254, "moving-person", LabelGroup::Moving, 255, 30, 30},
      {255, "moving-motorcyclist", LabelGroup::Moving, 150, 30, 90},
      {256, "moving-on-rails", LabelGroup::Moving, 0, 0, 255},
      {257, "moving-bus", LabelGroup::Moving, 100, 80, 250},
      {258, "moving-truck", LabelGroup::Moving, 80, 30, 180},
      {259, "moving-other-vehicle", LabelGroup::Moving, 0, 0, 255},
  };
  return table;
}

const SemanticLabel* findSemanticLabel(uint16_t class_id) {
  const auto& table = semanticKittiLabels();
  const auto it = std::lower_bound(table.begin(), table.end(), class_id,
                                   [](const SemanticLabel& l, uint16_t id) { return l.id < id; });
  return (it != table.end() && it->id == class_id) ? &*it : nullptr;
}

uint16_t semanticClassByName(const std::string& name) {
  for (const auto& l : semanticKittiLabels())
    if (name == l.name) return l.id;
  throw std::invalid_argument("unknown SemanticKITTI class name '" + name + "'");
}

std::vector<uint16_t> defaultClusterableClasses() {
  std::vector<uint16_t> ids;
  for (const auto& l : semanticKittiLabels())
    if (l.group == LabelGroup::Movable || l.group == LabelGroup::Moving) ids.push_back(l.id);
  return ids;
}

}  // namespace cndt
