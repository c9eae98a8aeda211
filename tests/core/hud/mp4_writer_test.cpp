#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/videoio.hpp>

#include "surround/hud/hud_renderer.hpp"

namespace surround::hud {
namespace {

namespace fs = std::filesystem;

TEST(Mp4Writer, WritesAFileVideoCaptureReadsWithTheRightFrameCount) {
  const fs::path path = fs::temp_directory_path() / ("surround_hud_" + std::to_string(::getpid()) + ".mp4");
  const cv::Size size(320, 240);
  {
    auto writer = Mp4Writer::open(path.string(), 10.0, size);
    // mp4v needs OpenCV's FFmpeg backend, which this build has: failing here is a real failure.
    ASSERT_TRUE(writer.ok()) << writer.status().to_string();
    for (int i = 0; i < 6; ++i) {
      ASSERT_TRUE((*writer)->write(cv::Mat(size, CV_8UC3, cv::Scalar(40 * i, 80, 200 - 30 * i))).ok());
    }
    // A frame of another size is resized, a grey one converted.
    ASSERT_TRUE((*writer)->write(cv::Mat(100, 130, CV_8UC3, cv::Scalar(0, 255, 0))).ok());
    ASSERT_TRUE((*writer)->write(cv::Mat(size, CV_8UC1, cv::Scalar(128))).ok());
    EXPECT_EQ((*writer)->write(cv::Mat()).code(), StatusCode::kInvalidArgument);
    EXPECT_EQ((*writer)->frames_written(), 8);
    ASSERT_TRUE((*writer)->close().ok());
    EXPECT_EQ((*writer)->write(cv::Mat(size, CV_8UC3)).code(), StatusCode::kFailedPrecondition);
  }
  cv::VideoCapture capture(path.string());
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT)), 8);
  int decoded = 0;
  cv::Mat frame;
  while (capture.read(frame)) {
    EXPECT_EQ(frame.size(), size);
    ++decoded;
  }
  EXPECT_EQ(decoded, 8);
  capture.release();
  fs::remove(path);
}

TEST(Mp4Writer, OpenFailureNamesThePath) {
  auto missing_dir = Mp4Writer::open("/nonexistent/surround/out.mp4", 10.0, {64, 48});
  ASSERT_FALSE(missing_dir.ok());
  EXPECT_NE(missing_dir.status().message().find("/nonexistent/surround/out.mp4"), std::string::npos);
  auto bad_fps = Mp4Writer::open("/tmp/x.mp4", 0.0, {64, 48});
  ASSERT_FALSE(bad_fps.ok());
  EXPECT_EQ(bad_fps.status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace surround::hud
