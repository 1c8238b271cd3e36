#pragma once
// The SemanticKITTI label table (ids, names, groups, official colours) built
// into the library, and the helpers that split the 32-bit label encoding.
//
// Encoding: low 16 bits = semantic class, high 16 bits = instance id.

#include <cstdint>
#include <string>
#include <vector>

namespace cndt {

enum class LabelGroup : uint8_t { Unknown, Movable, Static, Moving };

struct SemanticLabel {
  uint16_t id;
  const char* name;
  LabelGroup group;
  uint8_t r, g, b;  ///< official colour (the table stores it as b,g,r)
};

/// Every class of SemanticKITTI's label definition, sorted by id.
const std::vector<SemanticLabel>& semanticKittiLabels();

/// The entry for `class_id`, or nullptr if SemanticKITTI does not define it.
const SemanticLabel* findSemanticLabel(uint16_t class_id);

/// Class id for a name such as "car" or "moving-car"; throws
/// std::invalid_argument for an unknown name.
uint16_t semanticClassByName(const std::string& name);

constexpr uint16_t labelClass(uint32_t label) { return static_cast<uint16_t>(label & 0xFFFFu); }
constexpr uint16_t labelInstance(uint32_t label) { return static_cast<uint16_t>(label >> 16); }
constexpr uint32_t makeLabel(uint16_t class_id, uint16_t instance) {
  return static_cast<uint32_t>(class_id) | (static_cast<uint32_t>(instance) << 16);
}

/// SemanticKITTI's moving classes 252-259 (the paper's dynamic cells).
constexpr bool isMovingClass(uint16_t class_id) { return class_id >= 252 && class_id <= 259; }

/// Classes of the `movable` and `moving` groups: the objects C-NDT-OM
/// clusters by default.
std::vector<uint16_t> defaultClusterableClasses();

}  // namespace cndt
