// Training samples: folder loading, the split by folder/blocks (no unit on both sides), and the
// vehicle-free windows (never touching a labelled box). Hermetic: images are written to a temp dir.
#include "surround/detect/training_samples.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <set>

namespace surround::detect {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("surround_ts_test_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_image(const fs::path& p, int value) {
  fs::create_directories(p.parent_path());
  cv::imwrite(p.string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(value, value, value)));
}

TEST(FileNumber, ReadsFirstDigitRun) {
  EXPECT_EQ(file_number("image0123.png"), 123);
  EXPECT_EQ(file_number("/a/b9/neg-7.pgm"), 7);
  EXPECT_EQ(file_number("extra.png"), -1);
}

TEST(LoadImageFolder, GroupsBySubfolderAndFiltersByPrefix) {
  TempDir dir;
  for (int i = 0; i < 3; ++i) write_image(dir.path() / "A" / ("image" + std::to_string(i) + ".png"), i);
  for (int i = 0; i < 2; ++i) write_image(dir.path() / "B" / ("neg-" + std::to_string(i) + ".png"), i);
  write_image(dir.path() / "B" / "pos-0.png", 9);
  auto all = load_image_folder(dir.path().string(), 1);
  ASSERT_TRUE(all.ok()) << all.status().message();
  ASSERT_EQ(all->size(), 6u);
  EXPECT_EQ((*all)[0].group, "A");
  EXPECT_EQ((*all)[0].label, 1);
  EXPECT_EQ((*all)[0].box_px, cv::Rect(0, 0, 8, 8));
  FolderOptions neg;
  neg.name_prefix = "neg-";
  auto negs = load_image_folder((dir.path() / "B").string(), -1, neg);
  ASSERT_TRUE(negs.ok());
  EXPECT_EQ(negs->size(), 2u);
  for (const auto& c : *negs) EXPECT_EQ(c.group, "B");
  EXPECT_EQ(load_image_folder((dir.path() / "missing").string(), 1).status().code(), StatusCode::kNotFound);
}

std::vector<LabelledCrop> fake_crops() {
  std::vector<LabelledCrop> crops;
  for (const std::string g : {"GTI_Far", "GTI_Left", "GTI_MiddleClose", "KITTI"}) {
    for (int i = 0; i < 57; ++i) {
      LabelledCrop c;
      c.group = g;
      c.file = "/x/" + g + "/image" + std::to_string(i * 3) + ".png";
      crops.push_back(c);
    }
  }
  return crops;
}

void expect_no_unit_on_both_sides(const std::vector<LabelledCrop>& crops, const Split& s, const SplitOptions& o) {
  std::set<std::string> train, val;
  for (int i : s.train) train.insert(split_unit(crops[i], o));
  for (int i : s.validation) val.insert(split_unit(crops[i], o));
  for (const auto& u : val) EXPECT_FALSE(train.count(u)) << u << " is on both sides";
  EXPECT_EQ(s.train.size() + s.validation.size(), crops.size());
}

TEST(SplitByGroup, NamedFolderGoesWhollyToValidation) {
  const auto crops = fake_crops();
  SplitOptions o;
  o.validation_groups = {"GTI_Left"};
  auto s = split_by_group(crops, o);
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s->validation.size(), 57u);
  for (int i : s->validation) EXPECT_EQ(crops[i].group, "GTI_Left");
  for (int i : s->train) EXPECT_NE(crops[i].group, "GTI_Left");
  expect_no_unit_on_both_sides(crops, *s, o);
}

TEST(SplitByGroup, BlocksNeverStraddleTheSplit) {
  const auto crops = fake_crops();
  SplitOptions o;
  o.block_size = 20;  // file numbers 0..168 in blocks of 20
  o.validation_every = 4;
  o.validation_offset = 1;
  auto s = split_by_group(crops, o);
  ASSERT_TRUE(s.ok());
  EXPECT_GT(s->validation.size(), 0u);
  EXPECT_GT(s->train.size(), s->validation.size());
  expect_no_unit_on_both_sides(crops, *s, o);
  // Every validation crop's block of file numbers holds no training crop of the same folder.
  for (int v : s->validation) {
    for (int t : s->train) {
      if (crops[v].group != crops[t].group) continue;
      EXPECT_NE(file_number(crops[v].file) / 20, file_number(crops[t].file) / 20);
    }
  }
  o.validation_offset = 4;
  EXPECT_EQ(split_by_group(crops, o).status().code(), StatusCode::kInvalidArgument);
}

TEST(VehicleFreeWindows, NeverOverlapAnyBoxIncludingDontCare) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0, 1200), y(300, 650), w(10, 200);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<AnnotatedBox> boxes;
    for (int i = 0; i < 6; ++i) boxes.push_back({i, cv::Rect2d(x(rng), y(rng), w(rng), w(rng) * 0.6), i % 2 == 0});
    NegativeWindowOptions o;
    o.margin_px = 4;
    const auto windows = vehicle_free_windows({1280, 720}, boxes, o);
    ASSERT_FALSE(windows.empty());
    for (const auto& r : windows) {
      EXPECT_TRUE((r & cv::Rect(0, 0, 1280, 720)) == r);
      for (const auto& b : boxes) {
        const cv::Rect2d grown(b.box_px.x - 4, b.box_px.y - 4, b.box_px.width + 8, b.box_px.height + 8);
        EXPECT_EQ((cv::Rect2d(r) & grown).area(), 0.0);
      }
    }
  }
}

TEST(BoxesAt, InterpolatesBetweenAnnotatedFrames) {
  Annotations a;
  a.frames[1] = {{1, cv::Rect2d(100, 100, 50, 40), true}, {2, cv::Rect2d(0, 0, 10, 10), false}};
  a.frames[11] = {{1, cv::Rect2d(120, 100, 70, 40), true}};
  const auto mid = boxes_at(a, 6);
  ASSERT_EQ(mid.size(), 2u);
  EXPECT_DOUBLE_EQ(mid[0].box_px.x, 110);
  EXPECT_DOUBLE_EQ(mid[0].box_px.width, 60);
  EXPECT_FALSE(mid[1].must_detect);
  EXPECT_EQ(boxes_at(a, 11).size(), 1u);
  EXPECT_EQ(boxes_at(a, 50).size(), 1u);
}

TEST(LoadMotAnnotations, ReadsBoxesAndListedEmptyFrames) {
  TempDir dir;
  std::ofstream(dir.path() / "gt.txt") << "1,1,10,20,30,40,1,3,1.0\n1,2,5,5,8,8,0,3,0.5\n";
  std::ofstream(dir.path() / "frames.txt") << "1\n11\n";
  auto a = load_mot_annotations((dir.path() / "gt.txt").string());
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_EQ(a->frames.size(), 2u);
  EXPECT_EQ(a->frames.at(1).size(), 2u);
  EXPECT_FALSE(a->frames.at(1)[1].must_detect);
  EXPECT_TRUE(a->frames.at(11).empty());
  std::ofstream(dir.path() / "bad.txt") << "1,1,10\n";
  EXPECT_EQ(load_mot_annotations((dir.path() / "bad.txt").string()).status().code(), StatusCode::kDataLoss);
}

}  // namespace
}  // namespace surround::detect
