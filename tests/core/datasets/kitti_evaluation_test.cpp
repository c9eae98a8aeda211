// The fair-evaluation pieces: the labels' region (camera field of view, range), pooling CLEAR-MOT
// counts over sequences, grouping a drive into pipeline frames, and a hand-made sequence end to end.
#include "surround/datasets/kitti_evaluation.hpp"

#include <cmath>
#include <gtest/gtest.h>

#include "core/datasets/kitti_text.hpp"
#include "surround/datasets/pipeline_frames.hpp"

namespace surround::datasets {
namespace {

constexpr double kPi = 3.14159265358979323846;

KittiEgoTransform transform() {
  return KittiEgoTransform::from_calib(*parse_kitti_calib(testing::calib_text(false), "calib"));
}

TEST(KittiLabelRegion, AheadIsInsideBesideAndBehindAreOutside) {
  const auto tf = transform();
  KittiEvalParams p;
  p.image_width_px = 1200;  // principal point 600, f = 700 px: +-40.6 deg
  EXPECT_TRUE(in_kitti_label_region(tf, p, {0.0, 20.0}));
  EXPECT_TRUE(in_kitti_label_region(tf, p, {-5.0, 10.0}));    // 27 deg left
  EXPECT_FALSE(in_kitti_label_region(tf, p, {10.0, 10.0}));   // 45 deg right
  EXPECT_FALSE(in_kitti_label_region(tf, p, {-20.0, 5.0}));   // 76 deg left: outside the image
  EXPECT_FALSE(in_kitti_label_region(tf, p, {0.0, -10.0}));   // behind
  EXPECT_FALSE(in_kitti_label_region(tf, p, {0.0, 120.0}));   // beyond max_range (110 m)
}

TEST(PoolTrackingMetrics, EqualsScoringTheSequencesAsOne) {
  // Two short "sequences" with distinct ids: pooling their metrics = scoring the concatenation.
  auto frame = [](TimestampNs t, std::vector<eval::EvalObject> tracks, std::vector<eval::EvalObject> truth) {
    eval::EvalFrame f;
    f.timestamp_ns = t;
    f.tracks = std::move(tracks);
    f.truth = std::move(truth);
    return f;
  };
  const std::vector<eval::EvalFrame> a = {frame(0, {{1, {0.1, 10}}}, {{100, {0, 10}}}),
                                          frame(1, {{1, {0.3, 11}}, {2, {5, 5}}}, {{100, {0, 11}}})};
  const std::vector<eval::EvalFrame> b = {frame(2, {}, {{200, {1, 20}}}), frame(3, {{9, {1.5, 21}}}, {{200, {1, 20.8}}})};
  std::vector<eval::EvalFrame> both = a;
  both.insert(both.end(), b.begin(), b.end());
  const eval::EvalParams ep;
  const eval::TrackingMetrics pooled = pool_tracking_metrics({eval::evaluate_tracking(a, ep), eval::evaluate_tracking(b, ep)});
  const eval::TrackingMetrics whole = eval::evaluate_tracking(both, ep);
  EXPECT_EQ(pooled.matches, whole.matches);
  EXPECT_EQ(pooled.misses, whole.misses);
  EXPECT_EQ(pooled.false_positives, whole.false_positives);
  EXPECT_EQ(pooled.ground_truth_count, whole.ground_truth_count);
  EXPECT_NEAR(pooled.position_rmse, whole.position_rmse, 1e-12);
  EXPECT_NEAR(pooled.motp, whole.motp, 1e-12);
  EXPECT_NEAR(pooled.mota, whole.mota, 1e-12);
  EXPECT_NEAR(pooled.precision, whole.precision, 1e-12);
  EXPECT_NEAR(pooled.recall, whole.recall, 1e-12);
}

TEST(PipelineFrames, EachFrameHoldsWhatArrivedSinceThePreviousOne) {
  drive::Drive d;
  for (TimestampNs t : {0, 50, 100, 150, 250}) d.can.push_back(CanSample{t, 1.0});
  for (TimestampNs t : {0, 100, 200}) d.scans.push_back(ObjectScan{t, SensorKind::kLidar, "l", {}});
  const auto frames = pipeline_frames(d, {0, 100, 200});
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].can.size(), 1u);
  EXPECT_EQ(frames[1].can.size(), 2u);
  EXPECT_EQ(frames[2].can.size(), 1u);  // 150; 250 is after the last frame
  for (const auto& f : frames) EXPECT_EQ(f.scans.size(), 1u);
  EXPECT_EQ(frames[2].frame_index, 2u);
  EXPECT_EQ(frames[2].timestamp_ns, 200);
}

