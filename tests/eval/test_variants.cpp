// Map variant specs and the spread of a metric over runs.
#include <gtest/gtest.h>

#include <cmath>

#include "cndt_octomap/eval/MapVariant.h"
#include "cndt_octomap/eval/Spread.h"

namespace cndt::test {
namespace {

TEST(MapVariant, ModeAlone) {
  const eval::MapVariant v = eval::parseMapVariant("ndt-om");
  EXPECT_EQ(v.mode, UpdateMode::NdtOm);
  EXPECT_EQ(v.name, "ndt-om");
  EXPECT_DOUBLE_EQ(v.sensor_model.eta, NdtSensorModel{}.eta);
}

TEST(MapVariant, ModifiersApplyOnTopOfTheBase) {
  eval::MapVariant base;
  base.sensor_model.eta = 0.3;
  base.clustering.membership_test = MembershipTest::ChiSquareDensity;
  const eval::MapVariant v = eval::parseMapVariant("c-ndt-om+pearson+no-ghosts+eta=0.5", base);
  EXPECT_EQ(v.mode, UpdateMode::ClusteredNdtOm);
  EXPECT_EQ(v.clustering.membership_test, MembershipTest::PearsonPValue);
  EXPECT_FALSE(v.clustering.keep_ghosts);
  EXPECT_TRUE(v.clustering.share_decisive_only);
  EXPECT_TRUE(v.clustering.eject_new_occupant);
  EXPECT_DOUBLE_EQ(v.sensor_model.eta, 0.5);
  const eval::MapVariant kept = eval::parseMapVariant("c-ndt-om", base);
  EXPECT_DOUBLE_EQ(kept.sensor_model.eta, 0.3);
  EXPECT_EQ(kept.clustering.membership_test, MembershipTest::ChiSquareDensity);
}

TEST(MapVariant, EachRuleAndClusteringSwitch) {
  EXPECT_FALSE(eval::parseMapVariant("c-ndt-om+share-all").clustering.share_decisive_only);
  EXPECT_FALSE(eval::parseMapVariant("c-ndt-om+keep-new-occupants").clustering.eject_new_occupant);
  EXPECT_TRUE(eval::parseMapVariant("c-ndt-om+instance-aware").clustering.instance_aware);
  EXPECT_FALSE(eval::parseMapVariant("c-ndt-om+instance-aware+class-only").clustering.instance_aware);
  EXPECT_FALSE(eval::parseMapVariant("c-ndt-om+no-clustering").clustering.enabled);
  EXPECT_EQ(eval::parseMapVariant("c-ndt-om+chi2-density").clustering.membership_test,
            MembershipTest::ChiSquareDensity);
  const eval::MapVariant paper = eval::parseMapVariant("ndt-om+paper+eta=0.5");
  EXPECT_DOUBLE_EQ(paper.sensor_model.clamp_min_log_odds, NdtSensorModel::paper().clamp_min_log_odds);
  EXPECT_FALSE(paper.sensor_model.decisive_needs_free_evidence);
  EXPECT_DOUBLE_EQ(paper.sensor_model.eta, 0.5);
}

TEST(MapVariant, CleaningAndPoseRefinement) {
  EXPECT_FALSE(eval::parseMapVariant("c-ndt-om").refine_poses);
  const eval::MapVariant cleaning = eval::parseMapVariant("c-ndt-om+cleaning");
  EXPECT_TRUE(cleaning.refine_poses);
  EXPECT_DOUBLE_EQ(cleaning.sensor_model.prob_miss, NdtSensorModel::cleaning().prob_miss);
  EXPECT_DOUBLE_EQ(cleaning.sensor_model.clamp_min_log_odds, NdtSensorModel::cleaning().clamp_min_log_odds);
  EXPECT_DOUBLE_EQ(cleaning.sensor_model.max_range_m, NdtSensorModel::kitti().max_range_m);
  // Left to right: the ablations of the cleaning settings.
  EXPECT_FALSE(eval::parseMapVariant("c-ndt-om+cleaning+no-refine").refine_poses);
  EXPECT_DOUBLE_EQ(eval::parseMapVariant("ndt-om+cleaning+p-miss=0.4").sensor_model.prob_miss, 0.4);
  EXPECT_TRUE(eval::parseMapVariant("octomap+refine").refine_poses);
  EXPECT_THROW(eval::parseMapVariant("ndt-om+p-miss=0.7"), std::invalid_argument);
}

TEST(MapVariant, BadSpecsNameTheProblem) {
  auto message = [](const std::string& spec) {
    try {
      eval::parseMapVariant(spec);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("ndtom").find("not a mode"), std::string::npos);
  EXPECT_NE(message("c-ndt-om+ghosts").find("unknown modifier 'ghosts'"), std::string::npos);
  EXPECT_NE(message("c-ndt-om+eta=x").find("needs a number"), std::string::npos);
  EXPECT_NE(message("c-ndt-om+eta=0.9").find("eta"), std::string::npos);  // out of [0, 0.5]
  EXPECT_NE(message("c-ndt-om+speed=1").find("unknown setting"), std::string::npos);
}

TEST(Spread, MeanSdRangeMedian) {
  const eval::Spread s = eval::spreadOf({2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0});
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  EXPECT_DOUBLE_EQ(eval::spreadOf({3.0}).sd, 0.0);
  EXPECT_EQ(eval::spreadOf({}).n, 0u);
}

}  // namespace
}  // namespace cndt::test
