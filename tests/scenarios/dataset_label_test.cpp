// How a candidate is labelled in each split (scenarios/dataset_label.h).
#include <gtest/gtest.h>

#include "doorsim/scenarios/dataset_label.h"

namespace doorsim::scenarios {
namespace {

CandidateMatch match(int type, const std::string& hit) {
  CandidateMatch m;
  m.type = type;
  m.handle = type > 0 ? 0 : -1;
  m.nearest_m = type > 0 ? 0.02 : 0.30;
  m.hit = hit;
  return m;
}

TEST(DatasetLabel, AHandleSeenOnItsGraspPointIsItsTypeInEverySplit) {
  for (const char* split : {"train", "val", "test"}) {
    const auto l = dataset_label(match(2, "lever"), split);
    ASSERT_TRUE(l) << split;
    EXPECT_EQ(l->type, 2);
    EXPECT_FALSE(l->off_grasp);
  }
}

TEST(DatasetLabel, ALookAlikeOrTheDoorFarFromAHandleIsType0InEverySplit) {
  for (const char* hit : {"towel_bar", "door", "wall", "unknown"})
    for (const char* split : {"train", "val", "test"}) {
      const auto l = dataset_label(match(0, hit), split);
      ASSERT_TRUE(l) << hit << " " << split;
      EXPECT_EQ(l->type, 0);
      EXPECT_FALSE(l->off_grasp);
    }
}

TEST(DatasetLabel, BareDoorBesideAHandleIsLeftOutOfTrainAndValButScoredAsTheHandleInTest) {
  // A dropout hole in a brushed leaf 3 cm from a lever's grasp point: its pixels show the door.
  EXPECT_FALSE(dataset_label(match(2, "door"), "train"));
  EXPECT_FALSE(dataset_label(match(1, "door"), "val"));
  EXPECT_FALSE(dataset_label(match(2, "unknown"), "train"));
  const auto l = dataset_label(match(2, "door"), "test");
  ASSERT_TRUE(l);
  EXPECT_EQ(l->type, 2);
  EXPECT_FALSE(l->off_grasp);
}

TEST(DatasetLabel, AHandleSeenOffItsGraspPointIsLeftOutOfTrainAndValAndType0OffGraspInTest) {
  EXPECT_FALSE(dataset_label(match(0, "knob"), "train"));
  EXPECT_FALSE(dataset_label(match(0, "knob"), "val"));
  const auto l = dataset_label(match(0, "knob"), "test");
  ASSERT_TRUE(l);
  EXPECT_EQ(l->type, 0);
  EXPECT_TRUE(l->off_grasp);
}

}  // namespace
}  // namespace doorsim::scenarios