// A car 20 m ahead, driving with the ego: after confirmation it is tracked within the noise.
KittiDrive following_car(double sigma, int frames) {
  KittiSequence seq;
  seq.name = "follow";
  std::string labels, oxts;
  for (int k = 0; k < frames; ++k) {
    labels += testing::label_line(k, 1, "Car", 0.0, 1.65, 20.0, -kPi / 2);
    // 10 m/s north (yaw pi/2): latitude advances 1 m per frame.
    oxts += testing::oxts_line(49.0 + k * 1.0 / 111195.0, 8.0, kPi / 2, 10.0, 0.0);
  }
  seq.labels = *parse_kitti_labels(labels, "l");
  seq.oxts = *parse_kitti_oxts(oxts, "o");
  seq.calib = *parse_kitti_calib(testing::calib_text(false), "c");
  KittiImportParams params;
  params.noise_sigma_x = params.noise_sigma_z = sigma;
  return *convert_kitti_sequence(seq, params);
}

TEST(KittiEvaluation, FollowedCarIsTrackedWithinTheMeasurementNoise) {
  const KittiDrive kd = following_car(0.2, 60);
  auto ev = evaluate_kitti_sequence(kd, kitti_pipeline_params(tracking::TrackerParams{}), KittiEvalParams{});
  ASSERT_TRUE(ev.ok()) << ev.status().message();
  EXPECT_EQ(ev->frames, 60);
  EXPECT_EQ(ev->metrics.ground_truth_count, 60);
  EXPECT_EQ(ev->metrics.false_positives, 0);
  EXPECT_EQ(ev->metrics.identity_switches, 0);
  EXPECT_GE(ev->metrics.matches, 57);  // all but the confirmation frames
  EXPECT_LT(ev->metrics.position_rmse, ev->measurement_rmse);
  EXPECT_EQ(ev->confirmed_tracks, 1);
}

TEST(KittiEvaluation, TrackInADontCareBoxWithoutTruthIsIgnoredNotAFalsePositive) {
  KittiDrive kd = following_car(0.0, 30);
  // Drop the truth (the "car" becomes unlabelled) but cover it with a DontCare box from frame 0.
  for (auto& g : kd.drive.ground_truth) g.vehicles.clear();
  for (auto& f : kd.frames) f.dont_care.push_back(Eigen::Vector4d(500, 100, 700, 300));
  auto ev = evaluate_kitti_sequence(kd, kitti_pipeline_params(tracking::TrackerParams{}), KittiEvalParams{});
  ASSERT_TRUE(ev.ok()) << ev.status().message();
  EXPECT_EQ(ev->metrics.false_positives, 0);
  EXPECT_GT(ev->tracks_ignored_in_dont_care, 20);
  // Without the box the same track is a false positive in every confirmed frame.
  for (auto& f : kd.frames) f.dont_care.clear();
  auto bare = evaluate_kitti_sequence(kd, kitti_pipeline_params(tracking::TrackerParams{}), KittiEvalParams{});
  ASSERT_TRUE(bare.ok());
  EXPECT_GT(bare->metrics.false_positives, 20);
}

TEST(VehiclesInExtent, CountsOnlyVehiclesInsideTheBox) {
  drive::GroundTruthFrame g;
  for (Eigen::Vector2d p : {Eigen::Vector2d(0, 10), Eigen::Vector2d(-9, 49), Eigen::Vector2d(10, 10), Eigen::Vector2d(0, -51)}) {
    drive::VehicleTruth v;
    v.position = p;
    g.vehicles.push_back(v);
  }
  EXPECT_EQ(vehicles_in_extent(g, 9.25, -50, 50), 2);
}

}  // namespace
}  // namespace surround::datasets
