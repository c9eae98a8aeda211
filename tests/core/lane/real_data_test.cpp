// Real data: CULane sample frames and the solidWhiteRight clip (SURROUND_DATA, default ../shared/data).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "surround/detect/vehicle_detector.hpp"
#include "surround/lane/lane_metrics.hpp"
#include "surround/lane/lane_tracker.hpp"

#include "support/real_data.hpp"

namespace surround::lane {
namespace {

namespace fs = std::filesystem;

fs::path data_dir() { return test_support::real_data_dir(); }

std::vector<fs::path> culane_images(const fs::path& dir) {
  std::vector<fs::path> images;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() == ".jpg") images.push_back(e.path());
  }
  std::sort(images.begin(), images.end());
  return images;
}

// This image's vehicle boxes from `detector` below the tracker's horizon, as surround-lanes
// --mask-vehicles detector finds them (score >= 0.5, windows >= 48 px wide).
std::vector<VehicleBox> detect_boxes(detect::VehicleDetector* detector, const LaneTracker& tracker, const cv::Mat& img) {
  std::vector<VehicleBox> boxes;
  if (!detector) return boxes;
  detect::DetectOptions options;
  options.min_width_px = 48;
  options.score_threshold = 0.5;
  if (const auto c = tracker.camera()) {
    const double horizon = c->horizon_row_px();
    if (horizon > 0.0 && horizon < img.rows - 1) {
      options.search_region = detect::below_horizon(std::max(0, static_cast<int>(horizon) - img.rows / 10), img.size());
    }
  }
  auto dets = detector->detect(img, options);
  EXPECT_TRUE(dets.ok()) << dets.status().to_string();
  if (dets.ok()) {
    for (const auto& d : *dets) boxes.push_back({d.left_px, d.top_px, d.width_px, d.height_px});
  }
  return boxes;
}

// Each image on its own (tracks reset); the ego boundaries' CULane counts against the ground truth.
// With a detector, its boxes are passed to the tracker (Section 5.4.1).
DetectionCounts score_ego(LaneTracker& tracker, const std::vector<fs::path>& images,
                          detect::VehicleDetector* detector = nullptr) {
  DetectionCounts ego;
  int k = 0;
  for (const auto& img_path : images) {
    const cv::Mat img = cv::imread(img_path.string());
    EXPECT_FALSE(img.empty()) << img_path;
    tracker.reset_tracks();
    const std::vector<VehicleBox> boxes = detect_boxes(detector, tracker, img);
    auto out = tracker.process(img, seconds_to_ns(10.0 * k++), std::nullopt, std::nullopt, boxes);
    EXPECT_TRUE(out.ok()) << out.status().to_string();
    if (!out.ok()) continue;
    std::vector<ImageLane> pred;
    for (const auto& e : out->lanes) {
      pred.push_back(e.image_polyline);
      for (const auto& p : e.image_polyline) {
        EXPECT_TRUE(p.x() >= 0 && p.x() < img.cols && p.y() >= 0 && p.y() < img.rows);
      }
    }
    std::string gt = img_path.string();
    gt = gt.substr(0, gt.size() - 4) + ".lines.txt";
    auto truth = read_culane_lines(gt);
    EXPECT_TRUE(truth.ok()) << truth.status().to_string();
    if (!truth.ok()) continue;
    ego += culane_match(ego_lanes(pred, img.cols, img.rows), ego_lanes(*truth, img.cols, img.rows), img.cols,
                        img.rows);
  }
  return ego;
}

TEST(LaneRealData, CulaneSampleDetectsLanes) {
  const fs::path dir = data_dir() / "culane-sample";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no CULane sample at " << dir << " (set SURROUND_DATA)";
  const auto images = culane_images(dir);
  ASSERT_FALSE(images.empty());
  auto tracker = LaneTracker::create(LaneParams{}, std::nullopt);
  ASSERT_TRUE(tracker.ok());
  const DetectionCounts ego = score_ego(**tracker, images);
  // A regression floor below the measured 0.414 (docs/lanes.md, sixth round); the target is 0.70.
  EXPECT_GT(ego.f1(), 0.38) << "TP " << ego.true_positives << " FP " << ego.false_positives << " FN "
                            << ego.false_negatives;
}

// As surround-lanes --self-calibrate: one pass over the images only to estimate the camera, then each
// image with that camera fixed.
TEST(LaneRealData, CulaneSampleSelfCalibratedDetectsMoreLanes) {
  const fs::path dir = data_dir() / "culane-sample";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no CULane sample at " << dir << " (set SURROUND_DATA)";
  const auto images = culane_images(dir);
  ASSERT_FALSE(images.empty());
  auto first = LaneTracker::create(LaneParams{}, std::nullopt);
  ASSERT_TRUE(first.ok());
  const DetectionCounts per_image = score_ego(**first, images);
  const auto camera = (*first)->camera();
  ASSERT_TRUE(camera.has_value());
  auto tracker = LaneTracker::create(LaneParams{}, camera);
  ASSERT_TRUE(tracker.ok());
  const DetectionCounts ego = score_ego(**tracker, images);
  // Measured 0.478 (docs/lanes.md, sixth round); a floor with margin, and above the per-image estimate.
  EXPECT_GT(ego.f1(), 0.45) << "TP " << ego.true_positives << " FP " << ego.false_positives << " FN "
                            << ego.false_negatives;
  EXPECT_GT(ego.f1(), per_image.f1());
}

