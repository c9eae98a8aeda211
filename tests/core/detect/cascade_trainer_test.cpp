// The cascade trainer on a tiny seeded synthetic set (rendered dark-bottom boxes vs textured
// clutter): stage targets, OpenCV XML round trip with identical decisions, resume, param errors.
#include "surround/detect/cascade_trainer.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <random>
#include <set>
#include <sstream>

#include "support/real_data.hpp"

namespace surround::detect {
namespace {

namespace fs = std::filesystem;

const cv::Size kWin(24, 18);

// A vehicle-like pattern: a light body, dark windows, a very dark band (shadow) at the bottom.
void draw_car(cv::Mat& img, cv::Rect r, std::mt19937& rng) {
  const int body = 120 + static_cast<int>(rng() % 110);
  const auto sx = [&](double f) { return r.x + static_cast<int>(std::lround(f * r.width)); };
  const auto sy = [&](double f) { return r.y + static_cast<int>(std::lround(f * r.height)); };
  cv::rectangle(img, cv::Point(sx(0.12), sy(0.15)), cv::Point(sx(0.88), sy(0.78)), cv::Scalar(body), cv::FILLED);
  cv::rectangle(img, cv::Point(sx(0.25), sy(0.2)), cv::Point(sx(0.75), sy(0.42)), cv::Scalar(body / 3), cv::FILLED);
  cv::rectangle(img, cv::Point(sx(0.08), sy(0.75)), cv::Point(sx(0.92), sy(0.9)), cv::Scalar(15 + rng() % 25),
                cv::FILLED);
}

cv::Mat clutter(cv::Size size, std::mt19937& rng) {
  cv::Mat img(size, CV_8UC1, cv::Scalar(60 + rng() % 120));
  for (int k = 0; k < size.area() / 150; ++k) {
    const cv::Point a(static_cast<int>(rng() % size.width), static_cast<int>(rng() % size.height));
    const cv::Point b(a.x + static_cast<int>(rng() % 30) - 15, a.y + static_cast<int>(rng() % 30) - 15);
    if (rng() % 2) {
      cv::rectangle(img, a, b, cv::Scalar(rng() % 256), cv::FILLED);
    } else {
      cv::line(img, a, b, cv::Scalar(rng() % 256), 1 + static_cast<int>(rng() % 3));
    }
  }
  cv::Mat noise(size, CV_8UC1);
  cv::randn(noise, 0, 12);
  cv::Mat out;
  cv::add(img, noise, out);  // saturating
  return out;
}

cv::Mat positive(std::mt19937& rng) {
  cv::Mat img = clutter(kWin, rng);
  cv::Rect r(static_cast<int>(rng() % 3) - 1, static_cast<int>(rng() % 3) - 1, kWin.width, kWin.height);
  draw_car(img, r, rng);
  cv::Mat noise(kWin, CV_8UC1);
  cv::randn(noise, 0, 6);
  cv::Mat out;
  cv::add(img, noise, out);
  return out;
}

CascadeTrainingSet synthetic_set(unsigned seed, int n_pos, int n_neg_images) {
  std::mt19937 rng(seed);
  CascadeTrainingSet set;
  for (int i = 0; i < n_pos; ++i) set.positives.push_back(positive(rng));
  for (int i = 0; i < n_neg_images; ++i) {
    NegativeImage n;
    n.grey = clutter({96, 72}, rng);
    n.name = "clutter" + std::to_string(i);
    set.negatives.push_back(n);
  }
  return set;
}

CascadeTrainerParams small_params() {
  CascadeTrainerParams p;
  p.window_px = kWin;
  p.num_stages = 3;
  p.max_features = 3000;
  p.scan_stride_px = 3;
  p.min_negatives = 20;
  p.num_threads = 2;
  p.seed = 5;
  return p;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("surround_cascade_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CascadeTrainerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    set_ = new CascadeTrainingSet(synthetic_set(1, 300, 30));
    Result<CascadeTrainingResult> r = train_cascade(*set_, small_params());
    ASSERT_TRUE(r.ok()) << r.status().to_string();
    trained_ = new CascadeTrainingResult(std::move(r).value());
  }
  static void TearDownTestSuite() {
    delete set_;
    delete trained_;
  }
  static CascadeTrainingSet* set_;
  static CascadeTrainingResult* trained_;
};
CascadeTrainingSet* CascadeTrainerTest::set_ = nullptr;
CascadeTrainingResult* CascadeTrainerTest::trained_ = nullptr;

TEST_F(CascadeTrainerTest, EveryStageReachesItsHitRateAndFalseAlarmTargets) {
  ASSERT_EQ(trained_->cascade.stages.size(), 3u) << trained_->stop_reason;
  ASSERT_EQ(trained_->stages.size(), 3u);
  for (const StageReport& s : trained_->stages) {
    EXPECT_GE(s.hit_rate, 0.995) << "stage " << s.stage;
    EXPECT_LE(s.false_alarm, 0.5) << "stage " << s.stage;
    EXPECT_GT(s.num_negatives, 0);
    EXPECT_LT(s.num_weak, 100);
  }
  // The cascade so far passes fewer negative windows after every stage.
  for (std::size_t k = 1; k < trained_->stages.size(); ++k) {
    const auto& a = trained_->stages[k - 1];
    const auto& b = trained_->stages[k];
    EXPECT_LT(static_cast<double>(b.windows_accepted) / b.windows_scanned,
              static_cast<double>(a.windows_accepted) / a.windows_scanned);
  }
  // On its own training positives the cascade keeps at least 0.995^3 of them.
  const CascadeEvaluator ev(trained_->cascade);
  EXPECT_GE(acceptance_rate(ev, set_->positives), std::pow(0.995, 3) - 1e-9);
}

TEST_F(CascadeTrainerTest, GeneralisesToFreshSyntheticSamples) {
  const CascadeTrainingSet fresh = synthetic_set(99, 200, 0);
  const CascadeEvaluator ev(trained_->cascade);
  EXPECT_GT(acceptance_rate(ev, fresh.positives), 0.9);
}

TEST_F(CascadeTrainerTest, XmlLoadsInOpenCvAndDecidesLikeOurEvaluatorOnThousandsOfWindows) {
  const fs::path xml = temp_dir("roundtrip.xml");
  ASSERT_TRUE(write_cascade_xml(trained_->cascade, xml.string()).ok());
  cv::CascadeClassifier cv_cascade;
  ASSERT_TRUE(cv_cascade.load(xml.string()));
  EXPECT_EQ(cv_cascade.getOriginalWindowSize(), kWin);
  EXPECT_FALSE(cv_cascade.isOldFormatCascade());
  // Our reader gives back the same cascade bit for bit.
  const Result<HaarCascade> back = read_cascade_xml(xml.string());
  ASSERT_TRUE(back.ok()) << back.status().to_string();
  ASSERT_EQ(back->stages.size(), trained_->cascade.stages.size());
  for (std::size_t s = 0; s < back->stages.size(); ++s) {
    EXPECT_EQ(back->stages[s].threshold, trained_->cascade.stages[s].threshold);
    ASSERT_EQ(back->stages[s].stumps.size(), trained_->cascade.stages[s].stumps.size());
    for (std::size_t w = 0; w < back->stages[s].stumps.size(); ++w) {
      EXPECT_EQ(back->stages[s].stumps[w].threshold, trained_->cascade.stages[s].stumps[w].threshold);
      EXPECT_EQ(back->stages[s].stumps[w].left, trained_->cascade.stages[s].stumps[w].left);
    }
  }
  const CascadeEvaluator ev(*back);
  // Scenes of clutter with cars pasted in; OpenCV scans scale 1 at a step of 2 px and skips the
  // window after one rejected by the first stage, so only the windows it evaluates are compared.
  std::mt19937 rng(42);
  long windows = 0, accepted = 0, agree = 0;
  for (int scene = 0; scene < 6; ++scene) {
    cv::Mat img = clutter({120, 80}, rng);
    for (int c = 0; c < 6; ++c) {
      const cv::Rect r(static_cast<int>(rng() % 96), static_cast<int>(rng() % 62), kWin.width, kWin.height);
      draw_car(img, r, rng);
    }
    std::vector<cv::Rect> found;
    cv_cascade.detectMultiScale(img, found, 1.1, 0, 0, kWin, kWin);
    std::set<std::pair<int, int>> cv_hits;
    for (const cv::Rect& f : found) cv_hits.insert({f.x, f.y});
    const Result<IntegralImage> ii = IntegralImage::compute(img);
    ASSERT_TRUE(ii.ok());
    for (int y = 0; y + kWin.height <= img.rows; y += 2) {
      for (int x = 0; x + kWin.width <= img.cols; x += 2) {
        const CascadeEvaluator::Decision d = ev.evaluate(*ii, {x, y});
        const bool theirs = cv_hits.count({x, y}) > 0;
        ++windows;
        accepted += d.accepted ? 1 : 0;
        agree += d.accepted == theirs ? 1 : 0;
        EXPECT_EQ(d.accepted, theirs) << "scene " << scene << " window at " << x << "," << y;
        // OpenCV skips the next window of the row after one its first stage rejects (runAt == 0).
        if (d.variance_ok && d.stages_passed == 0) {
          x += 2;
          if (x + kWin.width <= img.cols) {
            EXPECT_EQ(cv_hits.count({x, y}), 0u);
          }
        }
      }
    }
    EXPECT_EQ(cv_hits.size(), found.size());  // raw windows, no grouping
  }
  EXPECT_GT(windows, 2000);
  EXPECT_GT(accepted, 10);           // the comparison covers accepted windows...
  EXPECT_LT(accepted, windows / 2);  // ...and rejected ones
  EXPECT_EQ(agree, windows);
  fs::remove(xml);
}

TEST_F(CascadeTrainerTest, ResumingAfterTwoStagesGivesTheUninterruptedCascade) {
  const fs::path dir = temp_dir("resume");
  CascadeTrainerParams p = small_params();
  p.num_stages = 2;
  p.num_threads = 1;  // a different thread count must not change the result
  Result<CascadeTrainingResult> first = train_cascade(*set_, p, dir.string());
  ASSERT_TRUE(first.ok()) << first.status().to_string();
  ASSERT_EQ(first->cascade.stages.size(), 2u);
  p.num_stages = 3;
  p.num_threads = 2;
  std::vector<std::string> lines;
  Result<CascadeTrainingResult> resumed =
      train_cascade(*set_, p, dir.string(), [&](const std::string& l) { lines.push_back(l); });
  ASSERT_TRUE(resumed.ok()) << resumed.status().to_string();
  EXPECT_EQ(resumed->resumed_stages, 2);
  EXPECT_EQ(resumed->stages.size(), 1u);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.front().find("resuming"), std::string::npos);
  const fs::path a = temp_dir("resumed.xml"), b = temp_dir("straight.xml");
  ASSERT_TRUE(write_cascade_xml(resumed->cascade, a.string()).ok());
  ASSERT_TRUE(write_cascade_xml(trained_->cascade, b.string()).ok());
  EXPECT_EQ(read_text(a), read_text(b));
  // A changed result-defining key is refused, naming it.
  p.seed = 6;
  const Result<CascadeTrainingResult> other = train_cascade(*set_, p, dir.string());
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.status().message().find("cascade_trainer.seed"), std::string::npos) << other.status().message();
  fs::remove_all(dir);
  fs::remove(a);
  fs::remove(b);
}

