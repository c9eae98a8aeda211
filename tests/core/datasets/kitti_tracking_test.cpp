// The KITTI tracking parsers on hand-written text and files: good lines, and malformed ones whose
// errors must name the file, the line and the column.
#include "surround/datasets/kitti_tracking.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/datasets/kitti_text.hpp"
#include "core/datasets/temp_dir.hpp"

namespace surround::datasets {
namespace {

using ::testing::HasSubstr;
using testing::calib_text;
using testing::dont_care_line;
using testing::label_line;
using testing::oxts_line;

TEST(KittiLabels, ParsesEveryColumnOfAVehicleAndADontCare) {
  const std::string text = label_line(0, 3, "Car", -4.5, 1.8, 13.4, -2.1, 1.5, 1.8, 4.4) + dont_care_line(0, 10, 20, 30, 40);
  auto labels = parse_kitti_labels(text, "labels.txt");
  ASSERT_TRUE(labels.ok()) << labels.status().message();
  ASSERT_EQ(labels->size(), 2u);
  const KittiLabel& car = (*labels)[0];
  EXPECT_EQ(car.frame, 0);
  EXPECT_EQ(car.track_id, 3);
  EXPECT_EQ(car.type, "Car");
  EXPECT_DOUBLE_EQ(car.height, 1.5);
  EXPECT_DOUBLE_EQ(car.width, 1.8);
  EXPECT_DOUBLE_EQ(car.length, 4.4);
  EXPECT_DOUBLE_EQ(car.location.x(), -4.5);
  EXPECT_DOUBLE_EQ(car.location.z(), 13.4);
  EXPECT_DOUBLE_EQ(car.rotation_y, -2.1);
  EXPECT_FALSE(car.score.has_value());
  EXPECT_FALSE(car.dont_care());
  const KittiLabel& dc = (*labels)[1];
  EXPECT_TRUE(dc.dont_care());
  EXPECT_EQ(dc.track_id, -1);
  EXPECT_DOUBLE_EQ(dc.bbox[0], 10);
  EXPECT_DOUBLE_EQ(dc.bbox[3], 40);
}

TEST(KittiLabels, AcceptsAResultFileScoreAndCrLfAndBlankLines) {
  std::string line = label_line(2, 1, "Van", 1, 1.7, 20, 0);
  line.insert(line.size() - 1, " 0.75");
  auto labels = parse_kitti_labels("\n" + line.substr(0, line.size() - 1) + "\r\n\n", "r.txt");
  ASSERT_TRUE(labels.ok()) << labels.status().message();
  ASSERT_EQ(labels->size(), 1u);
  ASSERT_TRUE((*labels)[0].score.has_value());
  EXPECT_DOUBLE_EQ(*(*labels)[0].score, 0.75);
}

TEST(KittiLabels, WrongColumnCountNamesTheLine) {
  auto labels = parse_kitti_labels(label_line(0, 1, "Car", 0, 1.7, 10, 0) + "0 1 Car 0 0\n", "l.txt");
  ASSERT_FALSE(labels.ok());
  EXPECT_EQ(labels.status().code(), StatusCode::kDataLoss);
  EXPECT_THAT(labels.status().message(), HasSubstr("l.txt line 2"));
  EXPECT_THAT(labels.status().message(), HasSubstr("expected 17 columns"));
}

TEST(KittiLabels, NonNumericValueNamesLineAndColumn) {
  std::string line = label_line(0, 1, "Car", 0, 1.7, 10, 0);
  line.replace(line.find("10.000000"), 9, "ten");
  auto labels = parse_kitti_labels(line, "l.txt");
  ASSERT_FALSE(labels.ok());
  EXPECT_THAT(labels.status().message(), HasSubstr("l.txt line 1: column 16 (location z) = 'ten' is not a number"));
}

TEST(KittiLabels, FractionalFrameIsRejected) {
  std::string line = label_line(0, 1, "Car", 0, 1.7, 10, 0);
  line.replace(0, 1, "0.5");
  auto labels = parse_kitti_labels(line, "l.txt");
  ASSERT_FALSE(labels.ok());
  EXPECT_THAT(labels.status().message(), HasSubstr("column 1 (frame) = '0.5' is not an integer"));
}

TEST(KittiLabels, UnknownTypeIsRejected) {
  auto labels = parse_kitti_labels(label_line(0, 1, "Spaceship", 0, 1.7, 10, 0), "l.txt");
  ASSERT_FALSE(labels.ok());
  EXPECT_THAT(labels.status().message(), HasSubstr("'Spaceship' is not a KITTI object type"));
}

TEST(KittiLabels, FramesGoingBackwardsAreRejected) {
  auto labels = parse_kitti_labels(label_line(5, 1, "Car", 0, 1.7, 10, 0) + label_line(4, 1, "Car", 0, 1.7, 10, 0), "l.txt");
  ASSERT_FALSE(labels.ok());
  EXPECT_THAT(labels.status().message(), HasSubstr("l.txt line 2"));
  EXPECT_THAT(labels.status().message(), HasSubstr("goes backwards"));
}

TEST(KittiLabels, VehicleWithoutTrackIdOrWithZeroSizeIsRejected) {
  EXPECT_FALSE(parse_kitti_labels(label_line(0, -1, "Car", 0, 1.7, 10, 0), "l.txt").ok());
  auto zero = parse_kitti_labels(label_line(0, 1, "Car", 0, 1.7, 10, 0, 1.5, 0.0, 4.0), "l.txt");
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(zero.status().message(), HasSubstr("dimensions"));
}

TEST(KittiOxts, ParsesTheNamedColumns) {
  auto oxts = parse_kitti_oxts(oxts_line(49.01, 8.42, -1.22, 3.51, 0.146, 0.3), "o.txt");
  ASSERT_TRUE(oxts.ok()) << oxts.status().message();
  ASSERT_EQ(oxts->size(), 1u);
  const KittiOxts& o = (*oxts)[0];
  EXPECT_DOUBLE_EQ(o.lat, 49.01);
  EXPECT_DOUBLE_EQ(o.lon, 8.42);
  EXPECT_DOUBLE_EQ(o.yaw, -1.22);
  EXPECT_DOUBLE_EQ(o.vf, 3.51);
  EXPECT_DOUBLE_EQ(o.af, 0.3);
  EXPECT_DOUBLE_EQ(o.wu, 0.146);
  EXPECT_EQ(o.values.size(), 30u);
}

TEST(KittiOxts, TwentyNineColumnsAreAnError) {
  std::string line = oxts_line(49, 8, 0, 1, 0);
  line = line.substr(0, line.rfind(' ')) + "\n";
  auto oxts = parse_kitti_oxts(oxts_line(49, 8, 0, 1, 0) + line, "o.txt");
  ASSERT_FALSE(oxts.ok());
  EXPECT_THAT(oxts.status().message(), HasSubstr("o.txt line 2: expected 30 columns, got 29"));
}

TEST(KittiOxts, NanAndGapsAreErrors) {
  std::string line = oxts_line(49, 8, 0, 1, 0);
  line.replace(line.find("100.0"), 5, "nan");
  auto nan = parse_kitti_oxts(line, "o.txt");
  ASSERT_FALSE(nan.ok());
  EXPECT_THAT(nan.status().message(), HasSubstr("column 3"));
  auto gap = parse_kitti_oxts(oxts_line(49, 8, 0, 1, 0) + "\n" + oxts_line(49, 8, 0, 1, 0), "o.txt");
  ASSERT_FALSE(gap.ok());
  EXPECT_THAT(gap.status().message(), HasSubstr("o.txt line 2: empty line inside the file"));
}

TEST(KittiCalib, ReadsTheFourMatricesRowMajor) {
  auto calib = parse_kitti_calib(calib_text(), "c.txt");
  ASSERT_TRUE(calib.ok()) << calib.status().message();
  EXPECT_DOUBLE_EQ(calib->p2(0, 0), 700);
  EXPECT_DOUBLE_EQ(calib->p2(1, 2), 180);
  EXPECT_DOUBLE_EQ(calib->tr_velo_cam(0, 1), -1);
  EXPECT_DOUBLE_EQ(calib->tr_velo_cam(2, 3), -0.27);
  EXPECT_DOUBLE_EQ(calib->tr_imu_velo(1, 3), 0.32);
  EXPECT_TRUE(calib->r_rect.isIdentity());
}

TEST(KittiCalib, AcceptsTheObjectBenchmarkKeyNames) {
  std::string text = calib_text();
  text.replace(text.find("R_rect"), 6, "R0_rect:");
  text.replace(text.find("Tr_velo_cam"), 11, "Tr_velo_to_cam:");
  text.replace(text.find("Tr_imu_velo"), 11, "Tr_imu_to_velo:");
  EXPECT_TRUE(parse_kitti_calib(text, "c.txt").ok());
}

TEST(KittiCalib, MissingOrShortMatrixIsNamed) {
  std::string text = calib_text();
  const auto p2 = text.find("P2:");
  auto missing = parse_kitti_calib(text.substr(0, p2) + text.substr(text.find('\n', p2) + 1), "c.txt");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.status().message(), HasSubstr("c.txt: P2 (left colour camera projection) is missing"));
  text.replace(text.find("R_rect 1 0 0"), 12, "R_rect 1 0");
  auto short_matrix = parse_kitti_calib(text, "c.txt");
  ASSERT_FALSE(short_matrix.ok());
  EXPECT_THAT(short_matrix.status().message(), HasSubstr("'R_rect' has 8 values, expected 9"));
}

TEST(KittiSequenceFiles, ReadsTheThreeFilesOfASequence) {
  testing::TempDir dir("seq_ok");
  dir.write("label_02/0003.txt", label_line(0, 1, "Car", 0, 1.7, 10, -1.57) + label_line(1, 1, "Car", 0, 1.7, 11, -1.57));
  dir.write("oxts/0003.txt", oxts_line(49, 8, 0, 5, 0) + oxts_line(49, 8, 0, 5, 0));
  dir.write("calib/0003.txt", calib_text());
  auto seq = read_kitti_sequence(dir.path().string(), "0003");
  ASSERT_TRUE(seq.ok()) << seq.status().message();
  EXPECT_EQ(seq->name, "0003");
  EXPECT_EQ(seq->frame_count(), 2);
  EXPECT_EQ(seq->labels.size(), 2u);
}

TEST(KittiSequenceFiles, MissingFileIsNotFoundNamingThePath) {
  testing::TempDir dir("seq_missing");
  dir.write("label_02/0000.txt", label_line(0, 1, "Car", 0, 1.7, 10, 0));
  dir.write("calib/0000.txt", calib_text());
  auto seq = read_kitti_sequence(dir.path().string(), "0000");
  ASSERT_FALSE(seq.ok());
  EXPECT_EQ(seq.status().code(), StatusCode::kNotFound);
  EXPECT_THAT(seq.status().message(), HasSubstr("oxts/0000.txt"));
}

TEST(KittiSequenceFiles, LabelPastTheLastOxtsLineIsAnError) {
  testing::TempDir dir("seq_short");
  dir.write("label_02/0000.txt", label_line(2, 1, "Car", 0, 1.7, 10, 0));
  dir.write("oxts/0000.txt", oxts_line(49, 8, 0, 5, 0) + oxts_line(49, 8, 0, 5, 0));
  dir.write("calib/0000.txt", calib_text());
  auto seq = read_kitti_sequence(dir.path().string(), "0000");
  ASSERT_FALSE(seq.ok());
  EXPECT_THAT(seq.status().message(), HasSubstr("frame 2 has no OXTS line"));
}

TEST(KittiSequenceFiles, ParseErrorInAFileNamesThatFile) {
  testing::TempDir dir("seq_bad");
  dir.write("label_02/0000.txt", label_line(0, 1, "Car", 0, 1.7, 10, 0));
  dir.write("oxts/0000.txt", "1 2 3\n");
  dir.write("calib/0000.txt", calib_text());
  auto seq = read_kitti_sequence(dir.path().string(), "0000");
  ASSERT_FALSE(seq.ok());
  EXPECT_THAT(seq.status().message(), HasSubstr("oxts/0000.txt line 1: expected 30 columns, got 3"));
}

}  // namespace
}  // namespace surround::datasets
