// An imported drive written to disk reads back as the same drive, and a second write is refused.
#include "surround/datasets/write_drive.hpp"

#include <gtest/gtest.h>

#include "core/datasets/kitti_text.hpp"
#include "core/datasets/temp_dir.hpp"
#include "surround/datasets/kitti_convert.hpp"

namespace surround::datasets {
namespace {

TEST(WriteDrive, KittiDriveReadsBackWithItsScansCanAndTruth) {
  KittiSequence seq;
  seq.name = "rt";
  std::string labels, oxts;
  for (int k = 0; k < 4; ++k) {
    labels += testing::label_line(k, 2, "Car", -3.0, 1.65, 15.0 + k, -1.5);
    oxts += testing::oxts_line(49.0, 8.0, 0.3, 6.0, 0.05);
  }
  seq.labels = *parse_kitti_labels(labels, "l");
  seq.oxts = *parse_kitti_oxts(oxts, "o");
  seq.calib = *parse_kitti_calib(testing::calib_text(), "c");
  auto kd = convert_kitti_sequence(seq, KittiImportParams{});
  ASSERT_TRUE(kd.ok());
  testing::TempDir dir("write_drive");
  const std::string path = (dir.path() / "drive").string();
  auto n = write_drive(kd->drive, path);
  ASSERT_TRUE(n.ok()) << n.status().message();
  EXPECT_EQ(n->scans, 4u);
  EXPECT_EQ(n->objects, 4u);
  EXPECT_EQ(n->ground_truth, 4u);
  auto back = drive::read_drive(path);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->info.source, "recorded");
  ASSERT_EQ(back->scans.size(), 4u);
  ASSERT_EQ(back->can.size(), 4u);
  ASSERT_EQ(back->ground_truth.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(back->scans[k].objects.at(0).position, kd->drive.scans[k].objects.at(0).position);
    EXPECT_EQ(back->ground_truth[k].vehicles.at(0).position, kd->drive.ground_truth[k].vehicles.at(0).position);
    EXPECT_EQ(back->can[k].yaw_rate, 0.05);
  }
  auto again = write_drive(kd->drive, path);
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.status().message().find(path), std::string::npos);
}

}  // namespace
}  // namespace surround::datasets
