#include "cndt_octomap/LabelHistogram.h"

#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt {

int LabelHistogram::size() const {
  int n = 0;
  while (n < kCapacity && entries_[n].weight > 0.0f) ++n;
  return n;
}

void LabelHistogram::add(uint32_t label, float weight) {
  if (!(weight > 0.0f)) return;
  int n = 0;
  for (; n < kCapacity && entries_[n].weight > 0.0f; ++n) {
    if (entries_[n].label == label) {
      entries_[n].weight += weight;
      return;
    }
  }
  if (n < kCapacity) {
    entries_[n] = {label, weight};
    return;
  }
  int lightest = 0;
  for (int i = 1; i < kCapacity; ++i)
    if (entries_[i].weight < entries_[lightest].weight) lightest = i;
  if (entries_[lightest].weight < weight) entries_[lightest] = {label, weight};
}

void LabelHistogram::merge(const LabelHistogram& other) {
  for (int i = 0; i < kCapacity && other.entries_[i].weight > 0.0f; ++i)
    add(other.entries_[i].label, other.entries_[i].weight);
}

void LabelHistogram::scale(float factor) {
  for (auto& e : entries_)
    if (e.weight > 0.0f) e.weight *= factor;
}

float LabelHistogram::classWeight(uint16_t class_id) const {
  float w = 0.0f;
  for (int i = 0; i < kCapacity && entries_[i].weight > 0.0f; ++i)
    if (labelClass(entries_[i].label) == class_id) w += entries_[i].weight;
  return w;
}

float LabelHistogram::totalWeight() const {
  float w = 0.0f;
  for (int i = 0; i < kCapacity && entries_[i].weight > 0.0f; ++i) w += entries_[i].weight;
  return w;
}

uint16_t LabelHistogram::majorityClass() const {
  uint16_t best = 0;
  float best_w = 0.0f;
  for (int i = 0; i < kCapacity && entries_[i].weight > 0.0f; ++i) {
    const uint16_t c = labelClass(entries_[i].label);
    const float w = classWeight(c);
    if (w > best_w || (w == best_w && c < best)) {
      best = c;
      best_w = w;
    }
  }
  return best;
}

uint16_t LabelHistogram::majorityInstance() const {
  const uint16_t c = majorityClass();
  uint16_t best = 0;
  float best_w = 0.0f;
  for (int i = 0; i < kCapacity && entries_[i].weight > 0.0f; ++i) {
    if (labelClass(entries_[i].label) != c) continue;
    const uint16_t inst = labelInstance(entries_[i].label);
    if (entries_[i].weight > best_w || (entries_[i].weight == best_w && inst < best)) {
      best = inst;
      best_w = entries_[i].weight;
    }
  }
  return best;
}

bool LabelHistogram::operator==(const LabelHistogram& o) const {
  for (int i = 0; i < kCapacity; ++i)
    if (entries_[i].label != o.entries_[i].label || entries_[i].weight != o.entries_[i].weight)
      return false;
  return true;
}

}  // namespace cndt
