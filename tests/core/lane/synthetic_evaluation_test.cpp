#include "surround/lane/synthetic_evaluation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "surround/drive/drive.hpp"
#include "surround/sim/drive_export.hpp"
#include "surround/sim/scenario.hpp"

namespace surround::lane {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string drive_dir() const { return (path_ / "drive").string(); }

 private:
  fs::path path_;
};

// A seeded drive of one preset, rendered once for every test of a suite (Drive names the preset,
// seed and duration).
template <typename Drive>
class RenderedDrive : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir(std::string("surround-lane-synthetic-") + Drive::kPreset);
    auto config = sim::preset(Drive::kPreset, Drive::kSeed);
    ASSERT_TRUE(config.ok()) << config.status().to_string();
    sim::DriveOptions options;
    options.duration = Drive::kDuration;  // [s]
    auto summary = sim::write_drive(*config, options, dir_->drive_dir());
    ASSERT_TRUE(summary.ok()) << summary.status().to_string();
    auto drive = drive::read_drive(dir_->drive_dir());
    ASSERT_TRUE(drive.ok()) << drive.status().to_string();
    drive_ = new drive::Drive(std::move(*drive));
  }
  static void TearDownTestSuite() {
    delete drive_;
    delete dir_;
    drive_ = nullptr;
    dir_ = nullptr;
  }
  static inline TempDir* dir_ = nullptr;
  static inline drive::Drive* drive_ = nullptr;
};

// One seeded 5 s free-flow drive.
struct FreeFlowDrive {
  static constexpr const char* kPreset = "free-flow";
  static constexpr std::uint64_t kSeed = 1;
  static constexpr double kDuration = 5.0;  // [s]
};
using SyntheticFreeFlow = RenderedDrive<FreeFlowDrive>;

TEST_F(SyntheticFreeFlow, EgoBoundariesWithinTenCentimetresAtTwentyMetres) {
  ASSERT_NE(drive_, nullptr);
  auto eval = evaluate_synthetic_drive(*drive_, LaneParams{}, std::nullopt);
  ASSERT_TRUE(eval.ok()) << eval.status().to_string();
  EXPECT_EQ(eval->frames, static_cast<int>(drive_->camera_frames.size()));
  EXPECT_EQ(eval->frames_without_can, 0);
  for (BoundaryPosition p : {BoundaryPosition::kEgoLeft, BoundaryPosition::kEgoRight}) {
    const BoundaryEvaluation* b = eval->find(p);
    ASSERT_NE(b, nullptr) << static_cast<int>(p);
    EXPECT_EQ(b->frames_with_truth, eval->frames_scored);
    EXPECT_GE(b->detected_share(), 0.9) << static_cast<int>(p);
    EXPECT_LT(b->at[1].mean_abs_error, 0.10) << static_cast<int>(p);  // [m] issue 4's target at 20 m
    EXPECT_EQ(b->at[1].samples, b->frames_detected);
  }
}

TEST_F(SyntheticFreeFlow, EgoMarkingTypesRightInNinetyFivePercentOfFrames) {
  ASSERT_NE(drive_, nullptr);
  auto eval = evaluate_synthetic_drive(*drive_, LaneParams{}, std::nullopt);
  ASSERT_TRUE(eval.ok()) << eval.status().to_string();
  for (BoundaryPosition p : {BoundaryPosition::kEgoLeft, BoundaryPosition::kEgoRight}) {
    const BoundaryEvaluation* b = eval->find(p);
    ASSERT_NE(b, nullptr);
    EXPECT_GE(b->type_right_share(), 0.95) << static_cast<int>(p);
  }
}

TEST_F(SyntheticFreeFlow, SameDriveGivesSameFigures) {
  ASSERT_NE(drive_, nullptr);
  auto a = evaluate_synthetic_drive(*drive_, LaneParams{}, std::nullopt);
  auto b = evaluate_synthetic_drive(*drive_, LaneParams{}, std::nullopt);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->boundaries.size(), b->boundaries.size());
  for (std::size_t i = 0; i < a->boundaries.size(); ++i) {
    EXPECT_EQ(a->boundaries[i].frames_type_right, b->boundaries[i].frames_type_right);
    EXPECT_DOUBLE_EQ(a->boundaries[i].at[1].mean_abs_error, b->boundaries[i].at[1].mean_abs_error);
  }
}

