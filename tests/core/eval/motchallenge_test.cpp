#include "surround/eval/motchallenge.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include <unistd.h>

namespace surround::eval {
namespace {

TEST(MotChallenge, LineHasTheTenFieldsInOrder) {
  EXPECT_EQ(motchallenge_line(1, 3, 912, 484, 97, 109, 0.95, -1, -1, -1), "1,3,912,484,97,109,0.95,-1,-1,-1");
  EXPECT_EQ(motchallenge_line(12, 7, -1, -1, -1, -1, 1, 3.25, 41.5, -1), "12,7,-1,-1,-1,-1,1,3.25,41.5,-1");
}

TEST(MotChallenge, RecordOfATrackUsesTheGroundPlaneConvention) {
  TrackedObject t;
  t.track_id = 5;
  t.position = {-3.5, 27.25};
  EXPECT_EQ(motchallenge_line(motchallenge_record(4, t)), "4,5,-1,-1,-1,-1,1,-3.5,27.25,-1");
}

TEST(MotChallenge, WriteThenReadRoundTripsExactly) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-200.0, 200.0);
  std::vector<MotRecord> records;
  for (int i = 0; i < 200; ++i) {
    MotRecord r;
    r.frame = 1 + i / 5;
    r.id = i % 5;
    r.bb_left = u(rng);
    r.bb_top = u(rng);
    r.bb_width = std::abs(u(rng));
    r.bb_height = std::abs(u(rng));
    r.confidence = 0.5 + u(rng) / 400.0;
    r.x = u(rng);
    r.y = u(rng) * 1e-7;
    r.z = -1;
    records.push_back(r);
  }
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("surround_mot_roundtrip_" + std::to_string(::getpid()) + ".txt")).string();
  ASSERT_TRUE(write_motchallenge_file(path, records).ok());
  auto read = read_motchallenge_file(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(read.ok()) << read.status().to_string();
  ASSERT_EQ(read->size(), records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    const MotRecord &a = records[i], &b = (*read)[i];
    EXPECT_EQ(a.frame, b.frame);
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.bb_left, b.bb_left);
    EXPECT_EQ(a.bb_top, b.bb_top);
    EXPECT_EQ(a.bb_width, b.bb_width);
    EXPECT_EQ(a.bb_height, b.bb_height);
    EXPECT_EQ(a.confidence, b.confidence);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.z, b.z);
  }
}

TEST(MotChallenge, ReadsShortGroundTruthLinesAndSkipsBlankLines) {
  auto r = parse_motchallenge("1, 1, 10, 20, 30, 40\r\n\n2,1,11,21,30,40,1,5,6,-1\n");
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ((*r)[0].bb_height, 40);
  EXPECT_EQ((*r)[0].confidence, -1);  // absent
  EXPECT_EQ((*r)[1].frame, 2);
  EXPECT_EQ((*r)[1].y, 6);
}

TEST(MotChallenge, ErrorsNameTheLineAndTheField) {
  auto too_few = parse_motchallenge("1,1,10,20,30,40\n1,2,3\n", "gt.txt");
  ASSERT_FALSE(too_few.ok());
  EXPECT_NE(too_few.status().message().find("gt.txt line 2"), std::string::npos) << too_few.status().message();
  auto bad_number = parse_motchallenge("1,1,10,abc,30,40\n", "gt.txt");
  ASSERT_FALSE(bad_number.ok());
  EXPECT_NE(bad_number.status().message().find("bb_top = 'abc'"), std::string::npos) << bad_number.status().message();
  auto zero_frame = parse_motchallenge("0,1,10,20,30,40\n");
  ASSERT_FALSE(zero_frame.ok());
  EXPECT_NE(zero_frame.status().message().find("1-based"), std::string::npos);
  auto fractional_id = parse_motchallenge("1,1.5,10,20,30,40\n");
  ASSERT_FALSE(fractional_id.ok());
  EXPECT_NE(fractional_id.status().message().find("id"), std::string::npos);
  EXPECT_EQ(read_motchallenge_file("/nonexistent/dir/gt.txt").status().code(), StatusCode::kNotFound);
}

TEST(MotChallenge, EvalFramesFromFilesGiveTheSameMetricsAsTheFrames) {
  // Truth 1 tracked by 4 in frames 1-3, missed in 4; clutter in frame 2; truth 2 marked ignore.
  auto gt = parse_motchallenge(
      "1,1,-1,-1,-1,-1,1,0,10,-1\n2,1,-1,-1,-1,-1,1,0,11,-1\n3,1,-1,-1,-1,-1,1,0,12,-1\n"
      "4,1,-1,-1,-1,-1,1,0,13,-1\n2,2,-1,-1,-1,-1,0,5,5,-1\n");
  auto res = parse_motchallenge(
      "1,4,-1,-1,-1,-1,1,0.5,10,-1\n2,4,-1,-1,-1,-1,1,0.5,11,-1\n3,4,-1,-1,-1,-1,1,0.5,12,-1\n"
      "2,9,-1,-1,-1,-1,1,-8,30,-1\n");
  ASSERT_TRUE(gt.ok() && res.ok());
  const auto frames = eval_frames_from_motchallenge(*res, *gt, 0.1);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[3].timestamp_ns, seconds_to_ns(0.3));
  const TrackingMetrics m = evaluate_tracking(frames, {});
  EXPECT_EQ(m.ground_truth_count, 4);
  EXPECT_EQ(m.matches, 3);
  EXPECT_EQ(m.misses, 1);
  EXPECT_EQ(m.false_positives, 1);
  EXPECT_NEAR(m.position_rmse, 0.5, 1e-12);
}

}  // namespace
}  // namespace surround::eval
