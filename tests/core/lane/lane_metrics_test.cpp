#include "surround/lane/lane_metrics.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace surround::lane {
namespace {

ImageLane vertical(double x, double y0 = 300, double y1 = 590) { return {{x, y0}, {x, y1}}; }

TEST(CulaneMetric, IdenticalLanesHaveIouOneAndFarLanesZero) {
  EXPECT_NEAR(culane_iou(vertical(400), vertical(400), 1640, 590), 1.0, 1e-12);
  EXPECT_NEAR(culane_iou(vertical(400), vertical(500), 1640, 590), 0.0, 1e-12);
  // 30 px wide lanes 10 px apart overlap 20 of 40 columns: IoU = 0.5 (not a match: needs > 0.5).
  const double iou = culane_iou(vertical(400), vertical(410), 1640, 590);
  EXPECT_NEAR(iou, 0.5, 0.05);
}

TEST(CulaneMetric, MatchesOneToOneAndCounts) {
  const std::vector<ImageLane> truth = {vertical(300), vertical(700), vertical(1100)};
  // One exact, one 5 px off (IoU ~0.71), one far off, one duplicate of the first.
  const std::vector<ImageLane> pred = {vertical(300), vertical(705), vertical(1400), vertical(302)};
  const DetectionCounts c = culane_match(pred, truth, 1640, 590);
  EXPECT_EQ(c.true_positives, 2);
  EXPECT_EQ(c.false_positives, 2);
  EXPECT_EQ(c.false_negatives, 1);
  EXPECT_NEAR(c.precision(), 0.5, 1e-12);
  EXPECT_NEAR(c.recall(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(c.f1(), 2 * 0.5 * (2.0 / 3) / (0.5 + 2.0 / 3), 1e-12);
}

TEST(CulaneMetric, EgoLanesAreTheNearestEitherSideOfTheCentre) {
  const std::vector<ImageLane> lanes = {{{100, 590}, {700, 400}}, {{600, 590}, {780, 400}},
                                        {{1100, 590}, {850, 400}}, {{1600, 590}, {900, 400}}};
  const auto ego = ego_lanes(lanes, 1640, 590);
  ASSERT_EQ(ego.size(), 2u);
  EXPECT_EQ(ego[0][0].x(), 600);
  EXPECT_EQ(ego[1][0].x(), 1100);
}

TEST(CulaneMetric, ReadsAndWritesLinesFiles) {
  const std::string path = (std::filesystem::temp_directory_path() / "lane_metrics_test.lines.txt").string();
  ASSERT_TRUE(write_culane_lines(path, {vertical(10.5), {{1, 2}, {3, 4}, {5, 6}}}).ok());
  auto back = read_culane_lines(path);
  ASSERT_TRUE(back.ok());
  ASSERT_EQ(back->size(), 2u);
  EXPECT_NEAR((*back)[0][0].x(), 10.5, 1e-9);
  EXPECT_EQ((*back)[1].size(), 3u);
  std::ofstream(path) << "1 2 3\n";
  EXPECT_FALSE(read_culane_lines(path).ok());
  std::filesystem::remove(path);
}

// A truth pair of ego lanes converging toward (820, 400) and predictions built to fail in one way each.
ImageLane line(double x_bottom, double x_top, double y_top = 400, double y_bottom = 590) {
  ImageLane l;
  for (double y = y_bottom; y >= y_top - 1e-9; y -= 10) {
    l.emplace_back(x_bottom + (x_top - x_bottom) * (y_bottom - y) / (y_bottom - y_top), y);
  }
  return l;
}

EgoLossCause left_cause(const std::vector<ImageLane>& pred, const std::vector<ImageLane>& truth) {
  for (const auto& d : diagnose_ego_lanes(pred, truth, 1640, 590)) {
    if (d.side == 0) return d.cause;
  }
  return EgoLossCause::kSpurious;
}

TEST(CulaneEgoDiagnosis, NamesWhyEachTruthEgoLaneIsMissed) {
  const std::vector<ImageLane> truth = {line(500, 800), line(1150, 840)};
  const ImageLane right = line(1150, 840);
  EXPECT_EQ(left_cause({line(500, 800), right}, truth), EgoLossCause::kMatched);
  EXPECT_EQ(left_cause({right}, truth), EgoLossCause::kNoPrediction);
  // Too short toward the horizon: only its lowest 60 px drawn; right once extrapolated over the truth's rows.
  ImageLane short_left;
  for (const auto& p : line(500, 800)) {
    if (p.y() >= 530) short_left.push_back(p);
  }
  EXPECT_EQ(left_cause({short_left, right}, truth), EgoLossCause::kExtent);
  // 30 px to the side everywhere (16 px across the slanted lane): IoU about 0.3, matches once shifted.
  EXPECT_EQ(left_cause({line(530, 830), right}, truth), EgoLossCause::kLateralOffset);
  // Right over the near half of the rows, bent up to 190 px away toward the horizon.
  ImageLane bent;
  for (const auto& p : line(500, 800)) bent.emplace_back(p.x() + (p.y() < 495 ? 2.0 * (495 - p.y()) : 0.0), p.y());
  EXPECT_EQ(left_cause({bent, right}, truth), EgoLossCause::kFarShape);
  // Another marking one lane further left.
  EXPECT_EQ(left_cause({line(150, 760), right}, truth), EgoLossCause::kWrongMarking);
  // The left truth lane found, but its bottom lies right of the image centre, so it counts as the right lane.
  const std::vector<ImageLane> crossing = {line(810, 780), line(1150, 840)};
  EXPECT_EQ(left_cause({line(825, 780), line(1150, 840)}, crossing), EgoLossCause::kWrongSide);
  // A predicted ego lane on a side without truth.
  const auto spurious = diagnose_ego_lanes({line(500, 800), right}, {right}, 1640, 590);
  ASSERT_EQ(spurious.size(), 2u);
  EXPECT_EQ(spurious[0].cause, EgoLossCause::kSpurious);
  EXPECT_EQ(spurious[1].cause, EgoLossCause::kMatched);
}

TEST(CulaneEgoDiagnosis, ReportsOffsetsAndExtents) {
  const std::vector<ImageLane> truth = {line(500, 800), line(1150, 840)};
  ImageLane shorter;  // 30 px right of the truth's left lane, up to row 450 only
  for (const auto& p : line(530, 830)) {
    if (p.y() >= 450) shorter.push_back(p);
  }
  const auto d = diagnose_ego_lanes({shorter, line(1150, 840)}, truth, 1640, 590);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0].median_dx, 30.0, 1e-6);
  EXPECT_NEAR(d[0].near_dx, 30.0, 1e-6);
  EXPECT_NEAR(d[0].pred_top_y, 450.0, 1e-9);
  EXPECT_NEAR(d[0].truth_top_y, 400.0, 1e-9);
  EXPECT_LT(d[0].iou, 0.5);
  EXPECT_GT(d[0].iou_shifted, 0.9);
  EXPECT_NEAR(d[1].iou, 1.0, 1e-9);
  EXPECT_STREQ(ego_loss_cause_name(d[0].cause), "lateral_offset");
}

// Made-up lanes with answers worked out by hand from TuSimple's LaneEval.bench.
TEST(TusimpleMetric, KnownAnswers) {
  const std::vector<double> ys = {200, 210, 220, 230, 240, 250, 260, 270, 280, 290};
  const std::vector<double> g1(10, 300.0), g2(10, 600.0);
  // Perfect: accuracy 1, no FP/FN.
  auto s = tusimple_frame_score({g1, g2}, {g1, g2}, ys);
  EXPECT_DOUBLE_EQ(s.accuracy, 1.0);
  EXPECT_DOUBLE_EQ(s.fp, 0.0);
  EXPECT_DOUBLE_EQ(s.fn, 0.0);
  // A prediction 19 px off matches (threshold 20 px on a vertical lane); 21 px off does not.
  std::vector<double> off19(10, 319.0), off21(10, 621.0);
  s = tusimple_frame_score({off19, off21}, {g1, g2}, ys);
  EXPECT_DOUBLE_EQ(s.accuracy, 0.5);  // (1 + 0) / 2
  EXPECT_DOUBLE_EQ(s.fp, 0.5);        // 1 of 2 predictions unmatched
  EXPECT_DOUBLE_EQ(s.fn, 0.5);        // 1 of 2 lanes missed
  // 8 of 10 points right is below 85 %: a miss, but its accuracy 0.8 still counts.
  std::vector<double> partial = g1;
  partial[0] = partial[1] = 500.0;
  s = tusimple_frame_score({partial}, {g1}, ys);
  EXPECT_DOUBLE_EQ(s.accuracy, 0.8);
  EXPECT_DOUBLE_EQ(s.fn, 1.0);
  EXPECT_DOUBLE_EQ(s.fp, 1.0);
  // Invalid points (-2) on both sides agree.
  std::vector<double> g_short = g1, p_short = g1;
  g_short[0] = p_short[0] = -2;
  s = tusimple_frame_score({p_short}, {g_short}, ys);
  EXPECT_DOUBLE_EQ(s.accuracy, 1.0);
  // A slanted lane gets a wider threshold: 20 / cos(45 deg) = 28.3 px.
  std::vector<double> slant(10), slant_off(10);
  for (int i = 0; i < 10; ++i) {
    slant[i] = 300 + 10.0 * i;
    slant_off[i] = slant[i] + 25.0;
  }
  s = tusimple_frame_score({slant_off}, {slant}, ys);
  EXPECT_DOUBLE_EQ(s.accuracy, 1.0);
  // More than gt + 2 predictions score (0, 0, 1).
  s = tusimple_frame_score({g1, g1, g1, g1}, {g1}, ys);
  EXPECT_DOUBLE_EQ(s.accuracy, 0.0);
  EXPECT_DOUBLE_EQ(s.fn, 1.0);
}

TEST(TusimpleMetric, JsonLinesRoundTripAndDatasetMeans) {
  TusimpleFrame a{"clips/1/20.jpg", {200, 210}, {{300, 301}, {600, -2}}, 5.0};
  TusimpleFrame b{"clips/2/20.jpg", {200, 210}, {{100, 100}}, 5.0};
  const std::string path = (std::filesystem::temp_directory_path() / "lane_metrics_test.json").string();
  std::ofstream(path) << tusimple_json_line(a) << "\n" << tusimple_json_line(b) << "\n";
  auto frames = read_tusimple_json_lines(path);
  ASSERT_TRUE(frames.ok()) << frames.status().to_string();
  ASSERT_EQ(frames->size(), 2u);
  EXPECT_EQ((*frames)[0].lanes[1][1], -2);
  // Predict frame a perfectly and miss frame b entirely.
  auto score = tusimple_score({a}, *frames);
  ASSERT_TRUE(score.ok());
  EXPECT_DOUBLE_EQ(score->accuracy, 0.5);
  EXPECT_DOUBLE_EQ(score->fn, 0.5);
  std::filesystem::remove(path);
}

TEST(TusimpleMetric, SamplesPolylinesAtRows) {
  const auto xs = sample_lane_at_rows({{100, 200}, {200, 300}}, {150, 200, 250, 300, 350});
  EXPECT_EQ(xs[0], -2);
  EXPECT_DOUBLE_EQ(xs[1], 100);
  EXPECT_DOUBLE_EQ(xs[2], 150);
  EXPECT_DOUBLE_EQ(xs[3], 200);
  EXPECT_EQ(xs[4], -2);
}

}  // namespace
}  // namespace surround::lane
