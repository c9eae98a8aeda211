#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim_test_helpers.hpp"
#include "surround/drive/drive.hpp"
#include "surround/sim/drive_export.hpp"

namespace surround::sim {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("surround_sim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(WriteDrive, RoundTripsThroughReadDrive) {
  const std::string dir = fresh_dir("roundtrip");
  const ScenarioConfig config = preset("free-flow", 3).value();
  DriveOptions options;
  options.duration = 2.0;
  int progress_calls = 0;
  double last = -1.0;
  Result<DriveSummary> summary = write_drive(config, options, dir, [&](double f) {
    EXPECT_GE(f, last);
    last = f;
    ++progress_calls;
  });
  ASSERT_TRUE(summary.ok()) << summary.status().to_string();
  EXPECT_DOUBLE_EQ(last, 1.0);
  EXPECT_GT(progress_calls, 1);
  EXPECT_EQ(summary->camera_frames, 51);
  EXPECT_EQ(summary->can_samples, 101);
  EXPECT_EQ(summary->scans, 41 + 41 + 21 + 21);

  Result<drive::Drive> drive = drive::read_drive(dir);
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  EXPECT_EQ(drive->info.source, "synthetic");
  EXPECT_EQ(drive->info.preset, "free-flow");
  EXPECT_EQ(drive->info.seed, 3u);
  EXPECT_EQ(drive->info.lane_count, 3);
  EXPECT_NEAR(drive->info.duration, 2.0, 1e-9);
  ASSERT_TRUE(drive->camera.has_value());
  EXPECT_EQ(drive->camera_frames.size(), 51u);
  EXPECT_EQ(drive->can.size(), 101u);
  EXPECT_EQ(drive->scans.size(), static_cast<std::size_t>(summary->scans));
  ASSERT_EQ(drive->ground_truth.size(), 51u);

  // The first ground-truth frame is the initial world.
  const Simulator sim = Simulator::create(config).value();
  const drive::GroundTruthFrame expected = ground_truth(sim.world());
  const drive::GroundTruthFrame& got = drive->ground_truth.front();
  EXPECT_EQ(got.timestamp_ns, expected.timestamp_ns);
  ASSERT_EQ(got.vehicles.size(), expected.vehicles.size());
  for (std::size_t i = 0; i < got.vehicles.size(); ++i) {
    EXPECT_EQ(got.vehicles[i].id, expected.vehicles[i].id);
    EXPECT_NEAR((got.vehicles[i].position - expected.vehicles[i].position).norm(), 0.0, 1e-9);
  }
  ASSERT_EQ(got.boundaries.size(), expected.boundaries.size());
  for (std::size_t i = 0; i < got.boundaries.size(); ++i) {
    EXPECT_EQ(got.boundaries[i].position, expected.boundaries[i].position);
    EXPECT_EQ(got.boundaries[i].marking, expected.boundaries[i].marking);
    EXPECT_NEAR(got.boundaries[i].lateral_offset, expected.boundaries[i].lateral_offset, 1e-9);
  }
  // A camera frame decodes to the calibrated size.
  Result<cv::Mat> image = drive::load_camera_image(drive->camera_frames.back());
  ASSERT_TRUE(image.ok()) << image.status().to_string();
  EXPECT_EQ(image->cols, 704);
  EXPECT_EQ(image->rows, 480);
  fs::remove_all(dir);
}

TEST(WriteDrive, SameInputsGiveByteIdenticalFiles) {
  const std::string a = fresh_dir("det_a"), b = fresh_dir("det_b");
  const ScenarioConfig config = preset("dense", 5).value();
  DriveOptions options;
  options.duration = 1.0;
  ASSERT_TRUE(write_drive(config, options, a).ok());
  ASSERT_TRUE(write_drive(config, options, b).ok());
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), a);
    if (rel == "drive.json" || rel == "camera/frames.jsonl") continue;  // these name their directory
    EXPECT_EQ(slurp(entry.path()), slurp(fs::path(b) / rel)) << rel;
    ++compared;
  }
  EXPECT_GT(compared, 20);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(WriteDrive, RejectsBadDurationAndAnExistingDrive) {
  const std::string dir = fresh_dir("reject");
  DriveOptions options;
  options.duration = 0.0;
  EXPECT_FALSE(write_drive(preset("urban", 1).value(), options, dir).ok());
  options.duration = 0.2;
  options.camera = false;
  ASSERT_TRUE(write_drive(preset("urban", 1).value(), options, dir).ok());
  Result<DriveSummary> again = write_drive(preset("urban", 1).value(), options, dir);
  EXPECT_FALSE(again.ok());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace surround::sim
