// Real data (SURROUND_DATA, default ../shared/data): KITTI tracking sequence 0000 and the comma2k19
// segment through the readers, the conversion and the pipeline. Skips when the data is absent.
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>

#include "surround/datasets/comma2k19.hpp"
#include "surround/datasets/kitti_evaluation.hpp"
#include "surround/datasets/pipeline_frames.hpp"

#include "support/real_data.hpp"

namespace surround::datasets {
namespace {

namespace fs = std::filesystem;

fs::path data_dir() { return test_support::real_data_dir(); }

TEST(KittiRealData, Sequence0000IsTrackedWithinTheMeasuredBounds) {
  const fs::path root = data_dir() / "kitti-tracking";
  if (!fs::is_directory(root / "label_02")) GTEST_SKIP() << "no KITTI tracking labels at " << root << " (set SURROUND_DATA)";
  auto seq = read_kitti_sequence(root.string(), "0000");
  ASSERT_TRUE(seq.ok()) << seq.status().message();
  EXPECT_EQ(seq->frame_count(), 154);
  auto kd = convert_kitti_sequence(*seq, KittiImportParams{});  // sigma 0.2 m per axis, seed 1
  ASSERT_TRUE(kd.ok()) << kd.status().message();
  auto ev = evaluate_kitti_sequence(*kd, kitti_pipeline_params(tracking::TrackerParams{}), KittiEvalParams{});
  ASSERT_TRUE(ev.ok()) << ev.status().message();
  // Measured (docs/real_data.md): RMSE 0.209 m against the noise's 0.293 m, MOTA 0.945, recall 0.952.
  EXPECT_LT(ev->metrics.position_rmse, 0.28);
  EXPECT_LT(ev->metrics.position_rmse, ev->measurement_rmse);
  EXPECT_GT(ev->metrics.mota, 0.90);
  EXPECT_GT(ev->metrics.recall, 0.90);
  EXPECT_EQ(ev->metrics.ground_truth_count, 495);
}

TEST(Comma2k19RealData, RadarLogTracksTheLeadVehicle) {
  const fs::path root = data_dir() / "comma2k19";
  if (!fs::is_directory(root / "csv_derived")) GTEST_SKIP() << "no comma2k19 CSVs at " << root << " (set SURROUND_DATA)";
  auto log = read_comma2k19(root.string());
  ASSERT_TRUE(log.ok()) << log.status().message();
  EXPECT_EQ(log->radar.size(), 10100u);
  auto d = convert_comma2k19(*log, Comma2k19ImportParams{});
  ASSERT_TRUE(d.ok()) << d.status().message();
  const auto params = kitti_pipeline_params(tracking::TrackerParams{});
  auto pipe = pipeline::Pipeline::create(params, std::nullopt);
  ASSERT_TRUE(pipe.ok());
  const auto frames = pipeline_frames(*d, scan_times(*d));
  std::vector<PerceptionResult> results;
  for (const auto& f : frames) {
    auto r = (*pipe)->process(f);
    ASSERT_TRUE(r.ok()) << r.status().message();
    results.push_back(*r);
  }
  const Comma2k19Summary s = summarise_comma2k19_run(frames, results, params.nominal_lane_width / 2, params.map.rows_behind);
  // Measured: 1200 scans, 8.42 objects per scan; the tracked lead within 2 m of the radar's in 96.7 % of frames.
  EXPECT_EQ(s.frames, 1200);
  EXPECT_NEAR(s.radar_objects_per_scan, 8.42, 0.01);
  EXPECT_GT(s.lead_same_object_share, 0.9);
  EXPECT_GT(s.frames_with_both, 1100);
}

}  // namespace
}  // namespace surround::datasets
