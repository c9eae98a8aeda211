// Video-backed drives: import_video, DriveWriter::set_video / add_video_frame, CameraImageReader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "surround/drive/drive.hpp"
#include "surround/drive/video_import.hpp"

namespace surround::drive {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 12;

// Frame i: a grey level that identifies it (MJPG keeps the mean within a few levels) and a bar whose
// position moves, so neighbouring frames differ in structure too.
cv::Mat coded_frame(int i) {
  cv::Mat image(96, 128, CV_8UC3, cv::Scalar::all(10 + 18 * i));
  cv::rectangle(image, cv::Rect(8 * i, 30, 12, 36), cv::Scalar(255, 255, 255), cv::FILLED);
  return image;
}

// The index of the coded frame nearest to the image (L1 distance).
int nearest_coded_frame(const cv::Mat& image) {
  int best = -1;
  double best_distance = INFINITY;
  for (int i = 0; i < kFrames; ++i) {
    const double d = cv::norm(image, coded_frame(i), cv::NORM_L1);
    if (d < best_distance) best_distance = d, best = i;
  }
  return best;
}

class VideoDriveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("surround_video_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    video_ = root_ / "clip.avi";
    cv::VideoWriter writer(video_.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(128, 96));
    ASSERT_TRUE(writer.isOpened()) << "OpenCV cannot write MJPG .avi here";
    for (int i = 0; i < kFrames; ++i) writer.write(coded_frame(i));
  }
  void TearDown() override { fs::remove_all(root_); }

  VideoImportOptions options(const std::string& drive_name) const {
    VideoImportOptions o;
    o.video_path = video_.string();
    o.out_directory = (root_ / drive_name).string();
    return o;
  }

  fs::path root_, video_;
};

TEST_F(VideoDriveTest, AnImportedVideoReadsBackFrameExactWithTheVideoRateAndTheGivenSpeed) {
  VideoImportOptions o = options("drive");
  o.constant_speed = 20.0;
  auto summary = import_video(o);
  ASSERT_TRUE(summary.ok()) << summary.status().to_string();
  EXPECT_EQ(summary->frames, kFrames);
  EXPECT_NEAR(summary->fps, 10.0, 1e-9);
  EXPECT_NEAR(summary->duration, 1.2, 1e-9);
  EXPECT_EQ(summary->size, cv::Size(128, 96));

  auto drive = read_drive(o.out_directory);
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  EXPECT_EQ(drive->info.source, "recorded");
  EXPECT_EQ(drive->info.name, "clip.avi");
  EXPECT_NEAR(drive->info.duration, 1.2, 1e-9);
  ASSERT_EQ(drive->camera_frames.size(), static_cast<std::size_t>(kFrames));
  ASSERT_EQ(drive->can.size(), static_cast<std::size_t>(kFrames));
  EXPECT_TRUE(fs::is_regular_file(fs::path(o.out_directory) / "camera" / "video.avi"));
  for (int i = 0; i < kFrames; ++i) {
    EXPECT_EQ(drive->camera_frames[i].video_frame_index, i);
    EXPECT_EQ(drive->camera_frames[i].timestamp_ns, static_cast<TimestampNs>(i) * 100'000'000);
    EXPECT_EQ(drive->can[i].timestamp_ns, drive->camera_frames[i].timestamp_ns);
    EXPECT_DOUBLE_EQ(drive->can[i].speed, 20.0);
    EXPECT_DOUBLE_EQ(drive->can[i].yaw_rate, 0.0);
  }

  // In order, one decode each; then backwards and skipping ahead: still the right frames.
  CameraImageReader reader;
  for (int i = 0; i < kFrames; ++i) {
    auto image = reader.read(drive->camera_frames[i]);
    ASSERT_TRUE(image.ok()) << image.status().to_string();
    EXPECT_EQ(nearest_coded_frame(*image), i);
  }
  for (int i : {3, 2, 9, 10, 0, 11}) {
    auto image = reader.read(drive->camera_frames[i]);
    ASSERT_TRUE(image.ok()) << image.status().to_string();
    EXPECT_EQ(nearest_coded_frame(*image), i) << "read out of order";
    auto spot = load_camera_image(drive->camera_frames[i]);
    ASSERT_TRUE(spot.ok());
    EXPECT_EQ(cv::norm(*image, *spot, cv::NORM_INF), 0.0) << "the reader and the spot read disagree on frame " << i;
  }
}

