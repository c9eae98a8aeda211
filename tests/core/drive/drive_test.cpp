#include "surround/drive/drive.hpp"
#include "surround/drive/mot_ground_truth.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

namespace surround::drive {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

std::vector<std::string> read_lines(const fs::path& p) {
  std::vector<std::string> lines;
  std::istringstream in(read_text(p));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_lines(const fs::path& p, const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  write_text(p, text);
}

cv::Mat test_image(int seed) {
  cv::Mat image(120, 160, CV_8UC3, cv::Scalar(40 * seed, 100, 200 - 30 * seed));
  cv::rectangle(image, {10 + 20 * seed, 30}, {60 + 20 * seed, 90}, cv::Scalar(255, 255, 255), cv::FILLED);
  return image;
}

DriveInfo sample_info() {
  DriveInfo info;
  info.name = "unit test drive";
  info.source = "synthetic";
  info.preset = "dense";
  info.seed = 18446744073709551557ull;  // a large prime: tests the full uint64 range
  info.lane_count = 3;
  return info;
}

camera::PinholeCamera sample_camera() {
  camera::Intrinsics in;
  in.width_px = 160;
  in.height_px = 120;
  in.fx_px = 140.5;
  in.fy_px = 141.25;
  in.cx_px = 80.0;
  in.cy_px = 60.0;
  in.k1 = -0.1;
  camera::Extrinsics ex;
  ex.pitch = 0.0314159;
  return camera::PinholeCamera(in, ex);
}

std::vector<CanSample> sample_can() {
  std::vector<CanSample> can;
  const TurnSignal signals[] = {TurnSignal::kOff, TurnSignal::kLeft, TurnSignal::kRight, TurnSignal::kHazard};
  for (int i = 0; i < 4; ++i) {
    CanSample s;
    s.timestamp_ns = 1'000'000'000 + i * 10'000'000;
    s.speed = 27.777777777777779 + 0.1 * i;
    s.yaw_rate = -0.0123456789012345 * i;
    s.steering_angle = 0.001 / 3.0 * i;
    s.longitudinal_acceleration = -1.0 / 7.0;
    s.turn_signal = signals[i];
    can.push_back(s);
  }
  return can;
}

std::vector<ObjectScan> sample_scans() {
  ObjectScan radar;
  radar.timestamp_ns = 1'005'000'000;
  radar.kind = SensorKind::kRadar;
  radar.sensor_id = "radar_front";
  ObjectMeasurement full;
  full.object_id = 7;
  full.position = {1.0 / 3.0, 42.125};
  full.relative_velocity = Eigen::Vector2d(-0.5, -3.25);
  full.width = 1.85;
  full.length = 4.75;
  full.heading = 0.01;
  Eigen::Matrix2d cov;
  cov << 0.25, 0.01, 0.01, 1.5;
  full.position_covariance = cov;
  full.object_class = ObjectClass::kTruck;
  ObjectMeasurement bare;  // every optional field absent
  bare.object_id = -1;
  bare.position = {-3.5, -20.0};
  radar.objects = {full, bare};
  ObjectScan lidar;
  lidar.timestamp_ns = 1'005'000'000;  // same instant as the radar: allowed (non-decreasing)
  lidar.kind = SensorKind::kLidar;
  lidar.sensor_id = "lidar_roof";
  ObjectMeasurement only_size;
  only_size.object_id = 3;
  only_size.position = {0.0, 10.0};
  only_size.width = 0.6;
  only_size.object_class = ObjectClass::kPedestrian;
  lidar.objects = {only_size};
  ObjectScan empty;
  empty.timestamp_ns = 1'020'000'000;
  empty.kind = SensorKind::kRadar;
  empty.sensor_id = "radar_rear_left";
  return {radar, lidar, empty};
}

std::vector<GroundTruthFrame> sample_ground_truth() {
  std::vector<GroundTruthFrame> frames;
  for (int i = 0; i < 2; ++i) {
    GroundTruthFrame f;
    f.timestamp_ns = 1'000'000'000 + i * 33'333'333;
    f.ego.world_position = {1234.5678 + i, -98.7654321};
    f.ego.world_heading = 0.7853981633974483;
    f.ego.speed = 25.0;
    f.ego.acceleration = 0.3;
    f.ego.yaw_rate = 0.002;
    f.ego.station = 512.25 + i;
    f.ego.lane = 1;
    f.ego.lateral_in_lane = -0.15;
    VehicleTruth v;
    v.id = 11;
    v.position = {3.6, 25.0 + i};
    v.velocity = {0.0, 2.5};
    v.width = 1.9;
    v.length = 4.8;
    v.heading = -0.02;
    v.acceleration = -0.5;
    v.lane_index = 1;
    v.object_class = ObjectClass::kCar;
    v.image_box = ImageBoxTruth{101.25 + i, 55.5, 1.0 / 3.0 + 30.0, 22.75, 0.8125};
    VehicleTruth truck = v;
    truck.image_box.reset();  // behind the camera: no image box
    truck.id = 12;
    truck.position = {-3.6, -15.0};
    truck.lane_index = -1;
    truck.object_class = ObjectClass::kTruck;
    f.vehicles = {v, truck};
    const BoundaryPosition positions[] = {BoundaryPosition::kLeftOfLeftLane, BoundaryPosition::kEgoLeft,
                                          BoundaryPosition::kEgoRight, BoundaryPosition::kRightOfRightLane};
    const MarkingType markings[] = {MarkingType::kSolid, MarkingType::kDashed, MarkingType::kBottsDots,
                                    MarkingType::kNotDetected};
    for (int b = 0; b < 4; ++b) {
      LaneBoundary lb;
      lb.position = positions[b];
      lb.lateral_offset = -5.4 + 3.6 * b;
      lb.heading = 0.001 * b;
      lb.curvature = 1e-4;
      lb.curvature_rate = -1e-7;
      lb.marking = markings[b];
      lb.confidence = 0.9;
      f.boundaries.push_back(lb);
    }
    frames.push_back(f);
  }
  return frames;
}

class DriveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        fs::temp_directory_path() / ("surround_drive_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes the sample drive: 3 camera frames, CAN, scans with and without optional fields, truth.
  void write_sample_drive() {
    auto writer = DriveWriter::create(dir_.string(), sample_info(), sample_camera());
    ASSERT_TRUE(writer.ok()) << writer.status().to_string();
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE((*writer)->add_camera_frame(1'000'000'000 + i * 33'333'333, test_image(i)).ok());
    }
    for (const auto& s : sample_can()) ASSERT_TRUE((*writer)->add_can(s).ok());
    for (const auto& s : sample_scans()) ASSERT_TRUE((*writer)->add_scan(s).ok());
    for (const auto& f : sample_ground_truth()) ASSERT_TRUE((*writer)->add_ground_truth(f).ok());
    ASSERT_TRUE((*writer)->close(2.5).ok());
  }

  // Reads the drive, expecting an error whose message contains every fragment.
  void expect_error(StatusCode code, const std::vector<std::string>& fragments) {
    auto drive = read_drive(dir_.string());
    EXPECT_FALSE(drive.ok());
    if (drive.ok()) return;
    EXPECT_EQ(drive.status().code(), code) << drive.status().to_string();
    for (const auto& f : fragments) {
      EXPECT_NE(drive.status().message().find(f), std::string::npos)
          << "missing '" << f << "' in: " << drive.status().message();
    }
  }

  fs::path dir_;
};

void expect_equal(const ObjectMeasurement& a, const ObjectMeasurement& b) {
  EXPECT_EQ(a.object_id, b.object_id);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.relative_velocity.has_value(), b.relative_velocity.has_value());
  if (a.relative_velocity && b.relative_velocity) {
    EXPECT_EQ(*a.relative_velocity, *b.relative_velocity);
  }
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.heading, b.heading);
  EXPECT_EQ(a.position_covariance.has_value(), b.position_covariance.has_value());
  if (a.position_covariance && b.position_covariance) {
    EXPECT_EQ(*a.position_covariance, *b.position_covariance);
  }
  EXPECT_EQ(a.object_class, b.object_class);
}

TEST_F(DriveTest, WrittenDriveReadsBackEqual) {
  write_sample_drive();
  auto drive = read_drive(dir_.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();

  const DriveInfo want_info = sample_info();
  EXPECT_EQ(drive->info.format_version, kDriveFormatVersion);
  EXPECT_EQ(drive->info.name, want_info.name);
  EXPECT_EQ(drive->info.source, want_info.source);
  EXPECT_EQ(drive->info.preset, want_info.preset);
  EXPECT_EQ(drive->info.seed, want_info.seed);
  EXPECT_EQ(drive->info.duration, 2.5);
  EXPECT_EQ(drive->info.lane_count, want_info.lane_count);

  ASSERT_TRUE(drive->camera.has_value());
  EXPECT_EQ(drive->camera->intrinsics().fy_px, sample_camera().intrinsics().fy_px);
  EXPECT_EQ(drive->camera->intrinsics().k1, sample_camera().intrinsics().k1);
  EXPECT_EQ(drive->camera->extrinsics().pitch, sample_camera().extrinsics().pitch);

  ASSERT_EQ(drive->camera_frames.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const CameraFrame& f = drive->camera_frames[i];
    EXPECT_EQ(f.timestamp_ns, 1'000'000'000 + i * 33'333'333);
    EXPECT_EQ(f.camera_id, "front");
    EXPECT_EQ(f.video_frame_index, -1);
    EXPECT_TRUE(fs::path(f.image_path).is_absolute());
    auto image = load_camera_image(f);
    ASSERT_TRUE(image.ok()) << image.status().to_string();
    ASSERT_EQ(image->size(), test_image(i).size());
    // JPEG q90 is lossy but close.
    EXPECT_LT(cv::norm(*image, test_image(i), cv::NORM_L1) / image->total(), 6.0);
  }

  const auto can = sample_can();
  ASSERT_EQ(drive->can.size(), can.size());
  for (std::size_t i = 0; i < can.size(); ++i) {
    EXPECT_EQ(drive->can[i].timestamp_ns, can[i].timestamp_ns);
    EXPECT_EQ(drive->can[i].speed, can[i].speed);
    EXPECT_EQ(drive->can[i].yaw_rate, can[i].yaw_rate);
    EXPECT_EQ(drive->can[i].steering_angle, can[i].steering_angle);
    EXPECT_EQ(drive->can[i].longitudinal_acceleration, can[i].longitudinal_acceleration);
    EXPECT_EQ(drive->can[i].turn_signal, can[i].turn_signal);
  }

  const auto scans = sample_scans();
  ASSERT_EQ(drive->scans.size(), scans.size());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    EXPECT_EQ(drive->scans[i].timestamp_ns, scans[i].timestamp_ns);
    EXPECT_EQ(drive->scans[i].kind, scans[i].kind);
    EXPECT_EQ(drive->scans[i].sensor_id, scans[i].sensor_id);
    ASSERT_EQ(drive->scans[i].objects.size(), scans[i].objects.size());
    for (std::size_t k = 0; k < scans[i].objects.size(); ++k)
      expect_equal(drive->scans[i].objects[k], scans[i].objects[k]);
  }

  const auto truth = sample_ground_truth();
  ASSERT_EQ(drive->ground_truth.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const GroundTruthFrame &a = drive->ground_truth[i], &b = truth[i];
    EXPECT_EQ(a.timestamp_ns, b.timestamp_ns);
    EXPECT_EQ(a.ego.world_position, b.ego.world_position);
    EXPECT_EQ(a.ego.world_heading, b.ego.world_heading);
    EXPECT_EQ(a.ego.speed, b.ego.speed);
    EXPECT_EQ(a.ego.acceleration, b.ego.acceleration);
    EXPECT_EQ(a.ego.yaw_rate, b.ego.yaw_rate);
    EXPECT_EQ(a.ego.station, b.ego.station);
    EXPECT_EQ(a.ego.lane, b.ego.lane);
    EXPECT_EQ(a.ego.lateral_in_lane, b.ego.lateral_in_lane);
    ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
    for (std::size_t k = 0; k < b.vehicles.size(); ++k) {
      EXPECT_EQ(a.vehicles[k].id, b.vehicles[k].id);
      EXPECT_EQ(a.vehicles[k].position, b.vehicles[k].position);
      EXPECT_EQ(a.vehicles[k].velocity, b.vehicles[k].velocity);
      EXPECT_EQ(a.vehicles[k].width, b.vehicles[k].width);
      EXPECT_EQ(a.vehicles[k].length, b.vehicles[k].length);
      EXPECT_EQ(a.vehicles[k].heading, b.vehicles[k].heading);
      EXPECT_EQ(a.vehicles[k].acceleration, b.vehicles[k].acceleration);
      EXPECT_EQ(a.vehicles[k].lane_index, b.vehicles[k].lane_index);
      EXPECT_EQ(a.vehicles[k].object_class, b.vehicles[k].object_class);
      ASSERT_EQ(a.vehicles[k].image_box.has_value(), b.vehicles[k].image_box.has_value());
      if (b.vehicles[k].image_box) {
        const ImageBoxTruth &ba = *a.vehicles[k].image_box, &bb = *b.vehicles[k].image_box;
        EXPECT_EQ(ba.left_px, bb.left_px);
        EXPECT_EQ(ba.top_px, bb.top_px);
        EXPECT_EQ(ba.width_px, bb.width_px);
        EXPECT_EQ(ba.height_px, bb.height_px);
        EXPECT_EQ(ba.visible_fraction, bb.visible_fraction);
      }
    }
    ASSERT_EQ(a.boundaries.size(), b.boundaries.size());
    for (std::size_t k = 0; k < b.boundaries.size(); ++k) {
      EXPECT_EQ(a.boundaries[k].position, b.boundaries[k].position);
      EXPECT_EQ(a.boundaries[k].lateral_offset, b.boundaries[k].lateral_offset);
      EXPECT_EQ(a.boundaries[k].heading, b.boundaries[k].heading);
      EXPECT_EQ(a.boundaries[k].curvature, b.boundaries[k].curvature);
      EXPECT_EQ(a.boundaries[k].curvature_rate, b.boundaries[k].curvature_rate);
      EXPECT_EQ(a.boundaries[k].marking, b.boundaries[k].marking);
      EXPECT_EQ(a.boundaries[k].confidence, b.boundaries[k].confidence);
    }
  }
}

TEST_F(DriveTest, OptionalFieldsAreAbsentFromTheFileWhenUnset) {
  write_sample_drive();
  const auto lines = read_lines(dir_ / "objects.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  // The bare radar object has only id, x, z and class.
  EXPECT_NE(lines[0].find(R"({"class":"unknown","id":-1,"x":-3.5,"z":-20.0})"), std::string::npos) << lines[0];
}

TEST_F(DriveTest, GroundTruthWithoutImageBoxesFromAnOlderWriterStillReads) {
  write_sample_drive();
  // Drop every image_box object, as a writer before the key existed would have.
  std::vector<std::string> lines = read_lines(dir_ / "ground_truth.jsonl");
  for (std::string& line : lines) {
    for (std::size_t at; (at = line.find(",\"image_box\":{")) != std::string::npos;) {
      line.erase(at, line.find('}', at) - at + 1);
    }
    ASSERT_EQ(line.find("image_box"), std::string::npos) << line;
  }
  write_lines(dir_ / "ground_truth.jsonl", lines);
  auto drive = read_drive(dir_.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  ASSERT_EQ(drive->ground_truth.size(), 2u);
  for (const GroundTruthFrame& f : drive->ground_truth) {
    ASSERT_EQ(f.vehicles.size(), 2u);
    for (const VehicleTruth& v : f.vehicles) EXPECT_FALSE(v.image_box.has_value());
  }
}

TEST_F(DriveTest, ImageBoxOutOfRangeIsNamedAndRefusedByTheWriter) {
  write_sample_drive();
  std::vector<std::string> lines = read_lines(dir_ / "ground_truth.jsonl");
  const std::size_t at = lines[1].find("\"visible_fraction\":0.8125");
  ASSERT_NE(at, std::string::npos) << lines[1];
  lines[1].replace(at, std::string("\"visible_fraction\":0.8125").size(), "\"visible_fraction\":1.5");
  write_lines(dir_ / "ground_truth.jsonl", lines);
  expect_error(StatusCode::kDataLoss, {"ground_truth.jsonl line 2", "'vehicles[0].image_box.visible_fraction' = 1.5",
                                       "allowed [0, 1]"});

  const fs::path other = dir_.string() + "_writer";
  fs::remove_all(other);
  auto writer = DriveWriter::create(other.string(), sample_info(), std::nullopt);
  ASSERT_TRUE(writer.ok()) << writer.status().to_string();
  GroundTruthFrame frame = sample_ground_truth().front();
  frame.vehicles[0].image_box->width_px = 0.0;
  const Status st = (*writer)->add_ground_truth(frame);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("'vehicles[0].image_box.width_px' = 0 must be positive"), std::string::npos)
      << st.message();
  fs::remove_all(other);
}

TEST_F(DriveTest, MotGroundTruthHasOneLinePerImageBoxWithFlagsFromVisibilityAndHeight) {
  write_sample_drive();
  auto drive = read_drive(dir_.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  // The sample car is 22.75 px tall and 81 % visible: must be detected at the defaults.
  auto lines = mot_ground_truth(*drive);
  ASSERT_TRUE(lines.ok()) << lines.status().to_string();
  ASSERT_EQ(lines->size(), 2u);  // two truth frames, one boxed vehicle each (the truck has none)
  EXPECT_EQ((*lines)[0].frame, 1);
  EXPECT_EQ((*lines)[1].frame, 2);
  EXPECT_EQ((*lines)[0].id, 11);
  EXPECT_TRUE((*lines)[0].must_detect);
  EXPECT_EQ(mot_ground_truth_text({(*lines)[0]}), "1,11,101.25,55.50,30.33,22.75,1,3,0.812\n");
  MotGroundTruthParams taller;
  taller.min_height_px = 24.0;
  EXPECT_FALSE(mot_ground_truth(*drive, taller)->front().must_detect);
  MotGroundTruthParams more_visible;
  more_visible.min_visible_fraction = 0.9;
  EXPECT_FALSE(mot_ground_truth(*drive, more_visible)->front().must_detect);
  more_visible.min_visible_fraction = 1.5;
  EXPECT_EQ(mot_ground_truth(*drive, more_visible).status().code(), StatusCode::kInvalidArgument);

  const fs::path gt = dir_ / "mot" / "gt.txt";
  ASSERT_TRUE(write_mot_ground_truth(*drive, gt.string()).ok());
  EXPECT_EQ(read_lines(gt).size(), 2u);
  EXPECT_EQ(read_lines(dir_ / "mot" / "frames.txt"), (std::vector<std::string>{"1", "2", "3"}));
}

TEST_F(DriveTest, RecordedDriveWithoutGroundTruthOrCalibrationReads) {
  DriveInfo info = sample_info();
  info.source = "recorded";
  auto writer = DriveWriter::create(dir_.string(), info, std::nullopt);
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE((*writer)->add_can(sample_can()[0]).ok());
  ASSERT_TRUE((*writer)->close(0.0).ok());
  EXPECT_FALSE(fs::exists(dir_ / "ground_truth.jsonl"));
  auto drive = read_drive(dir_.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  EXPECT_FALSE(drive->camera.has_value());
  EXPECT_TRUE(drive->ground_truth.empty());
  EXPECT_TRUE(drive->camera_frames.empty());
  EXPECT_EQ(drive->can.size(), 1u);
}

TEST_F(DriveTest, MissingDriveJsonIsNotFound) {
  write_sample_drive();
  fs::remove(dir_ / "drive.json");
  expect_error(StatusCode::kNotFound, {dir_.string(), "drive.json is missing"});
  fs::remove_all(dir_);
  expect_error(StatusCode::kNotFound, {dir_.string(), "does not exist"});
}

TEST_F(DriveTest, NanValueNamesFileLineAndKey) {
  write_sample_drive();
  auto lines = read_lines(dir_ / "can.jsonl");
  lines[1] = R"({"t_ns":1010000000,"speed":NaN,"yaw_rate":0,"steering_angle":0,"accel":0,"turn_signal":"off"})";
  write_lines(dir_ / "can.jsonl", lines);
  expect_error(StatusCode::kDataLoss, {"can.jsonl line 2: 'speed' is NaN"});
}

TEST_F(DriveTest, NonFiniteAndNullValuesInNestedKeysAreNamed) {
  write_sample_drive();
  auto lines = read_lines(dir_ / "objects.jsonl");
  lines[2] = R"({"t_ns":1020000000,"sensor":"radar","sensor_id":"r","objects":[{"id":1,"x":1,"z":2},)"
             R"({"id":2,"x":-Infinity,"z":2}]})";
  write_lines(dir_ / "objects.jsonl", lines);
  expect_error(StatusCode::kDataLoss, {"objects.jsonl line 3: 'objects[1].x' is infinite"});
  lines[2] = R"({"t_ns":1020000000,"sensor":"radar","sensor_id":"r","objects":[{"id":1,"x":null,"z":2}]})";
  write_lines(dir_ / "objects.jsonl", lines);
  expect_error(StatusCode::kDataLoss, {"objects.jsonl line 3: 'objects[0].x' is null"});
  // A string that merely contains the word NaN stays a string.
  lines[2] = R"({"t_ns":1020000000,"sensor":"radar","sensor_id":"NaN Infinity","objects":[]})";
  write_lines(dir_ / "objects.jsonl", lines);
  auto drive = read_drive(dir_.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  EXPECT_EQ(drive->scans[2].sensor_id, "NaN Infinity");
}

TEST_F(DriveTest, BackwardsTimestampIsOutOfRange) {
  write_sample_drive();
  auto lines = read_lines(dir_ / "can.jsonl");
  std::swap(lines[1], lines[2]);
  write_lines(dir_ / "can.jsonl", lines);
  expect_error(StatusCode::kOutOfRange, {"can.jsonl line 3: 't_ns'", "goes backwards"});
}

TEST_F(DriveTest, UnknownSensorKindIsNamed) {
  write_sample_drive();
  auto lines = read_lines(dir_ / "objects.jsonl");
  const auto at = lines[1].find("\"lidar\"");
  ASSERT_NE(at, std::string::npos);
  lines[1].replace(at, 7, "\"sonar\"");
  write_lines(dir_ / "objects.jsonl", lines);
  expect_error(StatusCode::kDataLoss, {"objects.jsonl line 2: 'sensor' = 'sonar' is not one of radar|lidar"});
}

TEST_F(DriveTest, TruncatedLastLineIsAnErrorNamingTheLine) {
  write_sample_drive();
  std::string text = read_text(dir_ / "ground_truth.jsonl");
  text.resize(text.size() - 40);  // the second (last) record loses its end and its newline
  write_text(dir_ / "ground_truth.jsonl", text);
  expect_error(StatusCode::kDataLoss, {"ground_truth.jsonl line 2: truncated"});
}

TEST_F(DriveTest, CompleteLastLineWithoutNewlineIsAccepted) {
  write_sample_drive();
  std::string text = read_text(dir_ / "can.jsonl");
  text.pop_back();
  write_text(dir_ / "can.jsonl", text);
  auto drive = read_drive(dir_.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  EXPECT_EQ(drive->can.size(), sample_can().size());
}

TEST_F(DriveTest, MissingImageFileIsNotFound) {
  write_sample_drive();
  fs::remove(dir_ / "camera" / "000001.jpg");
  expect_error(StatusCode::kNotFound, {"camera/frames.jsonl line 2: 'file'", "camera/000001.jpg does not exist"});
}

TEST_F(DriveTest, MissingRequiredKeyAndHalfVelocityPairAreNamed) {
  write_sample_drive();
  auto can = read_lines(dir_ / "can.jsonl");
  can[0] = R"({"t_ns":1000000000,"speed":1,"steering_angle":0,"accel":0,"turn_signal":"off"})";
  write_lines(dir_ / "can.jsonl", can);
  expect_error(StatusCode::kDataLoss, {"can.jsonl line 1: 'yaw_rate' is missing"});
  fs::remove(dir_ / "can.jsonl");
  expect_error(StatusCode::kNotFound, {"can.jsonl (or can.csv) is missing"});
}

TEST_F(DriveTest, VelocityNeedsBothComponentsAndTurnSignalMustBeKnown) {
  write_sample_drive();
  const auto original_objects = read_lines(dir_ / "objects.jsonl");
  auto objects = original_objects;
  objects[2] = R"({"t_ns":1020000000,"sensor":"radar","sensor_id":"r","objects":[{"id":1,"x":1,"z":2,"vx":0.5}]})";
  write_lines(dir_ / "objects.jsonl", objects);
  expect_error(StatusCode::kDataLoss, {"objects.jsonl line 3: 'objects[0].vz' is missing"});
  write_lines(dir_ / "objects.jsonl", original_objects);
  auto can = read_lines(dir_ / "can.jsonl");
  can[3] = R"({"t_ns":1030000000,"speed":1,"yaw_rate":0,"steering_angle":0,"accel":0,"turn_signal":"up"})";
  write_lines(dir_ / "can.jsonl", can);
  expect_error(StatusCode::kDataLoss, {"can.jsonl line 4: 'turn_signal' = 'up' is not one of off|left|right|hazard"});
}

TEST_F(DriveTest, NewerFormatVersionIsRejected) {
  write_sample_drive();
  std::string info = read_text(dir_ / "drive.json");
  const auto at = info.find("\"format_version\": 1");
  ASSERT_NE(at, std::string::npos) << info;
  info.replace(at, 19, "\"format_version\": 2");
  write_text(dir_ / "drive.json", info);
  expect_error(StatusCode::kDataLoss, {"drive.json: 'format_version' = 2 is not supported"});
}

TEST_F(DriveTest, CanCsvReadsAndReportsBadValues) {
  write_sample_drive();
  fs::remove(dir_ / "can.jsonl");
  write_text(dir_ / "can.csv",
             "t_ns,speed,yaw_rate,steering_angle,accel,turn_signal\n"
             "1000000000,27.5,0.01,-0.002,0.25,off\n"
             "1010000000, 27.75 ,0.0125,-0.001,0.5,left\r\n");
  auto drive = read_drive(dir_.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  ASSERT_EQ(drive->can.size(), 2u);
  EXPECT_EQ(drive->can[1].timestamp_ns, 1010000000);
  EXPECT_EQ(drive->can[1].speed, 27.75);
  EXPECT_EQ(drive->can[1].yaw_rate, 0.0125);
  EXPECT_EQ(drive->can[1].steering_angle, -0.001);
  EXPECT_EQ(drive->can[1].longitudinal_acceleration, 0.5);
  EXPECT_EQ(drive->can[1].turn_signal, TurnSignal::kLeft);

  write_text(dir_ / "can.csv",
             "t_ns,speed,yaw_rate,steering_angle,accel,turn_signal\n"
             "1000000000,27.5,0.01,-0.002,0.25,off\n"
             "1010000000,nan,0.0125,-0.001,0.5,left\n");
  expect_error(StatusCode::kDataLoss, {"can.csv line 3: 'speed' is NaN"});
  write_text(dir_ / "can.csv", "t_ns,speed,yaw_rate,accel,turn_signal\n");
  expect_error(StatusCode::kDataLoss, {"can.csv line 1", "'steering_angle'"});
  write_text(dir_ / "can.jsonl", "");
  expect_error(StatusCode::kFailedPrecondition, {"both can.jsonl and can.csv exist"});
}

TEST_F(DriveTest, VideoFramesReferToTheVideo) {
  write_sample_drive();
  const fs::path video = dir_ / "camera" / "video.avi";
  {
    cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(160, 120));
    ASSERT_TRUE(writer.isOpened()) << "OpenCV cannot write MJPG .avi here";
    for (int i = 0; i < 3; ++i) writer.write(test_image(i));
  }
  for (int i = 0; i < 3; ++i) fs::remove(dir_ / "camera" / cv::format("%06d.jpg", i));
  write_lines(dir_ / "camera" / "frames.jsonl",
              {R"({"t_ns":1000000000,"frame":0,"camera_id":"front"})",
               R"({"t_ns":1033333333,"frame":1,"camera_id":"front"})", R"({"t_ns":1066666666,"frame":2})"});
  auto drive = read_drive(dir_.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  ASSERT_EQ(drive->camera_frames.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const CameraFrame& f = drive->camera_frames[i];
    EXPECT_EQ(f.video_frame_index, i);
    EXPECT_EQ(f.image_path, fs::absolute(video).lexically_normal().string());
    EXPECT_EQ(f.camera_id, "front");
    auto image = load_camera_image(f);
    ASSERT_TRUE(image.ok()) << image.status().to_string();
    ASSERT_EQ(image->size(), cv::Size(160, 120));
    // Each decoded frame is closest to the image written at its index.
    for (int other = 0; other < 3; ++other) {
      if (other == i) continue;
      EXPECT_LT(cv::norm(*image, test_image(i), cv::NORM_L1), cv::norm(*image, test_image(other), cv::NORM_L1));
    }
  }

  write_lines(dir_ / "camera" / "frames.jsonl", {R"({"t_ns":1000000000,"frame":3})"});
  expect_error(StatusCode::kOutOfRange, {"camera/frames.jsonl line 1: 'frame' = 3 is past the end", "(3 frames)"});
  fs::remove(video);
  expect_error(StatusCode::kNotFound, {"camera/frames.jsonl line 1: 'frame'", "video.mp4"});
}

TEST_F(DriveTest, WriterRefusesNonFiniteValuesBackwardsTimeAndAnExistingDrive) {
  auto writer = DriveWriter::create(dir_.string(), sample_info(), std::nullopt);
  ASSERT_TRUE(writer.ok());
  CanSample s = sample_can()[1];
  s.speed = std::nan("");
  Status nan = (*writer)->add_can(s);
  EXPECT_EQ(nan.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(nan.message().find("can.jsonl: 'speed' is NaN"), std::string::npos) << nan.message();
  ASSERT_TRUE((*writer)->add_can(sample_can()[1]).ok());
  Status backwards = (*writer)->add_can(sample_can()[0]);
  EXPECT_EQ(backwards.code(), StatusCode::kOutOfRange) << backwards.to_string();
  ObjectScan scan = sample_scans()[0];
  scan.objects[0].heading = INFINITY;
  Status inf = (*writer)->add_scan(scan);
  EXPECT_NE(inf.message().find("'objects[0].heading' is infinite"), std::string::npos) << inf.message();
  ASSERT_TRUE((*writer)->close(1.0).ok());
  EXPECT_EQ((*writer)->add_can(sample_can()[2]).code(), StatusCode::kFailedPrecondition);

  auto again = DriveWriter::create(dir_.string(), sample_info(), std::nullopt);
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.status().code(), StatusCode::kFailedPrecondition);
  // What was accepted reads back.
  auto drive = read_drive(dir_.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  EXPECT_EQ(drive->can.size(), 1u);
}

}  // namespace
}  // namespace surround::drive
