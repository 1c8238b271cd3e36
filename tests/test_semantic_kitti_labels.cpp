#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "TempDir.h"
#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt {
namespace {

// The built-in table must agree, row for row, with the label definition
// shipped in ../shared/data (stored there as b,g,r).
TEST(SemanticKittiLabels, MatchesSharedCsv) {
  std::ifstream csv(test::dataPath("semantickitti-labels.csv"));
  ASSERT_TRUE(csv.is_open());
  std::string line;
  std::getline(csv, line);  // header
  size_t rows = 0;
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string id, name, group, b, g, r;
    std::getline(ss, id, ',');
    std::getline(ss, name, ',');
    std::getline(ss, group, ',');
    std::getline(ss, b, ',');
    std::getline(ss, g, ',');
    std::getline(ss, r, ',');
    const SemanticLabel* l = findSemanticLabel(static_cast<uint16_t>(std::stoi(id)));
    ASSERT_NE(l, nullptr) << id;
    EXPECT_EQ(name, l->name);
    EXPECT_EQ(std::stoi(r), l->r) << name;
    EXPECT_EQ(std::stoi(g), l->g) << name;
    EXPECT_EQ(std::stoi(b), l->b) << name;
    const LabelGroup expected = group == "movable" ? LabelGroup::Movable
                                : group == "moving" ? LabelGroup::Moving
                                : group == "static" ? LabelGroup::Static
                                                    : LabelGroup::Unknown;
    EXPECT_EQ(expected, l->group) << name;
    ++rows;
  }
  EXPECT_EQ(rows, semanticKittiLabels().size());
}

TEST(SemanticKittiLabels, EncodingAndGroups) {
  const uint32_t label = makeLabel(252, 7);
  EXPECT_EQ(labelClass(label), 252);
  EXPECT_EQ(labelInstance(label), 7);
  EXPECT_TRUE(isMovingClass(252));
  EXPECT_TRUE(isMovingClass(259));
  EXPECT_FALSE(isMovingClass(10));
  EXPECT_EQ(findSemanticLabel(2), nullptr);
  EXPECT_EQ(semanticClassByName("moving-car"), 252);
  EXPECT_THROW(semanticClassByName("spaceship"), std::invalid_argument);
  const auto clusterable = defaultClusterableClasses();
  EXPECT_EQ(clusterable.size(), 18u);  // 10 movable + 8 moving
  EXPECT_NE(std::find(clusterable.begin(), clusterable.end(), 10), clusterable.end());
  EXPECT_EQ(std::find(clusterable.begin(), clusterable.end(), 40), clusterable.end());
}

}  // namespace
}  // namespace cndt
