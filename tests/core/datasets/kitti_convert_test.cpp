// KITTI camera boxes -> Surround ego frame (known answers for positions, headings, offsets),
// the drive a sequence becomes (lidar objects, CAN, ground truth), and the seeded noise.
#include "surround/datasets/kitti_convert.hpp"

#include <cmath>
#include <gtest/gtest.h>

#include "core/datasets/kitti_text.hpp"

namespace surround::datasets {
namespace {

constexpr double kPi = 3.14159265358979323846;

KittiCalib calib(bool with_offsets) {
  auto c = parse_kitti_calib(testing::calib_text(with_offsets), "calib");
  EXPECT_TRUE(c.ok()) << c.status().message();
  return *c;
}

KittiSequence sequence(const std::string& labels, int frames, double vf = 5.0, double wu = 0.1, bool offsets = false) {
  KittiSequence seq;
  seq.name = "test";
  auto l = parse_kitti_labels(labels, "labels");
  EXPECT_TRUE(l.ok()) << l.status().message();
  seq.labels = *l;
  std::string oxts;
  for (int k = 0; k < frames; ++k) oxts += testing::oxts_line(49.0, 8.0, 0.0, vf, wu);
  seq.oxts = *parse_kitti_oxts(oxts, "oxts");
  seq.calib = calib(offsets);
  return seq;
}

TEST(KittiEgoTransform, BoxStraightAheadAtTenMetresIsAtZTenXZero) {
  const auto tf = KittiEgoTransform::from_calib(calib(false));
  const Eigen::Vector2d p = tf.position({0.0, 1.65, 10.0});
  EXPECT_NEAR(p.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.y(), 10.0, 1e-12);
}

TEST(KittiEgoTransform, ObjectLeftOfTheCameraHasNegativeX) {
  const auto tf = KittiEgoTransform::from_calib(calib(false));
  const Eigen::Vector2d left = tf.position({-3.0, 1.65, 20.0});   // camera x right: -3 is 3 m left
  const Eigen::Vector2d right = tf.position({2.0, 1.65, 20.0});
  EXPECT_NEAR(left.x(), -3.0, 1e-12);
  EXPECT_NEAR(right.x(), 2.0, 1e-12);
  EXPECT_NEAR(left.y(), 20.0, 1e-12);
}

TEST(KittiEgoTransform, EgoOriginSitsBelowTheImuBehindAndLeftOfTheCamera) {
  // The IMU is 1.08 m behind and 0.32 m left of camera 0 in this calibration.
  const auto tf = KittiEgoTransform::from_calib(calib(true));
  const Eigen::Vector2d p = tf.position({0.0, 1.65, 10.0});
  EXPECT_NEAR(p.y(), 11.08, 1e-9);
  EXPECT_NEAR(p.x(), 0.32, 1e-9);
}

TEST(KittiEgoTransform, HeadingFollowsSurroundsCounterClockwiseConvention) {
  const auto tf = KittiEgoTransform::from_calib(calib(false));
  EXPECT_NEAR(tf.heading(-kPi / 2), 0.0, 1e-12);             // driving ahead, along camera +z
  EXPECT_NEAR(tf.heading(0.0), -kPi / 2, 1e-12);             // facing camera +x: to the right
  EXPECT_NEAR(std::abs(tf.heading(kPi / 2)), kPi, 1e-12);    // oncoming
  EXPECT_NEAR(tf.heading(kPi), kPi / 2, 1e-12);              // facing left
  // A heading h points along (-sin h, cos h) in (x, z): check against the box's own axis.
  const double ry = -1.2;
  const double h = tf.heading(ry);
  const Eigen::Vector2d axis = tf.position({std::cos(ry), 0.0, -std::sin(ry)}) - tf.position({0.0, 0.0, 0.0});
  EXPECT_NEAR(-std::sin(h), axis.x(), 1e-12);
  EXPECT_NEAR(std::cos(h), axis.y(), 1e-12);
}

TEST(KittiEgoTransform, CameraPointInvertsPositionAtTheGivenHeight) {
  const auto tf = KittiEgoTransform::from_calib(calib(true));
  const Eigen::Vector3d camera(-2.5, 0.9, 17.0);
  const Eigen::Vector3d back = tf.camera_point(tf.position(camera), 0.9);
  EXPECT_NEAR((back - camera).norm(), 0.0, 1e-9);
}

TEST(KittiEgoTransform, ProjectsWithP2AndRejectsPointsBehindTheCamera) {
  const auto tf = KittiEgoTransform::from_calib(calib(false));
  const auto centre = tf.project({0.0, 0.0, 10.0});
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 600.0, 1e-9);  // the principal point
  EXPECT_NEAR(centre->y(), 180.0, 1e-9);
  const auto left = tf.project({-1.0, 0.0, 7.0});
  ASSERT_TRUE(left.has_value());
  EXPECT_NEAR(left->x(), 500.0, 1e-9);
  EXPECT_FALSE(tf.project({0.0, 0.0, -5.0}).has_value());
}

TEST(KittiConvert, VehiclesBecomeLidarObjectsAndTruthOthersDoNot) {
  const std::string labels = testing::label_line(0, 7, "Car", 0.0, 1.65, 10.0, -kPi / 2) +
                             testing::label_line(0, 8, "Pedestrian", 2.0, 1.65, 8.0, 0.0, 1.7, 0.6, 0.8) +
                             testing::label_line(0, 9, "Truck", -3.7, 1.65, 30.0, -kPi / 2, 3.0, 2.5, 12.0) +
                             testing::dont_care_line(0, 10, 20, 30, 40);
  KittiImportParams params;
  params.noise_sigma_x = params.noise_sigma_z = 0.0;
  auto kd = convert_kitti_sequence(sequence(labels, 2), params);
  ASSERT_TRUE(kd.ok()) << kd.status().message();
  ASSERT_EQ(kd->drive.scans.size(), 2u);
  const ObjectScan& scan = kd->drive.scans[0];
  EXPECT_EQ(scan.kind, SensorKind::kLidar);
  ASSERT_EQ(scan.objects.size(), 2u);  // Car and Truck, not the Pedestrian
  EXPECT_EQ(scan.objects[0].object_id, 7);
  EXPECT_EQ(scan.objects[0].object_class, ObjectClass::kCar);
  EXPECT_NEAR(scan.objects[0].position.x(), 0.0, 1e-12);
  EXPECT_NEAR(scan.objects[0].position.y(), 10.0, 1e-12);
  EXPECT_NEAR(*scan.objects[0].heading, 0.0, 1e-6);  // the text holds ry to 6 decimals
  EXPECT_EQ(scan.objects[1].object_class, ObjectClass::kTruck);
  EXPECT_NEAR(scan.objects[1].position.x(), -3.7, 1e-12);
  EXPECT_NEAR(*scan.objects[1].length, 12.0, 1e-12);
  EXPECT_FALSE(scan.objects[0].position_covariance.has_value());  // sigma 0: no covariance
  EXPECT_TRUE(kd->drive.scans[1].objects.empty());                // frame 1 has no labels: an empty scan
  ASSERT_EQ(kd->drive.ground_truth.size(), 2u);
  ASSERT_EQ(kd->drive.ground_truth[0].vehicles.size(), 2u);
  EXPECT_EQ(kd->drive.ground_truth[0].vehicles[1].lane_index, -1);
  ASSERT_EQ(kd->frames[0].dont_care.size(), 1u);
  EXPECT_DOUBLE_EQ(kd->frames[0].dont_care[0][2], 30.0);
  EXPECT_EQ(kd->drive.info.source, "recorded");
  EXPECT_NEAR(kd->drive.info.duration, 0.1, 1e-12);
}

TEST(KittiConvert, BoxCentreIsHalfTheHeightAboveTheBottomFace) {
  // A box tilted nowhere: its centre's ego position equals the bottom face's, whatever the height.
  KittiImportParams params;
  params.noise_sigma_x = params.noise_sigma_z = 0.0;
  auto kd = convert_kitti_sequence(sequence(testing::label_line(0, 1, "Car", 1.0, 1.65, 12.0, 0.0, 4.0), 1), params);
  ASSERT_TRUE(kd.ok());
  EXPECT_NEAR(kd->drive.scans[0].objects[0].position.x(), 1.0, 1e-12);
  EXPECT_NEAR(kd->drive.scans[0].objects[0].position.y(), 12.0, 1e-12);
}

TEST(KittiConvert, CanCarriesOxtsSpeedAndYawRateWithTheSameSign) {
  auto kd = convert_kitti_sequence(sequence("", 3, 8.5, 0.12), KittiImportParams{});
  ASSERT_TRUE(kd.ok());
  ASSERT_EQ(kd->drive.can.size(), 3u);
  EXPECT_EQ(kd->drive.can[2].timestamp_ns, 200'000'000);
  EXPECT_DOUBLE_EQ(kd->drive.can[1].speed, 8.5);
  EXPECT_DOUBLE_EQ(kd->drive.can[1].yaw_rate, 0.12);  // OXTS wu: about up, left positive, as Surround
  auto reversing = convert_kitti_sequence(sequence("", 1, -0.02, 0.0), KittiImportParams{});
  ASSERT_TRUE(reversing.ok());
  EXPECT_DOUBLE_EQ(reversing->drive.can[0].speed, 0.0);  // standstill jitter: CAN speed is not negative
}

TEST(KittiConvert, TruthVelocityComesFromTheOxtsPoses) {
  // Ego at rest; the car moves 1 m forward per frame (10 m/s).
  std::string labels;
  for (int k = 0; k < 3; ++k) labels += testing::label_line(k, 1, "Car", 0.0, 1.65, 10.0 + k, -kPi / 2);
  auto kd = convert_kitti_sequence(sequence(labels, 3, 0.0, 0.0), KittiImportParams{});
  ASSERT_TRUE(kd.ok());
  for (int k = 0; k < 3; ++k) {
    const auto& v = kd->drive.ground_truth[k].vehicles.at(0);
    EXPECT_NEAR(v.velocity.y(), 10.0, 1e-6) << "frame " << k;
    EXPECT_NEAR(v.velocity.x(), 0.0, 1e-6) << "frame " << k;
  }
}

TEST(KittiConvert, NoiseIsSeededAndHasTheRequestedSpread) {
  std::string labels;
  const int frames = 2000;
  for (int k = 0; k < frames; ++k) labels += testing::label_line(k, 1, "Car", 0.0, 1.65, 20.0, -kPi / 2);
  KittiImportParams params;
  params.noise_sigma_x = 0.3;
  params.noise_sigma_z = 0.1;
  params.seed = 42;
  const KittiSequence seq = sequence(labels, frames);
  auto a = convert_kitti_sequence(seq, params);
  auto b = convert_kitti_sequence(seq, params);
  params.seed = 43;
  auto c = convert_kitti_sequence(seq, params);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  double sx = 0, sz = 0, mx = 0;
  int differ = 0;
  for (int k = 0; k < frames; ++k) {
    const Eigen::Vector2d pa = a->drive.scans[k].objects[0].position;
    EXPECT_EQ(pa, b->drive.scans[k].objects[0].position);
    if (pa != c->drive.scans[k].objects[0].position) ++differ;
    const Eigen::Vector2d e = pa - a->drive.ground_truth[k].vehicles[0].position;
    sx += e.x() * e.x();
    sz += e.y() * e.y();
    mx += e.x();
  }
  EXPECT_EQ(differ, frames);
  EXPECT_NEAR(std::sqrt(sx / frames), 0.3, 0.3 * 0.1);
  EXPECT_NEAR(std::sqrt(sz / frames), 0.1, 0.1 * 0.1);
  EXPECT_NEAR(mx / frames, 0.0, 4 * 0.3 / std::sqrt(frames));
  const Eigen::Matrix2d cov = *a->drive.scans[0].objects[0].position_covariance;
  EXPECT_NEAR(cov(0, 0), 0.09, 1e-12);
  EXPECT_NEAR(cov(1, 1), 0.01, 1e-12);
  EXPECT_EQ(cov(0, 1), 0.0);
}

TEST(KittiConvert, RejectsANegativeSigmaNamingIt) {
  KittiImportParams params;
  params.noise_sigma_z = -0.1;
  auto kd = convert_kitti_sequence(sequence("", 1), params);
  ASSERT_FALSE(kd.ok());
  EXPECT_EQ(kd.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(kd.status().message().find("noise_sigma_z"), std::string::npos);
}

}  // namespace
}  // namespace surround::datasets
