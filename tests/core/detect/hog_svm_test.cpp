// HOG-SVM detector: the linear SVM solver, the HOG descriptor, the model file (round trip and
// malformed files) and a seeded synthetic scene in which a model trained on synthetic crops finds a
// rendered vehicle-like pattern. Hermetic: everything is generated here.
#include "surround/detect/hog_svm_detector.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>

namespace surround::detect {
namespace {

namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() / ("surround_hog_test_" + std::to_string(::getpid()) + "_" + name);
}

TEST(TrainLinearSvm, SeparatesASeparableToySet) {
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.3f);
  const int n = 400;
  cv::Mat x(n, 3, CV_32F);
  std::vector<int> y(n);
  for (int i = 0; i < n; ++i) {
    y[i] = i % 2 == 0 ? 1 : -1;
    // Class means (+2, -1, 0.5) and (-2, 1, 0.5): separable with a wide margin.
    x.at<float>(i, 0) = 2.0f * y[i] + noise(rng);
    x.at<float>(i, 1) = -1.0f * y[i] + noise(rng);
    x.at<float>(i, 2) = 0.5f + noise(rng);
  }
  LinearSvmOptions o;
  o.c = 1.0;
  auto svm = train_linear_svm(x, y, o);
  ASSERT_TRUE(svm.ok()) << svm.status().message();
  for (int i = 0; i < n; ++i) {
    EXPECT_GT(y[i] * svm->decision_value(x.ptr<float>(i)), 0.0) << "sample " << i;
  }
  // The same seed gives the same solution; the hyperplane points along the class difference.
  auto again = train_linear_svm(x, y, o);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(svm->weights, again->weights);
  EXPECT_GT(svm->weights[0], 0.0f);
  EXPECT_LT(svm->weights[1], 0.0f);
}

