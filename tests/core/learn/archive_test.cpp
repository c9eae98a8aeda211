// The sample archive on disk: round trip of crops and metadata, append after reopening, and a
// corrupt index line reported with its line number.
#include "surround/learn/sample_archive.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace surround::learn {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("surround_learn_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

Sample sample(Label label, QueryMethod method, Decision decision, int value) {
  Sample s;
  s.crop = cv::Mat(12, 20, CV_8UC3, cv::Scalar(value, value + 1, value + 2));
  s.crop.at<cv::Vec3b>(3, 4) = {1, 2, 3};
  s.label = label;
  s.provenance = {"clips/shadow.mp4", 17, cv::Rect2d(10.5, 20.25, 64, 48)};
  s.method = method;
  s.decision = decision;
  s.annotation_time = 2.5;
  s.round = 2;
  return s;
}

TEST(SampleArchive, RoundTripsCropsAndMetadataAcrossReopen) {
  const fs::path dir = fresh_dir("roundtrip");
  {
    auto a = SampleArchive::open(dir.string());
    ASSERT_TRUE(a.ok()) << a.status().to_string();
    ASSERT_TRUE(a->append(sample(Label::kPositive, QueryMethod::kMisclassification, Decision::kMissed, 40)).ok());
    ASSERT_TRUE(a->append(sample(Label::kNegative, QueryMethod::kConfidenceUnlabelled, Decision::kCropLabel, 90)).ok());
  }
  {
    auto a = SampleArchive::open(dir.string());
    ASSERT_TRUE(a.ok());
    ASSERT_EQ(a->size(), 2u);
    ASSERT_TRUE(a->append(sample(Label::kPositive, QueryMethod::kPassive, Decision::kCorpusLabel, 7)).ok());
  }
  auto a = SampleArchive::open(dir.string());
  ASSERT_TRUE(a.ok());
  auto all = a->load_all();
  ASSERT_TRUE(all.ok()) << all.status().to_string();
  ASSERT_EQ(all->size(), 3u);
  const Sample want = sample(Label::kNegative, QueryMethod::kConfidenceUnlabelled, Decision::kCropLabel, 90);
  const Sample& got = (*all)[1];
  EXPECT_EQ(got.label, want.label);
  EXPECT_EQ(got.method, want.method);
  EXPECT_EQ(got.decision, want.decision);
  EXPECT_EQ(got.provenance.file, want.provenance.file);
  EXPECT_EQ(got.provenance.frame, 17);
  EXPECT_EQ(got.provenance.box, want.provenance.box);
  EXPECT_DOUBLE_EQ(got.annotation_time, 2.5);
  EXPECT_EQ(got.round, 2);
  ASSERT_EQ(got.crop.size(), want.crop.size());
  EXPECT_EQ(cv::norm(got.crop, want.crop, cv::NORM_INF), 0.0);  // PNG is lossless
  EXPECT_EQ((*all)[0].decision, Decision::kMissed);
  EXPECT_EQ((*all)[2].method, QueryMethod::kPassive);
  fs::remove_all(dir);
}

TEST(SampleArchive, CorruptIndexLineIsDataLossNamingTheLine) {
  const fs::path dir = fresh_dir("corrupt");
  {
    auto a = SampleArchive::open(dir.string());
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE(a->append(sample(Label::kPositive, QueryMethod::kPassive, Decision::kCorpusLabel, 1)).ok());
  }
  std::ofstream(dir / "index.jsonl", std::ios::app) << "\n{\"crop\": \"crops/x.png\", \"label\": 3}\n";
  auto a = SampleArchive::open(dir.string());
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(a.status().message().find("line 3"), std::string::npos) << a.status().message();
  EXPECT_NE(a.status().message().find("label"), std::string::npos) << a.status().message();
  std::ofstream(dir / "index.jsonl") << "not json\n";
  auto b = SampleArchive::open(dir.string());
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("line 1"), std::string::npos) << b.status().message();
  fs::remove_all(dir);
}

TEST(SampleArchive, MissingCropFileIsDataLossAndEmptySampleIsRejected) {
  const fs::path dir = fresh_dir("missing");
  auto a = SampleArchive::open(dir.string());
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->append(Sample{}).code(), StatusCode::kInvalidArgument);
  ASSERT_TRUE(a->append(sample(Label::kPositive, QueryMethod::kPassive, Decision::kCorpusLabel, 1)).ok());
  fs::remove(dir / a->entries()[0].crop_file);
  EXPECT_EQ(a->load(0).status().code(), StatusCode::kDataLoss);
  EXPECT_EQ(a->load(5).status().code(), StatusCode::kOutOfRange);
  fs::remove_all(dir);
}

TEST(QueryMethodNames, RoundTripAndUnknownIsAnError) {
  for (const auto m : {QueryMethod::kPassive, QueryMethod::kConfidenceLabelled, QueryMethod::kConfidenceUnlabelled,
                       QueryMethod::kMisclassification}) {
    auto parsed = parse_query_method(query_method_name(m));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, m);
  }
  EXPECT_FALSE(parse_query_method("qbc").ok());
}

}  // namespace
}  // namespace surround::learn