TEST_F(VideoDriveTest, WithoutASpeedTheDriveHasNoCanAndAGivenRateSetsTheTimestamps) {
  VideoImportOptions o = options("drive");
  o.fps = 25.0;
  o.link = true;
  auto summary = import_video(o);
  ASSERT_TRUE(summary.ok()) << summary.status().to_string();
  auto drive = read_drive(o.out_directory);
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  EXPECT_TRUE(drive->can.empty());
  ASSERT_EQ(drive->camera_frames.size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(drive->camera_frames[5].timestamp_ns, 200'000'000);
  const fs::path linked = fs::path(o.out_directory) / "camera" / "video.avi";
  EXPECT_TRUE(fs::is_symlink(linked));
  EXPECT_EQ(fs::read_symlink(linked), fs::absolute(video_));
}

TEST_F(VideoDriveTest, BadInputIsRefusedNamingWhatWasWrongAndWritesNoDrive) {
  auto expect = [&](VideoImportOptions o, StatusCode code, const std::string& fragment) {
    auto r = import_video(o);
    ASSERT_FALSE(r.ok()) << fragment;
    EXPECT_EQ(r.status().code(), code) << r.status().to_string();
    EXPECT_NE(r.status().message().find(fragment), std::string::npos) << r.status().message();
    EXPECT_FALSE(fs::exists(fs::path(o.out_directory) / "drive.json")) << "a refused import wrote a drive";
  };
  VideoImportOptions missing = options("d1");
  missing.video_path = (root_ / "absent.mp4").string();
  expect(missing, StatusCode::kNotFound, "absent.mp4");

  VideoImportOptions not_a_video = options("d2");
  not_a_video.video_path = (root_ / "notes.mp4").string();
  std::ofstream(not_a_video.video_path) << "this is text, not a video\n";
  expect(not_a_video, StatusCode::kDataLoss, "notes.mp4");

  VideoImportOptions wrong_extension = options("d3");
  wrong_extension.video_path = (root_ / "clip.mkv").string();
  fs::copy_file(video_, wrong_extension.video_path);
  expect(wrong_extension, StatusCode::kInvalidArgument, ".mp4 or .avi");

  VideoImportOptions nan_fps = options("d4");
  nan_fps.fps = std::nan("");
  expect(nan_fps, StatusCode::kInvalidArgument, "fps");

  VideoImportOptions negative_speed = options("d5");
  negative_speed.constant_speed = -3.0;
  expect(negative_speed, StatusCode::kInvalidArgument, "speed");

  // An existing drive is kept as it was.
  VideoImportOptions twice = options("d6");
  ASSERT_TRUE(import_video(twice).ok());
  const auto before = fs::last_write_time(fs::path(twice.out_directory) / "drive.json");
  auto again = import_video(twice);
  EXPECT_EQ(again.status().code(), StatusCode::kFailedPrecondition) << again.status().to_string();
  EXPECT_EQ(fs::last_write_time(fs::path(twice.out_directory) / "drive.json"), before);
}

TEST_F(VideoDriveTest, TheReaderSaysWhichFrameIsPastTheEndAndWhichFileIsMissing) {
  CameraImageReader reader;
  CameraFrame past;
  past.image_path = video_.string();
  past.video_frame_index = kFrames + 3;
  auto r = reader.read(past);
  EXPECT_EQ(r.status().code(), StatusCode::kOutOfRange) << r.status().to_string();
  EXPECT_NE(r.status().message().find("before frame " + std::to_string(kFrames + 3)), std::string::npos) << r.status().message();
  // The reader recovers: an earlier frame still reads.
  CameraFrame first = past;
  first.video_frame_index = 0;
  auto ok = reader.read(first);
  ASSERT_TRUE(ok.ok()) << ok.status().to_string();
  EXPECT_EQ(nearest_coded_frame(*ok), 0);

  CameraFrame absent;
  absent.image_path = (root_ / "absent.jpg").string();
  EXPECT_EQ(reader.read(absent).status().code(), StatusCode::kNotFound);
  CameraFrame absent_video = absent;
  absent_video.image_path = (root_ / "absent.avi").string();
  absent_video.video_frame_index = 0;
  EXPECT_EQ(reader.read(absent_video).status().code(), StatusCode::kNotFound);
}

TEST_F(VideoDriveTest, AWriterHoldsStillImagesOrOneVideoNeverBoth) {
  DriveInfo info;
  info.source = "recorded";
  auto stills = DriveWriter::create((root_ / "stills").string(), info, std::nullopt);
  ASSERT_TRUE(stills.ok());
  ASSERT_TRUE((*stills)->add_camera_frame(0, coded_frame(0)).ok());
  EXPECT_EQ((*stills)->set_video(video_.string(), false).code(), StatusCode::kFailedPrecondition);

  auto video = DriveWriter::create((root_ / "video").string(), info, std::nullopt);
  ASSERT_TRUE(video.ok());
  EXPECT_EQ((*video)->add_video_frame(0, 0).code(), StatusCode::kFailedPrecondition) << "a frame before set_video";
  ASSERT_TRUE((*video)->set_video(video_.string(), false).ok());
  EXPECT_EQ((*video)->set_video(video_.string(), false).code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ((*video)->add_camera_frame(0, coded_frame(0)).code(), StatusCode::kFailedPrecondition);
  ASSERT_TRUE((*video)->add_video_frame(0, 0).ok());
  EXPECT_EQ((*video)->add_video_frame(100, 0).code(), StatusCode::kInvalidArgument) << "the same frame twice";
  ASSERT_TRUE((*video)->add_video_frame(100'000'000, 1).ok());
  ASSERT_TRUE((*video)->close(0.2).ok());
  auto drive = read_drive((root_ / "video").string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  EXPECT_EQ(drive->camera_frames.size(), 2u);
}

}  // namespace
}  // namespace surround::drive