// As surround-lanes --mask-vehicles detector: the shipped HOG-SVM model's boxes remove the candidates
// on vehicles (the model was trained on another camera; its boxes here are partial but help).
TEST(LaneRealData, CulaneSampleWithVehicleDetectorMasksFindsMoreEgoLanes) {
  const fs::path dir = data_dir() / "culane-sample";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no CULane sample at " << dir << " (set SURROUND_DATA)";
  const std::string model = std::string(SURROUND_SOURCE_DIR) + "/models/hog_svm_vehicle.yml";
  if (!fs::is_regular_file(model)) GTEST_SKIP() << "no detector model at " << model;
  auto detector = detect::load_detector(model);
  ASSERT_TRUE(detector.ok()) << detector.status().to_string();
  const auto images = culane_images(dir);
  ASSERT_FALSE(images.empty());
  auto plain = LaneTracker::create(LaneParams{}, std::nullopt);
  auto masked = LaneTracker::create(LaneParams{}, std::nullopt);
  ASSERT_TRUE(plain.ok() && masked.ok());
  const DetectionCounts without = score_ego(**plain, images);
  const DetectionCounts with = score_ego(**masked, images, detector->get());
  // Measured 0.596 with the boxes (0.578 before the kept side's refit; the lead-vehicle centring acts only with
  // them), 0.414 without (docs/lanes.md, seventh round and session 8 second pass).
  EXPECT_GT(with.f1(), 0.56) << "TP " << with.true_positives << " FP " << with.false_positives << " FN "
                             << with.false_negatives;
  EXPECT_GT(with.f1(), without.f1());
}

// The documented command (surround-lanes --images --self-calibrate, which runs the detector by default for
// images): the camera estimated over the images with the detector's boxes, then each image with it fixed.
TEST(LaneRealData, CulaneSampleSelfCalibratedWithVehicleDetectorCentresOnTheLeadVehicle) {
  const fs::path dir = data_dir() / "culane-sample";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no CULane sample at " << dir << " (set SURROUND_DATA)";
  const std::string model = std::string(SURROUND_SOURCE_DIR) + "/models/hog_svm_vehicle.yml";
  if (!fs::is_regular_file(model)) GTEST_SKIP() << "no detector model at " << model;
  auto detector = detect::load_detector(model);
  ASSERT_TRUE(detector.ok()) << detector.status().to_string();
  const auto images = culane_images(dir);
  ASSERT_FALSE(images.empty());
  auto first = LaneTracker::create(LaneParams{}, std::nullopt);
  ASSERT_TRUE(first.ok());
  score_ego(**first, images, detector->get());
  const auto camera = (*first)->camera();
  ASSERT_TRUE(camera.has_value());
  LaneParams off;
  off.fit.lead_vehicle_centring = false;
  auto centred = LaneTracker::create(LaneParams{}, camera);
  auto plain = LaneTracker::create(off, camera);
  ASSERT_TRUE(centred.ok() && plain.ok());
  LaneParams unrefitted;
  unrefitted.fit.lead_vehicle_refit_kept_side = false;
  auto mirrored_only = LaneTracker::create(unrefitted, camera);
  ASSERT_TRUE(mirrored_only.ok());
  const DetectionCounts with = score_ego(**centred, images, detector->get());
  const DetectionCounts without = score_ego(**plain, images, detector->get());
  const DetectionCounts without_refit = score_ego(**mirrored_only, images, detector->get());
  // Measured 0.670 (75 / 35 / 39; 0.652, 73 / 37 / 41 without the kept side's refit), 0.511 without the
  // centring (docs/lanes.md, seventh round and session 8 second pass); target 0.70.
  EXPECT_GT(with.f1(), 0.64) << "TP " << with.true_positives << " FP " << with.false_positives << " FN "
                             << with.false_negatives;
  EXPECT_GT(with.true_positives, without.true_positives + 8);
  EXPECT_GT(with.true_positives, without_refit.true_positives) << "the kept side's refit (lead_vehicle_refit_kept_side)";
}

TEST(LaneRealData, SolidWhiteRightIsDashedLeftSolidRight) {
  const fs::path video = data_dir() / "lane-videos" / "solidWhiteRight.mp4";
  if (!fs::is_regular_file(video)) GTEST_SKIP() << "no " << video << " (set SURROUND_DATA)";
  cv::VideoCapture cap(video.string());
  ASSERT_TRUE(cap.isOpened());
  auto tracker = LaneTracker::create(LaneParams{}, std::nullopt);
  ASSERT_TRUE(tracker.ok());
  cv::Mat frame;
  int frames = 0, right = 0;
  for (int k = 0; cap.read(frame); ++k) {
    auto out = (*tracker)->process(frame, seconds_to_ns(k / 25.0), std::nullopt, std::nullopt);
    ASSERT_TRUE(out.ok());
    ++frames;
    MarkingType l = MarkingType::kNotDetected, r = MarkingType::kNotDetected;
    for (const auto& e : out->lanes) {
      if (e.boundary.position == BoundaryPosition::kEgoLeft) l = e.boundary.marking;
      if (e.boundary.position == BoundaryPosition::kEgoRight) r = e.boundary.marking;
    }
    right += l == MarkingType::kDashed && r == MarkingType::kSolid;
  }
  ASSERT_GT(frames, 200);
  EXPECT_GE(static_cast<double>(right) / frames, 0.9);
}

}  // namespace
}  // namespace surround::lane