TEST(TrainLinearSvm, RejectsBadInput) {
  cv::Mat x = cv::Mat::ones(4, 2, CV_32F);
  EXPECT_EQ(train_linear_svm(x, {1, 1, 1, 1}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(train_linear_svm(x, {1, -1}).status().code(), StatusCode::kInvalidArgument);
  LinearSvmOptions o;
  o.c = 0;
  const auto st = train_linear_svm(x, {1, -1, 1, -1}, o).status();
  EXPECT_NE(st.message().find("LinearSvmOptions.c"), std::string::npos) << st.message();
}

TEST(HogDescriptor, HasTable44SizeAndUnitBlocks) {
  const HogParams p;  // 96x72, 8x8 cells, 4 bins, 2x2-cell blocks
  EXPECT_EQ(hog_descriptor_size(p), 11 * 8 * 16);
  std::mt19937 rng(2);
  cv::Mat crop(72, 96, CV_8UC3);
  cv::randu(crop, 0, 255);
  auto d = hog_descriptor(crop, p);
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(static_cast<int>(d->size()), hog_descriptor_size(p));
  for (int b = 0; b < 88; ++b) {  // every L2-Hys block has unit norm
    double ss = 0;
    for (int k = 0; k < 16; ++k) ss += (*d)[b * 16 + k] * (*d)[b * 16 + k];
    EXPECT_NEAR(ss, 1.0, 1e-3);
  }
  HogParams bad;
  bad.window_px = {100, 72};
  EXPECT_EQ(validate(bad).code(), StatusCode::kInvalidArgument);
}

// A vehicle-like pattern seen from behind: a dark body, a lighter rear window, two dark tyres and
// two red lamps, filling `box` of `image`.
void render_vehicle(cv::Mat& image, const cv::Rect& box, std::mt19937& rng) {
  std::uniform_int_distribution<int> shade(20, 70), jitter(-2, 2);
  const int w = box.width, h = box.height;
  const cv::Scalar body(shade(rng), shade(rng), shade(rng));
  cv::rectangle(image, cv::Rect(box.x, box.y + h / 6, w, h * 2 / 3), body, cv::FILLED);
  cv::rectangle(image, cv::Rect(box.x + w / 5 + jitter(rng), box.y + jitter(rng), w * 3 / 5, h / 4), body, cv::FILLED);
  cv::rectangle(image, cv::Rect(box.x + w / 4, box.y + h / 12, w / 2, h / 6), cv::Scalar(180, 170, 160), cv::FILLED);
  cv::rectangle(image, cv::Rect(box.x + w / 12, box.y + h * 5 / 6, w / 6, h / 6), cv::Scalar(10, 10, 10), cv::FILLED);
  cv::rectangle(image, cv::Rect(box.x + w * 3 / 4, box.y + h * 5 / 6, w / 6, h / 6), cv::Scalar(10, 10, 10), cv::FILLED);
  cv::rectangle(image, cv::Rect(box.x + w / 20, box.y + h / 3, w / 8, h / 10), cv::Scalar(30, 30, 220), cv::FILLED);
  cv::rectangle(image, cv::Rect(box.x + w * 33 / 40, box.y + h / 3, w / 8, h / 10), cv::Scalar(30, 30, 220), cv::FILLED);
}

// Road-like background: grey gradient, noise and a few random bright lines and blobs.
cv::Mat background(cv::Size size, std::mt19937& rng) {
  cv::Mat image(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y) image.row(y).setTo(cv::Scalar::all(90 + 60 * y / size.height));
  cv::Mat noise(size, CV_8UC3);
  cv::randn(noise, 0, 12);
  image += noise;
  std::uniform_int_distribution<int> ux(0, size.width - 1), uy(0, size.height - 1), uc(60, 230);
  for (int i = 0; i < 6; ++i) {
    cv::line(image, {ux(rng), uy(rng)}, {ux(rng), uy(rng)}, cv::Scalar::all(uc(rng)), 3);
    cv::circle(image, {ux(rng), uy(rng)}, 4 + ux(rng) % 15, cv::Scalar::all(uc(rng)), cv::FILLED);
  }
  return image;
}

HogSvmModel train_synthetic_model(unsigned seed) {
  std::mt19937 rng(seed);
  HogSvmModel m;
  std::vector<cv::Mat> crops;
  std::vector<int> labels;
  for (int i = 0; i < 300; ++i) {
    cv::Mat pos = background({96, 72}, rng);
    render_vehicle(pos, cv::Rect(4, 4, 88, 64), rng);
    crops.push_back(pos);
    labels.push_back(1);
    cv::Mat neg = background({96, 72}, rng);
    if (i % 3 == 0) render_vehicle(neg, cv::Rect(48, 36, 88, 64), rng);  // a part of a vehicle is a negative
    crops.push_back(neg);
    labels.push_back(-1);
  }
  cv::Mat x(static_cast<int>(crops.size()), hog_descriptor_size(m.hog), CV_32F);
  for (std::size_t i = 0; i < crops.size(); ++i) {
    auto d = hog_descriptor(crops[i], m.hog);
    EXPECT_TRUE(d.ok());
    std::copy(d->begin(), d->end(), x.ptr<float>(static_cast<int>(i)));
  }
  LinearSvmOptions o;
  o.c = 0.1;
  o.seed = seed;
  auto svm = train_linear_svm(x, labels, o);
  EXPECT_TRUE(svm.ok());
  m.svm = *svm;
  m.platt = {-2.0, 0.0};
  m.box = {4.0 / 96, 4.0 / 72, 88.0 / 96, 64.0 / 72};
  m.provenance = "hog_svm_test synthetic";
  return m;
}

TEST(HogSvmDetector, FindsARenderedVehicleWithAModelTrainedOnSyntheticCrops) {
  const HogSvmModel model = train_synthetic_model(3);
  auto detector = create_hog_svm_detector(model);
  std::mt19937 rng(17);
  int found = 0;
  for (int trial = 0; trial < 4; ++trial) {
    cv::Mat scene = background({480, 320}, rng);
    const cv::Rect truth(60 + 70 * trial, 90 + 20 * trial, 132, 96);  // 1.5x the training size
    render_vehicle(scene, truth, rng);
    DetectOptions o;
    o.score_threshold = 0.5;
    auto dets = detector->detect(scene, o);
    ASSERT_TRUE(dets.ok()) << dets.status().message();
    ASSERT_FALSE(dets->empty()) << "trial " << trial;
    ImageDetection t;
    t.left_px = truth.x;
    t.top_px = truth.y;
    t.width_px = truth.width;
    t.height_px = truth.height;
    const ImageDetection& best = dets->front();
    EXPECT_EQ(best.detector, "hog-svm");
    EXPECT_GE(best.score, 0.5);
    EXPECT_LE(best.score, 1.0);
    found += box_iou(best, t) > 0.5;
  }
  EXPECT_GE(found, 3) << "the best detection should overlap the rendered vehicle by IoU > 0.5";
}

// A vehicle half the window's size (48x36 against 96x72): the plain pyramid (never below the
// window) cannot frame it; upsampled levels on a band around it do, and nothing outside the band
// is searched at those sizes.
TEST(HogSvmDetector, UpsampledLevelsFindAVehicleSmallerThanTheWindow) {
  const HogSvmModel model = train_synthetic_model(3);
  auto detector = create_hog_svm_detector(model);
  std::mt19937 rng(23);
  int found_plain = 0, found_up = 0;
  const int trials = 4;
  for (int trial = 0; trial < trials; ++trial) {
    cv::Mat scene = background({480, 320}, rng);
    const cv::Rect truth(40 + 90 * trial, 120 + 10 * trial, 44, 32);  // window 48x36 after the calibration
    render_vehicle(scene, truth, rng);
    ImageDetection t;
    t.left_px = truth.x;
    t.top_px = truth.y;
    t.width_px = truth.width;
    t.height_px = truth.height;
    auto best_iou = [&](const std::vector<ImageDetection>& dets) {
      double best = 0;
      for (const auto& d : dets) best = std::max(best, box_iou(d, t));
      return best;
    };
    DetectOptions plain;
    plain.score_threshold = 0.5;
    plain.min_width_px = 40;
    auto a = detector->detect(scene, plain);
    ASSERT_TRUE(a.ok()) << a.status().message();
    for (const auto& d : *a) EXPECT_GE(d.width_px, 0.9 * 88) << "the plain pyramid never goes below the window";
    found_plain += best_iou(*a) > 0.5;

    DetectOptions up = plain;
    up.upsample_region = cv::Rect(0, 100, 480, 90);
    auto b = detector->detect(scene, up);
    ASSERT_TRUE(b.ok()) << b.status().message();
    for (const auto& d : *b) {
      if (d.width_px < 0.9 * 88) {  // from an upsampled level: inside the band
        EXPECT_GE(d.top_px, 100 - 1e-6);
        EXPECT_LE(d.top_px + d.height_px, 190 + 1e-6);
        EXPECT_GE(d.width_px, 40 * 88.0 / 96 - 1e-6) << "narrower than min_width_px";
      }
    }
    found_up += best_iou(*b) > 0.5;
  }
  EXPECT_EQ(found_plain, 0);
  EXPECT_GE(found_up, trials - 1);
}

TEST(HogSvmDetector, UpsamplingBeyondFourTimesIsRejectedNamingMinWidth) {
  auto detector = create_hog_svm_detector(train_synthetic_model(3));
  cv::Mat scene(240, 320, CV_8UC3, cv::Scalar::all(100));
  DetectOptions o;
  o.upsample_region = cv::Rect(0, 100, 320, 60);
  o.min_width_px = 20;  // 96 / 20 = 4.8x
  auto r = detector->detect(scene, o);
  ASSERT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("min_width_px"), std::string::npos) << r.status().message();
  o.min_width_px = 24;  // exactly 4x
  EXPECT_TRUE(detector->detect(scene, o).ok());
}

TEST(HogSvmDetector, ScanScoreEqualsTheCropDescriptorScore) {
  // A 96x72 image: the one unpadded window is the crop itself (edge padding repeats the same
  // border pixels the crop descriptor's gradient uses).
  HogSvmModel m = train_synthetic_model(4);
  std::mt19937 rng(9);
  cv::Mat crop = background({96, 72}, rng);
  render_vehicle(crop, cv::Rect(4, 4, 88, 64), rng);
  auto d = hog_descriptor(crop, m.hog);
  ASSERT_TRUE(d.ok());
  const double f = m.svm.decision_value(d->data());
  DetectOptions o;
  auto windows = scan_windows(m, crop, o, 1e-9);
  ASSERT_TRUE(windows.ok());
  bool seen = false;
  for (const auto& w : *windows) {
    if (w.window_px.x == 0 && w.window_px.y == 0 && w.window_px.width == 96) {
      EXPECT_NEAR(w.decision_value, f, 1e-4);
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
}

TEST(HogSvmDetector, EdgePadFractionSetsHowFarWindowsReachPastTheImageEdges) {
  // Every window the scan reports at p >= 1e-9 (all of them): the leftmost reaches
  // round(F * 96 / 8) cells of the 96 px window past the left edge, the rightmost as far past the
  // right edge; F = 0 keeps every window inside the image.
  HogSvmModel m = train_synthetic_model(4);
  std::mt19937 rng(3);
  const cv::Mat image = background({200, 72}, rng);
  for (const double f : {0.0, 0.35, 0.7}) {
    DetectOptions o;
    o.edge_pad_fraction = f;
    o.max_width_px = 96;  // one pyramid level: the model's own window size
    auto windows = scan_windows(m, image, o, 1e-9);
    ASSERT_TRUE(windows.ok());
    ASSERT_FALSE(windows->empty());
    double min_x = 1e9, max_right = -1e9;
    for (const auto& w : *windows) {
      min_x = std::min(min_x, w.window_px.x);
      max_right = std::max(max_right, w.window_px.x + w.window_px.width);
    }
    const double pad = 8.0 * std::lround(f * 96 / 8);
    EXPECT_NEAR(min_x, -pad, 1e-9) << f;
    EXPECT_GE(max_right, 200 + pad - 8 - 1e-9) << f;  // the last full cell step
    EXPECT_LE(max_right, 200 + pad + 1e-9) << f;
  }
  DetectOptions bad;
  bad.edge_pad_fraction = 1.5;
  EXPECT_FALSE(scan_windows(m, image, bad, 0.5).ok());
  EXPECT_NE(validate(bad).message().find("edge_pad_fraction"), std::string::npos);
}

TEST(HogSvmModelFile, RoundTripGivesIdenticalScores) {
  const HogSvmModel m = train_synthetic_model(5);
  const fs::path p = temp_path("round_trip.yml");
  ASSERT_TRUE(save_hog_svm_model(m, p.string()).ok());
  auto loaded = load_hog_svm_model(p.string());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_EQ(loaded->svm.weights, m.svm.weights);
  EXPECT_EQ(loaded->svm.bias, m.svm.bias);
  EXPECT_EQ(loaded->platt.a, m.platt.a);
  EXPECT_EQ(loaded->box.width, m.box.width);
  EXPECT_EQ(loaded->provenance, m.provenance);
  auto via_factory = load_detector(p.string());
  fs::remove(p);
  ASSERT_TRUE(via_factory.ok()) << via_factory.status().message();
  EXPECT_EQ((*via_factory)->name(), "hog-svm");
  EXPECT_EQ((*via_factory)->window_size(), cv::Size(96, 72));
  std::mt19937 rng(21);
  cv::Mat scene = background({320, 240}, rng);
  render_vehicle(scene, cv::Rect(100, 80, 110, 80), rng);
  auto original = create_hog_svm_detector(m);
  DetectOptions o;
  auto a = original->detect(scene, o);
  auto b = (*via_factory)->detect(scene, o);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->size(), b->size());
  for (std::size_t i = 0; i < a->size(); ++i) {
    EXPECT_EQ((*a)[i].score, (*b)[i].score);
    EXPECT_EQ((*a)[i].left_px, (*b)[i].left_px);
  }
}

// Writes the round-trip model with one line changed by `edit` and loads it.
Status load_edited(const std::function<std::string(std::string)>& edit) {
  HogSvmModel m;
  m.svm.weights.assign(static_cast<std::size_t>(hog_descriptor_size(m.hog)), 0.01f);
  const fs::path p = temp_path("edited.yml");
  EXPECT_TRUE(save_hog_svm_model(m, p.string()).ok());
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  in.close();
  std::ofstream(p) << edit(ss.str());
  const Status st = load_detector(p.string()).status();
  fs::remove(p);
  return st;
}

std::string replace_line(std::string text, const std::string& key, const std::string& line) {
  const auto at = text.find(key + ":");
  if (at == std::string::npos) return text;
  const auto end = text.find('\n', at);
  return text.replace(at, end - at, line);
}

TEST(HogSvmModelFile, MalformedModelIsDataLossNamingTheKey) {
  const Status no_bias = load_edited([](std::string t) { return replace_line(t, "bias", "# no bias"); });
  EXPECT_EQ(no_bias.code(), StatusCode::kDataLoss);
  EXPECT_NE(no_bias.message().find("'bias'"), std::string::npos) << no_bias.message();

  const Status wrong_bins = load_edited([](std::string t) { return replace_line(t, "orientation_bins", "orientation_bins: 9"); });
  EXPECT_EQ(wrong_bins.code(), StatusCode::kDataLoss);
  EXPECT_NE(wrong_bins.message().find("'weights'"), std::string::npos) << wrong_bins.message();

  const Status version = load_edited([](std::string t) { return replace_line(t, "format_version", "format_version: 7"); });
  EXPECT_EQ(version.code(), StatusCode::kDataLoss);
  EXPECT_NE(version.message().find("format_version 7"), std::string::npos) << version.message();

  const Status other = load_edited([](std::string t) { return replace_line(t, "format", "format: something-else"); });
  EXPECT_EQ(other.code(), StatusCode::kDataLoss);
  EXPECT_NE(other.message().find("'format'"), std::string::npos) << other.message();

  const Status nan_box = load_edited([](std::string t) { return replace_line(t, "box_width", "box_width: -1"); });
  EXPECT_EQ(nan_box.code(), StatusCode::kDataLoss);
  EXPECT_NE(nan_box.message().find("box calibration"), std::string::npos) << nan_box.message();
}

TEST(LoadDetector, DispatchesOnContentNotExtension) {
  HogSvmModel m;
  m.svm.weights.assign(static_cast<std::size_t>(hog_descriptor_size(m.hog)), 0.0f);
  const fs::path p = temp_path("our_model_as.xml");  // FileStorage writes XML for .xml
  ASSERT_TRUE(save_hog_svm_model(m, p.string()).ok());
  EXPECT_TRUE(is_hog_svm_model_file(p.string()));
  auto d = load_detector(p.string());
  fs::remove(p);
  ASSERT_TRUE(d.ok()) << d.status().message();
  EXPECT_EQ((*d)->name(), "hog-svm");
}

TEST(HogSvmModelFile, MissingFileIsNotFound) {
  EXPECT_EQ(load_hog_svm_model("/nonexistent/model.yml").status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace surround::detect