TEST(CascadeTrainer, StopsCleanlyWhenNegativesRunOut) {
  CascadeTrainingSet set = synthetic_set(2, 100, 1);
  set.negatives[0].grey = set.negatives[0].grey(cv::Rect(0, 0, 40, 30)).clone();
  CascadeTrainerParams p = small_params();
  p.num_stages = 10;
  p.min_negatives = 30;
  const Result<CascadeTrainingResult> r = train_cascade(set, p);
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_LT(r->cascade.stages.size(), 10u);
  EXPECT_NE(r->stop_reason.find("negatives exhausted"), std::string::npos) << r->stop_reason;
}

TEST(CascadeTrainer, NegativeWindowsNeverTouchVehicleBoxes) {
  // A negative image that is all car except a clutter strip: with the cars boxed, the cascade sees
  // only the strip, and finds too few windows.
  std::mt19937 rng(4);
  CascadeTrainingSet set = synthetic_set(3, 100, 0);
  NegativeImage n;
  n.grey = clutter({96, 40}, rng);
  for (int x = 0; x + 24 <= 96; x += 24) draw_car(n.grey, cv::Rect(x, 0, 24, 18), rng);
  n.vehicles_px = {cv::Rect(0, 0, 96, 18)};
  set.negatives.push_back(n);
  CascadeTrainerParams p = small_params();
  p.num_stages = 1;
  p.scan_stride_px = 1;
  p.vehicle_margin_px = 0.0;
  p.min_negatives = 1000;
  const Result<CascadeTrainingResult> r = train_cascade(set, p);
  ASSERT_TRUE(r.ok());
  // Windows start at rows 18..22 only (40 - 18 = 22): 5 rows x 73 columns.
  EXPECT_NE(r->stop_reason.find("negatives exhausted"), std::string::npos);
  EXPECT_NE(r->stop_reason.find("only "), std::string::npos);
}

