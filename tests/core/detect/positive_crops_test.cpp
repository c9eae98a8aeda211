// Positive crops cut from frames with exact vehicle boxes (synthetic drives): the window convention
// (the vehicle fills a window of the classifier's aspect ratio) and which boxes are left out.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "surround/detect/hog_svm_detector.hpp"
#include "surround/detect/training_samples.hpp"

namespace surround::detect {
namespace {

TEST(PositiveWindow, HoldsTheBoxCentredWithTheWindowsAspectRatio) {
  const cv::Size window(32, 24);
  for (const cv::Rect2d& box : {cv::Rect2d(100, 50, 30, 30), cv::Rect2d(10, 20, 80, 20), cv::Rect2d(5.5, 7.25, 12, 40)}) {
    const cv::Rect2d w = positive_window(box, window);
    EXPECT_NEAR(w.width / w.height, 32.0 / 24.0, 1e-9);
    EXPECT_NEAR(w.x + 0.5 * w.width, box.x + 0.5 * box.width, 1e-9);
    EXPECT_NEAR(w.y + 0.5 * w.height, box.y + 0.5 * box.height, 1e-9);
    EXPECT_LE(w.x, box.x + 1e-9);
    EXPECT_LE(w.y, box.y + 1e-9);
    EXPECT_GE(w.x + w.width, box.x + box.width - 1e-9);
    EXPECT_GE(w.y + w.height, box.y + box.height - 1e-9);
    // Smallest such window: one side touches the box.
    EXPECT_TRUE(std::abs(w.width - box.width) < 1e-9 || std::abs(w.height - box.height) < 1e-9);
    const cv::Rect2d wider = positive_window(box, window, 0.1);
    EXPECT_NEAR(wider.width, 1.2 * w.width, 1e-9);
    EXPECT_NEAR(wider.height, 1.2 * w.height, 1e-9);
  }
}

TEST(PositiveCrops, CutsOnlyMustDetectBoxesTallEnoughAndInsideTheImage) {
  cv::Mat image(120, 200, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::rectangle(image, cv::Rect(60, 40, 36, 30), cv::Scalar(30, 30, 200), cv::FILLED);
  const std::vector<AnnotatedBox> boxes = {
      {1, cv::Rect2d(60, 40, 36, 30), true},    // kept
      {2, cv::Rect2d(120, 40, 30, 20), true},   // 20 px tall: too small
      {3, cv::Rect2d(20, 60, 40, 30), false},   // not fit to learn from (e.g. mostly hidden)
      {4, cv::Rect2d(0, 50, 30, 30), true},     // cut by the left image edge
      {5, cv::Rect2d(175, 40, 20, 36), true},   // its (wider) window would leave the image at the right
  };
  PositiveCropOptions options;
  options.window_px = {32, 24};
  options.min_height_px = 24;
  const std::vector<LabelledCrop> crops = positive_crops(image, boxes, options, "frame.jpg", 7, "dense-1");
  ASSERT_EQ(crops.size(), 1u);
  const LabelledCrop& c = crops.front();
  EXPECT_EQ(c.label, 1);
  EXPECT_EQ(c.frame, 7);
  EXPECT_EQ(c.file, "frame.jpg");
  EXPECT_EQ(c.group, "dense-1");
  EXPECT_EQ(c.image.size(), c.box_px.size());
  EXPECT_NEAR(static_cast<double>(c.box_px.width) / c.box_px.height, 4.0 / 3.0, 0.05);
  // The vehicle fills the crop: its colour covers most of it (the box is 36x30 in a 40x30 window).
  cv::Mat red;
  cv::inRange(c.image, cv::Scalar(20, 20, 190), cv::Scalar(40, 40, 210), red);
  EXPECT_GT(cv::countNonZero(red), 0.85 * c.image.total());
  EXPECT_TRUE(c.image.data != image.data) << "a deep copy, not a view of the frame";
}

TEST(PositiveCrops, BadOptionsAreNamedAndGiveNoCrops) {
  PositiveCropOptions options;
  options.context = 1.5;
  const Status st = validate(options);
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message().find("PositiveCropOptions.context"), std::string::npos) << st.message();
  const cv::Mat image(50, 50, CV_8UC3, cv::Scalar::all(0));
  EXPECT_TRUE(positive_crops(image, {{1, cv::Rect2d(10, 10, 30, 30), true}}, options, "f", 1, "g").empty());
}

TEST(WindowHoldingBox, IsTheWindowWhoseCalibratedBoxHasTheBoxsLeftTopAndWidth) {
  const cv::Size window(32, 24);
  const cv::Size image(1280, 720);
  for (const cv::Rect2d& box : {cv::Rect2d(280, 417, 55, 24), cv::Rect2d(328, 419, 49, 21), cv::Rect2d(600, 300, 99, 36)}) {
    const double left = -0.10, top = 0.01, width = 1.06;
    const cv::Rect2d w = window_holding_box(box, window, left, top, width);
    EXPECT_NEAR(w.width / w.height, 32.0 / 24.0, 1e-9);
    const cv::Rect2d back = calibrated_box(w, BoxCalibration{left, top, width, box.height / w.height}, image);
    EXPECT_NEAR(back.x, box.x, 1e-6);
    EXPECT_NEAR(back.y, box.y, 1e-6);
    EXPECT_NEAR(back.width, box.width, 1e-6);
    EXPECT_NEAR(back.height, box.height, 1e-6);
  }
  // The box sits at the window's top (top 0.01): the window reaches far below it (the barrier in
  // front of an oncoming car), hardly above it; positive_window would centre it instead.
  const cv::Rect2d w = window_holding_box(cv::Rect2d(100, 100, 53, 20), window, -0.10, 0.01, 1.06);
  const double above = 100.0 - w.y, below = w.y + w.height - 120.0;
  EXPECT_GT(above, 0.0);
  EXPECT_GT(below, 10 * above);
  const cv::Rect2d centred = positive_window(cv::Rect2d(100, 100, 53, 20), window);
  EXPECT_NEAR(100.0 - centred.y, centred.y + centred.height - 120.0, 1e-9);
}

TEST(CutBySideEdge, IsABoxAtTheLeftOrRightEdgeWithItsRowsInside) {
  const cv::Size image(960, 540);
  EXPECT_TRUE(cut_by_side_edge(cv::Rect2d(0, 296, 80, 92), image));     // solidWhiteRight frame 96
  EXPECT_TRUE(cut_by_side_edge(cv::Rect2d(1, 296, 80, 92), image));     // within the 1 px margin
  EXPECT_TRUE(cut_by_side_edge(cv::Rect2d(860, 300, 100, 80), image));  // right edge
  EXPECT_FALSE(cut_by_side_edge(cv::Rect2d(10, 300, 150, 79), image));  // frame 126: whole
  EXPECT_FALSE(cut_by_side_edge(cv::Rect2d(0, 500, 80, 60), image));    // leaves the bottom
  EXPECT_FALSE(cut_by_side_edge(cv::Rect2d(0, -5, 80, 60), image));     // leaves the top
  EXPECT_FALSE(cut_by_side_edge(cv::Rect2d(960, 300, 50, 50), image));  // outside
  // positive_crops() leaves such a box out; that is what --extra-edge-cut overrides.
  cv::Mat frame(540, 960, CV_8UC3, cv::Scalar::all(90));
  PositiveCropOptions pc;
  pc.window_px = cv::Size(96, 72);
  AnnotatedBox b;
  b.box_px = cv::Rect2d(0, 296, 80, 92);
  b.must_detect = true;
  EXPECT_TRUE(positive_crops(frame, {b}, pc, "clip", 96, "g").empty());
}

TEST(SidePartCrop, IsTheImagesEndAtItsHeightWithTheColumnsPastTheCutRepeated) {
  // A 100x40 "side view" whose every column has its own grey level (column x = 2 x + 10).
  cv::Mat image(40, 100, CV_8UC1);
  for (int x = 0; x < image.cols; ++x) image.col(x).setTo(2 * x + 10);
  const cv::Size window(96, 72);  // 4:3: the crop is 53 x 40
  const cv::Mat left = side_part_crop(image, window, false, 1.0);
  ASSERT_EQ(left.size(), cv::Size(53, 40));
  EXPECT_EQ(left.at<uchar>(5, 0), 10);    // the image's first column
  EXPECT_EQ(left.at<uchar>(5, 52), 114);  // column 52, nothing repeated at cut share 1
  // The right end comes mirrored: the vehicle's end at the crop's left, its middle cut on the right.
  const cv::Mat right = side_part_crop(image, window, true, 1.0);
  ASSERT_EQ(right.size(), cv::Size(53, 40));
  EXPECT_EQ(right.at<uchar>(5, 0), 2 * 99 + 10);
  EXPECT_EQ(right.at<uchar>(5, 52), 2 * 47 + 10);
  // Cut at 60 %: columns from round(0.6 * 53) = 32 on repeat column 31, as the scan's edge padding.
  const cv::Mat cut = side_part_crop(image, window, false, 0.6);
  for (int x = 0; x < 32; ++x) EXPECT_EQ(cut.at<uchar>(7, x), 2 * x + 10) << x;
  for (int x = 32; x < 53; ++x) EXPECT_EQ(cut.at<uchar>(7, x), 2 * 31 + 10) << x;
  // An image narrower than the window at its height, or a cut share outside (0, 1]: nothing.
  EXPECT_TRUE(side_part_crop(cv::Mat(40, 50, CV_8UC1, cv::Scalar(0)), window, false, 1.0).empty());
  EXPECT_TRUE(side_part_crop(image, window, false, 0.0).empty());
  EXPECT_TRUE(side_part_crop(image, window, false, 1.5).empty());
}

TEST(WithInterpolatedFrames, FillsTheFramesBetweenWithIdsMustDetectInBothNeighbours) {
  Annotations a;
  a.frames[10] = {{1, cv::Rect2d(100, 50, 40, 20), true}, {2, cv::Rect2d(300, 60, 30, 15), true},
                  {3, cv::Rect2d(500, 60, 30, 15), true}};
  a.frames[14] = {{1, cv::Rect2d(60, 50, 60, 30), true}, {2, cv::Rect2d(290, 60, 30, 15), false},
                  {4, cv::Rect2d(700, 60, 30, 15), true}};
  a.frames[20] = {};
  const Annotations out = with_interpolated_frames(a);
  ASSERT_EQ(out.frames.size(), 6u);  // 10, 11, 12, 13, 14, 20: no box lives through 14-20
  for (int f : {11, 12, 13}) {
    ASSERT_EQ(out.frames.at(f).size(), 1u) << "frame " << f;  // id 2 is don't care at 14, 3 and 4 in one frame only
    const AnnotatedBox& b = out.frames.at(f)[0];
    const double s = (f - 10) / 4.0;
    EXPECT_EQ(b.id, 1);
    EXPECT_TRUE(b.must_detect);
    EXPECT_NEAR(b.box_px.x, 100 - 40 * s, 1e-9);
    EXPECT_NEAR(b.box_px.width, 40 + 20 * s, 1e-9);
    EXPECT_NEAR(b.box_px.height, 20 + 10 * s, 1e-9);
  }
  EXPECT_EQ(out.frames.at(10).size(), 3u);  // annotated frames unchanged
  EXPECT_EQ(out.frames.at(14).size(), 3u);
  EXPECT_TRUE(out.frames.at(20).empty());
  EXPECT_TRUE(with_interpolated_frames(Annotations{}).frames.empty());
}

}  // namespace
}  // namespace surround::detect