// One seeded 3 s dense drive (vehicles in every lane, with ground-truth image boxes).
struct DenseDrive {
  static constexpr const char* kPreset = "dense";
  static constexpr std::uint64_t kSeed = 3;
  static constexpr double kDuration = 3.0;  // [s]
};
using SyntheticDense = RenderedDrive<DenseDrive>;

TEST_F(SyntheticDense, TruthMaskingGivesTheBoxesAndRemovesCandidatesOnVehicles) {
  ASSERT_NE(drive_, nullptr);
  SyntheticEvaluationOptions none, truth;
  truth.mask_vehicles = VehicleMasking::kTruth;
  auto plain = evaluate_synthetic_drive(*drive_, LaneParams{}, std::nullopt);
  auto a = evaluate_synthetic_drive(*drive_, LaneParams{}, std::nullopt, none);
  auto b = evaluate_synthetic_drive(*drive_, LaneParams{}, std::nullopt, truth);
  ASSERT_TRUE(plain.ok() && a.ok() && b.ok()) << b.status().to_string();
  EXPECT_EQ(a->vehicle_boxes, 0);
  EXPECT_EQ(a->candidates_on_vehicles, 0);
  EXPECT_GT(b->vehicle_boxes, b->frames);  // more than one visible vehicle per frame in dense traffic
  EXPECT_GT(b->candidates_on_vehicles, 0);
  EXPECT_LT(b->candidates_on_vehicles, b->candidates);
  EXPECT_EQ(b->candidates, a->candidates);  // the extraction itself is unchanged
  // kNone is the default: the same figures as without options.
  ASSERT_EQ(a->boundaries.size(), plain->boundaries.size());
  for (std::size_t i = 0; i < a->boundaries.size(); ++i) {
    EXPECT_DOUBLE_EQ(a->boundaries[i].at[2].mean_abs_error, plain->boundaries[i].at[2].mean_abs_error);
  }
  // The ego boundaries stay tracked with the mask.
  for (BoundaryPosition p : {BoundaryPosition::kEgoLeft, BoundaryPosition::kEgoRight}) {
    const BoundaryEvaluation* e = b->find(p);
    ASSERT_NE(e, nullptr);
    EXPECT_GE(e->detected_share(), 0.9);
    EXPECT_LT(e->at[1].mean_abs_error, 0.10);
  }
}

TEST(SyntheticEvaluation, VehicleMaskingNamesParse) {
  EXPECT_EQ(parse_vehicle_masking("none"), VehicleMasking::kNone);
  EXPECT_EQ(parse_vehicle_masking("truth"), VehicleMasking::kTruth);
  EXPECT_FALSE(parse_vehicle_masking("tracker").has_value());
  EXPECT_STREQ(vehicle_masking_name(VehicleMasking::kTruth), "truth");
}

TEST(SyntheticEvaluation, RejectsDriveWithoutGroundTruth) {
  drive::Drive d;
  d.directory = "/nowhere";
  d.camera_frames.push_back({});
  auto eval = evaluate_synthetic_drive(d, LaneParams{}, std::nullopt);
  ASSERT_FALSE(eval.ok());
  EXPECT_EQ(eval.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(eval.status().message().find("ground truth"), std::string::npos);
}

TEST(SyntheticEvaluation, RejectsDriveWithoutCameraFrames) {
  drive::Drive d;
  d.ground_truth.push_back({});
  auto eval = evaluate_synthetic_drive(d, LaneParams{}, std::nullopt);
  ASSERT_FALSE(eval.ok());
  EXPECT_NE(eval.status().message().find("camera frames"), std::string::npos);
}

}  // namespace
}  // namespace surround::lane