TEST(CascadeTrainer, BadParamsGiveAnErrorNamingTheKey) {
  const auto msg = [](CascadeTrainerParams p) { return validate(p).message(); };
  CascadeTrainerParams p;
  EXPECT_TRUE(validate(p).ok());
  p.min_hit_rate = 1.5;
  EXPECT_NE(msg(p).find("cascade_trainer.min_hit_rate"), std::string::npos);
  p = {};
  p.max_false_alarm = 0.0;
  EXPECT_NE(msg(p).find("cascade_trainer.max_false_alarm"), std::string::npos);
  p = {};
  p.window_px = {2, 18};
  EXPECT_NE(msg(p).find("cascade_trainer.window_width"), std::string::npos);
  p = {};
  p.num_stages = 0;
  EXPECT_NE(msg(p).find("cascade_trainer.num_stages"), std::string::npos);
  p = {};
  p.num_threads = 0;
  EXPECT_NE(msg(p).find("cascade_trainer.num_threads"), std::string::npos);
  p = {};
  p.scan_scale_step = 1.0;
  EXPECT_NE(msg(p).find("cascade_trainer.scan_scale_step"), std::string::npos);
  // train_cascade refuses them too.
  p = {};
  p.min_hit_rate = -1;
  EXPECT_EQ(train_cascade(synthetic_set(1, 5, 1), p).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace surround::detect

namespace surround::detect {
namespace {

TEST(ShippedCascade, LoadsInOpenCvAndDecidesLikeOurEvaluatorOnARealFrame) {
  const fs::path model = fs::path(SURROUND_SOURCE_DIR) / "models" / "haar_vehicle.xml";
  const fs::path data = test_support::real_data_dir();
  const fs::path frame = data / "udacity-clips" / "test_images" / "test4.jpg";
  if (!fs::exists(frame)) GTEST_SKIP() << "no " << frame << " (set SURROUND_DATA)";
  ASSERT_TRUE(fs::exists(model)) << model;
  cv::CascadeClassifier cv_cascade;
  ASSERT_TRUE(cv_cascade.load(model.string()));
  const Result<HaarCascade> ours = read_cascade_xml(model.string());
  ASSERT_TRUE(ours.ok()) << ours.status().to_string();
  EXPECT_EQ(ours->stages.size(), 15u);
  const CascadeEvaluator ev(*ours);
  cv::Mat bgr = cv::imread(frame.string());
  ASSERT_FALSE(bgr.empty());
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  grey = grey(cv::Rect(640, 380, 400, 160)).clone();  // road, vehicles, shadows
  std::vector<cv::Rect> found;
  cv_cascade.detectMultiScale(grey, found, 1.1, 0, 0, kWin, kWin);
  std::set<std::pair<int, int>> cv_hits;
  for (const cv::Rect& f : found) cv_hits.insert({f.x, f.y});
  const Result<IntegralImage> ii = IntegralImage::compute(grey);
  ASSERT_TRUE(ii.ok());
  long windows = 0, accepted = 0, disagree = 0;
  for (int y = 0; y + kWin.height <= grey.rows; y += 2) {
    for (int x = 0; x + kWin.width <= grey.cols; x += 2) {
      const CascadeEvaluator::Decision d = ev.evaluate(*ii, {x, y});
      ++windows;
      accepted += d.accepted ? 1 : 0;
      disagree += d.accepted != (cv_hits.count({x, y}) > 0) ? 1 : 0;
      if (d.variance_ok && d.stages_passed == 0) x += 2;  // OpenCV skips the next window
    }
  }
  EXPECT_GT(windows, 5000);
  EXPECT_GT(accepted, 0) << "the comparison must cover accepted windows";
  EXPECT_EQ(static_cast<std::size_t>(accepted), found.size());
  EXPECT_EQ(disagree, 0);
}

}  // namespace
}  // namespace surround::detect
