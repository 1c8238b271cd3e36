#pragma once
// The categorical distribution p(l | points) of a cell: weighted counts of
// full SemanticKITTI labels (class + instance). Counts accumulate over scans;
// they are never replaced by the latest scan.

#include <array>
#include <cstdint>

namespace cndt {

class LabelHistogram {
 public:
  /// Distinct labels kept per cell. A cell rarely sees more; when a new label
  /// arrives in a full histogram the lightest entry is dropped if it weighs
  /// less than the newcomer (the majority label is always exact while at most
  /// this many labels were seen).
  static constexpr int kCapacity = 4;

  struct Entry {
    uint32_t label = 0;  ///< SemanticKITTI encoding: class | instance << 16
    float weight = 0.0f;
  };

  void add(uint32_t label, float weight);
  void merge(const LabelHistogram& other);
  void scale(float factor);
  void clear() { entries_ = {}; }

  bool empty() const { return entries_[0].weight <= 0.0f; }
  int size() const;
  const Entry& entry(int i) const { return entries_[i]; }

  /// Total weight of `class_id` over all its instances.
  float classWeight(uint16_t class_id) const;
  float totalWeight() const;
  /// Majority class (weights summed over instances; ties: lower id); 0 when empty.
  uint16_t majorityClass() const;
  /// The heaviest instance of the majority class.
  uint16_t majorityInstance() const;

  bool operator==(const LabelHistogram& o) const;

 private:
  std::array<Entry, kCapacity> entries_{};  // used entries first, weight > 0
};

}  // namespace cndt
